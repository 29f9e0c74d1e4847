// Reusable context models over BitModel: multi-bit symbols and adaptive integers.
//
// All are plain aggregates of BitModels (trivially copyable, no allocation, no virtual calls),
// so a caller's contexts are simply arrays of them, e.g. `AdaptiveSIntCoder angle_ctx[8];`.
//
// AdaptiveUIntCoder follows the Elias-gamma binarisation used by CABAC's UEGk and LZMA's
// distance slots: the bit length of the value through an adaptive tree, the two bits below the
// leading one through models per length, the remaining low bits as direct bits. For geometric
// or Laplacian residuals the low bits are close to uniform, so this is near-optimal while
// costing at most 6 + 3 adaptive decisions and two direct chunks per value.
#pragma once

#include <array>
#include <cstdint>

#include "entropy/range_coder.h"

namespace sww {

// An adaptive symbol of kBits bits (alphabet 2^kBits), coded most significant bit first as a
// path down a binary tree: node 1 is the root, node n has children 2n and 2n + 1.
template <int kBits>
struct BitTreeModel {
  static_assert(kBits >= 1 && kBits <= 16, "BitTreeModel supports 1 to 16 bits");
  static constexpr uint32_t kNumSymbols = 1u << kBits;

  // Codes the low kBits bits of `symbol`.
  void encode(RangeEncoder& encoder, uint32_t symbol) {
    uint32_t node = 1;
    for (int i = kBits - 1; i >= 0; --i) {
      const int bit = static_cast<int>((symbol >> i) & 1u);
      encoder.encode(nodes[node], bit);
      node = (node << 1) | static_cast<uint32_t>(bit);
    }
  }

  // Returns a symbol < kNumSymbols.
  uint32_t decode(RangeDecoder& decoder) {
    uint32_t node = 1;
    for (int i = 0; i < kBits; ++i) {
      node = (node << 1) | static_cast<uint32_t>(decoder.decode(nodes[node]));
    }
    return node - kNumSymbols;
  }

  std::array<BitModel, kNumSymbols> nodes{};  // nodes[0] unused
};

// An unsigned integer of up to 32 bits:
//   length = bit width of the value (0 for 0, 32 for >= 2^31), a 6-bit adaptive tree;
//   for length >= 2, the 1 or 2 bits below the leading one, adaptive, models per length;
//   the remaining length - 3 low bits, direct.
struct AdaptiveUIntCoder {
  static constexpr int kAdaptiveMantissaBits = 2;
  static constexpr uint32_t kMaxLength = 32;

  void encode(RangeEncoder& encoder, uint32_t value);
  // Marks the decoder corrupt (and returns a clamped value) if the stream holds a length > 32.
  uint32_t decode(RangeDecoder& decoder);

  BitTreeModel<6> length;
  std::array<BitTreeModel<kAdaptiveMantissaBits>, kMaxLength + 1> mantissa{};
};

// A signed integer (a prediction residual): a zero flag, a sign, then |value| - 1 through an
// AdaptiveUIntCoder. Covers all of INT32_MIN..INT32_MAX.
struct AdaptiveSIntCoder {
  void encode(RangeEncoder& encoder, int32_t value);
  // Marks the decoder corrupt (and returns a clamped value) if the magnitude does not fit.
  int32_t decode(RangeDecoder& decoder);

  BitModel is_zero;
  BitModel is_negative;
  AdaptiveUIntCoder magnitude;
};

}  // namespace sww
