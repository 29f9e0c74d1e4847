// Adaptive binary range coder: BitModel, RangeEncoder, RangeDecoder.
//
// Based on G. N. N. Martin, "Range encoding: an algorithm for removing redundancy from a
// digitised message" (1979), in the cache-byte form popularised by LZMA (I. Pavlov):
// 32-bit range, 64-bit low whose bit 32 is the carry, one cached output byte plus a count of
// pending 0xFF bytes that a later carry turns into 0x00. Byte oriented: the range is renormalised
// by whole bytes whenever it falls below 2^24.
//
// Stream format (pinned by golden tests):
//   - The encoder's first output byte (always 0 in LZMA) is not written; the decoder starts by
//     loading kRangeDecoderInitBytes bytes into its 32-bit code.
//   - A bit is coded against p0 = BitModel::p0() (probability of a 0, 15 bits): the range
//     splits at bound = (range >> 15) * p0, a 0 takes [0, bound), a 1 takes [bound, range).
//   - Direct (equiprobable) bits go in chunks of at most 16: range >>= k, value * range is added.
//   - finish() writes the 4 bytes of low, so a decoder reads exactly the bytes written.
//
// Bounds for streaming decoders (each normalisation step consumes one input byte):
//   - After any decision the range is at least 2^(24-15) * p_min >= 2^9 (p0 and 2^15 - p0 are
//     both >= 1), so at most two shifts restore it to >= 2^24: kMaxBytesPerDecision = 2.
//   - A k-bit direct chunk leaves range >= 2^(24-k): ceil(k/8) bytes, so a call with nbits bits
//     consumes at most max_bytes_for_direct_bits(nbits) = ceil(nbits / 8).
//   So a fresh decoder that is to decode N decisions and D direct-bit calls of n_i bits never
//   reads past kRangeDecoderInitBytes + 2 N + sum ceil(n_i / 8) bytes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/status.h"

namespace sww {

// Probabilities are fixed point with this many fraction bits.
constexpr int kProbBits = 15;
constexpr uint32_t kProbOne = 1u << kProbBits;

// Input bytes that one adaptive decision (RangeDecoder::decode) can consume at most.
constexpr size_t kMaxBytesPerDecision = 2;
// Input bytes that one decode_direct(nbits) call can consume at most; 4 for 32 bits.
constexpr size_t max_bytes_for_direct_bits(int nbits) {
  return nbits <= 0 ? 0 : static_cast<size_t>(nbits + 7) / 8;
}
constexpr size_t kMaxBytesPerDirectCall = max_bytes_for_direct_bits(32);
// Bytes a RangeDecoder reads on construction, before the first decision.
constexpr size_t kRangeDecoderInitBytes = 4;

// An adaptive estimate of the probability that the next bit is 0.
//
// An exponentially decaying average whose rate starts fast and slows as the context sees more
// bits: update n (from 0) moves p0 by 2^-s of the distance to the observed bit, with
// s = floor(log2(n + 2)) capped at kMaxShift. Early updates thus approximate the count-based
// (Krichevsky-Trofimov-like) estimate, later ones a window of ~2^kMaxShift bits.
// Measured (ideal code length, bits per bit) against the LZMA rate 2^-5 and a two-rate mix
// (2^-4 and 2^-7 averaged):          this    2^-5    mix
//   stationary p = 0.05, 1e5 bits    0.293   0.297   0.300   (entropy 0.290)
//   500 contexts of 100 bits, p=0.1  0.505   0.661   0.615   (entropy 0.461)
//   p switching 0.05 / 0.5 per 2000  0.674   0.664   0.664
// The update keeps p0 in [1, kProbOne - 1], so neither symbol ever gets an empty range.
// 4 bytes, trivially copyable; the default is p0 = 1/2, no bits seen.
class BitModel {
 public:
  static constexpr int kMaxShift = 7;

  // P(bit == 0) in units of 2^-kProbBits.
  uint32_t p0() const { return p0_; }

  // Adapts toward `bit` (0 or 1). Branch-free: mask is all ones for a 1.
  void update(int bit) {
    // s = floor(log2(seen_ + 2)); seen_ stops at 2^kMaxShift - 2, where s reaches kMaxShift.
    const int shift = 31 - __builtin_clz(static_cast<unsigned>(seen_) + 2u);
    const uint32_t mask = 0u - static_cast<uint32_t>(bit & 1);
    const uint32_t p = p0_;
    const uint32_t toward_zero = (kProbOne - p) >> shift;
    const uint32_t toward_one = p >> shift;
    p0_ = static_cast<uint16_t>(p + (toward_zero & ~mask) - (toward_one & mask));
    seen_ = static_cast<uint16_t>(seen_ + (seen_ < kSeenLimit ? 1u : 0u));
  }

 private:
  static constexpr uint16_t kSeenLimit = (1u << kMaxShift) - 2;

  uint16_t p0_ = kProbOne / 2;
  uint16_t seen_ = 0;
};

// Encodes bits into a byte buffer it owns. Cannot fail.
class RangeEncoder {
 public:
  RangeEncoder() = default;

  // Pre-sizes the output buffer.
  void reserve(size_t num_bytes) { out_.reserve(num_bytes); }

  // Codes `bit` (0 or nonzero = 1) with `model`'s probability, then adapts the model.
  void encode(BitModel& model, int bit) {
    const uint32_t bound = (range_ >> kProbBits) * model.p0();
    const int one = bit != 0 ? 1 : 0;
    const uint32_t mask = 0u - static_cast<uint32_t>(one);
    low_ += bound & mask;
    range_ = bound + ((range_ - 2 * bound) & mask);  // as in RangeDecoder::decode
    model.update(one);
    while (range_ < kTop) {
      range_ <<= 8;
      shift_low();
    }
  }

  // Codes the low `nbits` bits of `value` (0 <= nbits <= 32) as equiprobable bits, most
  // significant first; higher bits of `value` are ignored.
  void encode_direct(uint32_t value, int nbits);

  // Flushes and returns the stream; the encoder is reset to empty and may be reused.
  std::vector<uint8_t> finish();

  // Bytes finish() would return if called now (exact).
  size_t size() const;

 private:
  static constexpr uint32_t kTop = 1u << 24;

  void encode_direct_chunk(uint32_t value, int nbits);
  void shift_low();

  uint64_t low_ = 0;
  uint32_t range_ = 0xFFFFFFFFu;
  uint8_t cache_ = 0;
  uint64_t cache_size_ = 1;  // the cache byte plus pending 0xFF bytes
  bool skip_first_byte_ = true;
  std::vector<uint8_t> out_;
};

// Decodes a stream written by RangeEncoder from a buffer it does not own (which must outlive
// it). Never reads outside [data, data + size): past the end it reads zero bytes and counts
// them, so overrun() tells that the stream was too short for the symbols requested. Corrupt
// input yields arbitrary symbols, never undefined behaviour; models built on top call
// mark_corrupt() when they decode an impossible value. Callers turn both into a Status with
// check().
class RangeDecoder {
 public:
  RangeDecoder(const uint8_t* data, size_t size) : data_(data), size_(data == nullptr ? 0 : size) {
    for (size_t i = 0; i < kRangeDecoderInitBytes; ++i) code_ = (code_ << 8) | next_byte();
  }

  // Decodes one bit with `model`'s probability, then adapts the model as the encoder did.
  // Branch-free apart from renormalisation: random bits would mispredict half the time.
  int decode(BitModel& model) {
    const uint32_t bound = (range_ >> kProbBits) * model.p0();
    const int bit = code_ >= bound ? 1 : 0;
    const uint32_t mask = 0u - static_cast<uint32_t>(bit);
    code_ -= bound & mask;
    // bound for a 0, range_ - bound for a 1 (modular arithmetic, no overflow concern).
    range_ = bound + ((range_ - 2 * bound) & mask);
    model.update(bit);
    while (range_ < kTop) {
      range_ <<= 8;
      code_ = (code_ << 8) | next_byte();
    }
    return bit;
  }

  // Decodes `nbits` (0..32) equiprobable bits, most significant first; the result is < 2^nbits.
  uint32_t decode_direct(int nbits);

  // Points the decoder at a longer copy of its input (a streaming buffer that grew and may have
  // moved). The first size() bytes must be unchanged, and the decoder must not have read past
  // its old end: callers keep a margin of kMaxBytesPerDecision per decision they decode.
  void extend(const uint8_t* data, size_t size) {
    data_ = data;
    size_ = data == nullptr ? 0 : size;
  }
  size_t size() const { return size_; }

  // Bytes consumed so far, including any zero bytes read past the end.
  size_t position() const { return pos_; }
  // True once the decoder needed bytes beyond the end of its input.
  bool overrun() const { return pos_ > size_; }

  bool corrupt() const { return corrupt_; }
  void mark_corrupt() { corrupt_ = true; }

  // ok, or kTruncated "<what>: range-coded stream of 800 bytes ends early (needed 803)", or
  // kCorruptData "<what>: range-coded stream holds an impossible symbol".
  Status check(const char* what) const;

 private:
  static constexpr uint32_t kTop = 1u << 24;

  uint32_t decode_direct_chunk(int nbits);

  uint32_t next_byte() {
    const uint32_t byte = pos_ < size_ ? data_[pos_] : 0u;
    ++pos_;
    return byte;
  }

  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
  uint32_t range_ = 0xFFFFFFFFu;
  uint32_t code_ = 0;
  bool corrupt_ = false;
};

}  // namespace sww
