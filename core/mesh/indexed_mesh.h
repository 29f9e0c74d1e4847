// IndexedMesh: the flat triangle mesh that every module exchanges (positions plus index triples).
// OpenMesh types stay inside mesh/ and retile/; everything else works on this and on CornerTable.
#pragma once

#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

namespace sww {

using Triangle = std::array<uint32_t, 3>;

struct IndexedMesh {
  std::vector<glm::dvec3> positions;
  std::vector<Triangle> triangles;  // counter-clockwise seen from outside

  size_t num_vertices() const { return positions.size(); }
  size_t num_triangles() const { return triangles.size(); }
};

}  // namespace sww
