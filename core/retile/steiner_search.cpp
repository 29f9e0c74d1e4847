// The fallback path search (see steiner_search.h).
#include "retile/steiner_search.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

namespace sww::retiling {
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

// A* over a SteinerGraph, restricted to the unmarked part of M and to the ellipse of paths no
// longer than the query's limit, counting its moves.
class SteinerSearch {
 public:
  SteinerSearch(const PathTracer& tracer, const Surface& surface, const SteinerGraph& graph,
                const SteinerQuery& query)
      : tracer_(tracer),
        surface_(surface),
        m_(surface.mesh()),
        graph_(graph),
        target_(query.to),
        target_point_(surface.point(query.to)),
        limit_(query.limit) {}

  void start(int64_t id) {
    best_[id] = {0.0, -1};
    queue_.emplace(length(graph_.node_point(id) - target_point_), 0.0, id);
  }
  bool empty() const { return queue_.empty(); }
  // The most promising node not yet settled, and its distance (possibly stale: see stale()).
  std::pair<double, int64_t> pop() {
    const auto [f, d, id] = queue_.top();
    queue_.pop();
    return {d, id};
  }
  bool stale(int64_t id, double d) { return best_[id].first < d; }
  int64_t parent(int64_t id) { return best_[id].second; }
  size_t moves() const { return moves_; }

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
    ++moves_;
    const glm::dvec3 to_point = graph_.node_point(to);
    const double nd = d + length(to_point - from_point);
    // Outside the ellipse: no path through it is short enough.
    const double ahead = to == target_.idx() ? 0.0 : length(target_point_ - to_point);
    if (to != target_.idx() && nd + ahead > limit_) return;
    auto it = best_.find(to);
    if (it == best_.end() || nd < it->second.first) {
      best_[to] = {nd, from};
      queue_.emplace(nd + ahead, nd, to);
    }
  }

  const PathTracer& tracer_;
  const Surface& surface_;
  const SurfaceMesh& m_;
  const SteinerGraph& graph_;
  VH target_;
  glm::dvec3 target_point_;
  double limit_;
  size_t moves_ = 0;
  std::unordered_map<int64_t, std::pair<double, int64_t>> best_;  // node -> (distance, parent)
  using Item = std::tuple<double, double, int64_t>;               // (estimate, distance, node)
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue_;
};

}  // namespace

SteinerOutcome steiner_path(const Surface& surface, SearchScratch& scratch,
                            const PathTracer& tracer, SteinerQuery* query,
                            std::vector<PathNode>* out) {
  const SurfaceMesh& m = surface.mesh();
  const uint32_t s = scratch.next(m);  // vertex_stamp: settled vertices
  const SteinerGraph graph(surface, query->spacing);
  SteinerSearch search(tracer, surface, graph, *query);
  const VH a = query->from, b = query->to;
  search.start(a.idx());
  std::unordered_set<int64_t> settled_points;
  SteinerOutcome outcome = SteinerOutcome::kNoPath;
  while (!search.empty()) {
    if (search.moves() > query->max_moves) {
      outcome = SteinerOutcome::kOverBudget;
      break;
    }
    const auto [d, id] = search.pop();
    if (search.stale(id, d)) continue;
    if (id == b.idx()) {
      outcome = SteinerOutcome::kFound;
      break;
    }
    if (d > query->limit) continue;
    if (graph.is_vertex(id)) {
      const auto v = static_cast<size_t>(id);
      if (scratch.vertex_stamp[v] == s) continue;
      scratch.vertex_stamp[v] = s;
      for (FH f : m.vf_range(VH(static_cast<int>(id)))) search.face_moves(f, id, d);
    } else {
      if (!settled_points.insert(id).second) continue;
      const EH e = graph.node_edge(id);
      for (int k = 0; k < 2; ++k)
        search.face_moves(m.face_handle(m.halfedge_handle(e, static_cast<unsigned>(k))), id, d);
    }
  }
  query->moves_used = search.moves();
  if (outcome != SteinerOutcome::kFound) return outcome;
  out->clear();
  for (int64_t id = search.parent(b.idx()); id != a.idx(); id = search.parent(id))
    out->push_back(graph.path_node(id));
  std::reverse(out->begin(), out->end());
  return outcome;
}

}  // namespace sww::retiling
