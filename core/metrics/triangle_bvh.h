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
//  - T. Moller and B. Trumbore, "Fast, minimum storage ray-triangle intersection" (1997), for
//    the ray queries, with a small tolerance on the barycentric coordinates so that a ray
//    through an edge or a vertex hits its triangles instead of slipping between them; the
//    slab test for boxes with T. Ize's conservative rounding ("Robust BVH ray traversal", 2013).
#pragma once

#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <limits>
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
// A ray for TriangleBvh::intersect: the points origin + t * direction, t_min < t <= t_max.
struct Ray {
  glm::dvec3 origin{0.0};
  glm::dvec3 direction{0.0, 0.0, 1.0};  // unit length (t is then a distance in mesh units)
  double t_min = 0.0;                   // hits at t <= t_min are ignored (0: t > 0 only)
  double t_max = std::numeric_limits<double>::infinity();
  uint32_t skip_face = kInvalidIndex;  // a triangle never hit (the one the ray starts on)
};

// Which triangles a ray may hit.
enum class RayFacing : uint8_t {
  kAny,  // both sides
  // Only triangles whose normal (b - a) x (c - a) points along the ray (dot > 0): on a closed
  // mesh oriented outward, the inside of the wall where a ray cast from inside leaves the solid.
  kAway,
};

// The nearest hit of a ray; face kInvalidIndex (and t = +infinity) when it hits nothing.
struct RayHit {
  double t = std::numeric_limits<double>::infinity();  // distance along the unit direction
  glm::dvec3 point{0.0};                               // origin + t * direction
  uint32_t face = kInvalidIndex;                       // index into IndexedMesh::triangles
  bool hit() const { return face != kInvalidIndex; }
};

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

  // The nearest hit of `ray` on the surface: the smallest t in (t_min, t_max] over all
  // triangles (but skip_face, and those `facing` excludes), ties to the lowest face index.
  // Deterministic: the same per-triangle test decides whatever order the traversal takes.
  // Degenerate triangles and rays parallel to a triangle's plane do not hit it. A ray with a
  // non-finite origin or direction hits nothing.
  RayHit intersect(const Ray& ray, RayFacing facing = RayFacing::kAny) const;

  // The corners of face `face` (an index into the mesh's triangles, < num_triangles()).
  std::array<glm::dvec3, 3> triangle(uint32_t face) const;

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
  // The ray's t on the triangle in `slot`, or +infinity when it misses it.
  double slot_ray_t(const Ray& ray, RayFacing facing, uint32_t slot) const;

  std::vector<Node> nodes_;
  std::vector<glm::dvec3> corners_;     // 3 per slot, in leaf order
  std::vector<uint32_t> face_of_slot_;  // slot -> index into the mesh's triangles
  std::vector<uint32_t> slot_of_face_;  // the inverse, for hints
};

}  // namespace sww
