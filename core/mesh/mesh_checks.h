// The checks every consumer of an IndexedMesh makes before it trusts one, with one wording:
// face indices within the vertex count, finite coordinates. The code is kInvalidMesh unless the
// caller gives another (kInvalidArgument where the mesh is an argument to write out).
//
// Loops over every corner test the index or the coordinates themselves and build the error
// with the *_error() function only on failure: constructing a Status per corner would cost them
// some 15 % (CornerTable::build on the bunny).
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "common/status.h"
#include "mesh/indexed_mesh.h"

namespace sww {

// "face <face> references vertex <vertex> of <num_vertices>".
inline Status vertex_index_error(uint64_t face, int64_t vertex, uint64_t num_vertices,
                                 StatusCode code = StatusCode::kInvalidMesh) {
  return Status(code, "face " + std::to_string(face) + " references vertex " +
                          std::to_string(vertex) + " of " + std::to_string(num_vertices));
}

// vertex_index_error() unless 0 <= vertex < num_vertices. Signed, for the indices of files
// (negative ones too).
inline Status check_vertex_index(uint64_t face, int64_t vertex, uint64_t num_vertices,
                                 StatusCode code = StatusCode::kInvalidMesh) {
  if (vertex >= 0 && static_cast<uint64_t>(vertex) < num_vertices) return Status::ok();
  return vertex_index_error(face, vertex, num_vertices, code);
}

inline bool is_finite(const glm::dvec3& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

// "vertex <vertex> has a non-finite coordinate".
inline Status non_finite_vertex_error(uint64_t vertex, StatusCode code = StatusCode::kInvalidMesh) {
  return Status(code, "vertex " + std::to_string(vertex) + " has a non-finite coordinate");
}

// non_finite_vertex_error() for the first position with a NaN or infinite coordinate.
inline Status check_finite_positions(const std::vector<glm::dvec3>& positions,
                                     StatusCode code = StatusCode::kInvalidMesh) {
  for (size_t v = 0; v < positions.size(); ++v) {
    if (!is_finite(positions[v])) return non_finite_vertex_error(v, code);
  }
  return Status::ok();
}

}  // namespace sww
