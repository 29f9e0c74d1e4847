// Surface: the original mesh M as the retiler works on it, with the walks section 3 needs.
//
// M is an OpenMesh triangle mesh in double precision that only ever grows: samples are inserted
// by face or edge splits and bounding paths are committed by splitting the edges they cross,
// so that every path becomes a chain of mesh edges (retiler design notes). Split faces inherit
// the normal and the input face of the face they came from, so slivers never produce normals.
//
// The walks:
//   - plane curves: the intersection of M with a plane, followed face by face (the bisecting
//     plane for the sampling circle, the plane through A and B parallel to n_A + n_B for paths);
//     vertices on the plane count as lying on its positive side (symbolic perturbation), so a
//     plane enters and leaves every triangle it crosses through exactly two edges;
//   - graph searches: Dijkstra over mesh edges for snapping and for fallback paths;
//   - floods: face sets bounded by path edges, for triangloid marking.
#pragma once

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

#include <cstdint>
#include <functional>
#include <glm/vec3.hpp>
#include <vector>

#include "common/invalid_index.h"
#include "mesh/indexed_mesh.h"

namespace sww::retiling {

struct SurfaceTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using SurfaceMesh = OpenMesh::TriMesh_ArrayKernelT<SurfaceTraits>;
using VH = SurfaceMesh::VertexHandle;
using FH = SurfaceMesh::FaceHandle;
using EH = SurfaceMesh::EdgeHandle;
using HH = SurfaceMesh::HalfedgeHandle;

inline glm::dvec3 to_glm(const OpenMesh::Vec3d& p) {
  return {p[0], p[1], p[2]};
}
inline OpenMesh::Vec3d to_om(const glm::dvec3& p) {
  return {p.x, p.y, p.z};
}

// A point on a plane curve: on edge `edge` at `t` from its halfedge 0's start, inside `face`.
struct CurvePoint {
  glm::dvec3 point{0.0};
  EH edge;  // invalid when the point is inside `face` (a circle hit) or a vertex
  FH face;  // the face the curve enters through `edge` (or holds the point)
  double t = 0;
};

class Surface {
 public:
  explicit Surface(const IndexedMesh& mesh);

  SurfaceMesh& mesh() { return mesh_; }
  const SurfaceMesh& mesh() const { return mesh_; }

  // Positions are cached beside OpenMesh's: its property lookup is far slower than an array.
  const glm::dvec3& point(VH v) const { return points_[static_cast<size_t>(v.idx())]; }
  glm::dvec3 face_normal(FH f) const { return normal_[static_cast<size_t>(f.idx())]; }
  glm::dvec3 vertex_normal(VH v) const;
  uint32_t original_face(FH f) const { return original_face_[static_cast<size_t>(f.idx())]; }
  int32_t triangloid(FH f) const { return triangloid_[static_cast<size_t>(f.idx())]; }
  void set_triangloid(FH f, int32_t id) { triangloid_[static_cast<size_t>(f.idx())] = id; }
  bool is_path(EH e) const { return path_count_[static_cast<size_t>(e.idx())] > 0; }
  void add_path_edge(EH e) { ++path_count_[static_cast<size_t>(e.idx())]; }
  void remove_path_edge(EH e) { --path_count_[static_cast<size_t>(e.idx())]; }
  int32_t sample_of(VH v) const { return sample_[static_cast<size_t>(v.idx())]; }
  void set_sample(VH v, int32_t retiled_vertex) {
    sample_[static_cast<size_t>(v.idx())] = retiled_vertex;
  }
  double face_area(FH f) const;

  // Inserts a vertex at `p`: splits the edge when `edge` is valid (or snaps to one of its ends
  // when p is within `snap_t` of it), else splits `face`.
  VH insert_point(const glm::dvec3& p, EH edge, FH face);
  // Splits edge e at parameter t (from halfedge 0's start), or returns an end vertex when t is
  // within `snap_t` of 0 or 1.
  VH split_edge_at(EH e, double t, double snap_t = 1e-7);

  // Splits every edge longer than `max_length` until none is, the longest first, each at its
  // midpoint (the new vertices lie on M's faces: the shape does not change). Retiling much
  // finer than M's faces otherwise fills each large face with fans of long slivers, one per
  // later split, on which every search slows down. O(splits log splits); the number of splits
  // is about area(M) / max_length^2 on well-shaped faces, but a sliver's splits fan out from
  // its corners (a quad 1 wide and 100,000 long takes 520,000 at max_length 30): they stop
  // after `max_splits` (false; the longer edges stay).
  bool refine_long_edges(double max_length, size_t max_splits = SIZE_MAX);

  // Walks the intersection of M with the plane {x : dot(x - origin, normal) = 0} from point
  // `start` on edge `start_edge` into face `into`. `visit(entry, exit, face)` is called for each
  // crossed face with the segment's two ends; it returns false to stop. Stops at a boundary or
  // after `max_faces` faces. Returns false when it stopped at a boundary or the limit.
  bool walk_plane(
      const glm::dvec3& origin, const glm::dvec3& normal, const CurvePoint& start, size_t max_faces,
      const std::function<bool(const CurvePoint& entry, const CurvePoint& exit)>& visit) const;

  // The halfedge of the boundary edge of M leaving v (forward) or entering it, with M on its
  // left; invalid when there is none or it is already taken (its face marked, or a path).
  HH free_boundary_step(VH v, bool forward) const;

  // The face that contains the halfedge's left side, or invalid at a boundary.
  FH face_of(HH h) const { return mesh_.face_handle(h); }

 private:
  void grow_properties();

  VH add_vertex(const glm::dvec3& p);

  SurfaceMesh mesh_;
  std::vector<glm::dvec3> points_;
  std::vector<glm::dvec3> normal_;
  std::vector<uint32_t> original_face_;
  std::vector<int32_t> triangloid_;
  std::vector<int32_t> sample_;
  std::vector<uint16_t> path_count_;
};

}  // namespace sww::retiling
