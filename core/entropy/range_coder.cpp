// The cold parts of the range coder: carry propagation, direct bits, flushing.
#include "entropy/range_coder.h"

#include <string>

#include "common/assert.h"

namespace sww {
namespace {

constexpr int kMaxDirectChunkBits = 16;

uint32_t low_bits(uint32_t value, int nbits) {
  return nbits >= 32 ? value : value & ((1u << nbits) - 1u);
}

}  // namespace

// Moves the top byte of low (bits 24..31) into the output queue. The queue (cache_ and
// cache_size_ - 1 bytes of 0xFF after it) is written out once a carry can no longer reach it:
// when the byte now leaving is not 0xFF, or when a carry (bit 32) has just occurred.
void RangeEncoder::shift_low() {
  if (low_ < 0xFF000000u || low_ > 0xFFFFFFFFu) {
    const auto carry = static_cast<uint8_t>(low_ >> 32);
    uint8_t byte = cache_;
    do {
      // The very first queued byte is the integer part of the code value, always 0.
      if (skip_first_byte_) {
        skip_first_byte_ = false;
      } else {
        out_.push_back(static_cast<uint8_t>(byte + carry));
      }
      byte = 0xFF;
    } while (--cache_size_ != 0);
    cache_ = static_cast<uint8_t>(low_ >> 24);
  }
  ++cache_size_;
  low_ = (low_ & 0x00FFFFFFu) << 8;
}

void RangeEncoder::encode_direct_chunk(uint32_t value, int nbits) {
  range_ >>= nbits;
  low_ += static_cast<uint64_t>(value) * range_;
  while (range_ < kTop) {
    range_ <<= 8;
    shift_low();
  }
}

void RangeEncoder::encode_direct(uint32_t value, int nbits) {
  SWW_ASSERT(nbits >= 0 && nbits <= 32);
  if (nbits <= 0) return;
  if (nbits > 32) nbits = 32;
  value = low_bits(value, nbits);
  if (nbits > kMaxDirectChunkBits) {
    const int low_count = nbits - kMaxDirectChunkBits;
    encode_direct_chunk(value >> low_count, kMaxDirectChunkBits);
    encode_direct_chunk(low_bits(value, low_count), low_count);
  } else {
    encode_direct_chunk(value, nbits);
  }
}

size_t RangeEncoder::size() const {
  // Queued bytes (less the skipped first one) plus the four bytes of low.
  const size_t queued = static_cast<size_t>(cache_size_) - (skip_first_byte_ ? 1 : 0);
  return out_.size() + queued + 4;
}

std::vector<uint8_t> RangeEncoder::finish() {
  // Four shifts push low's bytes into the queue, the fifth writes the queue out.
  for (int i = 0; i < 5; ++i) shift_low();
  std::vector<uint8_t> out = std::move(out_);
  *this = RangeEncoder();
  return out;
}

uint32_t RangeDecoder::decode_direct_chunk(int nbits) {
  range_ >>= nbits;
  uint32_t value = code_ / range_;
  // A valid stream keeps code_ < range_ << nbits; anything else is corrupt input.
  if ((value >> nbits) != 0) {
    corrupt_ = true;
    value = (1u << nbits) - 1u;
  }
  code_ -= value * range_;
  while (range_ < kTop) {
    range_ <<= 8;
    code_ = (code_ << 8) | next_byte();
  }
  return value;
}

uint32_t RangeDecoder::decode_direct(int nbits) {
  SWW_ASSERT(nbits >= 0 && nbits <= 32);
  if (nbits <= 0) return 0;
  if (nbits > 32) nbits = 32;
  if (nbits > kMaxDirectChunkBits) {
    const int low_count = nbits - kMaxDirectChunkBits;
    const uint32_t high = decode_direct_chunk(kMaxDirectChunkBits);
    return (high << low_count) | decode_direct_chunk(low_count);
  }
  return decode_direct_chunk(nbits);
}

Status RangeDecoder::check(const char* what) const {
  const std::string prefix = what == nullptr ? std::string() : std::string(what) + ": ";
  if (overrun()) {
    return Status(StatusCode::kTruncated, prefix + "range-coded stream of " +
                                              std::to_string(size_) + " bytes ends early (needed " +
                                              std::to_string(pos_) + ")");
  }
  if (corrupt_) {
    return Status(StatusCode::kCorruptData,
                  prefix + "range-coded stream holds an impossible symbol");
  }
  return Status::ok();
}

}  // namespace sww
