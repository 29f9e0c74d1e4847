// Corner closing (see corner_closing.h).
#include "retile/corner_closing.h"

#include <algorithm>
#include <cmath>
#include <glm/trigonometric.hpp>

namespace sww::retiling {
namespace {

constexpr double kCloseForSix = 100;    // degrees, when v would have 6 triangles
constexpr double kCloseAboveSix = 120;  // degrees, when it would have more
constexpr double kCloseFlatness = 0.1;  // the sample's distance to the plane, times L

}  // namespace

uint32_t CornerCloser::incident_faces(uint32_t v) {
  const std::vector<Triangle>& tris = border_.triangles();
  for (; counted_ < tris.size(); ++counted_) {
    for (uint32_t x : tris[counted_]) {
      if (x >= incident_.size()) incident_.resize(std::max<size_t>(x + 1, 2 * incident_.size()), 0);
      ++incident_[x];
    }
  }
  return v < incident_.size() ? incident_[v] : 0;
}

bool CornerCloser::closes_corner(uint32_t v, uint32_t other, uint32_t w, uint32_t behind,
                                 const std::vector<glm::dvec3>& positions,
                                 const std::vector<VH>& samples, const glm::dvec3* sample) {
  if (w == other || w == behind || border_.is_dummy(v) || border_.is_dummy(w)) return false;
  // On M's boundary the corner belongs to the boundary's shape: the paper's rule decides.
  const SurfaceMesh& m = surface_.mesh();
  if (m.is_boundary(samples[v]) || m.is_boundary(samples[w])) return false;
  const glm::dvec3 to_other = positions[other] - positions[v];
  const glm::dvec3 to_w = positions[w] - positions[v];
  const double lengths = length(to_other) * length(to_w);
  if (!(lengths > 0)) return false;
  const double angle =
      glm::degrees(std::acos(std::clamp(glm::dot(to_other, to_w) / lengths, -1.0, 1.0)));
  const uint32_t valence = incident_faces(v) + 1;
  const bool wanted =
      (valence == 6 && angle < kCloseForSix) || (valence > 6 && angle < kCloseAboveSix);
  if (!wanted) return false;
  if (sample == nullptr) return true;
  const glm::dvec3 normal = glm::cross(to_other, to_w);
  const double normal_length = length(normal);
  if (!(normal_length > 0)) return false;
  return std::abs(glm::dot(*sample - positions[v], normal)) / normal_length <=
         kCloseFlatness * scale_.edge_length;
}

}  // namespace sww::retiling
