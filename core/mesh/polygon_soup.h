// PolygonSoup: vertices and polygons exactly as a file reader delivered them, before any check
// or triangulation (internal to mesh/). Filled by OpenMesh's readers (openmesh_reader.h) and by
// our own PLY reader (ply_reader.h); load_mesh() turns it into a validated IndexedMesh.
#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

namespace sww {

// Polygon p has the corners corners[polygon_start[p] .. polygon_start[p + 1]); indices are
// unchecked (may be negative or out of range). Coordinates are single precision widened to
// double, whichever reader filled them.
struct PolygonSoup {
  std::vector<glm::dvec3> positions;
  std::vector<int64_t> corners;
  std::vector<size_t> polygon_start{0};

  size_t num_polygons() const { return polygon_start.size() - 1; }
};

}  // namespace sww
