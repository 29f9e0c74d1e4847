// The lossless coder's quantization grid for a set of positions (lossless_grid.h): the double
// grid of the bounding box, and its rounding to floats with the check that it still holds every
// position within half a step.
#include "codec/lossless_grid.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <limits>
#include <optional>

namespace sww {
namespace {

// `x` rounded to float towards +infinity (`up`) or -infinity; none when that is not a finite
// float.
std::optional<float> to_float(double x, bool up) {
  if (!(std::fabs(x) <= static_cast<double>(FLT_MAX))) return std::nullopt;
  float f = static_cast<float>(x);  // the nearest float, at most FLT_MAX in magnitude
  const float inf = std::numeric_limits<float>::infinity();
  if (up && static_cast<double>(f) < x) f = std::nextafter(f, inf);
  if (!up && static_cast<double>(f) > x) f = std::nextafter(f, -inf);
  if (!std::isfinite(f)) return std::nullopt;
  return f;
}

// The double grid rounded to floats, or none when a value is not a float in range (the step a
// normal one: a subnormal step would be coarser than the double grid by more than rounding).
std::optional<LosslessGrid> rounded_to_floats(const LosslessGrid& grid) {
  LosslessGrid g = grid;
  const std::optional<float> step = to_float(grid.step, true);
  if (!step || *step < FLT_MIN) return std::nullopt;
  g.step = *step;
  for (int k = 0; k < 3; ++k) {
    const std::optional<float> min = to_float(grid.min[k], false);
    if (!min) return std::nullopt;
    g.min[k] = *min;
  }
  g.compact = true;
  return g;
}

// Whether every coordinate rounds to a grid point in range that lies within step / 2 of it,
// computed as the coder quantizes and the decoder dequantizes. Half a step is what rounding to
// the nearest index leaves; a coordinate at a cell's middle (the centre of a symmetric part
// sits there: 2^bits - 1 steps span the box) may end up off by that and a few units in the last
// place of the values, which counts as within.
bool holds_within_half_step(const LosslessGrid& g, const std::vector<glm::dvec3>& positions) {
  const auto max_index = static_cast<double>(g.max_index);
  for (const glm::dvec3& p : positions) {
    for (int k = 0; k < 3; ++k) {
      const double t = std::round((p[k] - g.min[k]) / g.step);
      if (!(t >= 0 && t <= max_index)) return false;
      const double grid_point = g.min[k] + t * g.step;
      const double rounding =
          4 * DBL_EPSILON * std::max({std::fabs(p[k]), std::fabs(g.min[k]), std::fabs(grid_point)});
      if (!(std::fabs(grid_point - p[k]) <= g.step / 2 + rounding)) return false;
    }
  }
  return true;
}

}  // namespace

LosslessGrid fit_lossless_grid(const std::vector<glm::dvec3>& positions, int bits, bool compact) {
  bits = std::clamp(bits, 1, kMaxQuantizationBits);
  LosslessGrid grid;
  grid.max_index = (uint32_t{1} << bits) - 1;
  if (positions.empty()) return grid;
  glm::dvec3 lo = positions[0], hi = positions[0];
  for (const glm::dvec3& p : positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const double extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  grid.min = lo;
  grid.step = extent > 0 ? extent / grid.max_index : 1.0;
  if (!compact) return grid;
  const std::optional<LosslessGrid> floats = rounded_to_floats(grid);
  if (floats && holds_within_half_step(*floats, positions)) return *floats;
  return grid;
}

namespace {

// The grid index of each coordinate, as the coder rounds it.
std::array<int64_t, 3> grid_index(const LosslessGrid& g, const glm::dvec3& p) {
  std::array<int64_t, 3> q{};
  for (size_t k = 0; k < 3; ++k) {
    const auto i = static_cast<glm::length_t>(k);
    q[k] = std::llround((p[i] - g.min[i]) / g.step);
  }
  return q;
}

// Whether three grid points are collinear: exact, indices below 2^24 keep the products in
// 64 bits.
bool collinear(const std::array<int64_t, 3>& a, const std::array<int64_t, 3>& b,
               const std::array<int64_t, 3>& c) {
  const int64_t u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const int64_t v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  return u[1] * v[2] - u[2] * v[1] == 0 && u[2] * v[0] - u[0] * v[2] == 0 &&
         u[0] * v[1] - u[1] * v[0] == 0;
}

// Whether a face has an area above rounding: points already on a grid (a simplified mesh
// placed on it) that are collinear there differ from a line by units in the last place only.
bool positive_area(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 n = glm::cross(b - a, c - a);
  const double longest =
      std::max({glm::dot(b - a, b - a), glm::dot(c - b, c - b), glm::dot(a - c, a - c)});
  return glm::length(n) > 1e-12 * longest;
}

}  // namespace

uint32_t first_collapsed_face(const std::vector<glm::dvec3>& positions,
                              const std::vector<std::array<uint32_t, 3>>& triangles,
                              const LosslessGrid& grid) {
  for (size_t f = 0; f < triangles.size(); ++f) {
    const std::array<uint32_t, 3>& t = triangles[f];
    if (t[0] >= positions.size() || t[1] >= positions.size() || t[2] >= positions.size()) continue;
    const glm::dvec3 &a = positions[t[0]], &b = positions[t[1]], &c = positions[t[2]];
    if (!positive_area(a, b, c)) continue;
    if (collinear(grid_index(grid, a), grid_index(grid, b), grid_index(grid, c))) {
      return static_cast<uint32_t>(f);
    }
  }
  return UINT32_MAX;
}

bool grid_flattens_an_axis(const std::vector<glm::dvec3>& positions, const LosslessGrid& grid) {
  if (positions.empty()) return false;
  glm::dvec3 lo = positions[0], hi = positions[0];
  for (const glm::dvec3& p : positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  for (int k = 0; k < 3; ++k) {
    const double extent = hi[k] - lo[k];
    if (extent > 0 && extent < grid.step) return true;
  }
  return false;
}

int bits_keeping_faces(const std::vector<glm::dvec3>& positions,
                       const std::vector<std::array<uint32_t, 3>>& triangles, int bits,
                       bool compact) {
  for (int b = std::clamp(bits, 1, kMaxQuantizationBits); b <= kMaxQuantizationBits; ++b) {
    const LosslessGrid grid = fit_lossless_grid(positions, b, compact);
    if (first_collapsed_face(positions, triangles, grid) == UINT32_MAX) return b;
  }
  return kMaxQuantizationBits + 1;
}

}  // namespace sww
