// What the lossless and SwingWrapper payload decoders share around their own phases (internal
// to core/codec): the payload's bytes as they arrive, checked against its declared size; the
// range decoder over the body behind the payload header, started once it can load its first
// bytes; sticky errors; and feed_payload(), the whole of a decoder's feed() but its phases.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/status.h"
#include "entropy/range_coder.h"

namespace sww {

struct PayloadFeed {
  size_t payload_size = 0;      // declared by the container header
  std::vector<uint8_t> buffer;  // the payload bytes fed so far
  bool last = false;            // all payload_size bytes are in
  size_t body_offset = 0;       // where the range-coded body starts, once the header is read
  std::optional<RangeDecoder> rd;
  Status error;

  // Starts the range decoder on the body unless it runs already. It loads its first bytes on
  // construction, so it waits (false) until they and one unit of `max_unit_bytes` are in, or
  // the payload is complete.
  bool start_body(size_t max_unit_bytes) {
    if (rd) return true;
    const size_t body = buffer.size() - body_offset;
    if (!last && body < kRangeDecoderInitBytes + max_unit_bytes) return false;
    rd.emplace(buffer.data() + body_offset, body);
    return true;
  }

  // True when the next unit, at most `max_unit_bytes` of body, can be decoded without running
  // past the bytes present (the range decoder must be started).
  bool unit_available(size_t max_unit_bytes) const {
    return last || buffer.size() - body_offset >= rd->position() + max_unit_bytes;
  }
};

// One feed() of the payload decoder state `s`, a PayloadFeed with
//   `phase`              of an enum Phase with kDone and kFailed (and its own phases),
//   fail(Status)         records the error, sets kFailed and returns it,
//   decode_available()   runs the phases as far as the bytes allow.
// Errors are sticky. Bytes past the declared payload size are kCorruptData, and a complete
// payload that leaves the decoder short of kDone is kTruncated; `name` names the coder in both.
template <class State>
Status feed_payload(State& s, const char* name, const uint8_t* data, size_t size) {
  using Phase = typename State::Phase;
  if (s.phase == Phase::kFailed) return s.error;
  if (size > s.payload_size - s.buffer.size() || (s.phase == Phase::kDone && size > 0)) {
    return s.fail(
        Status(StatusCode::kCorruptData, std::string("bytes after the ") + name + " payload"));
  }
  if (s.phase == Phase::kDone) return Status::ok();
  if (size > 0) s.buffer.insert(s.buffer.end(), data, data + size);
  s.last = s.buffer.size() == s.payload_size;
  if (s.rd) s.rd->extend(s.buffer.data() + s.body_offset, s.buffer.size() - s.body_offset);
  if (Status status = s.decode_available(); !status.is_ok()) return s.fail(std::move(status));
  if (s.last && s.phase != Phase::kDone) {
    return s.fail(Status(StatusCode::kTruncated, std::string(name) + " payload ends early"));
  }
  return Status::ok();
}

}  // namespace sww
