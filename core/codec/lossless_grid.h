// The quantization grid of the lossless coder (codec/lossless_codec.h): where it lies for a set of
// positions at a number of bits. The encoder quantizes on it, and the simplifier places its
// vertices on it (simplify/simplify_quadric.h, mesh_on_grid), so that both fit it with the one
// function below.
#pragma once

#include <array>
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
  // min and step are floats, which the payload header stores in 16 bytes instead of 32.
  bool compact = false;

  bool operator==(const LosslessGrid& o) const {
    return min == o.min && step == o.step && max_index == o.max_index && compact == o.compact;
  }
  bool operator!=(const LosslessGrid& o) const { return !(*this == o); }
};

// The grid of `bits` bits per coordinate (clamped to 1..kMaxQuantizationBits) over the
// bounding box of `positions`: origin at the box's minimum, spacing its longest side over
// 2^bits - 1 (1 when the box is a point or `positions` is empty).
//
// With `compact`, the compact grid where it serves: the minimum rounded towards -infinity to
// float and the step towards +infinity, so that the grid starts at or below the box and is no
// finer than the double one; taken (compact set) only when every coordinate of `positions` then
// lies within step / 2 of a grid point with an index in 0..max_index. Otherwise (a box far
// from the origin, whose float minimum lies more than half a step below it or whose far side
// the float grid does not reach; a step or coordinate out of the floats' normal range) the
// double grid, compact clear.
LosslessGrid fit_lossless_grid(const std::vector<glm::dvec3>& positions, int bits,
                               bool compact = false);

// The grid is cubic: one step, the box's longest side over 2^bits - 1, on every axis. A part
// much thinner than it is long (a needle 1 wide and 100,000 long: a step of 24 at 12 bits)
// then collapses across its width. The first face with an area above rounding whose corners'
// grid points are collinear (a face the grid makes degenerate), or UINT32_MAX when none.
uint32_t first_collapsed_face(const std::vector<glm::dvec3>& positions,
                              const std::vector<std::array<uint32_t, 3>>& triangles,
                              const LosslessGrid& grid);

// Whether the grid flattens an axis of the box: one thinner than a step but not flat. Faces
// smaller than a step collapse at any grid (the quantization's own loss); a whole part thinner
// than one (the needle) is what the cubic grid gets wrong.
bool grid_flattens_an_axis(const std::vector<glm::dvec3>& positions, const LosslessGrid& grid);

// The fewest bits from `bits` up to kMaxQuantizationBits whose grid collapses no face, or
// kMaxQuantizationBits + 1 when even that one does.
int bits_keeping_faces(const std::vector<glm::dvec3>& positions,
                       const std::vector<std::array<uint32_t, 3>>& triangles, int bits,
                       bool compact = false);

}  // namespace sww
