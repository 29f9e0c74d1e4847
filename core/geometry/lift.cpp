// The lift's offsets: umbrella vectors projected on vertex normals, zero on boundaries.
#include "geometry/lift.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace sww {
namespace {

// Vertices on an edge that does not have exactly two faces, or on a degenerate face. Each
// edge is listed under its smaller vertex (a few per vertex), so counting its faces sorts only
// those short lists.
std::vector<uint8_t> boundary_vertices(size_t num_vertices,
                                       const std::vector<Triangle>& triangles) {
  std::vector<uint8_t> boundary(num_vertices, 0);
  std::vector<uint32_t> start(num_vertices + 1, 0);
  for (const Triangle& t : triangles) {
    for (size_t k = 0; k < 3; ++k) {
      const uint32_t a = t[k], b = t[(k + 1) % 3];
      if (a != b) ++start[std::min(a, b) + 1];
    }
  }
  for (size_t v = 0; v < num_vertices; ++v) start[v + 1] += start[v];
  std::vector<uint32_t> other(start[num_vertices]);
  std::vector<uint32_t> fill(start.begin(), start.end() - 1);
  for (const Triangle& t : triangles) {
    for (size_t k = 0; k < 3; ++k) {
      const uint32_t a = t[k], b = t[(k + 1) % 3];
      if (a == b) {
        boundary[a] = 1;
      } else {
        other[fill[std::min(a, b)]++] = std::max(a, b);
      }
    }
  }
  for (size_t v = 0; v < num_vertices; ++v) {
    const auto first = other.begin() + start[v], last = other.begin() + start[v + 1];
    std::sort(first, last);
    for (auto i = first; i != last;) {
      auto j = i;
      while (j != last && *j == *i) ++j;
      if (j - i != 2) boundary[v] = boundary[*i] = 1;
      i = j;
    }
  }
  return boundary;
}

}  // namespace

std::vector<glm::dvec3> lift_offsets(const std::vector<glm::dvec3>& positions,
                                     const std::vector<Triangle>& triangles) {
  const size_t n = positions.size();
  std::vector<glm::dvec3> ring_sum(n, glm::dvec3(0.0)), normal(n, glm::dvec3(0.0));
  std::vector<uint32_t> ring_size(n, 0);
  // Each face adds its cross product to its corners' normals and, corner by corner, the next
  // corner to the ring: around a closed fan every neighbour is some face's next corner once.
  for (const Triangle& t : triangles) {
    const glm::dvec3 face_normal =
        glm::cross(positions[t[1]] - positions[t[0]], positions[t[2]] - positions[t[0]]);
    for (size_t k = 0; k < 3; ++k) {
      normal[t[k]] += face_normal;
      ring_sum[t[k]] += positions[t[(k + 1) % 3]];
      ++ring_size[t[k]];
    }
  }
  const std::vector<uint8_t> boundary = boundary_vertices(n, triangles);
  std::vector<glm::dvec3> offsets(n, glm::dvec3(0.0));
  for (size_t v = 0; v < n; ++v) {
    const double length = std::sqrt(glm::dot(normal[v], normal[v]));
    if (boundary[v] != 0 || ring_size[v] == 0 || !(length > 0)) continue;
    const glm::dvec3 unit = normal[v] / length;
    const glm::dvec3 umbrella = ring_sum[v] / static_cast<double>(ring_size[v]) - positions[v];
    offsets[v] = -glm::dot(umbrella, unit) * unit;
  }
  return offsets;
}

void apply_lift(std::vector<glm::dvec3>& positions, const std::vector<Triangle>& triangles,
                uint8_t code) {
  if (code == 0) return;
  const std::vector<glm::dvec3> offsets = lift_offsets(positions, triangles);
  const double c = lift_strength(code);
  for (size_t v = 0; v < positions.size(); ++v) positions[v] += c * offsets[v];
}

}  // namespace sww
