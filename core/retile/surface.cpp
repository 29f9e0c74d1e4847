// Surface: M with inherited attributes, splits and plane walks (see surface.h).
#include "retile/surface.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <queue>

#include "retile/retile_types.h"

namespace sww::retiling {

Surface::Surface(const IndexedMesh& mesh) {
  mesh_.reserve(mesh.num_vertices() * 2, mesh.num_triangles() * 4, mesh.num_triangles() * 4);
  std::vector<VH> handles;
  handles.reserve(mesh.num_vertices());
  for (const glm::dvec3& p : mesh.positions) handles.push_back(add_vertex(p));
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const Triangle& t = mesh.triangles[f];
    mesh_.add_face(handles[t[0]], handles[t[1]], handles[t[2]]);
    const glm::dvec3 a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
    normal_.push_back(unit(glm::cross(b - a, c - a)));
    original_face_.push_back(static_cast<uint32_t>(f));
  }
  grow_properties();
}

VH Surface::add_vertex(const glm::dvec3& p) {
  points_.push_back(p);
  return mesh_.add_vertex(to_om(p));
}

void Surface::grow_properties() {
  normal_.resize(mesh_.n_faces(), glm::dvec3(0.0));
  original_face_.resize(mesh_.n_faces(), kInvalidIndex);
  triangloid_.resize(mesh_.n_faces(), -1);
  sample_.resize(mesh_.n_vertices(), -1);
  path_count_.resize(mesh_.n_edges(), 0);
}

glm::dvec3 Surface::vertex_normal(VH v) const {
  glm::dvec3 sum(0.0);
  for (FH f : mesh_.vf_range(v)) sum += face_normal(f);
  return unit(sum);
}

double Surface::face_area(FH f) const {
  auto it = mesh_.cfv_iter(f);
  const glm::dvec3 a = point(*it);
  ++it;
  const glm::dvec3 b = point(*it);
  ++it;
  const glm::dvec3 c = point(*it);
  return 0.5 * std::sqrt(glm::dot(glm::cross(b - a, c - a), glm::cross(b - a, c - a)));
}

VH Surface::split_edge_at(EH e, double t, double snap_t) {
  const HH h = mesh_.halfedge_handle(e, 0);
  const VH from = mesh_.from_vertex_handle(h), to = mesh_.to_vertex_handle(h);
  if (t <= snap_t) return from;
  if (t >= 1 - snap_t) return to;
  const glm::dvec3 p = point(from) + t * (point(to) - point(from));
  // Faces on both sides keep their attributes: remember them before the split renumbers.
  const size_t old_faces = mesh_.n_faces();
  std::vector<std::pair<FH, size_t>> sides;
  for (int k = 0; k < 2; ++k) {
    const FH f = mesh_.face_handle(mesh_.halfedge_handle(e, static_cast<unsigned>(k)));
    if (f.is_valid()) sides.emplace_back(f, static_cast<size_t>(f.idx()));
  }
  const VH v = add_vertex(p);
  mesh_.split_edge(e, v);
  grow_properties();
  // New faces appear after old_faces; each is adjacent to v and came from one of the sides.
  for (FH f : mesh_.vf_range(v)) {
    const auto fi = static_cast<size_t>(f.idx());
    if (fi < old_faces) continue;
    // The new face shares an edge from v to its side's third vertex with the old face it was
    // cut from; the halves of the split edge lead to the other side instead.
    for (HH fh : mesh_.fh_range(f)) {
      const VH x = mesh_.from_vertex_handle(fh), y = mesh_.to_vertex_handle(fh);
      if (x != v && y != v) continue;
      const VH far = x == v ? y : x;
      if (far == from || far == to) continue;
      const FH other = mesh_.opposite_face_handle(fh);
      if (other.is_valid() && static_cast<size_t>(other.idx()) < old_faces) {
        for (const auto& [side, side_index] : sides) {
          if (side == other) {
            normal_[fi] = normal_[side_index];
            original_face_[fi] = original_face_[side_index];
            triangloid_[fi] = triangloid_[side_index];
          }
        }
      }
    }
  }
  // The split edge's two halves keep its path flag.
  for (EH ne : mesh_.ve_range(v)) {
    const VH a = mesh_.from_vertex_handle(mesh_.halfedge_handle(ne, 0));
    const VH b = mesh_.to_vertex_handle(mesh_.halfedge_handle(ne, 0));
    const VH other = a == v ? b : a;
    if ((other == from || other == to) &&
        static_cast<size_t>(ne.idx()) != static_cast<size_t>(e.idx())) {
      path_count_[static_cast<size_t>(ne.idx())] = path_count_[static_cast<size_t>(e.idx())];
    }
  }
  return v;
}

bool Surface::refine_long_edges(double max_length, size_t max_splits) {
  if (!(max_length > 0)) return true;
  auto edge_length = [&](EH e) {
    const HH h = mesh_.halfedge_handle(e, 0);
    return length(point(mesh_.to_vertex_handle(h)) - point(mesh_.from_vertex_handle(h)));
  };
  // Longest first: then the edges a split adds (medians of the split edge's faces) are at most
  // 0.87 times as long as the split edge, and the loop ends.
  std::priority_queue<std::pair<double, int>> queue;
  for (EH e : mesh_.edges()) {
    const double len = edge_length(e);
    if (len > max_length) queue.emplace(len, e.idx());
  }
  size_t splits = 0;
  while (!queue.empty()) {
    const auto [len, ei] = queue.top();
    queue.pop();
    const EH e(ei);
    if (std::abs(edge_length(e) - len) > 1e-12 * len) continue;  // split since it was queued
    if (splits++ >= max_splits) return false;
    const VH v = split_edge_at(e, 0.5);
    for (EH ne : mesh_.ve_range(v)) {
      const double ne_len = edge_length(ne);
      if (ne_len > max_length) queue.emplace(ne_len, ne.idx());
    }
  }
  return true;
}

VH Surface::insert_point(const glm::dvec3& p, EH edge, FH face) {
  if (edge.is_valid()) {
    const HH h = mesh_.halfedge_handle(edge, 0);
    const glm::dvec3 a = point(mesh_.from_vertex_handle(h)), b = point(mesh_.to_vertex_handle(h));
    const glm::dvec3 d = b - a;
    const double len2 = glm::dot(d, d);
    const double t = len2 > 0 ? glm::dot(p - a, d) / len2 : 0.0;
    return split_edge_at(edge, t);
  }
  // Inside the face: snap to a corner that is very close, else a 1-to-3 split.
  for (VH v : mesh_.fv_range(face)) {
    const glm::dvec3 d = point(v) - p;
    if (glm::dot(d, d) < 1e-20) return v;
  }
  const auto fi = static_cast<size_t>(face.idx());
  const glm::dvec3 n = normal_[fi];
  const uint32_t original = original_face_[fi];
  const int32_t tri = triangloid_[fi];
  const VH v = add_vertex(p);
  mesh_.split(face, v);
  grow_properties();
  for (FH f : mesh_.vf_range(v)) {
    const auto i = static_cast<size_t>(f.idx());
    normal_[i] = n;
    original_face_[i] = original;
    triangloid_[i] = tri;
  }
  return v;
}

bool Surface::walk_plane(
    const glm::dvec3& origin, const glm::dvec3& normal, const CurvePoint& start, size_t max_faces,
    const std::function<bool(const CurvePoint& entry, const CurvePoint& exit)>& visit) const {
  auto side = [&](VH v) { return glm::dot(point(v) - origin, normal) >= 0; };
  CurvePoint entry = start;
  for (size_t steps = 0; steps < max_faces; ++steps) {
    if (!entry.face.is_valid()) return false;
    // The exit edge: the other edge of the face whose ends lie on different sides.
    CurvePoint exit;
    bool found = false;
    for (HH h : mesh_.fh_range(entry.face)) {
      const EH e = mesh_.edge_handle(h);
      if (entry.edge.is_valid() && e == entry.edge) continue;
      const VH a = mesh_.from_vertex_handle(h), b = mesh_.to_vertex_handle(h);
      if (side(a) == side(b)) continue;
      const double da = glm::dot(point(a) - origin, normal);
      const double db = glm::dot(point(b) - origin, normal);
      double s = da / (da - db);  // from a towards b
      s = std::min(1.0, std::max(0.0, s));
      exit.point = point(a) + s * (point(b) - point(a));
      exit.edge = e;
      const HH h0 = mesh_.halfedge_handle(e, 0);
      exit.t = h0 == h ? s : 1 - s;
      exit.face = mesh_.opposite_face_handle(h);
      found = true;
      break;
    }
    if (!found) return false;
    if (!visit(entry, exit)) return true;
    entry = exit;
  }
  return false;
}

HH Surface::free_boundary_step(VH v, bool forward) const {
  for (HH h : mesh_.voh_range(v)) {
    const HH inner = forward ? h : mesh_.opposite_halfedge_handle(h);
    if (mesh_.is_boundary(inner) || !mesh_.is_boundary(mesh_.opposite_halfedge_handle(inner)))
      continue;
    if (triangloid(mesh_.face_handle(inner)) >= 0 || is_path(mesh_.edge_handle(inner))) return HH();
    return inner;
  }
  return HH();
}

}  // namespace sww::retiling
