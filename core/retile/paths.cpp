// Bounding paths on M (section 3.2; see paths.h).
#include "retile/paths.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <utility>

namespace sww::retiling {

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
  why->reason = "no path between the two vertices through the unmarked part of M";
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

namespace {

// The fallback's graph: the vertices of M and Steiner points on its edges, about `spacing`
// apart (at least each edge's midpoint, at most kPointsPerEdge - 1 of them). Node ids: a
// vertex's index, or nv + edge * kPointsPerEdge + point.
class SteinerGraph {
 public:
  static constexpr int64_t kPointsPerEdge = 32;

  SteinerGraph(const Surface& surface, double spacing)
      : surface_(surface),
        m_(surface.mesh()),
        nv_(static_cast<int64_t>(surface.mesh().n_vertices())),
        spacing_(spacing) {}

  bool is_vertex(int64_t id) const { return id < nv_; }
  int64_t first_point(EH e) const { return nv_ + static_cast<int64_t>(e.idx()) * kPointsPerEdge; }
  int64_t points_on(EH e) const {
    const HH h = m_.halfedge_handle(e, 0);
    const double len =
        length(surface_.point(m_.to_vertex_handle(h)) - surface_.point(m_.from_vertex_handle(h)));
    const double k = spacing_ > 0 ? std::ceil(len / spacing_) - 1 : 1;
    return static_cast<int64_t>(std::clamp(k, 1.0, static_cast<double>(kPointsPerEdge - 1)));
  }
  EH node_edge(int64_t id) const { return EH(static_cast<int>((id - nv_) / kPointsPerEdge)); }
  double edge_t(int64_t id, EH e) const {
    const int64_t j = (id - nv_) % kPointsPerEdge;
    return static_cast<double>(j + 1) / static_cast<double>(points_on(e) + 1);
  }
  glm::dvec3 node_point(int64_t id) const {
    if (is_vertex(id)) return surface_.point(VH(static_cast<int>(id)));
    const EH e = node_edge(id);
    const HH h = m_.halfedge_handle(e, 0);
    const glm::dvec3 p0 = surface_.point(m_.from_vertex_handle(h));
    return p0 + edge_t(id, e) * (surface_.point(m_.to_vertex_handle(h)) - p0);
  }
  PathNode path_node(int64_t id) const {
    PathNode node;
    if (is_vertex(id)) {
      node.vertex = VH(static_cast<int>(id));
    } else {
      node.edge = node_edge(id);
      node.t = edge_t(id, node.edge);
    }
    return node;
  }

 private:
  const Surface& surface_;
  const SurfaceMesh& m_;
  int64_t nv_;
  double spacing_;
};

// Dijkstra over a SteinerGraph, restricted to the unmarked part of M.
class SteinerSearch {
 public:
  SteinerSearch(const PathTracer& tracer, const Surface& surface, const SteinerGraph& graph,
                VH target)
      : tracer_(tracer), surface_(surface), m_(surface.mesh()), graph_(graph), target_(target) {}

  void start(int64_t id) {
    best_[id] = {0.0, -1};
    queue_.emplace(0.0, id);
  }
  bool empty() const { return queue_.empty(); }
  // The nearest node not yet settled, and its distance (possibly stale: see stale()).
  std::pair<double, int64_t> pop() {
    const auto item = queue_.top();
    queue_.pop();
    return item;
  }
  bool stale(int64_t id, double d) { return best_[id].first < d; }
  int64_t parent(int64_t id) { return best_[id].second; }

  // Every node reachable inside one unmarked face from node `from` at distance d.
  void face_moves(FH f, int64_t from, double d) {
    if (!f.is_valid() || surface_.triangloid(f) >= 0) return;
    const glm::dvec3 from_point = graph_.node_point(from);
    for (HH h : m_.fh_range(f)) {
      const VH v = m_.to_vertex_handle(h);
      if (v.idx() != from && (v == target_ || tracer_.vertex_free(v)))
        relax(from, from_point, d, v.idx());
      const EH e = m_.edge_handle(h);
      if (!edge_ok(e)) continue;
      const int64_t first = graph_.first_point(e);
      for (int64_t j = 0, k = graph_.points_on(e); j < k; ++j) {
        if (first + j != from) relax(from, from_point, d, first + j);
      }
    }
  }

 private:
  bool edge_ok(EH e) const {
    if (surface_.is_path(e) || m_.is_boundary(e)) return false;
    const FH f = m_.face_handle(m_.halfedge_handle(e, 0));
    return surface_.triangloid(f) < 0;
  }
  void relax(int64_t from, const glm::dvec3& from_point, double d, int64_t to) {
    const double nd = d + length(graph_.node_point(to) - from_point);
    auto it = best_.find(to);
    if (it == best_.end() || nd < it->second.first) {
      best_[to] = {nd, from};
      queue_.emplace(nd, to);
    }
  }

  const PathTracer& tracer_;
  const Surface& surface_;
  const SurfaceMesh& m_;
  const SteinerGraph& graph_;
  VH target_;
  std::unordered_map<int64_t, std::pair<double, int64_t>> best_;  // node -> (distance, parent)
  using Item = std::pair<double, int64_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue_;
};

}  // namespace

// The fallback: a shortest path through the unmarked part of M over a graph of the vertices and
// Steiner points on the edges of its faces (moves stay inside one face), so that it can leave a
// vertex through a wedge of a single face and approximates geodesics far better than mesh
// edges. Each edge carries points about L/4 apart (at least its midpoint), so that the graph
// stays fine where M's faces are much larger than the new triangles (CAD models, or retiling
// finer than the input).
bool PathTracer::graph_path(VH a, VH b, std::vector<PathNode>* out) {
  const SurfaceMesh& m = surface_.mesh();
  const uint32_t s = scratch_.next(m);
  const SteinerGraph graph(surface_, 0.25 * scale_.edge_length);
  SteinerSearch search(*this, surface_, graph, b);
  const double limit = 4 * length(surface_.point(b) - surface_.point(a)) + 2 * scale_.edge_length;
  search.start(a.idx());
  bool reached = false;
  std::unordered_map<int64_t, uint32_t> expanded_points;
  while (!search.empty()) {
    const auto [d, id] = search.pop();
    if (search.stale(id, d)) continue;
    if (id == b.idx()) {
      reached = true;
      break;
    }
    if (d > limit) break;
    if (graph.is_vertex(id)) {
      const auto v = static_cast<size_t>(id);
      if (scratch_.vertex_stamp[v] == s) continue;
      scratch_.vertex_stamp[v] = s;
      for (FH f : m.vf_range(VH(static_cast<int>(id)))) search.face_moves(f, id, d);
    } else {
      if (!expanded_points.emplace(id, 1).second) continue;
      const EH e = graph.node_edge(id);
      for (int k = 0; k < 2; ++k)
        search.face_moves(m.face_handle(m.halfedge_handle(e, static_cast<unsigned>(k))), id, d);
    }
  }
  if (!reached) return false;
  out->clear();
  for (int64_t id = search.parent(b.idx()); id != a.idx(); id = search.parent(id))
    out->push_back(graph.path_node(id));
  std::reverse(out->begin(), out->end());
  return true;
}

// Splits the crossed edges in order; every path becomes a chain of mesh edges. False when the
// result does not join up or visits a vertex twice (it would pinch the triangloid).
bool PathTracer::commit_path(VH a, VH b, const std::vector<PathNode>& nodes, std::vector<VH>* out) {
  SurfaceMesh& m = surface_.mesh();
  out->assign(1, a);
  for (const PathNode& node : nodes) {
    const VH v = node.vertex.is_valid() ? node.vertex : surface_.split_edge_at(node.edge, node.t);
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
