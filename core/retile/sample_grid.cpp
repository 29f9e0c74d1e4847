// The samples of M' in a hash grid (see sample_grid.h).
#include "retile/sample_grid.h"

#include <cmath>

#include "retile/retile_types.h"

namespace sww::retiling {

bool SampleGrid::cell_of(const glm::dvec3& p, Cell* c) const {
  constexpr double kLimit = 4e18;  // well inside int64_t
  for (int k = 0; k < 3; ++k) {
    const double x = std::floor(p[k] / cell_);
    if (!(std::abs(x) < kLimit)) return false;
    (*c)[static_cast<size_t>(k)] = static_cast<int64_t>(x);
  }
  return true;
}

void SampleGrid::sync(const std::vector<VH>& samples, const Surface& surface) {
  if (indexed_ > samples.size()) indexed_ = samples.size();
  for (; indexed_ < samples.size(); ++indexed_) {
    const VH v = samples[indexed_];
    Cell c{};
    if (v.is_valid() && cell_of(surface.point(v), &c))
      cells_[c].emplace_back(static_cast<uint32_t>(indexed_), v);
  }
}

bool SampleGrid::border_points_near(const glm::dvec3& point, double radius, uint32_t a, uint32_t b,
                                    const std::vector<VH>& samples, const Surface& surface,
                                    const ActiveBoundary& border, double cell,
                                    std::vector<glm::dvec3>* out) {
  if (cell_ == 0) {
    if (!(cell > 0) || !std::isfinite(cell)) return false;
    cell_ = cell;
  }
  Cell lo{}, hi{};
  const double reach = radius * (1 + 1e-9);
  if (!(reach >= 0) || !cell_of(point - glm::dvec3(reach), &lo) ||
      !cell_of(point + glm::dvec3(reach), &hi))
    return false;
  // A query box of many cells would cost more than it saves: let the search do without.
  for (int k = 0; k < 3; ++k) {
    const auto i = static_cast<size_t>(k);
    if (hi[i] - lo[i] > 16) return false;
  }
  sync(samples, surface);
  if (seen_.size() < samples.size()) seen_.resize(samples.size() * 2, 0);
  ++query_;
  out->clear();
  Cell c{};
  for (c[0] = lo[0]; c[0] <= hi[0]; ++c[0]) {
    for (c[1] = lo[1]; c[1] <= hi[1]; ++c[1]) {
      for (c[2] = lo[2]; c[2] <= hi[2]; ++c[2]) {
        const auto it = cells_.find(c);
        if (it == cells_.end()) continue;
        for (const auto& [r, v] : it->second) {
          if (r >= samples.size() || samples[r] != v || r == a || r == b) continue;
          if (seen_[r] == query_ || !border.vertex_on_boundary(r)) continue;
          const glm::dvec3 p = surface.point(v);
          if (length(p - point) > reach) continue;
          seen_[r] = query_;
          out->push_back(p);
        }
      }
    }
  }
  return true;
}

}  // namespace sww::retiling
