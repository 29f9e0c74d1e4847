// Whole-mesh measures (see mesh_measures.h).
#include "mesh/mesh_measures.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace sww {

double surface_area(const IndexedMesh& mesh) {
  double area = 0;
  for (const Triangle& t : mesh.triangles) {
    const glm::dvec3 a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
    area += 0.5 * glm::length(glm::cross(b - a, c - a));
  }
  return area;
}

double bounding_box_diagonal(const IndexedMesh& mesh) {
  if (mesh.positions.empty()) return 0;
  glm::dvec3 lo = mesh.positions[0], hi = mesh.positions[0];
  for (const glm::dvec3& p : mesh.positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  return glm::length(hi - lo);
}

}  // namespace sww
