// Sampling the next tip (section 3.1; see sampling.h).
#include "retile/sampling.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>

namespace sww::retiling {

std::vector<Candidate> Sampler::circle_candidates(const glm::dvec3& mid, const glm::dvec3& axis,
                                                  const std::vector<VH>& gate_path) const {
  const SurfaceMesh& m = surface_.mesh();
  std::vector<Candidate> result;
  // Where the gate's path crosses the bisecting plane.
  auto side = [&](VH v) { return glm::dot(surface_.point(v) - mid, axis) >= 0; };
  HH crossing;
  for (size_t i = 0; i + 1 < gate_path.size(); ++i) {
    if (side(gate_path[i]) != side(gate_path[i + 1])) {
      crossing = m.find_halfedge(gate_path[i], gate_path[i + 1]);
      break;
    }
  }
  if (!crossing.is_valid()) return result;
  const VH u = m.from_vertex_handle(crossing), w = m.to_vertex_handle(crossing);
  const double du = glm::dot(surface_.point(u) - mid, axis),
               dw = glm::dot(surface_.point(w) - mid, axis);
  const double s = std::clamp(du / (du - dw), 0.0, 1.0);
  const glm::dvec3 p0 = surface_.point(u) + s * (surface_.point(w) - surface_.point(u));
  const EH e = m.edge_handle(crossing);
  for (int k = 0; k < 2; ++k) {
    const HH side_h = k == 0 ? crossing : m.opposite_halfedge_handle(crossing);
    CurvePoint start;
    start.point = p0;
    start.edge = e;
    start.face = m.face_handle(side_h);
    if (!start.face.is_valid()) continue;
    double walked = 0;
    bool found = false;
    Candidate c;
    surface_.walk_plane(
        mid, axis, start, 50000, [&](const CurvePoint& entry, const CurvePoint& exit) {
          const glm::dvec3 d = exit.point - entry.point;
          const double r_exit = length(exit.point - mid);
          walked += length(d);
          if (!found && r_exit >= scale_.height) {
            // Solve |entry + s d - mid| = height for s in (0, 1].
            const glm::dvec3 q = entry.point - mid;
            const double qa = glm::dot(d, d), qb = 2 * glm::dot(d, q),
                         qc = glm::dot(q, q) - scale_.height * scale_.height;
            const double disc = std::max(0.0, qb * qb - 4 * qa * qc);
            const double s_hit =
                qa > 0 ? std::clamp((-qb + std::sqrt(disc)) / (2 * qa), 0.0, 1.0) : 1.0;
            c.point = entry.point + s_hit * d;
            c.face = entry.face;
            c.edge = s_hit >= 1.0 - 1e-9 ? exit.edge : EH();
            found = true;
            if (!boundary_tips_) return false;
          }
          // With dummy-vertex holes, a walk that leaves M through its boundary before the
          // circle, or a little after it, puts the tip on the boundary (at a coded height), so
          // that no strip too thin for a triangle is left along the boundary.
          const double beyond = kBoundaryReach * scale_.height;
          if (!exit.face.is_valid()) {
            if (boundary_tips_ && r_exit > 1e-3 * scale_.height && r_exit < beyond) {
              c.point = exit.point;
              c.face = entry.face;
              c.edge = exit.edge;
              c.on_boundary = true;
              found = true;
            }
            return false;
          }
          if (found && r_exit >= beyond) return false;
          return walked < 8 * scale_.height;
        });
    if (found) result.push_back(c);
  }
  return result;
}

bool Sampler::in_triangloid(const Candidate& c, int32_t* which) const {
  const SurfaceMesh& m = surface_.mesh();
  if (c.edge.is_valid()) {
    for (int k = 0; k < 2; ++k) {
      const FH f = m.face_handle(m.halfedge_handle(c.edge, static_cast<unsigned>(k)));
      if (f.is_valid() && surface_.triangloid(f) >= 0) {
        *which = surface_.triangloid(f);
        return true;
      }
    }
    return false;
  }
  *which = surface_.triangloid(c.face);
  return *which >= 0;
}

bool Sampler::along_boundary(VH v, bool forward, double distance, const glm::dvec3& origin,
                             const glm::dvec3& normal, Candidate* out) const {
  const SurfaceMesh& m = surface_.mesh();
  if (!m.is_boundary(v)) return false;
  auto side = [&](const glm::dvec3& p) { return glm::dot(p - origin, normal); };
  double walked = 0;
  bool have_fallback = false;
  Candidate fallback;
  for (size_t guard = 0; guard < m.n_vertices() && walked < 2 * distance; ++guard) {
    const HH step = surface_.free_boundary_step(v, forward);
    if (!step.is_valid()) break;
    const FH face = m.face_handle(step);
    const VH w = forward ? m.to_vertex_handle(step) : m.from_vertex_handle(step);
    const glm::dvec3 pv = surface_.point(v), pw = surface_.point(w);
    const double len = length(pw - pv);
    auto at = [&](double t, Candidate* c) {
      c->point = pv + t * (pw - pv);
      c->edge = m.edge_handle(step);
      c->face = face;
      c->on_boundary = true;
    };
    const double sv = side(pv), sw = side(pw);
    if ((sv < 0) != (sw < 0)) {
      Candidate crossing;
      at(std::clamp(sv / (sv - sw), 0.0, 1.0), &crossing);
      if (length(crossing.point - origin) >= 0.5 * scale_.height) {
        *out = crossing;
        return true;
      }
    }
    if (!have_fallback && walked + len >= distance) {
      at(len > 0 ? (distance - walked) / len : 0.0, &fallback);
      have_fallback = true;
    }
    walked += len;
    if (surface_.sample_of(w) >= 0) break;
    v = w;
  }
  if (have_fallback) *out = fallback;
  return have_fallback;
}

bool Sampler::nearest_boundary_point(const Candidate& c, double radius, Candidate* out) {
  const SurfaceMesh& m = surface_.mesh();
  const uint32_t s = scratch_.next(surface_.mesh());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  auto seed = [&](VH v) { queue.emplace(length(surface_.point(v) - c.point), v.idx()); };
  if (c.edge.is_valid()) {
    for (int k = 0; k < 2; ++k)
      seed(m.to_vertex_handle(m.halfedge_handle(c.edge, static_cast<unsigned>(k))));
  } else {
    for (VH v : m.fv_range(c.face)) seed(v);
  }
  double best = radius;
  bool found = false;
  while (!queue.empty()) {
    const auto [d, vi] = queue.top();
    queue.pop();
    if (d > best) break;
    const VH v(vi);
    if (scratch_.vertex_stamp[static_cast<size_t>(vi)] == s) continue;
    scratch_.vertex_stamp[static_cast<size_t>(vi)] = s;
    const glm::dvec3 pv = surface_.point(v);
    for (HH h : m.voh_range(v)) {
      const VH w = m.to_vertex_handle(h);
      if (scratch_.vertex_stamp[static_cast<size_t>(w.idx())] != s)
        queue.emplace(d + length(surface_.point(w) - pv), w.idx());
      // A boundary edge at v: its point nearest to c.
      const HH inner = m.is_boundary(h) ? m.opposite_halfedge_handle(h) : HH();
      if (!inner.is_valid()) continue;
      const FH face = m.face_handle(inner);
      if (surface_.triangloid(face) >= 0 || surface_.is_path(m.edge_handle(h))) continue;
      const glm::dvec3 pw = surface_.point(w), e = pw - pv;
      const double len2 = glm::dot(e, e);
      const double t = len2 > 0 ? std::clamp(glm::dot(c.point - pv, e) / len2, 0.0, 1.0) : 0.0;
      const glm::dvec3 q = pv + t * e;
      const double dq = length(q - c.point);
      if (dq < best) {
        best = dq;
        found = true;
        out->point = q;
        out->face = face;
        const EH edge = m.edge_handle(h);
        out->edge = edge;
        out->on_boundary = true;
      }
    }
  }
  return found;
}

namespace {

// Whether some point of `targets` lies within `slack` (plus `margin`, far above rounding) of p:
// a path from p can still reach it within the search radius.
bool leads_to(const glm::dvec3& p, double slack, double margin,
              const std::vector<glm::dvec3>& targets) {
  const double reach = slack + margin;
  if (reach < 0) return false;
  const double reach2 = reach * reach;
  for (const glm::dvec3& t : targets) {
    const glm::dvec3 d = t - p;
    if (glm::dot(d, d) <= reach2) return true;
  }
  return false;
}

}  // namespace

std::vector<std::pair<double, uint32_t>> Sampler::border_vertices_near(
    const Candidate& c, double radius, uint32_t a, uint32_t b, size_t max_found,
    const std::vector<glm::dvec3>* reachable) {
  if (reachable != nullptr && reachable->empty()) return {};
  const SurfaceMesh& m = surface_.mesh();
  const uint32_t s = scratch_.next(surface_.mesh());  // vertex_stamp: settled
  if (scratch_.tentative_stamp.size() < scratch_.vertex_stamp.size()) {
    scratch_.tentative_stamp.resize(scratch_.vertex_stamp.size(), 0);
    scratch_.tentative.resize(scratch_.vertex_stamp.size(), 0.0);
  }
  // A binary heap on a reused buffer; a vertex is pushed again only when its distance drops.
  std::vector<std::pair<double, int>>& heap = scratch_.heap;
  heap.clear();
  auto greater = std::greater<std::pair<double, int>>();
  auto push = [&](double d, int vi) {
    if (d > radius) return;
    const auto i = static_cast<size_t>(vi);
    if (scratch_.tentative_stamp[i] == s && scratch_.tentative[i] <= d) return;
    scratch_.tentative_stamp[i] = s;
    scratch_.tentative[i] = d;
    heap.emplace_back(d, vi);
    std::push_heap(heap.begin(), heap.end(), greater);
  };
  if (c.edge.is_valid()) {
    for (int k = 0; k < 2; ++k) {
      const VH v = m.to_vertex_handle(m.halfedge_handle(c.edge, static_cast<unsigned>(k)));
      push(length(surface_.point(v) - c.point), v.idx());
    }
  } else {
    for (VH v : m.fv_range(c.face)) push(length(surface_.point(v) - c.point), v.idx());
  }
  std::vector<std::pair<double, uint32_t>> found;
  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end(), greater);
    const auto [d, vi] = heap.back();
    heap.pop_back();
    if (scratch_.vertex_stamp[static_cast<size_t>(vi)] == s) continue;
    scratch_.vertex_stamp[static_cast<size_t>(vi)] = s;
    const VH v(vi);
    const int32_t r = surface_.sample_of(v);
    if (r >= 0 && static_cast<uint32_t>(r) != a && static_cast<uint32_t>(r) != b &&
        border_.vertex_on_boundary(static_cast<uint32_t>(r))) {
      found.emplace_back(d, static_cast<uint32_t>(r));
      if (found.size() >= max_found) break;
      if (reachable != nullptr && found.size() >= reachable->size()) break;  // all found
    }
    const glm::dvec3 pv = surface_.point(v);
    if (reachable != nullptr && !leads_to(pv, radius - d, 1e-9 * radius, *reachable)) continue;
    for (HH h : m.voh_range(v)) {
      const VH w = m.to_vertex_handle(h);
      if (scratch_.vertex_stamp[static_cast<size_t>(w.idx())] == s) continue;
      push(d + length(surface_.point(w) - pv), w.idx());
    }
  }
  return found;
}

}  // namespace sww::retiling
