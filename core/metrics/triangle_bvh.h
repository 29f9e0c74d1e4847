// TriangleBvh: a bounding volume hierarchy over the triangles of an IndexedMesh, answering
// "which point of the surface is closest to p" in double precision.
//
// Based on:
//  - C. Ericson, Real-Time Collision Detection (2005), 5.1.5: closest point on a triangle by
//    Voronoi regions (vertex, edge, face), here with a fallback to the three edges for
//    degenerate and sliver triangles.
//  - I. Wald, "On fast construction of SAH-based bounding volume hierarchies" (2007): binned SAH
//    build; the nodes live in one flat array in depth-first order (left child follows its parent).
//  - Nearest-first traversal with box-distance pruning, as in P. Cignoni et al.'s Metro (1998),
//    which this module's surface distance reproduces.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "common/invalid_index.h"
#include "common/status.h"
#include "mesh/indexed_mesh.h"

namespace sww {

// The closest point of a surface to a query point.
struct ClosestPoint {
  double distance = 0.0;  // Euclidean distance from the query to `point`, in mesh units
  glm::dvec3 point{0.0};  // the closest point, on triangle `face`
  uint32_t face = 0;      // index into IndexedMesh::triangles
};

// The point of triangle (a, b, c) closest to p. Exact up to rounding in all regions; works for
// degenerate triangles (collinear or coincident corners), where it returns the closest point of
// the segments.
glm::dvec3 closest_point_on_triangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                                     const glm::dvec3& c);

class TriangleBvh {
 public:
  // Triangles per leaf at most; small leaves suit closest-point queries.
  static constexpr uint32_t kMaxLeafTriangles = 4;

  // Builds the hierarchy over all triangles of `mesh` (zero-area triangles included: they still
  // have closest points). The BVH copies the corner positions and does not keep a reference to
  // `mesh`. Fails with kInvalidMesh when the mesh has no triangles, a triangle references a
  // vertex out of range, or a referenced position is not finite.
  static Result<TriangleBvh> build(const IndexedMesh& mesh);

  // The closest surface point to p. Deterministic: the distance is the minimum over all
  // triangles of the same per-triangle computation, whatever order the traversal takes. A query
  // with a NaN coordinate returns a NaN distance and face kInvalidIndex.
  ClosestPoint closest_point(const glm::dvec3& p) const;

  // Same, starting from the distance to triangle `hint_face` as the search radius, which prunes
  // most of the tree when consecutive queries are close (a hint out of range is ignored). The
  // distance returned is the same as without the hint.
  ClosestPoint closest_point(const glm::dvec3& p, uint32_t hint_face) const;

  uint32_t num_triangles() const { return static_cast<uint32_t>(face_of_slot_.size()); }
  uint32_t num_nodes() const { return static_cast<uint32_t>(nodes_.size()); }
  const glm::dvec3& bounds_min() const { return nodes_.front().lo; }
  const glm::dvec3& bounds_max() const { return nodes_.front().hi; }

 private:
  // An interior node has count == 0; its left child is the next node and its right child is
  // `first`. A leaf holds triangle slots [first, first + count).
  struct Node {
    glm::dvec3 lo;
    glm::dvec3 hi;
    uint32_t first;
    uint32_t count;
  };

  ClosestPoint search(const glm::dvec3& p, double best_sq, uint32_t best_slot) const;
  double slot_distance_sq(const glm::dvec3& p, uint32_t slot, glm::dvec3* point) const;

  std::vector<Node> nodes_;
  std::vector<glm::dvec3> corners_;     // 3 per slot, in leaf order
  std::vector<uint32_t> face_of_slot_;  // slot -> index into the mesh's triangles
  std::vector<uint32_t> slot_of_face_;  // the inverse, for hints
};

}  // namespace sww
