// The samples of M's vertices that stand for vertices of M', in a hash grid: which border
// vertices of M' could lie near a point, so that the snap searches (Sampler::border_vertices_near)
// need not settle the parts of M that lead to none of them.
//
// The grid follows GrownMesh::samples lazily: the vertices appended since the last query are
// indexed at the next one. A vertex that was dropped again (a rejected new vertex) leaves an entry
// behind, which the query checks against the samples and skips.
#pragma once

#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <unordered_map>
#include <utility>
#include <vector>

#include "edgebreaker/active_boundary.h"
#include "retile/surface.h"

namespace sww::retiling {

class SampleGrid {
 public:
  // The sample points of the border vertices of M' other than a and b that lie within `radius`
  // of `point` (straight distance, with a margin of 1e-9 of the radius), one per vertex.
  // `samples` is GrownMesh::samples; `cell` the grid's cell size, fixed by the first query
  // (about L). False, with `out` untouched, when the grid cannot tell (no usable cell size or a
  // point too far out for its cell indices).
  bool border_points_near(const glm::dvec3& point, double radius, uint32_t a, uint32_t b,
                          const std::vector<VH>& samples, const Surface& surface,
                          const ActiveBoundary& border, double cell, std::vector<glm::dvec3>* out);

 private:
  using Cell = std::array<int64_t, 3>;
  struct CellHash {
    size_t operator()(const Cell& c) const {
      uint64_t h = 1469598103934665603ull;
      for (int64_t x : c) h = (h ^ static_cast<uint64_t>(x)) * 1099511628211ull;
      return static_cast<size_t>(h);
    }
  };
  bool cell_of(const glm::dvec3& p, Cell* c) const;
  void sync(const std::vector<VH>& samples, const Surface& surface);

  double cell_ = 0;
  size_t indexed_ = 0;  // samples[0, indexed_) are in the grid
  std::unordered_map<Cell, std::vector<std::pair<uint32_t, VH>>, CellHash> cells_;
  std::vector<uint32_t> seen_;  // per vertex of M': the query that last listed it
  uint32_t query_ = 0;
};

}  // namespace sww::retiling
