// The simplified mesh placed on the lossless coder's grid by its vertices' quadrics
// (SimplificationSequence::place_on_grid and mesh_on_grid, simplify_quadric.h).
#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "codec/lossless_grid.h"
#include "common/invalid_index.h"
#include "simplify/simplify_quadric.h"

namespace sww {

namespace {

struct Box {
  glm::dvec3 lo{0.0}, hi{0.0};
  double extent = 0;  // the longest side
};

Box bounding_box(const std::vector<glm::dvec3>& positions) {
  Box box;
  box.lo = box.hi = positions[0];
  for (const glm::dvec3& p : positions) box.lo = glm::min(box.lo, p), box.hi = glm::max(box.hi, p);
  box.extent = std::max({box.hi.x - box.lo.x, box.hi.y - box.lo.y, box.hi.z - box.lo.z});
  return box;
}

// The values coordinate `x` of axis k may take on `grid` (one or two, in `out`). A coordinate
// that holds the box (on its lower face, or on its upper face along its longest side) goes to
// its nearest grid line, or with `keep_box` stays; any other to either grid line around it,
// with `keep_box` only to those inside the box (or stays, where none is).
int axis_choices(double x, int k, const LosslessGrid& grid, const Box& box, bool keep_box,
                 double out[2]) {
  const double lo = box.lo[k], hi = box.hi[k];
  const auto max_index = static_cast<double>(grid.max_index);
  if (x == lo || (x == hi && hi - lo == box.extent)) {
    const double t = std::clamp(std::round((x - grid.min[k]) / grid.step), 0.0, max_index);
    out[0] = keep_box ? x : grid.min[k] + t * grid.step;
    return 1;
  }
  const double below = std::clamp(std::floor((x - grid.min[k]) / grid.step), 0.0, max_index);
  const double above = std::min(below + 1, max_index);
  int n = 0;
  for (const double t : {below, above}) {
    const double c = grid.min[k] + t * grid.step;
    if ((keep_box && (c < lo || c > hi)) || (n == 1 && c == out[0])) continue;
    out[n++] = c;
  }
  if (n == 0) out[n++] = x;
  return n;
}

}  // namespace

void SimplificationSequence::place_on_grid(IndexedMesh& mesh, const std::vector<Quadric>& quadrics,
                                           const LosslessGrid& grid, bool keep_box) const {
  const Box box = bounding_box(mesh.positions);
  for (size_t v = 0; v < mesh.num_vertices(); ++v) {
    glm::dvec3& p = mesh.positions[v];
    double choices[3][2];
    int count[3];
    for (int k = 0; k < 3; ++k) count[k] = axis_choices(p[k], k, grid, box, keep_box, choices[k]);
    glm::dvec3 best = p;
    double best_error = -1;
    for (int i = 0; i < count[0]; ++i) {
      for (int j = 0; j < count[1]; ++j) {
        for (int k = 0; k < count[2]; ++k) {
          const glm::dvec3 c(choices[0][i], choices[1][j], choices[2][k]);
          const double e = quadrics[v].error(c - centre_);
          if (best_error < 0 || e < best_error) best = c, best_error = e;
        }
      }
    }
    p = best;
  }
}

IndexedMesh SimplificationSequence::mesh_on_grid(size_t collapses, int quantization_bits,
                                                 bool compact_grid) const {
  std::vector<uint32_t> output_of_input;
  IndexedMesh out = replay(collapses, &output_of_input);
  if (out.positions.empty()) return out;
  // Each output vertex's quadric: the sum over the input vertices merged into it.
  std::vector<Quadric> quadrics(out.num_vertices());
  for (size_t v = 0; v < output_of_input.size(); ++v) {
    if (output_of_input[v] != kInvalidIndex) quadrics[output_of_input[v]] += quadrics_[v];
  }
  const LosslessGrid grid = fit_lossless_grid(out.positions, quantization_bits, compact_grid);
  // Every coordinate on the grid, which the coder fits to the result again.
  IndexedMesh placed = out;
  place_on_grid(placed, quadrics, grid, false);
  if (fit_lossless_grid(placed.positions, quantization_bits, compact_grid) == grid) return placed;
  // The box on its grid lines spans another grid (the fit rounds its new sides differently):
  // the box stays as it is, and so does the grid.
  place_on_grid(out, quadrics, grid, true);
  return out;
}

}  // namespace sww
