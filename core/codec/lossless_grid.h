// The quantization grid of the lossless coder (codec/lossless_codec.h): where it lies for a set of
// positions at a number of bits. The encoder quantizes on it, and the simplifier places its
// vertices on it (simplify/simplify_quadric.h, mesh_on_grid), so that both fit it with the one
// function below.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

namespace sww {

// The most bits per coordinate the coder takes.
constexpr int kMaxQuantizationBits = 24;

// Grid point i along axis k is min[k] + i * step (in double arithmetic, as the decoder computes
// it), for i in 0..max_index.
struct LosslessGrid {
  glm::dvec3 min{0.0};
  double step = 1;
  uint32_t max_index = 0;  // 2^bits - 1
};

// The grid of `bits` bits per coordinate (clamped to 1..kMaxQuantizationBits) over the
// bounding box of `positions`: origin at the box's minimum, spacing its longest side over
// 2^bits - 1 (1 when the box is a point or `positions` is empty).
LosslessGrid fit_lossless_grid(const std::vector<glm::dvec3>& positions, int bits);

}  // namespace sww
