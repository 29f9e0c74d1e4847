// The fold and sliver guards (see guards.h).
#include "sharpen/guards.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace sww::sharpening {

double longest_edge2(const std::vector<glm::dvec3>& p, const Triangle& t) {
  double longest = 0;
  for (uint32_t k = 0; k < 3; ++k) {
    const glm::dvec3 e = p[t[(k + 1) % 3]] - p[t[k]];
    longest = std::max(longest, glm::dot(e, e));
  }
  return longest;
}

bool move_keeping_faces(std::vector<glm::dvec3>& p, const std::vector<Triangle>& triangles,
                        const Topology& topo, const FaceGeometry& g, uint32_t v,
                        const glm::dvec3& target, double min_shape) {
  const glm::dvec3 old = p[v];
  p[v] = target;
  for (uint32_t i = topo.star_start[v]; i < topo.star_start[v + 1]; ++i) {
    const Triangle& t = triangles[topo.star_faces[i]];
    if (!keeps_facing(p[t[0]], p[t[1]], p[t[2]], g.unit_normal[topo.star_faces[i]], min_shape)) {
      p[v] = old;
      return false;
    }
  }
  return true;
}

bool valid_split(const std::vector<glm::dvec3>& p, const Triangle& t, const glm::dvec3& normal,
                 const glm::dvec3& centroid, const glm::dvec3& x, double min_shape) {
  const double longest = longest_edge2(p, t);
  const glm::dvec3 d = x - centroid;
  if (!(glm::dot(d, d) <= kMaxReachEdges * kMaxReachEdges * longest)) return false;
  for (uint32_t k = 0; k < 3; ++k) {
    if (!keeps_facing(p[t[k]], p[t[(k + 1) % 3]], x, normal, min_shape)) return false;
  }
  return true;
}

}  // namespace sww::sharpening
