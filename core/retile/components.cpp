// The components of M and the first triangle of each (see components.h and growth.h).
#include "retile/components.h"

#include <functional>
#include <limits>
#include <queue>
#include <set>

#include "common/numeric.h"
#include "retile/growth.h"
#include "retile/retile_types.h"
#include "retile/triangloids.h"

namespace sww::retiling {
namespace {

// Faces connected through shared edges, in order of their lowest face.
std::vector<std::vector<uint32_t>> component_faces(const SurfaceMesh& m) {
  std::vector<std::vector<uint32_t>> components;
  std::vector<int32_t> component(m.n_faces(), -1);
  for (FH f : m.faces()) {
    if (component[static_cast<size_t>(f.idx())] >= 0) continue;
    const auto id = static_cast<int32_t>(components.size());
    components.emplace_back();
    std::vector<FH> stack{f};
    component[static_cast<size_t>(f.idx())] = id;
    while (!stack.empty()) {
      const FH g = stack.back();
      stack.pop_back();
      components.back().push_back(static_cast<uint32_t>(g.idx()));
      for (FH n : m.ff_range(g)) {
        if (component[static_cast<size_t>(n.idx())] < 0) {
          component[static_cast<size_t>(n.idx())] = id;
          stack.push_back(n);
        }
      }
    }
  }
  return components;
}

// Per vertex, the distance along edges to M's boundary.
std::vector<double> distance_to_boundary(const Surface& surface) {
  const SurfaceMesh& sm = surface.mesh();
  std::vector<double> to_boundary(sm.n_vertices(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (VH v : sm.vertices()) {
    if (sm.is_boundary(v)) {
      to_boundary[static_cast<size_t>(v.idx())] = 0;
      queue.emplace(0.0, v.idx());
    }
  }
  while (!queue.empty()) {
    const auto [d, vi] = queue.top();
    queue.pop();
    if (d > to_boundary[static_cast<size_t>(vi)]) continue;
    const glm::dvec3 pv = surface.point(VH(vi));
    for (VH w : sm.vv_range(VH(vi))) {
      const double nd = d + length(surface.point(w) - pv);
      if (nd < to_boundary[static_cast<size_t>(w.idx())]) {
        to_boundary[static_cast<size_t>(w.idx())] = nd;
        queue.emplace(nd, w.idx());
      }
    }
  }
  return to_boundary;
}

// The user's vertex when it lies in the component, else its lowest vertex.
VH first_seed(const SurfaceMesh& m, const std::vector<uint32_t>& faces, uint32_t seed_vertex) {
  const bool user = seed_vertex != kInvalidIndex;
  VH best;
  for (uint32_t f : faces) {
    for (VH v : m.fv_range(FH(static_cast<int>(f)))) {
      if (user && static_cast<uint32_t>(v.idx()) == seed_vertex) return v;
      if (!best.is_valid() ||
          (v.idx() < best.idx() && !(user && static_cast<uint32_t>(best.idx()) == seed_vertex))) {
        best = v;
      }
    }
  }
  return best;
}

}  // namespace

Components find_components(const Surface& surface, uint32_t seed_vertex, size_t real_faces,
                           size_t real_vertices, bool fans, double target_length) {
  const SurfaceMesh& sm = surface.mesh();
  Components components;
  components.faces = component_faces(sm);
  // Distance along edges to M's boundary (dummy-vertex holes: seeds keep away from it).
  const std::vector<double> to_boundary =
      fans ? distance_to_boundary(surface) : std::vector<double>{};
  auto near_hole = [&](VH v) {
    for (FH g : sm.vf_range(v)) {
      if (surface.original_face(g) >= real_faces) return true;
    }
    if (!fans) return false;
    // At least about L from M's boundary, so that the first triangle lies on M.
    for (VH w : sm.vv_range(v)) {
      if (sm.is_boundary(w)) return true;
    }
    return to_boundary[static_cast<size_t>(v.idx())] < 1.5 * target_length;
  };
  for (const std::vector<uint32_t>& faces : components.faces) {
    VH best = first_seed(sm, faces, seed_vertex);
    // Start away from M's boundary: the patches meet M there at a fold.
    if (near_hole(best)) {
      std::vector<VH> queue{best};
      std::set<int> seen{best.idx()};
      for (size_t i = 0; i < queue.size() && i < 100000; ++i) {
        if (!near_hole(queue[i]) && static_cast<size_t>(queue[i].idx()) < real_vertices) {
          best = queue[i];
          break;
        }
        for (VH w : sm.vv_range(queue[i])) {
          if (seen.insert(w.idx()).second) queue.push_back(w);
        }
      }
    }
    components.seeds.push_back(best);
  }
  return components;
}

namespace {

// The decoder receives the first vertices of each component as 32-bit floats.
glm::dvec3 as_float(const glm::dvec3& p) {
  return {static_cast<double>(static_cast<float>(p.x)),
          static_cast<double>(static_cast<float>(p.y)),
          static_cast<double>(static_cast<float>(p.z))};
}

// Where the sphere of radius r around the seed p1 first meets M, seen from p1 (breadth first
// over the vertices inside the sphere, so only the curve bounding p1's part counts): the edge
// and its parameter from halfedge 0's start. False when the sphere holds the whole component.
bool sphere_hit(const Surface& surface, SearchScratch& scratch, VH p1, double r, EH* edge,
                double* t) {
  const SurfaceMesh& m = surface.mesh();
  const glm::dvec3 x1 = surface.point(p1);
  const uint32_t s = scratch.next(m);
  std::vector<VH> queue{p1};
  scratch.vertex_stamp[static_cast<size_t>(p1.idx())] = s;
  for (size_t i = 0; i < queue.size(); ++i) {
    const VH v = queue[i];
    for (HH h : m.voh_range(v)) {
      const VH w = m.to_vertex_handle(h);
      if (length(surface.point(w) - x1) >= r) {
        // Solve |v + s (w - v) - p1| = r on the edge.
        const glm::dvec3 d = surface.point(w) - surface.point(v), q = surface.point(v) - x1;
        const double qa = glm::dot(d, d), qb = 2 * glm::dot(d, q), qc = glm::dot(q, q) - r * r;
        const double s_hit = std::clamp(
            (-qb + std::sqrt(std::max(0.0, qb * qb - 4 * qa * qc))) / (2 * qa), 0.0, 1.0);
        *edge = m.edge_handle(h);
        *t = m.halfedge_handle(*edge, 0) == h ? s_hit : 1 - s_hit;
        return true;
      }
      if (scratch.vertex_stamp[static_cast<size_t>(w.idx())] != s) {
        scratch.vertex_stamp[static_cast<size_t>(w.idx())] = s;
        queue.push_back(w);
      }
    }
  }
  return false;
}

// The loop b -> ... around a triangle from its three paths (each from one corner to the next).
std::vector<VH> triangle_loop(const std::vector<VH>& first, const std::vector<VH>& second,
                              const std::vector<VH>& third) {
  std::vector<VH> loop = first;
  loop.pop_back();
  loop.insert(loop.end(), second.begin(), second.end() - 1);
  loop.insert(loop.end(), third.begin(), third.end() - 1);
  return loop;
}

}  // namespace

// The first triangle of the next component: the seed p1, p2 where the sphere of radius L
// around it meets M, p3 on the circle around p1 p2's midpoint, on the side that makes the
// triangle counter-clockwise. The component's first L fixes the decoder's L.
Status Growth::start_component(StepWork* work) {
  const VH p1 = components_.seeds[components_.next++];
  RetileFailure f;
  f.stage = "start";
  f.point = surface_.point(p1);
  const double radius = scale_.edge_length > 0 ? scale_.edge_length : scale_.target_length;
  EH sphere_edge;
  double sphere_t = 0;
  if (!sphere_hit(surface_, scratch_, p1, radius, &sphere_edge, &sphere_t)) {
    f.reason = "the sphere of radius L around the seed does not meet the component: L is too large";
    return fail(f);
  }
  const VH p2 = surface_.split_edge_at(sphere_edge, sphere_t);
  const glm::dvec3 d1 = as_float(surface_.point(p1)), d2 = as_float(surface_.point(p2));
  if (scale_.edge_length == 0) {
    scale_.edge_length = length(d2 - d1);
    scale_.height = scale_.edge_length * kSqrt3 / 2;
    scale_.snap_radius = options_.snap_threshold_rel * scale_.edge_length;
  }
  Rejection why;
  std::vector<VH> path12;
  if (!trace_path(p1, p2, &path12, &why)) {
    f.reason = "no path from the seed to the second vertex";
    return fail(f);
  }
  const glm::dvec3 mid = (d1 + d2) * 0.5, axis = unit(d2 - d1);
  const std::vector<Candidate> candidates = sampler_.circle_candidates(mid, axis, path12);
  const Candidate* chosen = nullptr;
  for (const Candidate& cand : candidates) {
    const glm::dvec3 n = surface_.face_normal(cand.face);
    if (glm::dot(glm::cross(d2 - d1, cand.point - d1), n) > 0) chosen = &cand;
  }
  if (chosen == nullptr) {
    f.reason = "the circle around the first edge does not meet M on its left: L is too large";
    return fail(f);
  }
  const Candidate third = *chosen;
  const VH p3 = surface_.insert_point(third.point, third.edge, third.face);
  const glm::dvec3 d3 = as_float(third.point);
  const auto r1 = static_cast<uint32_t>(grown_.positions.size());
  for (const auto& [vh, pos] : {std::pair{p1, d1}, std::pair{p2, d2}, std::pair{p3, d3}}) {
    surface_.set_sample(vh, static_cast<int32_t>(grown_.positions.size()));
    grown_.samples.push_back(vh);
    grown_.positions.push_back(pos);
  }
  paths_.store(r1, r1 + 1, path12);
  std::vector<VH> path23, path31;
  if (!trace_path(p2, p3, &path23, &why) || !trace_path(p3, p1, &path31, &why)) {
    f.reason = why.reason;
    return fail(f);
  }
  paths_.store(r1 + 1, r1 + 2, path23);
  paths_.store(r1 + 2, r1, path31);
  const auto id = static_cast<int32_t>(boundary_.triangles().size());
  if (!mark_triangloid(surface_, scratch_, triangle_loop(path12, path23, path31), id,
                       triangloid_area_limit(), &why)) {
    f.stage = "triangloid";
    f.reason = "the first triangle: " + why.reason;
    f.triangloid = why.triangloid;
    return fail(f);
  }
  grown_.clers.component_starts.push_back(static_cast<uint32_t>(grown_.clers.symbols.size()));
  boundary_.start_component(r1, r1 + 1, r1 + 2);
  grown_.first_vertices.push_back({d1, d2, d3});
  work->gate = {ActiveBoundary::kNoNode, r1, r1 + 1, r1 + 2, 0};
  work->starts_component = true;
  work->circle_center = mid;
  work->circle_axis = axis;
  work->circle_radius = scale_.height;
  work->candidates = candidates;
  work->sample = third.point;
  work->done = true;
  work->label = Clers::kC;
  work->tip = r1 + 2;
  return Status::ok();
}

}  // namespace sww::retiling
