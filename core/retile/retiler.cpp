// The SwingWrapper retiler (see retiler.h). Sections of the paper are cited where they apply.
#include "retile/retiler.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <limits>
#include <map>
#include <queue>
#include <set>
#include <tuple>
#include <unordered_map>
#include <utility>

#include "geometry/dihedral.h"
#include "mesh/corner_table.h"
#include "mesh/mesh_measures.h"
#include "mesh/topology.h"
#include "mesh/triangulate.h"
#include "retile/surface.h"

namespace sww {

using namespace retiling;

namespace {

// Tips go onto M's boundary where it is within this many heights of the gate (kDummyFans).
constexpr double kBoundaryReach = 1.3;
// Samples this close to M's boundary (times L) move onto it (kDummyFans).
constexpr double kBoundarySnap = 0.35;
// A triangle behind a gate whose tip is nearer the gate's line than this many heights is flat:
// "farther from its tip" then says little about which side is ahead.
constexpr double kFlatBehind = 0.3;
// Corner closing (RetileOptions::close_corners). A border vertex at the end of the gate whose
// corner one more triangle would close (its neighbour on the border as the tip) gets that
// triangle now when it would then have 6 triangles and the corner's angle is below
// kCloseForSix degrees, or more than 6 and below kCloseAboveSix; provided M does not bulge over
// the corner: the sample lies within kCloseFlatness·L of the closing triangle's plane.
constexpr double kCloseForSix = 100;
constexpr double kCloseAboveSix = 120;
constexpr double kCloseFlatness = 0.1;

constexpr double kSqrt3 = 1.7320508075688772935274463415059;

glm::dvec3 unit(const glm::dvec3& v) {
  const double n = std::sqrt(glm::dot(v, v));
  return n > 0 ? v / n : glm::dvec3(0.0);
}

double length(const glm::dvec3& v) {
  return std::sqrt(glm::dot(v, v));
}

// The decoder receives the first vertices of each component as 32-bit floats.
glm::dvec3 as_float(const glm::dvec3& p) {
  return {static_cast<double>(static_cast<float>(p.x)),
          static_cast<double>(static_cast<float>(p.y)),
          static_cast<double>(static_cast<float>(p.z))};
}

uint64_t edge_key(uint32_t a, uint32_t b) {
  return a < b ? (uint64_t{a} << 32) | b : (uint64_t{b} << 32) | a;
}

// A point where the sampling circle meets M.
struct Candidate {
  glm::dvec3 point{0.0};
  EH edge;  // the edge it lies on, or invalid when it is inside `face`
  FH face;
  bool on_boundary = false;  // where the walk left M through its boundary, short of the circle
};

// A node of a path before it is committed: a vertex of M, or a point on an edge.
struct PathNode {
  VH vertex;
  EH edge;
  double t = 0;  // from the edge's halfedge 0 start
};

// Why a try failed, for the report.
struct Rejection {
  std::string stage, reason;
  int32_t triangloid = -1;
};

// Splits the patch's interior edges longer than `target` at their midpoints, longest first
// (Rivara's longest-edge bisection), so that the patch's faces become as small as M's own.
// Edges on the hole's loop are shared with M and never split.
bool refine_patch(IndexedMesh* mesh, size_t first_face, double target, const CornerTable& table) {
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> face_of;  // directed edge -> patch face
  using Item = std::tuple<double, uint32_t, uint32_t>;
  std::priority_queue<Item> queue;
  auto edge_length = [&](uint32_t a, uint32_t b) {
    return length(mesh->positions[a] - mesh->positions[b]);
  };
  // A diagonal of the patch between two loop vertices that M already joins by an edge would
  // give that edge four faces: such diagonals are split first, whatever their length.
  std::set<std::pair<uint32_t, uint32_t>> edges_of_m;
  for (uint32_t c = 0; c < table.num_corners(); ++c) {
    const uint32_t a = table.vertex(CornerTable::next(c)), b = table.vertex(CornerTable::prev(c));
    edges_of_m.emplace(std::min(a, b), std::max(a, b));
  }
  const double forced = std::numeric_limits<double>::infinity();
  auto add_face = [&](size_t f) {
    const Triangle& t = mesh->triangles[f];
    for (size_t k = 0; k < 3; ++k) {
      const uint32_t a = t[k], b = t[(k + 1) % 3];
      face_of[{a, b}] = static_cast<uint32_t>(f);
      if (face_of.count({b, a}) == 0) continue;
      if (edges_of_m.count({std::min(a, b), std::max(a, b)}) != 0) {
        queue.emplace(forced, a, b);
      } else if (edge_length(a, b) > target) {
        queue.emplace(edge_length(a, b), a, b);
      }
    }
  };
  for (size_t f = first_face; f < mesh->triangles.size(); ++f) add_face(f);
  // The third vertex of face t, which must hold the directed edge a -> b.
  auto third = [&](const Triangle& t, uint32_t a, uint32_t b, uint32_t* c) {
    for (size_t k = 0; k < 3; ++k) {
      if (t[k] == a && t[(k + 1) % 3] == b) {
        *c = t[(k + 2) % 3];
        return true;
      }
    }
    return false;
  };
  const size_t max_faces = mesh->triangles.size() + 200000;
  while (!queue.empty()) {
    if (mesh->triangles.size() >= max_faces) return false;
    const auto [len, a, b] = queue.top();
    queue.pop();
    auto ab = face_of.find({a, b});
    auto ba = face_of.find({b, a});
    if (ab == face_of.end() || ba == face_of.end()) continue;  // split already
    const uint32_t f1 = ab->second, f2 = ba->second;
    uint32_t c = 0, d = 0;
    if (!third(mesh->triangles[f1], a, b, &c) || !third(mesh->triangles[f2], b, a, &d))
      return false;
    const auto m = static_cast<uint32_t>(mesh->positions.size());
    mesh->positions.push_back(0.5 * (mesh->positions[a] + mesh->positions[b]));
    face_of.erase(ab);
    face_of.erase(ba);
    // (a, b, c) -> (a, m, c) + (m, b, c); (b, a, d) -> (b, m, d) + (m, a, d).
    mesh->triangles[f1] = {a, m, c};
    mesh->triangles[f2] = {b, m, d};
    mesh->triangles.push_back({m, b, c});
    mesh->triangles.push_back({m, a, d});
    for (size_t f :
         {size_t{f1}, size_t{f2}, mesh->triangles.size() - 2, mesh->triangles.size() - 1})
      add_face(f);
  }
  // A valid patch uses each directed edge once and shares no interior edge with M.
  std::set<std::pair<uint32_t, uint32_t>> directed;
  for (size_t f = first_face; f < mesh->triangles.size(); ++f) {
    const Triangle& t = mesh->triangles[f];
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) return false;
    for (size_t k = 0; k < 3; ++k) {
      const uint32_t a = t[k], b = t[(k + 1) % 3];
      if (!directed.emplace(a, b).second) return false;
    }
  }
  for (const auto& [a, b] : directed) {
    if (directed.count({b, a}) != 0 && edges_of_m.count({std::min(a, b), std::max(a, b)}) != 0)
      return false;
  }
  return true;
}

// Bulges the patch's own vertices out along its normal, by half their distance to the loop, so
// that the patch meets M at a crease rather than folding back flat onto it (an open sheet such
// as a relief would otherwise be closed by a coplanar copy of itself).
void inflate_patch(IndexedMesh* closed, const std::vector<uint32_t>& loop, size_t first_face,
                   size_t first_vertex) {
  glm::dvec3 normal(0.0);
  for (size_t f = first_face; f < closed->triangles.size(); ++f) {
    const Triangle& t = closed->triangles[f];
    normal += glm::cross(closed->positions[t[1]] - closed->positions[t[0]],
                         closed->positions[t[2]] - closed->positions[t[0]]);
  }
  normal = unit(normal);
  for (size_t v = first_vertex; v < closed->positions.size(); ++v) {
    double nearest = std::numeric_limits<double>::infinity();
    for (uint32_t u : loop)
      nearest = std::min(nearest, length(closed->positions[v] - closed->positions[u]));
    closed->positions[v] += 0.5 * nearest * normal;
  }
}

// The fallback patch: a web of rings shrinking towards the loop's centroid, about one edge
// apart. Always valid (no diagonals), if less even than the refined triangulation.
void web_patch(IndexedMesh* closed, const std::vector<uint32_t>& loop, double edge) {
  const size_t n = loop.size();
  glm::dvec3 centroid(0.0);
  for (uint32_t v : loop) centroid += closed->positions[v];
  centroid /= static_cast<double>(n);
  double radius = 0;
  for (uint32_t v : loop) radius = std::max(radius, length(closed->positions[v] - centroid));
  const int rings =
      static_cast<int>(std::clamp(std::ceil(radius / std::max(edge, 1e-300)), 1.0, 64.0));
  std::vector<std::vector<uint32_t>> ring(static_cast<size_t>(rings));
  ring[0] = loop;
  for (int k = 1; k < rings; ++k) {
    const double t = static_cast<double>(k) / rings;
    for (uint32_t v : loop) {
      ring[static_cast<size_t>(k)].push_back(static_cast<uint32_t>(closed->positions.size()));
      closed->positions.push_back(closed->positions[v] + t * (centroid - closed->positions[v]));
    }
  }
  const auto apex = static_cast<uint32_t>(closed->positions.size());
  closed->positions.push_back(centroid);
  // `loop` runs like the patch's faces (against M's).
  for (size_t k = 0; k + 1 < ring.size(); ++k) {
    for (size_t i = 0; i < n; ++i) {
      const uint32_t u0 = ring[k][i], w0 = ring[k][(i + 1) % n];
      const uint32_t u1 = ring[k + 1][i], w1 = ring[k + 1][(i + 1) % n];
      closed->triangles.push_back({u0, w0, w1});
      closed->triangles.push_back({u0, w1, u1});
    }
  }
  const std::vector<uint32_t>& inner = ring.back();
  for (size_t i = 0; i < n; ++i) closed->triangles.push_back({inner[i], inner[(i + 1) % n], apex});
}

// Closes each boundary loop of M with a patch of virtual faces (they come after the input's),
// so that the retiler walks a closed surface; retiled triangles that stand mostly for virtual
// faces become M''s holes again (Edgebreaker's dummy-vertex extension for holes). The patch is
// the loop's ear-clipping triangulation, refined until its faces are as small as the loop's
// edges, so that the walks work on it as anywhere else on M.
IndexedMesh close_holes_with_fans(const IndexedMesh& mesh, const CornerTable& table,
                                  std::vector<uint32_t>* patch_of_face) {
  IndexedMesh closed = mesh;
  std::vector<uint32_t> out_corner(mesh.num_vertices(), kInvalidIndex);
  for (uint32_t c = 0; c < table.num_corners(); ++c) {
    if (table.is_boundary(c)) out_corner[table.vertex(CornerTable::next(c))] = c;
  }
  std::vector<uint8_t> done(table.num_corners(), 0);
  uint32_t patch_count = 0;
  for (uint32_t c = 0; c < table.num_corners(); ++c) {
    if (!table.is_boundary(c) || done[c]) continue;
    // The loop, in the direction of its faces' edges; the patch runs the other way.
    std::vector<uint32_t> loop;
    double perimeter = 0;
    for (uint32_t e = c; e != kInvalidIndex && !done[e];
         e = out_corner[table.vertex(CornerTable::prev(e))]) {
      done[e] = 1;
      loop.push_back(table.vertex(CornerTable::next(e)));
      perimeter +=
          length(mesh.positions[table.vertex(CornerTable::prev(e))] - mesh.positions[loop.back()]);
    }
    std::reverse(loop.begin(), loop.end());
    const size_t first = closed.triangles.size(), first_vertex = closed.positions.size();
    const double edge = perimeter / static_cast<double>(loop.size());
    const bool clipped = triangulate_polygon(closed.positions, loop, closed.triangles);
    if (!clipped || !refine_patch(&closed, first, 1.5 * edge, table)) {
      closed.triangles.resize(first);
      closed.positions.resize(first_vertex);
      web_patch(&closed, loop, edge);
    }
    inflate_patch(&closed, loop, first, first_vertex);
    patch_of_face->resize(closed.triangles.size() - mesh.num_triangles(), patch_count);
    ++patch_count;
  }
  return closed;
}

bool has_boundary(const CornerTable& table) {
  for (uint32_t c = 0; c < table.num_corners(); ++c) {
    if (table.is_boundary(c)) return true;
  }
  return false;
}

}  // namespace

std::string RetileFailure::message() const {
  std::string text =
      "retiling stopped at step " + std::to_string(step) + " (" + stage + "): " + reason;
  if (gate_a != kInvalidIndex) {
    text += "; gate (" + std::to_string(gate_a) + ", " + std::to_string(gate_b) + ")";
  }
  if (original_face != kInvalidIndex) text += "; near face " + std::to_string(original_face);
  char where[96];
  std::snprintf(where, sizeof(where), " at (%.6g, %.6g, %.6g)", point.x, point.y, point.z);
  text += where;
  if (triangloid >= 0) text += "; against triangloid " + std::to_string(triangloid);
  return text;
}

struct Retiler::Impl {
  Impl(const IndexedMesh& closed, size_t input_faces, size_t input_vertices,
       const RetileOptions& opts)
      : options(opts),
        surface(closed),
        quantizer(opts.angle_bits),
        boundary(true),
        real_faces(input_faces),
        real_vertices(input_vertices) {}

  RetileOptions options;
  Surface surface;
  AngleQuantizer quantizer;
  ActiveBoundary boundary;
  size_t real_faces;                    // faces of M; the others close its holes
  size_t real_vertices;                 // vertices of M; the others are the holes' centres
  std::vector<uint32_t> patch_of_face;  // per virtual face (index - real_faces): its hole
  // HoleMode::kDummyFans: M keeps its boundary; per input vertex its boundary loop (-1: none);
  // per loop its dummy vertex of M' once a gate has reached it.
  bool fans = false;
  std::vector<int32_t> loop_of_vertex;
  std::vector<uint32_t> dummy_of_loop;
  double target_length = 0;  // L as asked for
  double edge_length = 0;    // L as the decoder derives it (set by the first component)
  double height = 0;         // L·√3/2
  double snap_radius = 0;

  std::vector<glm::dvec3> positions;  // decoded positions of M' vertices
  std::vector<VH> samples;            // their samples on M
  std::vector<Clers> labels;
  std::vector<uint8_t> starts;
  std::unordered_map<uint64_t, std::vector<VH>> paths;  // from the lower vertex id to the higher
  ClersString clers;
  std::vector<uint32_t> angle_codes;
  std::vector<uint8_t> height_codes;  // per C vertex, aligned with angle_codes
  std::vector<int8_t> lateral_codes;
  std::vector<std::array<glm::dvec3, 3>> first_vertices;
  std::vector<uint32_t> incident;  // per vertex of M': its triangles so far (incident_faces())
  size_t incident_counted = 0;     // the triangles counted in `incident`

  std::vector<std::vector<uint32_t>> components;  // input faces of each component
  std::vector<VH> seeds;
  size_t next_component = 0;

  size_t steps = 0;
  bool finished = false;
  std::optional<RetileFailure> failure;
  RetileStats stats;
  std::chrono::steady_clock::duration busy{};

  // Scratch stamps for searches.
  std::vector<uint32_t> vertex_stamp, face_stamp, edge_stamp;
  uint32_t stamp = 0;
  std::vector<uint32_t> tentative_stamp;  // Dijkstra: tentative distances valid for a stamp
  std::vector<double> tentative;
  std::vector<std::pair<double, int>> heap_buffer;

  void init_components(const IndexedMesh& input);
  // The triangles of M' so far at vertex v.
  uint32_t incident_faces(uint32_t v);
  // Corner closing: whether the triangle across the gate with tip w, the border neighbour of
  // the gate's end v (the other end: `other`), should be tried before the paper's snap.
  bool closes_corner(uint32_t v, uint32_t other, uint32_t w, uint32_t behind,
                     const Candidate* sample);
  void init_loops(const CornerTable& table);
  // Holes (kDummyFans).
  int32_t loop_of(VH v) const;
  bool is_hole_gate(uint32_t a, uint32_t b) const;
  Status hole_face(const ActiveBoundary::Gate& gate, RetileStep* info);
  bool boundary_arc(VH a, VH b, std::vector<VH>* out) const;
  // The halfedge of the boundary edge of M leaving v (forward) or entering it, with M on its
  // left; invalid when there is none or it is already taken (its face marked, or a path).
  HH free_boundary_step(VH v, bool forward) const;
  // Applies a snap onto the border node `tip_node` and records its symbol's data.
  Status record_tip(uint32_t tip_node, bool left_glued, bool right_glued, Clers* label);
  std::vector<uint8_t> hole_faces() const;
  Status step(RetileStep* info);
  Status start_component(RetileStep* info);
  Status grow(RetileStep* info);
  Status fail(RetileFailure f);

  uint32_t next_stamp() {
    if (vertex_stamp.size() < surface.mesh().n_vertices())
      vertex_stamp.resize(surface.mesh().n_vertices() * 2, 0);
    if (face_stamp.size() < surface.mesh().n_faces())
      face_stamp.resize(surface.mesh().n_faces() * 2, 0);
    if (edge_stamp.size() < surface.mesh().n_edges())
      edge_stamp.resize(surface.mesh().n_edges() * 2, 0);
    return ++stamp;
  }

  // Paths.
  std::vector<VH> path_between(uint32_t from, uint32_t to) const;
  bool has_edge(uint32_t a, uint32_t b) const { return paths.count(edge_key(a, b)) != 0; }
  bool compute_path(VH a, VH b, std::vector<VH>* out, Rejection* why);
  bool plane_path(VH a, VH b, std::vector<PathNode>* nodes);
  void shorten(VH a, VH b, std::vector<PathNode>* nodes) const;
  bool graph_path(VH a, VH b, std::vector<PathNode>* nodes);
  bool commit_path(VH a, VH b, const std::vector<PathNode>& nodes, std::vector<VH>* out);
  // A vertex a path may pass through: no sample, on no triangloid or path, not on M's boundary.
  bool vertex_free(VH v) const {
    const SurfaceMesh& m = surface.mesh();
    if (surface.sample_of(v) >= 0 || m.is_boundary(v)) return false;
    for (HH h : m.voh_range(v)) {
      const FH f = m.face_handle(h);
      if ((f.is_valid() && surface.triangloid(f) >= 0) || surface.is_path(m.edge_handle(h)))
        return false;
    }
    return true;
  }
  void flag(const std::vector<VH>& path, int delta);

  // Sampling.
  std::vector<Candidate> circle_candidates(const glm::dvec3& mid, const glm::dvec3& axis,
                                           const std::vector<VH>& gate_path);
  std::vector<std::pair<double, uint32_t>> border_vertices_near(const Candidate& c, double radius,
                                                                uint32_t a, uint32_t b);
  bool candidate_in_triangloid(const Candidate& c, int32_t* which) const;
  // The nearest point of M's boundary within `radius` of c (along M), as a candidate.
  bool nearest_boundary_point(const Candidate& c, double radius, Candidate* out);
  // Walks M's boundary from v (forward: M on the left) over free boundary edges, for at most
  // `distance`: the first point where it crosses the plane (origin, normal), or else the point
  // at `distance`.
  bool along_boundary(VH v, bool forward, double distance, const glm::dvec3& origin,
                      const glm::dvec3& normal, Candidate* out) const;

  // Triangloids.
  bool mark_triangloid(const std::vector<VH>& loop, int32_t id, Rejection* why);
  Status try_triangle(uint32_t a, uint32_t b, uint32_t tip, uint32_t tip_node, bool tip_is_new,
                      Rejection* why, Clers* label);
};

void Retiler::Impl::init_components(const IndexedMesh& input) {
  // Faces connected through shared edges, in order of their lowest face.
  const SurfaceMesh& m = surface.mesh();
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
  // Distance along edges to M's boundary (kDummyFans: seeds keep away from it).
  std::vector<double> to_boundary;
  if (fans) {
    const SurfaceMesh& sm = surface.mesh();
    to_boundary.assign(sm.n_vertices(), std::numeric_limits<double>::infinity());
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
  }
  auto near_boundary = [&](VH v) {
    return !to_boundary.empty() && to_boundary[static_cast<size_t>(v.idx())] < 1.5 * target_length;
  };
  for (const std::vector<uint32_t>& faces : components) {
    // The seed: the user's vertex when it lies in this component, else the lowest vertex.
    VH best;
    for (uint32_t f : faces) {
      for (VH v : m.fv_range(FH(static_cast<int>(f)))) {
        if (options.seed_vertex != kInvalidIndex &&
            static_cast<uint32_t>(v.idx()) == options.seed_vertex) {
          best = v;
          break;
        }
        if (!best.is_valid() ||
            (v.idx() < best.idx() && !(options.seed_vertex != kInvalidIndex &&
                                       static_cast<uint32_t>(best.idx()) == options.seed_vertex))) {
          best = v;
        }
      }
    }
    // Start away from M's boundary: the patches meet M there at a fold.
    const SurfaceMesh& sm = surface.mesh();
    auto near_hole = [&](VH v) {
      for (FH g : sm.vf_range(v)) {
        if (surface.original_face(g) >= real_faces) return true;
      }
      if (fans) {
        // At least about L from M's boundary, so that the first triangle lies on M.
        for (VH w : sm.vv_range(v)) {
          if (sm.is_boundary(w)) return true;
        }
        return near_boundary(v);
      }
      return false;
    };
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
    seeds.push_back(best);
  }
  (void)input;
}

// Retiled triangles whose triangloids are mostly virtual (hole-closing) faces are M''s holes.
// Dropping them must leave every vertex manifold: where it would not, the vertex keeps them.
std::vector<uint8_t> Retiler::Impl::hole_faces() const {
  const size_t n = boundary.triangles().size();
  std::vector<uint8_t> holes(n, 0);
  if (fans) {
    for (size_t f = 0; f < n; ++f) {
      for (uint32_t v : boundary.triangles()[f]) holes[f] = holes[f] || boundary.is_dummy(v);
    }
    return holes;
  }
  if (real_faces == surface.mesh().n_faces() && real_vertices == surface.mesh().n_vertices()) {
    bool any_virtual = false;
    for (FH f : surface.mesh().faces())
      any_virtual = any_virtual || surface.original_face(f) >= real_faces;
    if (!any_virtual) return holes;
  }
  std::vector<double> real(n, 0.0), all(n, 0.0);
  for (FH f : surface.mesh().faces()) {
    const int32_t id = surface.triangloid(f);
    if (id < 0) continue;
    const double a = surface.face_area(f);
    all[static_cast<size_t>(id)] += a;
    if (surface.original_face(f) < real_faces) real[static_cast<size_t>(id)] += a;
  }
  // Each triangle's dominant hole (by virtual area).
  const size_t num_patches =
      patch_of_face.empty() ? 0 : *std::max_element(patch_of_face.begin(), patch_of_face.end()) + 1;
  std::vector<std::map<uint32_t, double>> patch_area(n);
  for (FH f : surface.mesh().faces()) {
    const int32_t id = surface.triangloid(f);
    const uint32_t original = surface.original_face(f);
    if (id < 0 || original < real_faces) continue;
    patch_area[static_cast<size_t>(id)][patch_of_face[original - real_faces]] +=
        surface.face_area(f);
  }
  std::vector<int64_t> patch(n, -1);
  for (size_t f = 0; f < n; ++f) {
    double best = 0;
    for (const auto& [p, a] : patch_area[f]) {
      if (a > best) {
        best = a;
        patch[f] = p;
      }
    }
  }
  for (size_t f = 0; f < n; ++f) holes[f] = real[f] < 0.5 * all[f] ? 1 : 0;
  const std::vector<Triangle>& tris = boundary.triangles();
  // One hole of M' per hole of M: of each hole's dropped faces keep only the largest
  // edge-connected group, and drop at least the most virtual triangle of every hole.
  {
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> face_of_edge;
    for (size_t f = 0; f < n; ++f) {
      for (size_t k = 0; k < 3; ++k)
        face_of_edge[{tris[f][k], tris[f][(k + 1) % 3]}] = static_cast<uint32_t>(f);
    }
    std::vector<int64_t> group(n, -1);
    std::vector<size_t> group_size;
    std::vector<int64_t> group_patch;
    for (size_t f = 0; f < n; ++f) {
      if (!holes[f] || group[f] >= 0) continue;
      const auto g = static_cast<int64_t>(group_size.size());
      group_size.push_back(0);
      group_patch.push_back(patch[f]);
      std::vector<size_t> stack{f};
      group[f] = g;
      while (!stack.empty()) {
        const size_t x = stack.back();
        stack.pop_back();
        ++group_size[static_cast<size_t>(g)];
        for (size_t k = 0; k < 3; ++k) {
          auto it = face_of_edge.find({tris[x][(k + 1) % 3], tris[x][k]});
          if (it == face_of_edge.end()) continue;
          const size_t y = it->second;
          if (holes[y] && group[y] < 0 && patch[y] == patch[f]) {
            group[y] = g;
            stack.push_back(y);
          }
        }
      }
    }
    std::vector<int64_t> largest(num_patches, -1);
    for (size_t g = 0; g < group_size.size(); ++g) {
      const int64_t p = group_patch[g];
      if (p < 0) continue;
      int64_t& best = largest[static_cast<size_t>(p)];
      if (best < 0 || group_size[g] > group_size[static_cast<size_t>(best)])
        best = static_cast<int64_t>(g);
    }
    for (size_t f = 0; f < n; ++f) {
      if (holes[f] && (patch[f] < 0 || group[f] != largest[static_cast<size_t>(patch[f])]))
        holes[f] = 0;
    }
    for (size_t p = 0; p < num_patches; ++p) {
      if (largest[p] >= 0) continue;
      size_t best = n;
      double best_share = 0;
      for (size_t f = 0; f < n; ++f) {
        const auto it = patch_area[f].find(static_cast<uint32_t>(p));
        if (it != patch_area[f].end() && all[f] > 0 && it->second / all[f] > best_share) {
          best_share = it->second / all[f];
          best = f;
        }
      }
      if (best < n) holes[best] = 1;
    }
  }
  for (int round = 0; round < 8; ++round) {
    std::vector<Triangle> kept;
    std::vector<uint32_t> kept_index;
    for (size_t f = 0; f < n; ++f) {
      if (!holes[f]) {
        kept.push_back(tris[f]);
        kept_index.push_back(static_cast<uint32_t>(f));
      }
    }
    Result<CornerTable> table = CornerTable::build(kept, static_cast<uint32_t>(positions.size()));
    if (!table.is_ok()) break;
    const std::vector<uint32_t> bad = table->non_manifold_vertices();
    if (bad.empty()) break;
    std::vector<uint8_t> is_bad(positions.size(), 0);
    for (uint32_t v : bad) is_bad[v] = 1;
    for (size_t f = 0; f < n; ++f) {
      if (holes[f] && (is_bad[tris[f][0]] || is_bad[tris[f][1]] || is_bad[tris[f][2]]))
        holes[f] = 0;
    }
  }
  return holes;
}

Status Retiler::Impl::fail(RetileFailure f) {
  f.step = steps;
  failure = f;
  return Status(StatusCode::kRetileFailure, f.message());
}

// ---------------------------------------------------------------------------------------------
// Paths (section 3.2).

std::vector<VH> Retiler::Impl::path_between(uint32_t from, uint32_t to) const {
  std::vector<VH> path = paths.at(edge_key(from, to));
  if (from > to) std::reverse(path.begin(), path.end());
  return path;
}

void Retiler::Impl::flag(const std::vector<VH>& path, int delta) {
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

// Walks the plane through a and b parallel to n_a + n_b from a to b over unmarked faces.
bool Retiler::Impl::plane_path(VH a, VH b, std::vector<PathNode>* crossings) {
  const SurfaceMesh& m = surface.mesh();
  const glm::dvec3 pa = surface.point(a), pb = surface.point(b);
  const glm::dvec3 dir = pb - pa;
  const glm::dvec3 n = surface.vertex_normal(a) + surface.vertex_normal(b);
  const glm::dvec3 plane_normal = unit(glm::cross(dir, n));
  if (glm::dot(plane_normal, plane_normal) == 0) return false;
  if (m.find_halfedge(a, b).is_valid()) {  // neighbours: the edge is the path
    crossings->clear();
    return true;
  }
  auto signed_distance = [&](VH v) { return glm::dot(surface.point(v) - pa, plane_normal); };
  // Leave a through the face of its fan that the plane crosses heading most towards b.
  double best_score = 0;
  CurvePoint start;
  for (HH h : m.voh_range(a)) {
    const FH f = m.face_handle(h);
    if (!f.is_valid() || surface.triangloid(f) >= 0) continue;
    const HH opposite_edge = m.next_halfedge_handle(h);
    const VH u = m.from_vertex_handle(opposite_edge), w = m.to_vertex_handle(opposite_edge);
    const double du = signed_distance(u), dw = signed_distance(w);
    if ((du >= 0) == (dw >= 0)) continue;
    const double s = std::clamp(du / (du - dw), 0.0, 1.0);
    const glm::dvec3 x = surface.point(u) + s * (surface.point(w) - surface.point(u));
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
  if (!start.edge.is_valid() || surface.is_path(start.edge)) return false;
  crossings->clear();
  crossings->push_back({VH(), start.edge, start.t});
  const double max_length = 3 * length(dir) + 2 * edge_length;
  double walked = length(start.point - pa);
  bool reached = false;
  auto contains = [&](FH f, VH v) {
    for (VH x : m.fv_range(f)) {
      if (x == v) return true;
    }
    return false;
  };
  surface.walk_plane(pa, plane_normal, start, 20000,
                     [&](const CurvePoint& entry, const CurvePoint& exit) {
                       if (surface.triangloid(entry.face) >= 0 || contains(entry.face, a))
                         return false;
                       if (contains(entry.face, b)) {
                         reached = true;
                         return false;
                       }
                       if (surface.is_path(exit.edge)) return false;
                       walked += length(exit.point - entry.point);
                       if (walked > max_length) return false;
                       crossings->push_back({VH(), exit.edge, exit.t});
                       return true;
                     });
  return reached;
}

// Slides each crossing along its edge to shorten the path (the paper's local snaps); vertex
// nodes stay where they are.
void Retiler::Impl::shorten(VH a, VH b, std::vector<PathNode>* nodes) const {
  const SurfaceMesh& m = surface.mesh();
  const size_t n = nodes->size();
  std::vector<glm::dvec3> p0(n), p1(n), point(n);
  for (size_t i = 0; i < n; ++i) {
    const PathNode& node = (*nodes)[i];
    if (node.vertex.is_valid()) {
      point[i] = p0[i] = p1[i] = surface.point(node.vertex);
      continue;
    }
    const HH h = m.halfedge_handle(node.edge, 0);
    p0[i] = surface.point(m.from_vertex_handle(h));
    p1[i] = surface.point(m.to_vertex_handle(h));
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
  const glm::dvec3 pa = surface.point(a), pb = surface.point(b);
  for (int pass = 0; pass < options.path_iterations; ++pass) {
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

// The fallback: a shortest path through the unmarked part of M over a graph of the vertices and
// Steiner points on the edges of its faces (moves stay inside one face), so that it can leave a
// vertex through a wedge of a single face and approximates geodesics far better than mesh
// edges. Each edge carries points about L/4 apart (at least its midpoint), so that the graph
// stays fine where M's faces are much larger than the new triangles (CAD models, or retiling
// finer than the input).
bool Retiler::Impl::graph_path(VH a, VH b, std::vector<PathNode>* out) {
  const SurfaceMesh& m = surface.mesh();
  const uint32_t s = next_stamp();
  constexpr int64_t kPointsPerEdge = 32;  // id = nv + edge * 32 + point
  const int64_t nv = static_cast<int64_t>(m.n_vertices());
  const double spacing = 0.25 * edge_length;
  std::unordered_map<int64_t, std::pair<double, int64_t>> best;  // node -> (distance, parent)
  using Item = std::pair<double, int64_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  const double limit = 4 * length(surface.point(b) - surface.point(a)) + 2 * edge_length;
  auto points_on = [&](EH e) {
    const HH h = m.halfedge_handle(e, 0);
    const double len =
        length(surface.point(m.to_vertex_handle(h)) - surface.point(m.from_vertex_handle(h)));
    const double k = spacing > 0 ? std::ceil(len / spacing) - 1 : 1;
    return static_cast<int64_t>(std::clamp(k, 1.0, static_cast<double>(kPointsPerEdge - 1)));
  };
  auto edge_t = [&](int64_t id, EH e) {
    const int64_t j = (id - nv) % kPointsPerEdge;
    return static_cast<double>(j + 1) / static_cast<double>(points_on(e) + 1);
  };
  auto node_edge = [&](int64_t id) { return EH(static_cast<int>((id - nv) / kPointsPerEdge)); };
  auto node_point = [&](int64_t id) {
    if (id < nv) return surface.point(VH(static_cast<int>(id)));
    const EH e = node_edge(id);
    const HH h = m.halfedge_handle(e, 0);
    const glm::dvec3 p0 = surface.point(m.from_vertex_handle(h));
    return p0 + edge_t(id, e) * (surface.point(m.to_vertex_handle(h)) - p0);
  };
  auto vertex_ok = [&](VH v) { return v == b || vertex_free(v); };
  auto edge_ok = [&](EH e) {
    if (surface.is_path(e) || m.is_boundary(e)) return false;
    const FH f = m.face_handle(m.halfedge_handle(e, 0));
    return surface.triangloid(f) < 0;
  };
  auto relax = [&](int64_t from, const glm::dvec3& from_point, double d, int64_t to) {
    const double nd = d + length(node_point(to) - from_point);
    auto it = best.find(to);
    if (it == best.end() || nd < it->second.first) {
      best[to] = {nd, from};
      queue.emplace(nd, to);
    }
  };
  // Every node reachable inside one unmarked face.
  auto face_moves = [&](FH f, int64_t from, double d) {
    if (!f.is_valid() || surface.triangloid(f) >= 0) return;
    const glm::dvec3 from_point = node_point(from);
    for (HH h : m.fh_range(f)) {
      const VH v = m.to_vertex_handle(h);
      if (v.idx() != from && vertex_ok(v)) relax(from, from_point, d, v.idx());
      const EH e = m.edge_handle(h);
      if (!edge_ok(e)) continue;
      const int64_t first = nv + static_cast<int64_t>(e.idx()) * kPointsPerEdge;
      for (int64_t j = 0, k = points_on(e); j < k; ++j) {
        if (first + j != from) relax(from, from_point, d, first + j);
      }
    }
  };
  best[a.idx()] = {0.0, -1};
  queue.emplace(0.0, a.idx());
  bool reached = false;
  std::unordered_map<int64_t, uint32_t> expanded_points;
  while (!queue.empty()) {
    const auto [d, id] = queue.top();
    queue.pop();
    if (best[id].first < d) continue;
    if (id == b.idx()) {
      reached = true;
      break;
    }
    if (d > limit) break;
    if (id < nv) {
      const auto v = static_cast<size_t>(id);
      if (vertex_stamp[v] == s) continue;
      vertex_stamp[v] = s;
      for (FH f : m.vf_range(VH(static_cast<int>(id)))) face_moves(f, id, d);
    } else {
      if (!expanded_points.emplace(id, 1).second) continue;
      const EH e = node_edge(id);
      for (int k = 0; k < 2; ++k)
        face_moves(m.face_handle(m.halfedge_handle(e, static_cast<unsigned>(k))), id, d);
    }
  }
  if (!reached) return false;
  out->clear();
  for (int64_t id = best[b.idx()].second; id != a.idx(); id = best[id].second) {
    PathNode node;
    if (id < nv) {
      node.vertex = VH(static_cast<int>(id));
    } else {
      node.edge = node_edge(id);
      node.t = edge_t(id, node.edge);
    }
    out->push_back(node);
  }
  std::reverse(out->begin(), out->end());
  return true;
}

// Splits the crossed edges in order; every path becomes a chain of mesh edges. False when the
// result does not join up or visits a vertex twice (it would pinch the triangloid).
bool Retiler::Impl::commit_path(VH a, VH b, const std::vector<PathNode>& nodes,
                                std::vector<VH>* out) {
  SurfaceMesh& m = surface.mesh();
  out->assign(1, a);
  for (const PathNode& node : nodes) {
    const VH v = node.vertex.is_valid() ? node.vertex : surface.split_edge_at(node.edge, node.t);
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

bool Retiler::Impl::compute_path(VH a, VH b, std::vector<VH>* out, Rejection* why) {
  if (fans && boundary_arc(a, b, out)) {
    ++stats.plane_paths;
    return true;
  }
  std::vector<PathNode> nodes;
  if (plane_path(a, b, &nodes)) {
    shorten(a, b, &nodes);
    if (commit_path(a, b, nodes, out)) {
      ++stats.plane_paths;
      return true;
    }
  }
  if (graph_path(a, b, &nodes)) {
    shorten(a, b, &nodes);
    if (commit_path(a, b, nodes, out)) {
      ++stats.fallback_paths;
      return true;
    }
  }
  why->stage = "path";
  why->reason = "no path between the two vertices through the unmarked part of M";
  return false;
}

// ---------------------------------------------------------------------------------------------
// Sampling (section 3.1).

std::vector<Candidate> Retiler::Impl::circle_candidates(const glm::dvec3& mid,
                                                        const glm::dvec3& axis,
                                                        const std::vector<VH>& gate_path) {
  const SurfaceMesh& m = surface.mesh();
  std::vector<Candidate> result;
  // Where the gate's path crosses the bisecting plane.
  auto side = [&](VH v) { return glm::dot(surface.point(v) - mid, axis) >= 0; };
  HH crossing;
  for (size_t i = 0; i + 1 < gate_path.size(); ++i) {
    if (side(gate_path[i]) != side(gate_path[i + 1])) {
      crossing = m.find_halfedge(gate_path[i], gate_path[i + 1]);
      break;
    }
  }
  if (!crossing.is_valid()) return result;
  const VH u = m.from_vertex_handle(crossing), w = m.to_vertex_handle(crossing);
  const double du = glm::dot(surface.point(u) - mid, axis),
               dw = glm::dot(surface.point(w) - mid, axis);
  const double s = std::clamp(du / (du - dw), 0.0, 1.0);
  const glm::dvec3 p0 = surface.point(u) + s * (surface.point(w) - surface.point(u));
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
    surface.walk_plane(
        mid, axis, start, 50000, [&](const CurvePoint& entry, const CurvePoint& exit) {
          const glm::dvec3 d = exit.point - entry.point;
          const double r_exit = length(exit.point - mid);
          walked += length(d);
          if (!found && r_exit >= height) {
            // Solve |entry + s d - mid| = height for s in (0, 1].
            const glm::dvec3 q = entry.point - mid;
            const double qa = glm::dot(d, d), qb = 2 * glm::dot(d, q),
                         qc = glm::dot(q, q) - height * height;
            const double disc = std::max(0.0, qb * qb - 4 * qa * qc);
            const double s_hit =
                qa > 0 ? std::clamp((-qb + std::sqrt(disc)) / (2 * qa), 0.0, 1.0) : 1.0;
            c.point = entry.point + s_hit * d;
            c.face = entry.face;
            c.edge = s_hit >= 1.0 - 1e-9 ? exit.edge : EH();
            found = true;
            if (!fans) return false;
          }
          // With dummy-vertex holes, a walk that leaves M through its boundary before the
          // circle, or a little after it, puts the tip on the boundary (at a coded height), so
          // that no strip too thin for a triangle is left along the boundary.
          const double beyond = kBoundaryReach * height;
          if (!exit.face.is_valid()) {
            if (fans && r_exit > 1e-3 * height && r_exit < beyond) {
              c.point = exit.point;
              c.face = entry.face;
              c.edge = exit.edge;
              c.on_boundary = true;
              found = true;
            }
            return false;
          }
          if (found && r_exit >= beyond) return false;
          return walked < 8 * height;
        });
    if (found) result.push_back(c);
  }
  return result;
}

bool Retiler::Impl::candidate_in_triangloid(const Candidate& c, int32_t* which) const {
  const SurfaceMesh& m = surface.mesh();
  if (c.edge.is_valid()) {
    for (int k = 0; k < 2; ++k) {
      const FH f = m.face_handle(m.halfedge_handle(c.edge, static_cast<unsigned>(k)));
      if (f.is_valid() && surface.triangloid(f) >= 0) {
        *which = surface.triangloid(f);
        return true;
      }
    }
    return false;
  }
  *which = surface.triangloid(c.face);
  return *which >= 0;
}

bool Retiler::Impl::along_boundary(VH v, bool forward, double distance, const glm::dvec3& origin,
                                   const glm::dvec3& normal, Candidate* out) const {
  const SurfaceMesh& m = surface.mesh();
  if (!m.is_boundary(v)) return false;
  auto side = [&](const glm::dvec3& p) { return glm::dot(p - origin, normal); };
  double walked = 0;
  bool have_fallback = false;
  Candidate fallback;
  for (size_t guard = 0; guard < m.n_vertices() && walked < 2 * distance; ++guard) {
    const HH step = free_boundary_step(v, forward);
    if (!step.is_valid()) break;
    const FH face = m.face_handle(step);
    const VH w = forward ? m.to_vertex_handle(step) : m.from_vertex_handle(step);
    const glm::dvec3 pv = surface.point(v), pw = surface.point(w);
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
      if (length(crossing.point - origin) >= 0.5 * height) {
        *out = crossing;
        return true;
      }
    }
    if (!have_fallback && walked + len >= distance) {
      at(len > 0 ? (distance - walked) / len : 0.0, &fallback);
      have_fallback = true;
    }
    walked += len;
    if (surface.sample_of(w) >= 0) break;
    v = w;
  }
  if (have_fallback) *out = fallback;
  return have_fallback;
}

bool Retiler::Impl::nearest_boundary_point(const Candidate& c, double radius, Candidate* out) {
  const SurfaceMesh& m = surface.mesh();
  const uint32_t s = next_stamp();
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  auto seed = [&](VH v) { queue.emplace(length(surface.point(v) - c.point), v.idx()); };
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
    if (vertex_stamp[static_cast<size_t>(vi)] == s) continue;
    vertex_stamp[static_cast<size_t>(vi)] = s;
    const glm::dvec3 pv = surface.point(v);
    for (HH h : m.voh_range(v)) {
      const VH w = m.to_vertex_handle(h);
      if (vertex_stamp[static_cast<size_t>(w.idx())] != s)
        queue.emplace(d + length(surface.point(w) - pv), w.idx());
      // A boundary edge at v: its point nearest to c.
      const HH inner = m.is_boundary(h) ? m.opposite_halfedge_handle(h) : HH();
      if (!inner.is_valid()) continue;
      const FH face = m.face_handle(inner);
      if (surface.triangloid(face) >= 0 || surface.is_path(m.edge_handle(h))) continue;
      const glm::dvec3 pw = surface.point(w), e = pw - pv;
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

// Border vertices of M' whose samples lie within `radius` of c on M, nearest first (the paper's
// spiral search by adjacency, as Dijkstra over mesh edges).
std::vector<std::pair<double, uint32_t>> Retiler::Impl::border_vertices_near(const Candidate& c,
                                                                             double radius,
                                                                             uint32_t a,
                                                                             uint32_t b) {
  const SurfaceMesh& m = surface.mesh();
  const uint32_t s = next_stamp();  // vertex_stamp: settled; edge_stamp is not used here
  if (tentative_stamp.size() < vertex_stamp.size()) {
    tentative_stamp.resize(vertex_stamp.size(), 0);
    tentative.resize(vertex_stamp.size(), 0.0);
  }
  // A binary heap on a reused buffer; a vertex is pushed again only when its distance drops.
  std::vector<std::pair<double, int>>& heap = heap_buffer;
  heap.clear();
  auto greater = std::greater<std::pair<double, int>>();
  auto push = [&](double d, int vi) {
    if (d > radius) return;
    const auto i = static_cast<size_t>(vi);
    if (tentative_stamp[i] == s && tentative[i] <= d) return;
    tentative_stamp[i] = s;
    tentative[i] = d;
    heap.emplace_back(d, vi);
    std::push_heap(heap.begin(), heap.end(), greater);
  };
  if (c.edge.is_valid()) {
    for (int k = 0; k < 2; ++k) {
      const VH v = m.to_vertex_handle(m.halfedge_handle(c.edge, static_cast<unsigned>(k)));
      push(length(surface.point(v) - c.point), v.idx());
    }
  } else {
    for (VH v : m.fv_range(c.face)) push(length(surface.point(v) - c.point), v.idx());
  }
  std::vector<std::pair<double, uint32_t>> found;
  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end(), greater);
    const auto [d, vi] = heap.back();
    heap.pop_back();
    if (vertex_stamp[static_cast<size_t>(vi)] == s) continue;
    vertex_stamp[static_cast<size_t>(vi)] = s;
    const VH v(vi);
    const int32_t r = surface.sample_of(v);
    if (r >= 0 && static_cast<uint32_t>(r) != a && static_cast<uint32_t>(r) != b &&
        boundary.vertex_on_boundary(static_cast<uint32_t>(r))) {
      found.emplace_back(d, static_cast<uint32_t>(r));
    }
    const glm::dvec3 pv = surface.point(v);
    for (HH h : m.voh_range(v)) {
      const VH w = m.to_vertex_handle(h);
      if (vertex_stamp[static_cast<size_t>(w.idx())] == s) continue;
      push(d + length(surface.point(w) - pv), w.idx());
    }
  }
  return found;
}

// ---------------------------------------------------------------------------------------------
// Triangloids (section 3.3).

bool Retiler::Impl::mark_triangloid(const std::vector<VH>& loop, int32_t id, Rejection* why) {
  const SurfaceMesh& m = surface.mesh();
  why->stage = "triangloid";
  const uint32_t s = next_stamp();
  std::vector<HH> border;
  border.reserve(loop.size());
  std::vector<FH> region;
  // Adds face f to the region unless it lies beyond M's boundary or in another triangloid.
  auto admit = [&](FH f, const char* marked_reason) {
    if (!f.is_valid()) {
      why->reason = "it reaches the boundary of M";
      return false;
    }
    if (surface.triangloid(f) >= 0) {
      why->reason = marked_reason;
      why->triangloid = surface.triangloid(f);
      return false;
    }
    if (face_stamp[static_cast<size_t>(f.idx())] != s) {
      face_stamp[static_cast<size_t>(f.idx())] = s;
      region.push_back(f);
    }
    return true;
  };
  for (size_t i = 0; i < loop.size(); ++i) {
    const HH h = m.find_halfedge(loop[i], loop[(i + 1) % loop.size()]);
    if (!h.is_valid()) {
      why->reason = "its bounding paths do not join";
      return false;
    }
    border.push_back(h);
    if (!admit(m.face_handle(h), "it overlaps another triangloid")) return false;
  }
  // Flood inwards without crossing any path.
  const double area_limit = 8 * edge_length * edge_length;
  double area = 0;
  for (size_t i = 0; i < region.size(); ++i) {
    const FH f = region[i];
    area += surface.face_area(f);
    if (area > area_limit) {
      why->reason = "its region is far larger than the triangle (it wraps around the surface)";
      return false;
    }
    for (HH h : m.fh_range(f)) {
      if (surface.is_path(m.edge_handle(h))) continue;
      if (!admit(m.opposite_face_handle(h), "it touches another triangloid")) return false;
    }
  }
  // Reaching its own boundary from outside: the region holds the end of a handle (figure 5).
  for (HH h : border) {
    const FH g = m.opposite_face_handle(h);
    if (g.is_valid() && face_stamp[static_cast<size_t>(g.idx())] == s) {
      why->reason = "it holds the end of a handle (the marking reaches its own boundary again)";
      return false;
    }
  }
  // A disk has Euler characteristic 1.
  int64_t vertices = 0, edges = 0;
  for (FH f : region) {
    for (HH h : m.fh_range(f)) {
      const EH e = m.edge_handle(h);
      if (edge_stamp[static_cast<size_t>(e.idx())] != s) {
        edge_stamp[static_cast<size_t>(e.idx())] = s;
        ++edges;
      }
      const VH v = m.to_vertex_handle(h);
      if (vertex_stamp[static_cast<size_t>(v.idx())] != s) {
        vertex_stamp[static_cast<size_t>(v.idx())] = s;
        ++vertices;
      }
    }
  }
  const int64_t chi = vertices - edges + static_cast<int64_t>(region.size());
  if (chi != 1) {
    why->reason = "it is not simply connected (Euler characteristic " + std::to_string(chi) + ")";
    return false;
  }
  for (FH f : region) surface.set_triangloid(f, id);
  return true;
}

// Builds the triangle (b, a, tip) across the gate: its missing paths and its triangloid.
Status Retiler::Impl::try_triangle(uint32_t a, uint32_t b, uint32_t tip, uint32_t tip_node,
                                   bool tip_is_new, Rejection* why, Clers* label) {
  const bool left_glued = !tip_is_new && tip_node == boundary.left_tip_node();
  const bool right_glued = !tip_is_new && tip_node == boundary.right_tip_node();
  if (!tip_is_new && tip == boundary.gate().behind) {
    // The triangle behind the gate, turned over: a component of two faces.
    why->stage = "snap";
    why->reason = "the snap would repeat the triangle behind the gate (L is too large)";
    return Status(StatusCode::kRetileFailure, why->reason);
  }
  if ((!left_glued && has_edge(a, tip)) || (!right_glued && has_edge(tip, b))) {
    why->stage = "snap";
    why->reason = "the snap would repeat an edge of M' (non-manifold)";
    return Status(StatusCode::kRetileFailure, why->reason);
  }
  std::vector<VH> left, right;
  std::vector<std::vector<VH>*> added;
  if (left_glued) {
    left = path_between(a, tip);
  } else {
    if (!compute_path(samples[a], samples[tip], &left, why))
      return Status(StatusCode::kRetileFailure, why->reason);
    flag(left, +1);
    added.push_back(&left);
  }
  if (right_glued) {
    right = path_between(tip, b);
  } else {
    if (!compute_path(samples[tip], samples[b], &right, why)) {
      for (auto* p : added) flag(*p, -1);
      return Status(StatusCode::kRetileFailure, why->reason);
    }
    flag(right, +1);
    added.push_back(&right);
  }
  // The loop b -> a -> tip -> b, counter-clockwise around the triangloid.
  std::vector<VH> loop = path_between(b, a);
  loop.pop_back();
  loop.insert(loop.end(), left.begin(), left.end() - 1);
  loop.insert(loop.end(), right.begin(), right.end() - 1);
  const auto id = static_cast<int32_t>(boundary.triangles().size());
  if (!mark_triangloid(loop, id, why)) {
    for (auto* p : added) flag(*p, -1);
    return Status(StatusCode::kRetileFailure, why->reason);
  }
  if (!left_glued)
    paths[edge_key(a, tip)] = a < tip ? left : std::vector<VH>(left.rbegin(), left.rend());
  if (!right_glued)
    paths[edge_key(tip, b)] = tip < b ? right : std::vector<VH>(right.rbegin(), right.rend());
  // Record the step in the clers stream and the active boundary.
  if (tip_is_new) {
    boundary.apply_c(tip);
    *label = Clers::kC;
    clers.symbols.push_back(*label);
    return Status::ok();
  }
  return record_tip(tip_node, left_glued, right_glued, label);
}

Status Retiler::Impl::record_tip(uint32_t tip_node, bool left_glued, bool right_glued,
                                 Clers* label) {
  Result<ActiveBoundary::Location> where = boundary.locate(tip_node);
  const bool merge = where.is_ok() && !where->on_current_loop && !left_glued && !right_glued;
  MergeInfo info;
  if (merge) {
    info.depth = where->depth;
    info.offset = where->offset;
    info.length = boundary.loop_length_from(boundary.stacked_gate_node(where->depth));
  }
  Result<uint32_t> applied = boundary.apply_tip_node(tip_node, label);
  if (!applied.is_ok()) return Status(StatusCode::kInternal, applied.status().message());
  if (*label == Clers::kS) clers.s_offsets.push_back(where->offset);
  if (*label == Clers::kM) clers.merges.push_back(info);
  clers.symbols.push_back(*label);
  return Status::ok();
}

// ---------------------------------------------------------------------------------------------
// Holes as dummy-vertex fans (HoleMode::kDummyFans).

void Retiler::Impl::init_loops(const CornerTable& table) {
  const TopologyInfo topology = compute_topology(table);
  loop_of_vertex.assign(real_vertices, -1);
  for (size_t loop = 0; loop < topology.boundary_loops.size(); ++loop) {
    for (uint32_t v : topology.boundary_loops[loop]) loop_of_vertex[v] = static_cast<int32_t>(loop);
  }
  dummy_of_loop.assign(topology.boundary_loops.size(), kInvalidIndex);
}

// The boundary loop of M through v: an input vertex knows it; a vertex made by splitting a
// boundary edge finds the next input vertex along the boundary.
int32_t Retiler::Impl::loop_of(VH v) const {
  const SurfaceMesh& m = surface.mesh();
  HH h;
  for (HH out : m.voh_range(v)) {
    if (m.is_boundary(out)) h = out;
  }
  if (!h.is_valid()) return -1;
  for (size_t guard = 0; guard < m.n_halfedges(); ++guard) {
    const auto x = static_cast<size_t>(m.from_vertex_handle(h).idx());
    if (x < real_vertices) return loop_of_vertex[x];
    h = m.next_halfedge_handle(h);
  }
  return -1;
}

// A gate along a hole: its path runs on M's boundary, with M on its left (the side of the
// triangle behind) and nothing on its right.
bool Retiler::Impl::is_hole_gate(uint32_t a, uint32_t b) const {
  if (!fans || boundary.is_dummy(a) || boundary.is_dummy(b)) return false;
  const SurfaceMesh& m = surface.mesh();
  const std::vector<VH> path = path_between(a, b);
  if (path.size() < 2) return false;
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const HH h = m.find_halfedge(path[i], path[i + 1]);
    if (!h.is_valid() || m.is_boundary(h) || !m.is_boundary(m.opposite_halfedge_handle(h)))
      return false;
  }
  return true;
}

// The triangle across a gate along a hole: its tip is the hole's dummy vertex, new (C) the
// first time, else a snap onto it. It stands for no part of M.
Status Retiler::Impl::hole_face(const ActiveBoundary::Gate& gate, RetileStep* info) {
  const uint32_t a = gate.a, b = gate.b;
  const int32_t loop = loop_of(samples[a]);
  RetileFailure f;
  f.stage = "hole";
  f.gate_a = a;
  f.gate_b = b;
  f.point = surface.point(samples[a]);
  if (loop < 0 || static_cast<size_t>(loop) >= dummy_of_loop.size()) {
    f.reason = "a gate along M's boundary belongs to no boundary loop";
    return fail(f);
  }
  uint32_t& dummy = dummy_of_loop[static_cast<size_t>(loop)];
  Clers label = Clers::kC;
  if (dummy == kInvalidIndex || !boundary.vertex_on_boundary(dummy)) {
    if (dummy != kInvalidIndex) {
      f.reason = "the hole's fan closed before all of the hole's gates were reached";
      return fail(f);
    }
    dummy = static_cast<uint32_t>(positions.size());
    const GateFrame frame = gate_frame(positions[a], positions[b], positions[gate.behind]);
    positions.push_back(frame.mid);
    samples.emplace_back();
    boundary.mark_dummy(dummy);
    clers.dummy_symbols.push_back(static_cast<uint32_t>(clers.symbols.size()));
    boundary.apply_c(dummy);
    clers.symbols.push_back(Clers::kC);
  } else {
    // The dummy's node: a neighbour of the gate, else one on the current loop, else any.
    const std::vector<uint32_t> nodes = boundary.nodes_of_vertex(dummy);
    uint32_t node = nodes.front();
    bool found = false;
    for (uint32_t n : nodes) {
      if (n == boundary.left_tip_node() || n == boundary.right_tip_node()) {
        node = n;
        found = true;
      }
    }
    for (uint32_t n : nodes) {
      if (found) break;
      Result<ActiveBoundary::Location> where = boundary.locate(n);
      if (where.is_ok() && where->on_current_loop) {
        node = n;
        found = true;
      }
    }
    const bool left_glued = node == boundary.left_tip_node();
    const bool right_glued = node == boundary.right_tip_node();
    if ((!left_glued && has_edge(a, dummy)) || (!right_glued && has_edge(dummy, b))) {
      f.reason = "the hole's triangle would repeat an edge of M' (non-manifold)";
      return fail(f);
    }
    SWW_RETURN_IF_ERROR(record_tip(node, left_glued, right_glued, &label));
  }
  paths.emplace(edge_key(a, dummy), std::vector<VH>{});
  paths.emplace(edge_key(dummy, b), std::vector<VH>{});
  labels.push_back(label);
  starts.push_back(0);
  if (info != nullptr) {
    info->gate_a = a;
    info->gate_b = b;
    info->behind = gate.behind;
    info->label = label;
    info->face = static_cast<uint32_t>(labels.size() - 1);
    info->tip = dummy;
    info->snapped_to = label == Clers::kC ? -1 : static_cast<int64_t>(dummy);
  }
  return Status::ok();
}

// Two samples on the same boundary loop of M, b following a along it (M on the left) within a
// few L, with no other sample, path or triangloid in between: the arc is their path.
HH Retiler::Impl::free_boundary_step(VH v, bool forward) const {
  const SurfaceMesh& m = surface.mesh();
  for (HH h : m.voh_range(v)) {
    const HH inner = forward ? h : m.opposite_halfedge_handle(h);
    if (m.is_boundary(inner) || !m.is_boundary(m.opposite_halfedge_handle(inner))) continue;
    if (surface.triangloid(m.face_handle(inner)) >= 0 || surface.is_path(m.edge_handle(inner)))
      return HH();
    return inner;
  }
  return HH();
}

bool Retiler::Impl::boundary_arc(VH a, VH b, std::vector<VH>* out) const {
  const SurfaceMesh& m = surface.mesh();
  if (!m.is_boundary(a) || !m.is_boundary(b)) return false;
  out->assign(1, a);
  double walked = 0;
  VH v = a;
  for (size_t guard = 0; guard < m.n_vertices(); ++guard) {
    const HH along = free_boundary_step(v, true);
    if (!along.is_valid()) return false;
    const VH w = m.to_vertex_handle(along);
    walked += length(surface.point(w) - surface.point(v));
    if (walked > 3 * edge_length) return false;
    out->push_back(w);
    if (w == b) return true;
    if (surface.sample_of(w) >= 0) return false;
    for (HH h : m.voh_range(w)) {
      if (surface.is_path(m.edge_handle(h))) return false;
    }
    v = w;
  }
  return false;
}

// ---------------------------------------------------------------------------------------------
// Steps.

Status Retiler::Impl::start_component(RetileStep* info) {
  SurfaceMesh& m = surface.mesh();
  const size_t c = next_component++;
  const VH p1 = seeds[c];
  const glm::dvec3 x1 = surface.point(p1);
  RetileFailure f;
  f.stage = "start";
  f.point = x1;
  const double length_for_sphere = edge_length > 0 ? edge_length : target_length;
  // p2: where the sphere of radius L around p1 first meets M, seen from p1 (breadth first over
  // the vertices inside the sphere, so only the curve bounding p1's part counts).
  EH sphere_edge;
  double sphere_t = 0;
  {
    const uint32_t s = next_stamp();
    std::vector<VH> queue{p1};
    vertex_stamp[static_cast<size_t>(p1.idx())] = s;
    for (size_t i = 0; i < queue.size() && !sphere_edge.is_valid(); ++i) {
      const VH v = queue[i];
      for (HH h : m.voh_range(v)) {
        const VH w = m.to_vertex_handle(h);
        const double dw = length(surface.point(w) - x1);
        if (dw >= length_for_sphere) {
          // Solve |v + s (w - v) - p1| = L on the edge.
          const glm::dvec3 d = surface.point(w) - surface.point(v), q = surface.point(v) - x1;
          const double qa = glm::dot(d, d), qb = 2 * glm::dot(d, q),
                       qc = glm::dot(q, q) - length_for_sphere * length_for_sphere;
          const double s_hit = std::clamp(
              (-qb + std::sqrt(std::max(0.0, qb * qb - 4 * qa * qc))) / (2 * qa), 0.0, 1.0);
          const EH e = m.edge_handle(h);
          sphere_edge = e;
          sphere_t = m.halfedge_handle(e, 0) == h ? s_hit : 1 - s_hit;
          break;
        }
        if (vertex_stamp[static_cast<size_t>(w.idx())] != s) {
          vertex_stamp[static_cast<size_t>(w.idx())] = s;
          queue.push_back(w);
        }
      }
    }
  }
  if (!sphere_edge.is_valid()) {
    f.reason = "the sphere of radius L around the seed does not meet the component: L is too large";
    return fail(f);
  }
  const VH p2 = surface.split_edge_at(sphere_edge, sphere_t);
  const glm::dvec3 d1 = as_float(x1), d2 = as_float(surface.point(p2));
  if (edge_length == 0) {
    edge_length = length(d2 - d1);
    height = edge_length * kSqrt3 / 2;
    snap_radius = options.snap_threshold_rel * edge_length;
  }
  Rejection why;
  std::vector<VH> path12;
  if (!compute_path(p1, p2, &path12, &why)) {
    f.reason = "no path from the seed to the second vertex";
    return fail(f);
  }
  flag(path12, +1);
  // p3: on the circle around the midpoint, on the side that makes (p1, p2, p3) counter-clockwise.
  const glm::dvec3 mid = (d1 + d2) * 0.5, axis = unit(d2 - d1);
  const std::vector<Candidate> candidates = circle_candidates(mid, axis, path12);
  const Candidate* chosen = nullptr;
  for (const Candidate& cand : candidates) {
    const glm::dvec3 n = surface.face_normal(cand.face);
    if (glm::dot(glm::cross(d2 - d1, cand.point - d1), n) > 0) chosen = &cand;
  }
  if (chosen == nullptr) {
    f.reason = "the circle around the first edge does not meet M on its left: L is too large";
    return fail(f);
  }
  const Candidate third = *chosen;
  const VH p3 = surface.insert_point(third.point, third.edge, third.face);
  const glm::dvec3 d3 = as_float(third.point);
  const auto r1 = static_cast<uint32_t>(positions.size());
  for (const auto& [vh, pos] : {std::pair{p1, d1}, std::pair{p2, d2}, std::pair{p3, d3}}) {
    surface.set_sample(vh, static_cast<int32_t>(positions.size()));
    samples.push_back(vh);
    positions.push_back(pos);
  }
  paths[edge_key(r1, r1 + 1)] = path12;
  std::vector<VH> path23, path31;
  if (!compute_path(p2, p3, &path23, &why) ||
      (flag(path23, +1), !compute_path(p3, p1, &path31, &why))) {
    f.reason = why.reason;
    return fail(f);
  }
  flag(path31, +1);
  paths[edge_key(r1 + 1, r1 + 2)] = path23;
  paths[edge_key(r1 + 2, r1)] = std::vector<VH>(path31.rbegin(), path31.rend());
  std::vector<VH> loop = path12;
  loop.pop_back();
  loop.insert(loop.end(), path23.begin(), path23.end() - 1);
  loop.insert(loop.end(), path31.begin(), path31.end() - 1);
  const auto id = static_cast<int32_t>(boundary.triangles().size());
  if (!mark_triangloid(loop, id, &why)) {
    f.stage = "triangloid";
    f.reason = "the first triangle's " + why.reason;
    f.triangloid = why.triangloid;
    return fail(f);
  }
  clers.component_starts.push_back(static_cast<uint32_t>(clers.symbols.size()));
  boundary.start_component(r1, r1 + 1, r1 + 2);
  first_vertices.push_back({d1, d2, d3});
  labels.push_back(Clers::kC);
  starts.push_back(1);
  if (info != nullptr) {
    info->starts_component = true;
    info->label = Clers::kC;
    info->face = static_cast<uint32_t>(id);
    info->gate_a = r1;
    info->gate_b = r1 + 1;
    info->behind = r1 + 2;
    info->circle_center = mid;
    info->circle_axis = axis;
    info->circle_radius = height;
    for (const Candidate& cand : candidates) info->candidates.push_back(cand.point);
    info->has_sample = true;
    info->sample = third.point;
    info->tip = r1 + 2;
    info->triangloid = id;
  }
  return Status::ok();
}

uint32_t Retiler::Impl::incident_faces(uint32_t v) {
  const std::vector<Triangle>& tris = boundary.triangles();
  for (; incident_counted < tris.size(); ++incident_counted) {
    for (uint32_t x : tris[incident_counted]) {
      if (x >= incident.size()) incident.resize(std::max<size_t>(x + 1, 2 * incident.size()), 0);
      ++incident[x];
    }
  }
  return v < incident.size() ? incident[v] : 0;
}

bool Retiler::Impl::closes_corner(uint32_t v, uint32_t other, uint32_t w, uint32_t behind,
                                  const Candidate* sample) {
  if (w == other || w == behind || boundary.is_dummy(v) || boundary.is_dummy(w)) return false;
  // On M's boundary the corner belongs to the boundary's shape: the paper's rule decides.
  const SurfaceMesh& m = surface.mesh();
  if (m.is_boundary(samples[v]) || m.is_boundary(samples[w])) return false;
  const glm::dvec3 to_other = positions[other] - positions[v];
  const glm::dvec3 to_w = positions[w] - positions[v];
  const double lengths = length(to_other) * length(to_w);
  if (!(lengths > 0)) return false;
  const double angle =
      glm::degrees(std::acos(std::clamp(glm::dot(to_other, to_w) / lengths, -1.0, 1.0)));
  const uint32_t valence = incident_faces(v) + 1;
  const bool wanted =
      (valence == 6 && angle < kCloseForSix) || (valence > 6 && angle < kCloseAboveSix);
  if (!wanted) return false;
  if (sample == nullptr) return true;
  const glm::dvec3 normal = glm::cross(to_other, to_w);
  const double normal_length = length(normal);
  if (!(normal_length > 0)) return false;
  return std::abs(glm::dot(sample->point - positions[v], normal)) / normal_length <=
         kCloseFlatness * edge_length;
}

Status Retiler::Impl::grow(RetileStep* info) {
  const ActiveBoundary::Gate gate = boundary.gate();
  if (is_hole_gate(gate.a, gate.b)) return hole_face(gate, info);
  const uint32_t a = gate.a, b = gate.b, behind = gate.behind;
  const GateFrame frame = gate_frame(positions[a], positions[b], positions[behind]);
  RetileFailure f;
  f.gate_a = a;
  f.gate_b = b;
  f.point = surface.point(samples[a]) * 0.5 + surface.point(samples[b]) * 0.5;
  const std::vector<Candidate> candidates =
      circle_candidates(frame.mid, frame.e, path_between(a, b));
  if (info != nullptr) {
    info->gate_a = a;
    info->gate_b = b;
    info->behind = behind;
    info->circle_center = frame.mid;
    info->circle_axis = frame.e;
    info->circle_radius = height;
    for (const Candidate& c : candidates) info->candidates.push_back(c.point);
    info->snap_radius = snap_radius;
  }
  // Of the intersections, the one farther from the tip behind the gate; when that triangle is
  // nearly flat (its tip close to the gate's line), the one farther ahead of the gate instead.
  const Candidate* chosen = nullptr;
  double best = -std::numeric_limits<double>::infinity();
  const glm::dvec3 to_behind = positions[behind] - frame.mid;
  const bool flat_behind =
      length(to_behind - glm::dot(to_behind, frame.e) * frame.e) < kFlatBehind * height;
  for (const Candidate& c : candidates) {
    const double d =
        flat_behind ? glm::dot(c.point - frame.mid, frame.u) : length(c.point - positions[behind]);
    if (d > best) {
      best = d;
      chosen = &c;
    }
  }
  // A gate touching M's boundary whose sample fell into a triangloid, while another
  // intersection lies ahead of the gate on free surface: the gate runs along a strip between
  // the front and the boundary (the triangle behind is a sliver), so "farther from the tip
  // behind" picked the wrong side. The free intersection ahead is taken instead.
  int32_t ignored = -1;
  const SurfaceMesh& sm = surface.mesh();
  if (fans && chosen != nullptr && (sm.is_boundary(samples[a]) || sm.is_boundary(samples[b])) &&
      candidate_in_triangloid(*chosen, &ignored)) {
    double ahead = 0;
    for (const Candidate& c : candidates) {
      const double d = glm::dot(c.point - frame.mid, frame.u);
      if (d > ahead && !candidate_in_triangloid(c, &ignored)) {
        ahead = d;
        chosen = &c;
      }
    }
  }
  // With dummy-vertex holes a sample close to M's boundary moves onto it, so that no strip too
  // thin for a triangle is left between the two.
  Candidate moved;
  if (fans && chosen != nullptr && !chosen->on_boundary &&
      nearest_boundary_point(*chosen, kBoundarySnap * edge_length, &moved)) {
    chosen = &moved;
  }
  // A gate ending on M's boundary whose sample would stand too near it (the boundary turns
  // across the gate, or there is no sample): the tip goes about L along the boundary.
  Candidate along;
  if (fans && (chosen == nullptr ||
               (chosen->on_boundary && length(chosen->point - frame.mid) < 0.5 * height))) {
    if (along_boundary(samples[a], true, edge_length, frame.mid, frame.e, &along) ||
        along_boundary(samples[b], false, edge_length, frame.mid, frame.e, &along)) {
      chosen = &along;
    }
  }
  // Snap targets: border vertices near the sample, or, with no sample, near the gate.
  int32_t inside = -1;
  const bool in_triangloid = chosen != nullptr && candidate_in_triangloid(*chosen, &inside);
  std::vector<std::pair<double, uint32_t>> near;
  if (chosen != nullptr) {
    f.point = chosen->point;
    f.original_face = surface.original_face(chosen->face);
    // Graph distances along mesh edges overestimate geodesics: search a little farther and
    // judge by the straight distance, so that the effective snap radius is the one asked for.
    near = border_vertices_near(*chosen, in_triangloid ? 3 * edge_length : 1.5 * snap_radius, a, b);
    if (!in_triangloid) {
      std::vector<std::pair<double, uint32_t>> within;
      for (const auto& [d, w] : near) {
        const double straight = length(surface.point(samples[w]) - chosen->point);
        if (straight <= snap_radius) within.emplace_back(straight, w);
      }
      std::sort(within.begin(), within.end());
      near = std::move(within);
    }
    if (info != nullptr) {
      info->has_sample = true;
      info->sample = chosen->point;
    }
  } else {
    // The circle misses M (the gate bridges a gap or L is too large here): only a snap onto
    // the border can still close this gate.
    Candidate at_gate;
    const SurfaceMesh& m = surface.mesh();
    at_gate.point = surface.point(samples[a]);
    at_gate.face = *m.vf_range(samples[a]).begin();
    near = border_vertices_near(at_gate, snap_radius, a, b);
  }
  Rejection why;
  why.stage = "circle";
  why.reason = "the circle misses M on both sides of the gate";
  Clers label = Clers::kC;
  uint32_t tip = kInvalidIndex;
  bool done = false;
  std::vector<uint32_t> tried;
  auto try_snap = [&](uint32_t w) {
    if (std::find(tried.begin(), tried.end(), w) != tried.end()) return;
    tried.push_back(w);
    const std::vector<uint32_t> nodes = boundary.nodes_of_vertex(w);
    uint32_t node = nodes.front();
    for (uint32_t n : nodes) {
      if (n == boundary.left_tip_node() || n == boundary.right_tip_node()) node = n;
    }
    const bool ok = try_triangle(a, b, w, node, false, &why, &label).is_ok();
    if (ok) {
      done = true;
      tip = w;
      if (info != nullptr) info->snapped_to = w;
    }
  };
  // 1. Corner closing: a border neighbour whose corner is ready to close, so that its vertex
  //    gets valence 6 (the paper's rule alone leaves about a quarter of the vertices irregular).
  if (options.close_corners) {
    const uint32_t left = boundary.node_vertex(boundary.left_tip_node());
    const uint32_t right = boundary.node_vertex(boundary.right_tip_node());
    if (closes_corner(b, a, right, behind, chosen)) try_snap(right);
    if (!done && closes_corner(a, b, left, behind, chosen)) try_snap(left);
    if (done) {
      ++stats.corner_closings;
      if (info != nullptr) info->closed_corner = true;
    }
  }
  // 2. The paper's snap: the nearest border vertices within the snap radius (any distance when
  //    the sample fell inside a triangloid), nearest first.
  for (size_t k = 0; k < near.size() && k < 6 && !done; ++k) try_snap(near[k].second);
  // 3. A new vertex: the sample's angle, quantized; every later step uses the decoded position.
  if (!done && chosen != nullptr && !in_triangloid) {
    const uint32_t code = quantizer.quantize(tip_angle(frame, chosen->point));
    // A tip on M's boundary stands where the boundary is: quantized height in the bisecting
    // plane and offset along the gate.
    uint32_t height_code = 0;
    int32_t lateral_code = 0;
    if (chosen->on_boundary) {
      const glm::dvec3 x = chosen->point - frame.mid;
      height_code = tip_height_code(height, std::sqrt(glm::dot(x, frame.u) * glm::dot(x, frame.u) +
                                                      glm::dot(x, frame.w) * glm::dot(x, frame.w)));
      lateral_code = tip_lateral_code(height, glm::dot(x, frame.e));
    }
    const glm::dvec3 decoded = quantizer.place_tip(frame, tip_height(height, height_code), code) +
                               tip_lateral(height, lateral_code) * frame.e;
    const VH vh = surface.insert_point(chosen->point, chosen->edge, chosen->face);
    if (surface.sample_of(vh) < 0) {
      const auto t = static_cast<uint32_t>(positions.size());
      surface.set_sample(vh, static_cast<int32_t>(t));
      samples.push_back(vh);
      positions.push_back(decoded);
      const bool ok = try_triangle(a, b, t, 0, true, &why, &label).is_ok();
      if (ok) {
        done = true;
        tip = t;
        angle_codes.push_back(code);
        height_codes.push_back(static_cast<uint8_t>(height_code));
        lateral_codes.push_back(static_cast<int8_t>(lateral_code));
      } else {
        surface.set_sample(vh, -1);
        samples.pop_back();
        positions.pop_back();
      }
    }
  }
  // 4. Last resort where the front closes in a narrow channel: the neighbours on the border
  //    (L, R or E triangles) and other border vertices a little farther away.
  if (!done) {
    Candidate around;
    if (chosen != nullptr) {
      around = *chosen;
    } else {
      around.point = f.point;
      around.face = *surface.mesh().vf_range(samples[a]).begin();
    }
    const std::vector<std::pair<double, uint32_t>> wider =
        border_vertices_near(around, 2 * edge_length, a, b);
    const uint32_t left = boundary.node_vertex(boundary.left_tip_node());
    const uint32_t right = boundary.node_vertex(boundary.right_tip_node());
    for (const auto& [d, w] : wider) {
      if (!done && (w == left || w == right)) try_snap(w);
    }
    for (size_t k = 0; k < wider.size() && k < 8 && !done; ++k) try_snap(wider[k].second);
  }
  if (!done) {
    f.stage = why.stage;
    f.reason = why.reason;
    f.triangloid = why.triangloid >= 0 ? why.triangloid : inside;
    return fail(f);
  }
  labels.push_back(label);
  starts.push_back(0);
  if (info != nullptr) {
    info->label = label;
    info->face = static_cast<uint32_t>(labels.size() - 1);
    info->tip = tip;
    info->triangloid = static_cast<int32_t>(labels.size() - 1);
  }
  return Status::ok();
}

Status Retiler::Impl::step(RetileStep* info) {
  if (failure) return Status(StatusCode::kRetileFailure, failure->message());
  if (finished) return Status::ok();
  const auto t0 = std::chrono::steady_clock::now();
  if (info != nullptr) {
    *info = RetileStep{};
    info->index = steps;
  }
  Status status;
  if (!boundary.has_gate()) {
    if (next_component >= components.size()) {
      finished = true;
      busy += std::chrono::steady_clock::now() - t0;
      return Status::ok();
    }
    status = start_component(info);
  } else {
    status = grow(info);
  }
  if (status.is_ok() && fans) {
    if (Status skipped = boundary.skip_dummy_gates(); !skipped.is_ok()) {
      RetileFailure f;
      f.stage = "hole";
      f.reason = skipped.message();
      status = fail(f);
    }
  }
  if (status.is_ok()) {
    ++steps;
    ++stats.labels[static_cast<size_t>(labels.back())];
    if (!boundary.has_gate() && next_component >= components.size()) finished = true;
  }
  busy += std::chrono::steady_clock::now() - t0;
  return status;
}

// ---------------------------------------------------------------------------------------------
// Public interface.

Retiler::Retiler() = default;
Retiler::~Retiler() = default;

Result<std::unique_ptr<Retiler>> Retiler::create(const IndexedMesh& mesh,
                                                 const RetileOptions& options) {
  if (!(options.edge_length > 0) || !std::isfinite(options.edge_length)) {
    return Status(StatusCode::kInvalidArgument, "the edge length L must be positive");
  }
  if (!(options.snap_threshold_rel >= 0) || options.snap_threshold_rel > 2) {
    return Status(StatusCode::kInvalidArgument,
                  "the snap threshold must be in [0, 2] (a fraction of L)");
  }
  if (options.angle_bits < kMinAngleBits || options.angle_bits > kMaxAngleBits) {
    return Status(StatusCode::kInvalidArgument, "angle bits must be in " +
                                                    std::to_string(kMinAngleBits) + ".." +
                                                    std::to_string(kMaxAngleBits));
  }
  if (options.path_iterations < 0 || options.path_iterations > 1000) {
    return Status(StatusCode::kInvalidArgument, "path iterations must be in 0..1000");
  }
  if (mesh.triangles.empty()) return Status(StatusCode::kInvalidMesh, "the mesh has no faces");
  if (options.seed_vertex != kInvalidIndex && options.seed_vertex >= mesh.num_vertices()) {
    return Status(StatusCode::kInvalidArgument,
                  "seed vertex " + std::to_string(options.seed_vertex) + " is out of range (" +
                      std::to_string(mesh.num_vertices()) + " vertices)");
  }
  for (size_t v = 0; v < mesh.num_vertices(); ++v) {
    const glm::dvec3& p = mesh.positions[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      return Status(StatusCode::kInvalidMesh,
                    "vertex " + std::to_string(v) + " has a non-finite coordinate");
    }
  }
  Result<CornerTable> table =
      CornerTable::build(mesh.triangles, static_cast<uint32_t>(mesh.num_vertices()));
  if (!table.is_ok()) return table.status();
  if (const std::vector<uint32_t> bad = table->non_manifold_vertices(); !bad.empty()) {
    return Status(StatusCode::kInvalidMesh, std::to_string(bad.size()) +
                                                " non-manifold vertices, e.g. vertex " +
                                                std::to_string(bad[0]) + "; repair the mesh first");
  }
  std::unique_ptr<Retiler> retiler(new Retiler());
  const bool fans = has_boundary(*table) && options.holes != HoleMode::kPatches;
  std::vector<uint32_t> patch_of_face;
  const IndexedMesh closed =
      fans ? IndexedMesh{} : close_holes_with_fans(mesh, *table, &patch_of_face);
  retiler->impl_ = std::make_unique<Impl>(fans ? mesh : closed, mesh.num_triangles(),
                                          mesh.num_vertices(), options);
  Impl& impl = *retiler->impl_;
  impl.patch_of_face = std::move(patch_of_face);
  impl.target_length = options.edge_length;
  impl.fans = fans;
  if (fans) impl.init_loops(*table);
  impl.init_components(fans ? mesh : closed);
  return retiler;
}

Status Retiler::step(RetileStep* info) {
  return impl_->step(info);
}

Status Retiler::run() {
  while (!impl_->finished) SWW_RETURN_IF_ERROR(impl_->step(nullptr));
  return Status::ok();
}

bool Retiler::finished() const {
  return impl_->finished;
}
const RetileFailure* Retiler::failure() const {
  return impl_->failure ? &*impl_->failure : nullptr;
}
size_t Retiler::steps_taken() const {
  return impl_->steps;
}
const std::vector<glm::dvec3>& Retiler::positions() const {
  return impl_->positions;
}
const std::vector<Triangle>& Retiler::triangles() const {
  return impl_->boundary.triangles();
}
const std::vector<Clers>& Retiler::face_labels() const {
  return impl_->labels;
}
std::vector<uint8_t> Retiler::hole_faces() const {
  return impl_->hole_faces();
}

IndexedMesh Retiler::partition_mesh() const {
  const SurfaceMesh& m = impl_->surface.mesh();
  IndexedMesh out;
  std::vector<uint32_t> index(m.n_vertices(), kInvalidIndex);
  for (FH f : m.faces()) {
    if (impl_->surface.original_face(f) >= impl_->real_faces) continue;  // closes a hole
    Triangle t{};
    size_t k = 0;
    for (VH v : m.fv_range(f)) {
      uint32_t& slot = index[static_cast<size_t>(v.idx())];
      if (slot == kInvalidIndex) {
        slot = static_cast<uint32_t>(out.positions.size());
        out.positions.push_back(impl_->surface.point(v));
      }
      t[k++] = slot;
    }
    out.triangles.push_back(t);
  }
  return out;
}

std::vector<int32_t> Retiler::partition_ids() const {
  const SurfaceMesh& m = impl_->surface.mesh();
  std::vector<int32_t> ids;
  ids.reserve(m.n_faces());
  for (FH f : m.faces()) {
    if (impl_->surface.original_face(f) < impl_->real_faces)
      ids.push_back(impl_->surface.triangloid(f));
  }
  return ids;
}

std::vector<std::vector<glm::dvec3>> Retiler::paths() const {
  std::vector<std::pair<uint64_t, const std::vector<VH>*>> sorted;
  for (const auto& [key, path] : impl_->paths) {
    if (!path.empty()) sorted.emplace_back(key, &path);  // edges to a hole's dummy have none
  }
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::vector<glm::dvec3>> out;
  for (const auto& [key, path] : sorted) {
    std::vector<glm::dvec3> line;
    for (VH v : *path) line.push_back(impl_->surface.point(v));
    out.push_back(std::move(line));
  }
  return out;
}

RetileSnapshot Retiler::snapshot() const {
  RetileSnapshot s;
  s.mesh.positions = positions();
  s.mesh.triangles = triangles();
  s.labels = face_labels();
  s.hole_faces = hole_faces();
  s.partition = partition_mesh();
  s.partition_ids = partition_ids();
  s.paths = paths();
  if (impl_->failure) s.failure = *impl_->failure;
  s.steps = impl_->steps;
  s.finished = impl_->finished;
  return s;
}

Result<RetileResult> Retiler::result() const {
  const Impl& impl = *impl_;
  if (!impl.finished) return Status(StatusCode::kInvalidArgument, "the retiling is not finished");
  RetileResult r;
  r.mesh.positions = impl.positions;
  r.mesh.triangles = impl.boundary.triangles();
  r.face_labels = impl.labels;
  r.starts_component = impl.starts;
  r.clers = impl.clers;
  r.angle_codes = impl.angle_codes;
  if (std::any_of(impl.height_codes.begin(), impl.height_codes.end(),
                  [](uint8_t code) { return code != 0; })) {
    r.height_codes = impl.height_codes;
    r.lateral_codes = impl.lateral_codes;
  }
  r.first_vertices = impl.first_vertices;
  r.edge_length = impl.edge_length;
  r.partition = partition_mesh();
  r.partition_ids = partition_ids();
  r.hole_faces = impl.hole_faces();
  if (impl.boundary.has_dummies()) {
    r.dummy_vertices.assign(r.mesh.num_vertices(), 0);
    for (size_t v = 0; v < r.dummy_vertices.size(); ++v)
      r.dummy_vertices[v] = impl.boundary.is_dummy(static_cast<uint32_t>(v)) ? 1 : 0;
  }
  r.stats = impl.stats;
  r.stats.steps = impl.steps;
  r.stats.seconds = std::chrono::duration<double>(impl.busy).count();
  // Valence-6 fraction over the interior vertices of M' (those on no hole face).
  std::vector<uint32_t> valence(r.mesh.num_vertices(), 0);
  std::vector<uint8_t> on_hole(r.mesh.num_vertices(), 0);
  for (size_t f = 0; f < r.mesh.num_triangles(); ++f) {
    const bool hole = f < r.hole_faces.size() && r.hole_faces[f] != 0;
    for (uint32_t v : r.mesh.triangles[f]) {
      ++valence[v];
      if (hole) on_hole[v] = 1;
    }
  }
  size_t six = 0, interior = 0;
  for (size_t v = 0; v < valence.size(); ++v) {
    if (on_hole[v]) continue;
    ++interior;
    six += valence[v] == 6 ? 1u : 0u;
  }
  r.stats.valence6_fraction =
      interior == 0 ? 0 : static_cast<double>(six) / static_cast<double>(interior);
  return r;
}

double edge_length_for_triangles(const IndexedMesh& mesh, double triangles) {
  return std::sqrt(4 * surface_area(mesh) / (std::sqrt(3.0) * triangles));
}

IndexedMesh without_holes(const RetileResult& result) {
  // Keep the vertices' order (the decoder's), dropping those only hole faces use.
  std::vector<uint32_t> index(result.mesh.num_vertices(), kInvalidIndex);
  std::vector<Triangle> kept;
  for (size_t f = 0; f < result.mesh.num_triangles(); ++f) {
    if (f < result.hole_faces.size() && result.hole_faces[f]) continue;
    kept.push_back(result.mesh.triangles[f]);
    for (uint32_t v : kept.back()) index[v] = 0;
  }
  IndexedMesh out;
  for (size_t v = 0; v < index.size(); ++v) {
    if (index[v] == kInvalidIndex) continue;
    index[v] = static_cast<uint32_t>(out.positions.size());
    out.positions.push_back(result.mesh.positions[v]);
  }
  for (Triangle& t : kept) {
    for (uint32_t& v : t) v = index[v];
  }
  out.triangles = std::move(kept);
  return out;
}

Result<LargestLength> find_largest_length(const IndexedMesh& mesh, const RetileOptions& options,
                                          int runs) {
  if (!(options.edge_length > 0))
    return Status(StatusCode::kInvalidArgument, "the starting L must be positive");
  LargestLength best;
  double ok_length = 0, bad_length = 0;
  auto trial = [&](double length_to_try) -> Result<bool> {
    RetileOptions o = options;
    o.edge_length = length_to_try;
    RetileFailure failure;
    Result<RetileResult> r = retile(mesh, o, &failure);
    ++best.runs;
    if (r.is_ok()) {
      ok_length = length_to_try;
      best.edge_length = length_to_try;
      best.result = std::move(*r);
      return true;
    }
    if (r.status().code() != StatusCode::kRetileFailure) return r.status();
    bad_length = length_to_try;
    best.failed_length = length_to_try;
    best.failure = failure;
    return false;
  };
  // Bracket: grow from a success, or shrink from a failure.
  Result<bool> first = trial(options.edge_length);
  if (!first.is_ok()) return first.status();
  const double floor_length = options.edge_length / 1024;
  while (best.runs < runs) {
    if (ok_length > 0 && bad_length > 0) break;
    const double next = ok_length > 0 ? ok_length * 2 : bad_length / 2;
    if (next < floor_length) break;
    Result<bool> t = trial(next);
    if (!t.is_ok()) return t.status();
  }
  if (ok_length == 0) {
    return Status(StatusCode::kRetileFailure, "no edge length down to " +
                                                  std::to_string(floor_length) +
                                                  " retiles the mesh: " + best.failure.message());
  }
  // Bisect (geometrically) between the largest success and the smallest failure.
  while (best.runs < runs && bad_length > 0 && bad_length / ok_length > 1.02) {
    const double mid = std::sqrt(ok_length * bad_length);
    Result<bool> t = trial(mid);
    if (!t.is_ok()) return t.status();
  }
  best.failed_length = bad_length;
  return best;
}

uint32_t attempt_seed(const IndexedMesh& mesh, const RetileOptions& options, int attempt) {
  const uint32_t first = options.seed_vertex != kInvalidIndex ? options.seed_vertex : 0;
  if (attempt == 0 || mesh.num_vertices() == 0) return first;
  // Golden-ratio steps through the vertex numbering.
  const auto n = static_cast<uint64_t>(mesh.num_vertices());
  const auto step = static_cast<uint64_t>(0.6180339887498949 * static_cast<double>(n)) | 1u;
  return static_cast<uint32_t>((first + static_cast<uint64_t>(attempt) * step) % n);
}

Result<RetileResult> retile(const IndexedMesh& mesh, const RetileOptions& options,
                            RetileFailure* failure) {
  Status first_error;
  const int attempts = std::max(1, options.attempts);
  // kAuto runs as kDummyFans first (Retiler::create); the patches only when every seed failed
  // and the mesh has holes at all.
  auto with_seeds = [&](HoleMode holes) -> Result<RetileResult> {
    for (int attempt = 0; attempt < attempts; ++attempt) {
      RetileOptions run = options;
      run.seed_vertex = attempt_seed(mesh, options, attempt);
      run.holes = holes;
      Result<std::unique_ptr<Retiler>> retiler = Retiler::create(mesh, run);
      if (!retiler.is_ok()) return retiler.status();
      const Status status = (*retiler)->run();
      if (status.is_ok()) return (*retiler)->result();
      if (first_error.is_ok()) {
        first_error = status;
        if (failure != nullptr && (*retiler)->failure() != nullptr)
          *failure = *(*retiler)->failure();
      }
      // Failures of the start itself (L too large for a component) do not depend on the seed
      // much; still try the others, they are cheap when they fail early.
    }
    return first_error;
  };
  Result<RetileResult> result = with_seeds(options.holes);
  if (result.is_ok() || result.status().code() != StatusCode::kRetileFailure ||
      options.holes != HoleMode::kAuto) {
    return result;
  }
  Result<CornerTable> table =
      CornerTable::build(mesh.triangles, static_cast<uint32_t>(mesh.num_vertices()));
  if (!table.is_ok() || !has_boundary(*table)) return result;
  return with_seeds(HoleMode::kPatches);
}

}  // namespace sww
