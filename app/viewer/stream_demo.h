// StreamDemo: plays a .swg file into a StreamDecoder at a chosen bandwidth, so that the model
// appears triangle by triangle as its bytes arrive.
//
// Time is given by the caller (advance(dt)), so the demo is deterministic and testable: after
// t seconds at b bytes per second, floor(t * b) bytes have been fed (or the whole file). Once the
// last byte is in, the decoder's last steps run as the decode options say: a sharpened mesh then
// has its split faces rewritten in place and its vertices moved (StreamDecoder).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "sww.h"

namespace sww::viewer {

class StreamDemo {
 public:
  // Starts over with `file` (shared, not copied); paused, nothing received.
  void reset(std::shared_ptr<const std::vector<uint8_t>> file);
  // Back to the start of the same file.
  void rewind();
  // How the decoder ends (whether it sharpens); takes effect at the next reset() or rewind().
  void set_decode_options(const DecodeOptions& options) { options_ = options; }
  const DecodeOptions& decode_options() const { return options_; }

  void play() { playing_ = true; }
  void pause() { playing_ = false; }
  bool playing() const { return playing_; }
  void set_bandwidth(double bytes_per_second) { bandwidth_ = bytes_per_second; }
  double bandwidth() const { return bandwidth_; }

  // While playing, advances the clock by `dt_seconds` and feeds the bytes now due. Returns the
  // number of bytes fed. Pauses at the end of the file or on a decoding error.
  size_t advance(double dt_seconds);
  // Jumps to a share of the file received (scripted capture): rewinds, then feeds
  // floor(fraction * size) bytes at once. The clock is set as if they came at the bandwidth.
  void seek_fraction(double fraction);

  size_t bytes_received() const { return fed_; }
  size_t total_bytes() const { return file_ ? file_->size() : 0; }
  double elapsed_seconds() const { return elapsed_; }
  // Seconds the whole file takes at the current bandwidth.
  double duration_seconds() const;
  bool finished() const { return file_ != nullptr && fed_ == file_->size(); }
  const Status& status() const { return status_; }
  const StreamDecoder& decoder() const { return decoder_; }

 private:
  void feed_to(size_t target);

  std::shared_ptr<const std::vector<uint8_t>> file_;
  DecodeOptions options_;
  StreamDecoder decoder_;
  Status status_;
  double bandwidth_ = 20000.0;
  double elapsed_ = 0.0;
  double budget_ = 0.0;  // fractional bytes carried between frames
  size_t fed_ = 0;
  bool playing_ = false;
};

}  // namespace sww::viewer
