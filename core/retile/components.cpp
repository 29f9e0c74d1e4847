// The components of M and the first triangle of each (see components.h and growth.h).
#include "retile/components.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <glm/common.hpp>
#include <glm/vec3.hpp>
#include <limits>
#include <queue>
#include <set>
#include <unordered_map>
#include <unordered_set>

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

// The creases of M in a grid of cells `cell` wide, for distance queries within one cell.
class CreaseGrid {
 public:
  // Edges next to the faces that close M's holes (from `real_faces` on) are no creases: the
  // seeds keep away from those by themselves (find_components).
  CreaseGrid(const Surface& surface, size_t real_faces, double cell)
      : surface_(surface), cell_(cell) {
    const SurfaceMesh& m = surface.mesh();
    const double cos_limit = std::cos(kSeedCreaseDegrees * 3.14159265358979323846 / 180);
    for (EH e : m.edges()) {
      const HH h0 = m.halfedge_handle(e, 0), h1 = m.halfedge_handle(e, 1);
      const FH f0 = m.face_handle(h0), f1 = m.face_handle(h1);
      if (!f0.is_valid() || !f1.is_valid()) continue;
      if (surface.original_face(f0) >= real_faces || surface.original_face(f1) >= real_faces)
        continue;
      if (glm::dot(surface.face_normal(f0), surface.face_normal(f1)) >= cos_limit) continue;
      const glm::dvec3 a = surface.point(m.from_vertex_handle(h0)),
                       b = surface.point(m.to_vertex_handle(h0));
      const glm::ivec3 lo = key(glm::min(a, b)), hi = key(glm::max(a, b));
      for (int x = lo.x; x <= hi.x; ++x) {
        for (int y = lo.y; y <= hi.y; ++y) {
          for (int z = lo.z; z <= hi.z; ++z) cells_[pack({x, y, z})].push_back(e.idx());
        }
      }
      any_ = true;
    }
  }
  bool empty() const { return !any_; }
  // The distance from p to the nearest crease, or `cell_` when none is nearer.
  double distance(const glm::dvec3& p) const {
    const SurfaceMesh& m = surface_.mesh();
    const glm::ivec3 c = key(p);
    double best = cell_;
    for (int x = c.x - 1; x <= c.x + 1; ++x) {
      for (int y = c.y - 1; y <= c.y + 1; ++y) {
        for (int z = c.z - 1; z <= c.z + 1; ++z) {
          const auto it = cells_.find(pack({x, y, z}));
          if (it == cells_.end()) continue;
          for (int ei : it->second) {
            const HH h = m.halfedge_handle(EH(ei), 0);
            const glm::dvec3 a = surface_.point(m.from_vertex_handle(h)),
                             b = surface_.point(m.to_vertex_handle(h));
            const glm::dvec3 d = b - a;
            const double len2 = glm::dot(d, d);
            const double t = len2 > 0 ? std::clamp(glm::dot(p - a, d) / len2, 0.0, 1.0) : 0.0;
            best = std::min(best, length(p - (a + t * d)));
          }
        }
      }
    }
    return best;
  }

 private:
  glm::ivec3 key(const glm::dvec3& p) const {
    return glm::ivec3(static_cast<int>(std::floor(p.x / cell_)),
                      static_cast<int>(std::floor(p.y / cell_)),
                      static_cast<int>(std::floor(p.z / cell_)));
  }
  static uint64_t pack(const glm::ivec3& k) {
    auto u = [](int v) { return static_cast<uint64_t>(static_cast<uint32_t>(v) & 0x1fffffu); };
    return u(k.x) | (u(k.y) << 21) | (u(k.z) << 42);
  }
  const Surface& surface_;
  double cell_;
  bool any_ = false;
  std::unordered_map<uint64_t, std::vector<int>> cells_;
};

}  // namespace

void move_seeds_off_creases(Surface& surface, Components* components, size_t real_faces, bool fans,
                            double target_length) {
  const double reach = kSeedCreaseDistance * target_length;
  if (!(reach > 0)) return;
  const CreaseGrid creases(surface, real_faces, reach);
  if (creases.empty()) return;
  const SurfaceMesh& m = surface.mesh();
  auto usable = [&](FH f) {
    if (surface.original_face(f) >= real_faces) return false;
    if (!fans) return true;
    for (VH v : m.fv_range(f)) {
      if (m.is_boundary(v)) return false;
    }
    return true;
  };
  for (VH& seed : components->seeds) {
    double best_distance = creases.distance(surface.point(seed));
    if (best_distance >= reach) continue;
    // Candidate points of each face: its centroid and a point next to each of its corners (a
    // CAD face's corners are often the points farthest from its edges). The seed's number
    // picks one of the first kSeedChoices candidates that keep the distance, and how far from
    // the corner: on a part made of repeated cells the nearest such point is the same place in
    // every cell, and the runs from different seeds would all be one run shifted.
    const auto pick = static_cast<uint32_t>(seed.idx());
    const double near_corner = 0.02 + 0.1 * static_cast<double>((pick * 2654435761u) >> 24) / 255.0;
    struct Spot {
      FH face;
      glm::dvec3 point;
    };
    Spot best{FH(), glm::dvec3(0.0)};
    std::vector<Spot> far;
    std::vector<FH> queue;
    std::unordered_set<int> seen;
    for (FH f : m.vf_range(seed)) {
      if (seen.insert(f.idx()).second) queue.push_back(f);
    }
    for (size_t i = 0; i < queue.size() && i < kSeedSearchFaces && far.size() < kSeedChoices; ++i) {
      const FH f = queue[i];
      if (usable(f)) {
        std::array<glm::dvec3, 3> q;
        size_t k = 0;
        for (VH v : m.fv_range(f)) q[k++] = surface.point(v);
        const glm::dvec3 c = (q[0] + q[1] + q[2]) / 3.0;
        for (const glm::dvec3& x :
             {c, q[0] + near_corner * 3.0 * (c - q[0]), q[1] + near_corner * 3.0 * (c - q[1]),
              q[2] + near_corner * 3.0 * (c - q[2])}) {
          const double d = creases.distance(x);
          if (d >= reach) {
            far.push_back({f, x});
          } else if (d > best_distance) {
            best_distance = d;
            best = {f, x};
          }
        }
      }
      for (FH g : m.ff_range(f)) {
        if (seen.insert(g.idx()).second) queue.push_back(g);
      }
    }
    const Spot& spot = far.empty() ? best : far[pick % far.size()];
    if (spot.face.is_valid()) seed = surface.insert_point(spot.point, EH(), spot.face);
  }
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
