// Sides, their planes and where planes meet (see sides.h).
#include "sharpen/sides.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>

namespace sww::sharpening {

void SideSet::clear() {
  ++stamp_;  // forgets every face seen (wraps only after 2^32 sets, far more than faces)
  members_.clear();
  sides_.clear();
}

const std::vector<Side>& SideSet::by_weight() const {
  sorted_ = sides_;
  fit_planes(sorted_);
  std::stable_sort(sorted_.begin(), sorted_.end(),
                   [](const Side& a, const Side& b) { return a.weight > b.weight; });
  return sorted_;
}

void SideSet::fit_planes(std::vector<Side>& sides) const {
  std::array<glm::dvec3, kMaxSides> normal, centroid;
  std::array<double, kMaxSides> weight;
  normal.fill(glm::dvec3(0.0));
  centroid.fill(glm::dvec3(0.0));
  weight.fill(0.0);
  for (const auto& [face, s] : members_) {
    const glm::dvec3& n = g_.unit_normal[face];
    const double a = glm::dot(n, sides[s].unit) >= kPlaneCos ? g_.area2[face] : 0.0;
    normal[s] += a * n;
    centroid[s] += a * g_.centroid[face];
    weight[s] += a;
  }
  for (size_t s = 0; s < sides.size(); ++s) {
    const double length = std::sqrt(glm::dot(normal[s], normal[s]));
    if (length > 0) sides[s].unit = normal[s] / length;
    if (weight[s] > 0) {
      sides[s].offset = glm::dot(sides[s].unit, centroid[s] / weight[s]);
    } else {
      sides[s].unit = glm::dvec3(0.0);  // no core: a plane through nothing, never met
    }
  }
}

void add_star_sides(const Topology& topo, const std::vector<uint8_t>& kind, const Triangle& t,
                    SideSet& sides) {
  for (uint32_t v : t) {
    if (!sides.first_visit(v)) continue;
    for (uint32_t i = topo.star_start[v]; i < topo.star_start[v + 1]; ++i) {
      if (kind[topo.star_faces[i]] == kFlat) sides.add(topo.star_faces[i]);
    }
  }
}

bool meet_two(const Side& a, const Side& b, const glm::dvec3& c, glm::dvec3& x) {
  const double g = glm::dot(a.unit, b.unit);
  const double det = 1 - g * g;
  if (!(det > 1e-6)) return false;
  const double ra = a.offset - glm::dot(a.unit, c), rb = b.offset - glm::dot(b.unit, c);
  x = c + ((ra - g * rb) / det) * a.unit + ((rb - g * ra) / det) * b.unit;
  return true;
}

bool meet_three(const Side& a, const Side& b, const Side& c, glm::dvec3& x) {
  const glm::dvec3 bc = glm::cross(b.unit, c.unit), ca = glm::cross(c.unit, a.unit),
                   ab = glm::cross(a.unit, b.unit);
  const double volume = glm::dot(a.unit, bc);
  if (!(std::abs(volume) > kMinCornerVolume)) return false;
  x = (a.offset * bc + b.offset * ca + c.offset * ab) / volume;
  return true;
}

}  // namespace sww::sharpening
