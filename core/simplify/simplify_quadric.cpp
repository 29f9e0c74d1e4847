// Garland-Heckbert edge collapses on flat arrays (simplify_quadric.h): face quadrics and
// constraint planes, a heap of edges with lazy invalidation, the link condition and the
// fold-over test, and the replay of a recorded sequence.
#include "simplify/simplify_quadric.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <queue>
#include <string>

#include "common/invalid_index.h"
#include "mesh/corner_table.h"
#include "mesh/mesh_checks.h"

namespace sww {
namespace {

// The position is pulled towards the edge's midpoint with this weight (relative to the trace of
// the summed quadric), so that directions the quadric does not constrain (a flat region, along a
// crease) take the midpoint instead of a far, arbitrary point. Measured at equal triangle count
// against decimate_quadric (geometric mean of the L2 ratios at 1/4, 1/16, 1/64 of the input):
// 1e-2: 0.55 on the shared models, 0.70 on assets/cad; 1e-3: 0.53, 0.70; 1e-4: 0.52, 0.71;
// 1e-6: 0.51, 0.72.
constexpr double kMidpointPull = 1e-4;
constexpr double kPi = 3.14159265358979323846;

// 4 sqrt(3) area / (sum of squared edge lengths), from twice the area vector.
double triangle_quality(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
                        const glm::dvec3& twice_area) {
  const glm::dvec3 e0 = p1 - p0, e1 = p2 - p1, e2 = p0 - p2;
  const double sum = glm::dot(e0, e0) + glm::dot(e1, e1) + glm::dot(e2, e2);
  return sum > 0 ? 2 * std::sqrt(3.0) * glm::length(twice_area) / sum : 0.0;
}

struct HeapEntry {
  double cost;
  uint32_t lo, hi;              // the edge's vertices, lo < hi
  uint32_t lo_stamp, hi_stamp;  // their versions when the cost was computed
};

// The heap's order: lowest cost first, ties by vertex indices (a strict total order on
// distinct edges, so the pops are the same on every run and platform).
struct HeapAfter {
  bool operator()(const HeapEntry& x, const HeapEntry& y) const {
    if (x.cost != y.cost) return x.cost > y.cost;
    if (x.lo != y.lo) return x.lo > y.lo;
    if (x.hi != y.hi) return x.hi > y.hi;
    return x.lo_stamp > y.lo_stamp;
  }
};

struct Candidate {
  glm::dvec3 position{0.0};
  double cost = 0;
};

// The positions a collapse may take, cheapest first: the optimal one (when the system is not
// singular), the midpoint and both endpoints.
struct Candidates {
  Candidate items[4];
  uint32_t size = 0;
};

// The live faces around a vertex (one corner each) and its distinct neighbours.
struct Ring {
  std::vector<uint32_t> corners;
  std::vector<uint32_t> neighbours;
  bool boundary = false;  // an interior vertex has as many neighbours as faces
};

class Simplifier {
 public:
  Simplifier(const IndexedMesh& mesh, const CornerTable& table, const SimplifyOptions& options);
  std::vector<EdgeCollapse> run(size_t target_triangles);
  const glm::dvec3& centre() const { return centre_; }
  const std::vector<Quadric>& quadrics() const { return quadrics_; }

 private:
  void add_face_quadrics();
  void add_edge_constraints(const CornerTable& table);
  glm::dvec3 face_normal(uint32_t f) const;

  template <class F>
  void for_each_corner(uint32_t v, F&& fn);
  void gather(uint32_t v, std::vector<uint32_t>& mark, Ring& ring);

  Candidates candidates(uint32_t a, uint32_t b) const;
  void push(uint32_t u, uint32_t v);
  bool link_allows(uint32_t a, uint32_t b);
  // The faces' orientation and shape with the merged vertex at p (after link_allows(a, b)).
  bool faces_allow(uint32_t a, uint32_t b, const glm::dvec3& p) const {
    return keeps_faces(a, b, ring_a_, p) && keeps_faces(b, a, ring_b_, p);
  }
  bool keeps_faces(uint32_t moved, uint32_t other, const Ring& ring, const glm::dvec3& p) const;
  uint32_t collapse(uint32_t a, uint32_t b, const glm::dvec3& p);
  void push_around(uint32_t a);
  void push_all();
  void run_pass(size_t target_triangles, std::vector<EdgeCollapse>& collapses);

  SimplifyOptions options_;
  double cos_max_turn_ = 0;
  glm::dvec3 centre_{0.0};  // positions are kept relative to it, for the quadrics' precision
  std::vector<glm::dvec3> pos_;
  std::vector<uint32_t> corner_vertex_;  // V
  std::vector<uint32_t> next_corner_;    // the next corner of the same vertex
  std::vector<uint32_t> first_corner_;   // per vertex
  std::vector<uint8_t> face_alive_;
  std::vector<Quadric> quadrics_;
  std::vector<uint32_t> stamp_;
  std::vector<uint8_t> removed_;
  std::vector<uint8_t> refused_;  // a collapse of one of its edges was refused
  std::vector<uint32_t> mark_a_, mark_b_, mark_touched_;
  uint32_t epoch_ = 0;
  size_t alive_faces_ = 0;
  Ring ring_a_, ring_b_, ring_x_;
  std::vector<uint32_t> touched_;
  std::priority_queue<HeapEntry, std::vector<HeapEntry>, HeapAfter> heap_;
};

Simplifier::Simplifier(const IndexedMesh& mesh, const CornerTable& table,
                       const SimplifyOptions& options)
    : options_(options) {
  const size_t nv = mesh.num_vertices(), nf = mesh.num_triangles();
  glm::dvec3 lo = mesh.positions[0], hi = mesh.positions[0];
  for (const glm::dvec3& p : mesh.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  centre_ = (lo + hi) * 0.5;
  pos_.reserve(nv);
  for (const glm::dvec3& p : mesh.positions) pos_.push_back(p - centre_);
  corner_vertex_ = table.v_array();
  next_corner_.assign(3 * nf, kInvalidIndex);
  first_corner_.assign(nv, kInvalidIndex);
  for (uint32_t c = static_cast<uint32_t>(3 * nf); c-- > 0;) {
    next_corner_[c] = first_corner_[corner_vertex_[c]];
    first_corner_[corner_vertex_[c]] = c;
  }
  face_alive_.assign(nf, 1);
  alive_faces_ = nf;
  quadrics_.assign(nv, Quadric{});
  stamp_.assign(nv, 0);
  removed_.assign(nv, 0);
  refused_.assign(nv, 0);
  mark_a_.assign(nv, 0);
  mark_b_.assign(nv, 0);
  mark_touched_.assign(nv, 0);
  add_face_quadrics();
  add_edge_constraints(table);
  // Every edge once: at its first corner, or its only one on a boundary.
  const std::vector<uint32_t>& o = table.o_array();
  for (uint32_t c = 0; c < o.size(); ++c) {
    if (o[c] == kInvalidIndex || c < o[c]) {
      push(corner_vertex_[CornerTable::next(c)], corner_vertex_[CornerTable::prev(c)]);
    }
  }
}

glm::dvec3 Simplifier::face_normal(uint32_t f) const {
  const glm::dvec3& p0 = pos_[corner_vertex_[3 * f]];
  return glm::cross(pos_[corner_vertex_[3 * f + 1]] - p0, pos_[corner_vertex_[3 * f + 2]] - p0);
}

// Each face's plane, weighted by its area, to its three vertices.
void Simplifier::add_face_quadrics() {
  for (uint32_t f = 0; f < face_alive_.size(); ++f) {
    const glm::dvec3 n = face_normal(f);
    const double twice_area = glm::length(n);
    if (!(twice_area > 0)) continue;
    const glm::dvec3 unit = n / twice_area;
    const Quadric q =
        Quadric::plane(unit, -glm::dot(unit, pos_[corner_vertex_[3 * f]]), twice_area / 2);
    for (uint32_t k = 0; k < 3; ++k) quadrics_[corner_vertex_[3 * f + k]] += q;
  }
}

// The plane through the edge opposite corner c, perpendicular to c's face, weighted
// weight * |edge|^2, to both ends of the edge: on boundaries, and on both sides of creases.
void Simplifier::add_edge_constraints(const CornerTable& table) {
  const double cos_crease = std::cos(options_.crease_angle_deg * kPi / 180);
  const bool creases = options_.crease_angle_deg < 180 && options_.crease_weight > 0;
  auto constrain = [&](uint32_t c, double weight) {
    const uint32_t u = corner_vertex_[CornerTable::next(c)];
    const uint32_t v = corner_vertex_[CornerTable::prev(c)];
    const glm::dvec3 edge = pos_[v] - pos_[u];
    const glm::dvec3 n = glm::cross(edge, face_normal(c / 3));
    const double length = glm::length(n);
    if (!(length > 0)) return;
    const glm::dvec3 unit = n / length;
    const Quadric q = Quadric::plane(unit, -glm::dot(unit, pos_[u]), weight * glm::dot(edge, edge));
    quadrics_[u] += q;
    quadrics_[v] += q;
  };
  const std::vector<uint32_t>& o = table.o_array();
  for (uint32_t c = 0; c < o.size(); ++c) {
    if (o[c] == kInvalidIndex) {
      if (options_.boundary_weight > 0) constrain(c, options_.boundary_weight);
    } else if (creases && c < o[c]) {
      const glm::dvec3 n1 = face_normal(c / 3), n2 = face_normal(o[c] / 3);
      const double l1 = glm::length(n1), l2 = glm::length(n2);
      if (l1 > 0 && l2 > 0 && glm::dot(n1, n2) < cos_crease * l1 * l2) {
        constrain(c, options_.crease_weight);
        constrain(o[c], options_.crease_weight);
      }
    }
  }
}

// Calls fn(corner) for each live corner of v, unlinking the dead ones on the way.
template <class F>
void Simplifier::for_each_corner(uint32_t v, F&& fn) {
  uint32_t* link = &first_corner_[v];
  while (*link != kInvalidIndex) {
    const uint32_t c = *link;
    if (!face_alive_[c / 3]) {
      *link = next_corner_[c];
      continue;
    }
    fn(c);
    link = &next_corner_[c];
  }
}

// The ring of v; its neighbours are marked with the current epoch in `mark`.
void Simplifier::gather(uint32_t v, std::vector<uint32_t>& mark, Ring& ring) {
  ring.corners.clear();
  ring.neighbours.clear();
  const uint32_t epoch = epoch_;
  for_each_corner(v, [&](uint32_t c) {
    ring.corners.push_back(c);
    for (uint32_t w :
         {corner_vertex_[CornerTable::next(c)], corner_vertex_[CornerTable::prev(c)]}) {
      if (mark[w] != epoch) {
        mark[w] = epoch;
        ring.neighbours.push_back(w);
      }
    }
  });
  ring.boundary = ring.neighbours.size() != ring.corners.size();
}

Candidates Simplifier::candidates(uint32_t a, uint32_t b) const {
  const Quadric q = quadrics_[a] + quadrics_[b];
  const glm::dvec3 mid = (pos_[a] + pos_[b]) * 0.5;
  Candidates c;
  glm::dvec3 x;
  if (q.minimiser(mid, kMidpointPull, &x)) c.items[c.size++] = {x, q.error(x)};
  for (const glm::dvec3& p : {mid, pos_[a], pos_[b]}) c.items[c.size++] = {p, q.error(p)};
  // Stable: on equal errors the optimum, then the midpoint, then a, then b.
  std::stable_sort(c.items, c.items + c.size,
                   [](const Candidate& u, const Candidate& v) { return u.cost < v.cost; });
  return c;
}

void Simplifier::push(uint32_t u, uint32_t v) {
  const uint32_t lo = std::min(u, v), hi = std::max(u, v);
  heap_.push({candidates(lo, hi).items[0].cost, lo, hi, stamp_[lo], stamp_[hi]});
}

// Whether the faces around `moved` that do not contain `other` keep their orientation and do
// not become slivers when `moved` goes to p.
bool Simplifier::keeps_faces(uint32_t moved, uint32_t other, const Ring& ring,
                             const glm::dvec3& p) const {
  for (uint32_t c : ring.corners) {
    const uint32_t v1 = corner_vertex_[CornerTable::next(c)];
    const uint32_t v2 = corner_vertex_[CornerTable::prev(c)];
    if (v1 == other || v2 == other) continue;
    const glm::dvec3 &p0 = pos_[moved], &p1 = pos_[v1], &p2 = pos_[v2];
    const glm::dvec3 n_old = glm::cross(p1 - p0, p2 - p0);
    const glm::dvec3 n_new = glm::cross(p1 - p, p2 - p);
    const double l_old = glm::length(n_old), l_new = glm::length(n_new);
    if (!(glm::dot(n_old, n_new) > cos_max_turn_ * l_old * l_new)) return false;
    if (options_.min_triangle_quality > 0) {
      const double q_new = triangle_quality(p, p1, p2, n_new);
      if (q_new < options_.min_triangle_quality && q_new < triangle_quality(p0, p1, p2, n_old)) {
        return false;
      }
    }
  }
  return true;
}

// The link condition (with a virtual vertex joined to every boundary vertex) and the smallest
// components. Leaves the rings of a and b gathered.
bool Simplifier::link_allows(uint32_t a, uint32_t b) {
  ++epoch_;
  gather(a, mark_a_, ring_a_);
  gather(b, mark_b_, ring_b_);
  // The edge's opposite vertices.
  uint32_t opposite[2] = {kInvalidIndex, kInvalidIndex};
  uint32_t num_opposite = 0;
  for (uint32_t c : ring_a_.corners) {
    const uint32_t v1 = corner_vertex_[CornerTable::next(c)];
    const uint32_t v2 = corner_vertex_[CornerTable::prev(c)];
    if (v1 != b && v2 != b) continue;
    if (num_opposite == 2) return false;
    opposite[num_opposite++] = v1 == b ? v2 : v1;
  }
  if (num_opposite == 0) return false;
  // Common neighbours: exactly the opposite vertices (the virtual vertex is common when both
  // ends are on a boundary, which it must be exactly for a boundary edge).
  uint32_t common = 0;
  for (uint32_t w : ring_b_.neighbours) {
    if (w != a && mark_a_[w] == epoch_) ++common;
  }
  if (common != num_opposite) return false;
  const bool boundary_edge = num_opposite == 1;
  if (!boundary_edge && ring_a_.boundary && ring_b_.boundary) return false;
  auto faces_with = [&](const Ring& ring, uint32_t x, uint32_t y) {
    uint32_t n = 0;
    for (uint32_t c : ring.corners) {
      const uint32_t v1 = corner_vertex_[CornerTable::next(c)];
      const uint32_t v2 = corner_vertex_[CornerTable::prev(c)];
      if ((v1 == x || v2 == x) && (y == kInvalidIndex || v1 == y || v2 == y)) ++n;
    }
    return n;
  };
  if (boundary_edge) {
    // A lone triangle: its three edges on the boundary.
    if (faces_with(ring_a_, opposite[0], kInvalidIndex) == 1 &&
        faces_with(ring_b_, opposite[0], kInvalidIndex) == 1) {
      return false;
    }
  } else if (faces_with(ring_a_, opposite[0], opposite[1]) > 0 &&
             faces_with(ring_b_, opposite[0], opposite[1]) > 0) {
    return false;  // a tetrahedron
  }
  return true;
}

// Merges b into a at p (rings gathered by link_allows); returns the faces removed.
uint32_t Simplifier::collapse(uint32_t a, uint32_t b, const glm::dvec3& p) {
  uint32_t removed_faces = 0;
  for (uint32_t c : ring_a_.corners) {
    const uint32_t v1 = corner_vertex_[CornerTable::next(c)];
    const uint32_t v2 = corner_vertex_[CornerTable::prev(c)];
    if (v1 == b || v2 == b) {
      face_alive_[c / 3] = 0;
      ++removed_faces;
    }
  }
  alive_faces_ -= removed_faces;
  pos_[a] = p;
  quadrics_[a] += quadrics_[b];
  removed_[b] = 1;
  ++stamp_[a];
  // b's corners become a's: renamed, and b's list spliced in front of a's.
  uint32_t* link = &first_corner_[b];
  while (*link != kInvalidIndex) {
    const uint32_t c = *link;
    if (!face_alive_[c / 3]) {
      *link = next_corner_[c];
      continue;
    }
    corner_vertex_[c] = a;
    link = &next_corner_[c];
  }
  *link = first_corner_[a];
  first_corner_[a] = first_corner_[b];
  first_corner_[b] = kInvalidIndex;
  return removed_faces;
}

// After a collapse into a: a's edges, and every edge of a neighbour that had a collapse refused
// (its neighbourhood changed); each edge once.
void Simplifier::push_around(uint32_t a) {
  ++epoch_;
  gather(a, mark_a_, ring_a_);
  refused_[a] = 0;
  touched_.clear();
  const uint32_t touch_epoch = epoch_;
  for (uint32_t x : ring_a_.neighbours) {
    if (!refused_[x]) continue;
    refused_[x] = 0;
    ++stamp_[x];
    mark_touched_[x] = touch_epoch;
    touched_.push_back(x);
  }
  for (uint32_t x : ring_a_.neighbours) push(a, x);
  for (uint32_t x : touched_) {
    ++epoch_;
    gather(x, mark_b_, ring_x_);
    for (uint32_t y : ring_x_.neighbours) {
      if (y == a) continue;
      if (mark_touched_[y] == touch_epoch && y < x) continue;
      push(x, y);
    }
  }
}

std::vector<EdgeCollapse> Simplifier::run(size_t target_triangles) {
  std::vector<EdgeCollapse> collapses;
  const bool two_passes = options_.strict_normal_turn_deg < options_.max_normal_turn_deg;
  cos_max_turn_ = std::cos(
      (two_passes ? options_.strict_normal_turn_deg : options_.max_normal_turn_deg) * kPi / 180);
  for (int pass = 0; pass < (two_passes ? 2 : 1); ++pass) {
    if (pass == 1) {
      if (alive_faces_ <= target_triangles) break;
      cos_max_turn_ = std::cos(options_.max_normal_turn_deg * kPi / 180);
      push_all();
    }
    run_pass(target_triangles, collapses);
  }
  return collapses;
}

// Every edge of the current mesh, once (the heap is empty).
void Simplifier::push_all() {
  std::fill(refused_.begin(), refused_.end(), 0);
  for (uint32_t v = 0; v < removed_.size(); ++v) {
    if (removed_[v]) continue;
    ++epoch_;
    gather(v, mark_a_, ring_a_);
    for (uint32_t x : ring_a_.neighbours) {
      if (x > v) push(v, x);
    }
  }
}

void Simplifier::run_pass(size_t target_triangles, std::vector<EdgeCollapse>& collapses) {
  while (alive_faces_ > target_triangles && !heap_.empty()) {
    const HeapEntry e = heap_.top();
    heap_.pop();
    if (removed_[e.lo] || removed_[e.hi] || stamp_[e.lo] != e.lo_stamp ||
        stamp_[e.hi] != e.hi_stamp) {
      continue;  // an endpoint changed since: the edge was pushed again
    }
    // The cheapest position that keeps the mesh valid; when it costs more than the entry said
    // (a cheaper one folds a face), the edge goes back at its true cost.
    const Candidates options = candidates(e.lo, e.hi);
    const Candidate* chosen = nullptr;
    if (link_allows(e.lo, e.hi)) {
      for (uint32_t i = 0; i < options.size && chosen == nullptr; ++i) {
        if (faces_allow(e.lo, e.hi, options.items[i].position)) chosen = &options.items[i];
      }
    }
    if (chosen == nullptr) {
      refused_[e.lo] = refused_[e.hi] = 1;
      continue;
    }
    if (chosen->cost > e.cost) {
      heap_.push({chosen->cost, e.lo, e.hi, e.lo_stamp, e.hi_stamp});
      continue;
    }
    collapse(e.lo, e.hi, chosen->position);
    collapses.push_back({e.lo, e.hi, chosen->position + centre_,
                         static_cast<uint32_t>(alive_faces_), chosen->cost});
    push_around(e.lo);
  }
}

Status check_options(const SimplifyOptions& o) {
  auto bad = [](const char* what) { return Status(StatusCode::kInvalidArgument, what); };
  if (!(o.boundary_weight >= 0) || !std::isfinite(o.boundary_weight)) {
    return bad("boundary weight must be finite and not negative");
  }
  if (!(o.crease_weight >= 0) || !std::isfinite(o.crease_weight)) {
    return bad("crease weight must be finite and not negative");
  }
  if (!(o.crease_angle_deg >= 0 && o.crease_angle_deg <= 180)) {
    return bad("crease angle must be in 0..180 degrees");
  }
  if (!(o.max_normal_turn_deg > 0 && o.max_normal_turn_deg <= 180) ||
      !(o.strict_normal_turn_deg > 0 && o.strict_normal_turn_deg <= 180)) {
    return bad("normal turns must be in (0, 180] degrees");
  }
  if (!(o.min_triangle_quality >= 0 && o.min_triangle_quality <= 1)) {
    return bad("triangle quality must be in 0..1");
  }
  return Status::ok();
}

// The corner table of a manifold input; kInvalidMesh otherwise.
Result<CornerTable> check_mesh(const IndexedMesh& mesh) {
  if (mesh.triangles.empty()) return Status(StatusCode::kInvalidMesh, "the mesh has no faces");
  if (mesh.num_vertices() >= kInvalidIndex / 2 || mesh.num_triangles() >= kInvalidIndex / 4) {
    return Status(StatusCode::kInvalidMesh, "too many vertices or faces");
  }
  SWW_RETURN_IF_ERROR(check_finite_positions(mesh.positions));
  Result<CornerTable> table =
      CornerTable::build(mesh.triangles, static_cast<uint32_t>(mesh.num_vertices()));
  if (!table.is_ok()) return table.status();
  if (const std::vector<uint32_t> bad = table->non_manifold_vertices(); !bad.empty()) {
    return Status(StatusCode::kInvalidMesh, std::to_string(bad.size()) +
                                                " non-manifold vertices, e.g. vertex " +
                                                std::to_string(bad[0]));
  }
  return table;
}

}  // namespace

Result<SimplificationSequence> SimplificationSequence::build(const IndexedMesh& mesh,
                                                             const SimplifyOptions& options) {
  SWW_RETURN_IF_ERROR(check_options(options).with_context("simplify"));
  Result<CornerTable> table = check_mesh(mesh);
  if (!table.is_ok()) return table.status().with_context("simplify");
  SimplificationSequence sequence;
  sequence.input_ = mesh;
  Simplifier simplifier(mesh, *table, options);
  sequence.centre_ = simplifier.centre();
  sequence.quadrics_ = simplifier.quadrics();
  sequence.collapses_ = simplifier.run(options.target_triangles);
  return sequence;
}

size_t SimplificationSequence::triangles_after(size_t collapses) const {
  if (collapses == 0 || collapses_.empty()) return input_.num_triangles();
  return collapses_[std::min(collapses, collapses_.size()) - 1].triangles_after;
}

size_t SimplificationSequence::collapses_for(size_t triangles) const {
  if (input_.num_triangles() <= triangles) return 0;
  // The counts never grow: the first collapse that leaves at most `triangles`.
  const auto it =
      std::partition_point(collapses_.begin(), collapses_.end(),
                           [&](const EdgeCollapse& c) { return c.triangles_after > triangles; });
  return it == collapses_.end() ? collapses_.size()
                                : static_cast<size_t>(it - collapses_.begin()) + 1;
}

IndexedMesh SimplificationSequence::replay(size_t collapses,
                                           std::vector<uint32_t>* output_of_input) const {
  collapses = std::min(collapses, collapses_.size());
  const size_t nv = input_.num_vertices();
  std::vector<uint32_t> parent(nv);
  for (uint32_t v = 0; v < nv; ++v) parent[v] = v;
  std::vector<glm::dvec3> positions = input_.positions;
  for (size_t i = 0; i < collapses; ++i) {
    parent[collapses_[i].removed] = collapses_[i].kept;
    positions[collapses_[i].kept] = collapses_[i].position;
  }
  auto find = [&](uint32_t v) {
    while (parent[v] != v) {
      parent[v] = parent[parent[v]];
      v = parent[v];
    }
    return v;
  };
  // Surviving faces in input order, then the vertices they use, renumbered in input order.
  IndexedMesh out;
  out.triangles.reserve(triangles_after(collapses));
  std::vector<uint32_t> index(nv, kInvalidIndex);
  for (const Triangle& t : input_.triangles) {
    const Triangle m{find(t[0]), find(t[1]), find(t[2])};
    if (m[0] == m[1] || m[1] == m[2] || m[2] == m[0]) continue;
    out.triangles.push_back(m);
    for (uint32_t v : m) index[v] = 0;
  }
  for (uint32_t v = 0; v < nv; ++v) {
    if (index[v] == kInvalidIndex) continue;
    index[v] = static_cast<uint32_t>(out.positions.size());
    out.positions.push_back(positions[v]);
  }
  for (Triangle& t : out.triangles) {
    for (uint32_t& v : t) v = index[v];
  }
  if (output_of_input != nullptr) {
    output_of_input->resize(nv);
    for (uint32_t v = 0; v < nv; ++v) (*output_of_input)[v] = index[find(v)];
  }
  return out;
}

IndexedMesh SimplificationSequence::mesh_after(size_t collapses) const {
  return replay(collapses, nullptr);
}

Result<IndexedMesh> simplify_quadric(const IndexedMesh& mesh, const SimplifyOptions& options) {
  Result<SimplificationSequence> sequence = SimplificationSequence::build(mesh, options);
  if (!sequence.is_ok()) return sequence.status();
  return sequence->mesh_after(sequence->num_collapses());
}

}  // namespace sww
