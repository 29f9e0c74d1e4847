// The checks every consumer of an IndexedMesh makes before it trusts one, with one wording:
// face indices within the vertex count, finite coordinates. The code is kInvalidMesh unless the
// caller gives another (kInvalidArgument where the mesh is an argument to write out).
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "common/status.h"
#include "mesh/indexed_mesh.h"

namespace sww {

// "face <face> references vertex <vertex> of <num_vertices>" unless 0 <= vertex < num_vertices.
// Signed, for the indices of files (negative ones too).
inline Status check_vertex_index(uint64_t face, int64_t vertex, uint64_t num_vertices,
                                 StatusCode code = StatusCode::kInvalidMesh) {
  if (vertex >= 0 && static_cast<uint64_t>(vertex) < num_vertices) return Status::ok();
  return Status(code, "face " + std::to_string(face) + " references vertex " +
                          std::to_string(vertex) + " of " + std::to_string(num_vertices));
}

// "vertex <vertex> has a non-finite coordinate" when a coordinate of `p` is NaN or infinite.
inline Status check_finite_vertex(uint64_t vertex, const glm::dvec3& p,
                                  StatusCode code = StatusCode::kInvalidMesh) {
  if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) return Status::ok();
  return Status(code, "vertex " + std::to_string(vertex) + " has a non-finite coordinate");
}

// check_finite_vertex() on every position, naming the first that fails.
inline Status check_finite_positions(const std::vector<glm::dvec3>& positions,
                                     StatusCode code = StatusCode::kInvalidMesh) {
  for (size_t v = 0; v < positions.size(); ++v) {
    SWW_RETURN_IF_ERROR(check_finite_vertex(v, positions[v], code));
  }
  return Status::ok();
}

}  // namespace sww
