// Reading a mesh file with OpenMesh's readers into a raw polygon soup, bypassing OpenMesh's
// topology: its add_face() refuses non-manifold faces quietly, and we want to see and report
// them ourselves. Internal to mesh/: callers use load_mesh() in mesh_io.h.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "common/status.h"

namespace sww {

// Vertices and polygons exactly as the reader delivered them. Polygon p has the corners
// corners[polygon_start[p] .. polygon_start[p + 1]); indices are unchecked (may be negative or
// out of range). OpenMesh reads coordinates in single precision.
struct PolygonSoup {
  std::vector<glm::dvec3> positions;
  std::vector<int64_t> corners;
  std::vector<size_t> polygon_start{0};

  size_t num_polygons() const { return polygon_start.size() - 1; }
};

// Runs OpenMesh's reader for `path` (chosen by extension). kParseError when OpenMesh reports a
// failure. Serialised by a mutex: OpenMesh's readers are singletons holding per-file state.
// OpenMesh's own error output is muted during the read.
Result<PolygonSoup> read_with_openmesh(const std::string& path);

}  // namespace sww
