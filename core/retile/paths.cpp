// Bounding paths on M (section 3.2; see paths.h).
#include "retile/paths.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "retile/steiner_search.h"

namespace sww::retiling {

PathTracer::PathTracer(Surface& surface, SearchScratch& scratch, const Scale& scale, int iterations,
                       bool boundary_arcs)
    : surface_(surface),
      scratch_(scratch),
      scale_(scale),
      iterations_(iterations),
      boundary_arcs_(boundary_arcs) {
  double area = 0;
  for (FH f : surface.mesh().faces()) area += surface.face_area(f);
  const auto faces = static_cast<double>(surface.mesh().n_faces());
  input_faces_per_area_ = area > 0 ? faces / area : 0;
}

void flag_path(Surface& surface, const std::vector<VH>& path, int delta) {
  SurfaceMesh& m = surface.mesh();
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const HH h = m.find_halfedge(path[i], path[i + 1]);
    if (!h.is_valid()) continue;
    if (delta > 0) {
      surface.add_path_edge(m.edge_handle(h));
    } else {
      surface.remove_path_edge(m.edge_handle(h));
    }
  }
}

std::vector<VH> EdgePaths::between(uint32_t from, uint32_t to) const {
  std::vector<VH> path = paths_.at(edge_key(from, to));
  if (from > to) std::reverse(path.begin(), path.end());
  return path;
}

void EdgePaths::store(uint32_t a, uint32_t b, const std::vector<VH>& path) {
  paths_[edge_key(a, b)] = a < b ? path : std::vector<VH>(path.rbegin(), path.rend());
}

std::vector<std::vector<glm::dvec3>> EdgePaths::polylines(const Surface& surface) const {
  std::vector<std::pair<uint64_t, const std::vector<VH>*>> sorted;
  for (const auto& [key, path] : paths_) {
    if (!path.empty()) sorted.emplace_back(key, &path);  // edges to a hole's dummy have none
  }
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::vector<glm::dvec3>> out;
  for (const auto& [key, path] : sorted) {
    std::vector<glm::dvec3> line;
    for (VH v : *path) line.push_back(surface.point(v));
    out.push_back(std::move(line));
  }
  return out;
}

bool PathTracer::vertex_free(VH v) const {
  const SurfaceMesh& m = surface_.mesh();
  if (surface_.sample_of(v) >= 0 || m.is_boundary(v)) return false;
  for (HH h : m.voh_range(v)) {
    const FH f = m.face_handle(h);
    if ((f.is_valid() && surface_.triangloid(f) >= 0) || surface_.is_path(m.edge_handle(h)))
      return false;
  }
  return true;
}

bool PathTracer::trace(VH a, VH b, std::vector<VH>* out, Rejection* why) {
  if (boundary_arcs_ && boundary_arc(a, b, out)) {
    ++plane_paths_;
    return true;
  }
  std::vector<PathNode> nodes;
  if (plane_path(a, b, &nodes)) {
    shorten(a, b, &nodes);
    if (commit_path(a, b, nodes, out)) {
      ++plane_paths_;
      return true;
    }
  }
  if (graph_path(a, b, &nodes)) {
    shorten(a, b, &nodes);
    if (commit_path(a, b, nodes, out)) {
      ++fallback_paths_;
      return true;
    }
  }
  why->stage = "path";
  why->reason = over_budget_ ? "the path search ran out of its budget: the unmarked part of M is "
                               "crowded with split faces here"
                             : "no path between the two vertices through the unmarked part of M";
  return false;
}

// Walks the plane through a and b parallel to n_a + n_b from a to b over unmarked faces.
bool PathTracer::plane_path(VH a, VH b, std::vector<PathNode>* crossings) const {
  const SurfaceMesh& m = surface_.mesh();
  const glm::dvec3 pa = surface_.point(a), pb = surface_.point(b);
  const glm::dvec3 dir = pb - pa;
  const glm::dvec3 n = surface_.vertex_normal(a) + surface_.vertex_normal(b);
  const glm::dvec3 plane_normal = unit(glm::cross(dir, n));
  if (glm::dot(plane_normal, plane_normal) == 0) return false;
  if (m.find_halfedge(a, b).is_valid()) {  // neighbours: the edge is the path
    crossings->clear();
    return true;
  }
  auto signed_distance = [&](VH v) { return glm::dot(surface_.point(v) - pa, plane_normal); };
  // Leave a through the face of its fan that the plane crosses heading most towards b.
  double best_score = 0;
  CurvePoint start;
  for (HH h : m.voh_range(a)) {
    const FH f = m.face_handle(h);
    if (!f.is_valid() || surface_.triangloid(f) >= 0) continue;
    const HH opposite_edge = m.next_halfedge_handle(h);
    const VH u = m.from_vertex_handle(opposite_edge), w = m.to_vertex_handle(opposite_edge);
    const double du = signed_distance(u), dw = signed_distance(w);
    if ((du >= 0) == (dw >= 0)) continue;
    const double s = std::clamp(du / (du - dw), 0.0, 1.0);
    const glm::dvec3 x = surface_.point(u) + s * (surface_.point(w) - surface_.point(u));
    const double score = glm::dot(unit(x - pa), unit(dir));
    if (score > best_score) {
      best_score = score;
      const EH e = m.edge_handle(opposite_edge);
      start.point = x;
      start.edge = e;
      start.t = m.halfedge_handle(e, 0) == opposite_edge ? s : 1 - s;
      start.face = m.opposite_face_handle(opposite_edge);
    }
  }
  if (!start.edge.is_valid() || surface_.is_path(start.edge)) return false;
  crossings->clear();
  crossings->push_back({VH(), start.edge, start.t});
  const double max_length = 3 * length(dir) + 2 * scale_.edge_length;
  double walked = length(start.point - pa);
  bool reached = false;
  auto contains = [&](FH f, VH v) {
    for (VH x : m.fv_range(f)) {
      if (x == v) return true;
    }
    return false;
  };
  surface_.walk_plane(pa, plane_normal, start, 20000,
                      [&](const CurvePoint& entry, const CurvePoint& exit) {
                        if (surface_.triangloid(entry.face) >= 0 || contains(entry.face, a))
                          return false;
                        if (contains(entry.face, b)) {
                          reached = true;
                          return false;
                        }
                        if (surface_.is_path(exit.edge)) return false;
                        walked += length(exit.point - entry.point);
                        if (walked > max_length) return false;
                        crossings->push_back({VH(), exit.edge, exit.t});
                        return true;
                      });
  return reached;
}

// Slides each crossing along its edge to shorten the path (the paper's local snaps); vertex
// nodes stay where they are.
void PathTracer::shorten(VH a, VH b, std::vector<PathNode>* nodes) const {
  const SurfaceMesh& m = surface_.mesh();
  const size_t n = nodes->size();
  std::vector<glm::dvec3> p0(n), p1(n), point(n);
  for (size_t i = 0; i < n; ++i) {
    const PathNode& node = (*nodes)[i];
    if (node.vertex.is_valid()) {
      point[i] = p0[i] = p1[i] = surface_.point(node.vertex);
      continue;
    }
    const HH h = m.halfedge_handle(node.edge, 0);
    p0[i] = surface_.point(m.from_vertex_handle(h));
    p1[i] = surface_.point(m.to_vertex_handle(h));
    point[i] = p0[i] + node.t * (p1[i] - p0[i]);
  }
  // A crossing may slide onto an end of its edge only when that vertex is free (inside the
  // unmarked region), so that a path never runs along the border of a triangloid.
  std::vector<double> t_min(n, 0.0), t_max(n, 1.0);
  for (size_t i = 0; i < n; ++i) {
    if ((*nodes)[i].vertex.is_valid()) continue;
    const HH h0 = m.halfedge_handle((*nodes)[i].edge, 0);
    if (!vertex_free(m.from_vertex_handle(h0))) t_min[i] = 0.02;
    if (!vertex_free(m.to_vertex_handle(h0))) t_max[i] = 0.98;
  }
  const glm::dvec3 pa = surface_.point(a), pb = surface_.point(b);
  for (int pass = 0; pass < iterations_; ++pass) {
    for (size_t i = 0; i < n; ++i) {
      if ((*nodes)[i].vertex.is_valid()) continue;
      const glm::dvec3 prev = i == 0 ? pa : point[i - 1];
      const glm::dvec3 next = i + 1 == n ? pb : point[i + 1];
      // The point of the edge's line nearest to both neighbours: unfold the two neighbours
      // into one plane on opposite sides of the line; the straight segment between them
      // crosses the line at the minimum of |x - prev| + |x - next| (convex, so clamping to
      // the allowed part of the edge keeps it optimal there).
      const glm::dvec3 d = p1[i] - p0[i];
      const double len2 = glm::dot(d, d);
      double t = (*nodes)[i].t;
      if (len2 > 0) {
        const double ta = glm::dot(prev - p0[i], d) / len2, tb = glm::dot(next - p0[i], d) / len2;
        const double ra = length(prev - (p0[i] + ta * d)), rb = length(next - (p0[i] + tb * d));
        t = ra + rb > 0 ? ta + (tb - ta) * ra / (ra + rb) : 0.5 * (ta + tb);
      }
      t = std::clamp(t, t_min[i], t_max[i]);
      (*nodes)[i].t = t;
      point[i] = p0[i] + t * d;
    }
  }
}

// The fallback (steiner_search.h), with a budget of moves proportional to the graph the search
// ellipse would hold on an evenly split M: kMovesPerNode moves per node, the nodes being the
// Steiner points at the spacing and those of M's own faces (as dense as on average), and never
// less than kMinMoves. Only a region crowded far beyond that (fans of long slivers, split again
// and again) exhausts it.
bool PathTracer::graph_path(VH a, VH b, std::vector<PathNode>* out) {
  constexpr double kMovesPerNode = 256;
  constexpr double kMinMoves = 1 << 16;
  SteinerQuery query;
  query.from = a;
  query.to = b;
  query.spacing = 0.25 * scale_.edge_length;
  const double gap = length(surface_.point(b) - surface_.point(a));
  query.limit = 4 * gap + 2 * scale_.edge_length;
  // The ellipse of paths no longer than the limit, and the nodes it holds.
  const double major = 0.5 * query.limit;
  const double minor = std::sqrt(std::max(0.0, major * major - 0.25 * gap * gap));
  const double area = 3.14159265358979323846 * major * minor;
  const double nodes = area * (2 / (query.spacing * query.spacing) + 2 * input_faces_per_area_);
  query.max_moves = static_cast<size_t>(std::max(kMinMoves, kMovesPerNode * nodes));
  over_budget_ = false;
  const SteinerOutcome outcome = steiner_path(surface_, scratch_, *this, &query, out);
  over_budget_ = outcome == SteinerOutcome::kOverBudget;
  return outcome == SteinerOutcome::kFound;
}

// Splits the crossed edges in order; every path becomes a chain of mesh edges. False when the
// result does not join up or visits a vertex twice (it would pinch the triangloid).
//
// Several nodes may lie on one edge (a fallback path that runs along it): each split shortens
// the edge, so a node goes onto the piece of its edge that holds it now, between the vertices
// that this path's earlier splits put on the edge (or its ends).
bool PathTracer::commit_path(VH a, VH b, const std::vector<PathNode>& nodes, std::vector<VH>* out) {
  SurfaceMesh& m = surface_.mesh();
  struct Cut {
    int edge;  // the node's edge as it was before this path's splits
    double t;
    VH vertex;
  };
  std::vector<std::pair<VH, VH>> ends(nodes.size());
  for (size_t i = 0; i < nodes.size(); ++i) {
    if (nodes[i].vertex.is_valid()) continue;
    const HH h0 = m.halfedge_handle(nodes[i].edge, 0);
    ends[i] = {m.from_vertex_handle(h0), m.to_vertex_handle(h0)};
  }
  std::vector<Cut> cuts;
  out->assign(1, a);
  for (size_t i = 0; i < nodes.size(); ++i) {
    const PathNode& node = nodes[i];
    VH v = node.vertex;
    if (!v.is_valid()) {
      double t_lo = 0, t_hi = 1;
      VH lo = ends[i].first, hi = ends[i].second;
      for (const Cut& cut : cuts) {
        if (cut.edge != node.edge.idx()) continue;
        if (cut.t <= node.t && cut.t >= t_lo) {
          t_lo = cut.t;
          lo = cut.vertex;
        } else if (cut.t > node.t && cut.t <= t_hi) {
          t_hi = cut.t;
          hi = cut.vertex;
        }
      }
      if (lo == hi) {
        v = lo;
      } else {
        const HH piece = m.find_halfedge(lo, hi);
        if (!piece.is_valid()) return false;
        const EH e = m.edge_handle(piece);
        const double s = t_hi > t_lo ? (node.t - t_lo) / (t_hi - t_lo) : 0.0;
        v = surface_.split_edge_at(e, m.halfedge_handle(e, 0) == piece ? s : 1 - s);
      }
      cuts.push_back({node.edge.idx(), node.t, v});
    }
    if (v != out->back()) out->push_back(v);
  }
  if (b != out->back()) out->push_back(b);
  for (size_t i = 0; i + 1 < out->size(); ++i) {
    if (!m.find_halfedge((*out)[i], (*out)[i + 1]).is_valid()) return false;
  }
  std::vector<VH> sorted = *out;
  std::sort(sorted.begin(), sorted.end());
  return std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end();
}

// Two samples on the same boundary loop of M, b following a along it (M on the left) within a
// few L, with no other sample, path or triangloid in between: the arc is their path.
bool PathTracer::boundary_arc(VH a, VH b, std::vector<VH>* out) const {
  const SurfaceMesh& m = surface_.mesh();
  if (!m.is_boundary(a) || !m.is_boundary(b)) return false;
  out->assign(1, a);
  double walked = 0;
  VH v = a;
  for (size_t guard = 0; guard < m.n_vertices(); ++guard) {
    const HH along = surface_.free_boundary_step(v, true);
    if (!along.is_valid()) return false;
    const VH w = m.to_vertex_handle(along);
    walked += length(surface_.point(w) - surface_.point(v));
    if (walked > 3 * scale_.edge_length) return false;
    out->push_back(w);
    if (w == b) return true;
    if (surface_.sample_of(w) >= 0) return false;
    for (HH h : m.voh_range(w)) {
      if (surface_.is_path(m.edge_handle(h))) return false;
    }
    v = w;
  }
  return false;
}

}  // namespace sww::retiling
