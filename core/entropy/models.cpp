// Adaptive integer coders: Elias-gamma binarisation with adaptive length and leading mantissa
// bits, sign/zero flags for signed residuals.
#include "entropy/models.h"

namespace sww {
void AdaptiveUIntCoder::encode(RangeEncoder& encoder, uint32_t value) {
  const uint32_t len = value == 0 ? 0 : 32u - static_cast<uint32_t>(__builtin_clz(value));
  length.encode(encoder, len);
  if (len < 2) return;  // 0 and 1 are fully described by their length
  // Bits below the leading one: the top `adaptive` of them through the tree for this length.
  const int below = static_cast<int>(len) - 1;
  const int adaptive = below < kAdaptiveMantissaBits ? below : kAdaptiveMantissaBits;
  const int direct = below - adaptive;
  BitTreeModel<kAdaptiveMantissaBits>& tree = mantissa[len];
  uint32_t node = 1;
  for (int i = below - 1; i >= direct; --i) {
    const int bit = static_cast<int>((value >> i) & 1u);
    encoder.encode(tree.nodes[node], bit);
    node = (node << 1) | static_cast<uint32_t>(bit);
  }
  encoder.encode_direct(value, direct);
}

uint32_t AdaptiveUIntCoder::decode(RangeDecoder& decoder) {
  uint32_t len = length.decode(decoder);
  if (len > kMaxLength) {
    decoder.mark_corrupt();
    len = kMaxLength;
  }
  if (len < 2) return len;
  const int below = static_cast<int>(len) - 1;
  const int adaptive = below < kAdaptiveMantissaBits ? below : kAdaptiveMantissaBits;
  const int direct = below - adaptive;
  BitTreeModel<kAdaptiveMantissaBits>& tree = mantissa[len];
  uint32_t node = 1;
  for (int i = 0; i < adaptive; ++i) {
    node = (node << 1) | static_cast<uint32_t>(decoder.decode(tree.nodes[node]));
  }
  // node is now 1 followed by the adaptive bits: the leading one and the bits below it.
  const uint32_t high = node;
  return (high << direct) | decoder.decode_direct(direct);
}

void AdaptiveSIntCoder::encode(RangeEncoder& encoder, int32_t value) {
  encoder.encode(is_zero, value == 0 ? 1 : 0);
  if (value == 0) return;
  encoder.encode(is_negative, value < 0 ? 1 : 0);
  // |value| - 1 in 0..2^31 - 1, computed in 64 bits so that INT32_MIN does not overflow.
  const int64_t wide = value;
  const auto magnitude_minus_one = static_cast<uint32_t>((wide < 0 ? -wide : wide) - 1);
  magnitude.encode(encoder, magnitude_minus_one);
}

int32_t AdaptiveSIntCoder::decode(RangeDecoder& decoder) {
  if (decoder.decode(is_zero) == 1) return 0;
  const bool negative = decoder.decode(is_negative) == 1;
  const int64_t size = static_cast<int64_t>(magnitude.decode(decoder)) + 1;
  // Largest magnitudes: 2^31 - 1 positive, 2^31 negative.
  const int64_t limit = negative ? (int64_t{1} << 31) : (int64_t{1} << 31) - 1;
  int64_t clamped = size;
  if (clamped > limit) {
    decoder.mark_corrupt();
    clamped = limit;
  }
  return static_cast<int32_t>(negative ? -clamped : clamped);
}

}  // namespace sww
