// Holes closed by patches (see hole_patches.h).
#include "retile/hole_patches.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <set>
#include <tuple>
#include <utility>

#include "mesh/triangulate.h"
#include "retile/retile_types.h"

namespace sww::retiling {
namespace {

// The third vertex of face t, which must hold the directed edge a -> b.
bool third_vertex(const Triangle& t, uint32_t a, uint32_t b, uint32_t* c) {
  for (size_t k = 0; k < 3; ++k) {
    if (t[k] == a && t[(k + 1) % 3] == b) {
      *c = t[(k + 2) % 3];
      return true;
    }
  }
  return false;
}

// A valid patch uses each directed edge once and shares no interior edge with M.
bool patch_is_valid(const IndexedMesh& mesh, size_t first_face,
                    const std::set<std::pair<uint32_t, uint32_t>>& edges_of_m) {
  std::set<std::pair<uint32_t, uint32_t>> directed;
  for (size_t f = first_face; f < mesh.triangles.size(); ++f) {
    const Triangle& t = mesh.triangles[f];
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
    if (!third_vertex(mesh->triangles[f1], a, b, &c) ||
        !third_vertex(mesh->triangles[f2], b, a, &d))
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
  return patch_is_valid(*mesh, first_face, edges_of_m);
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

}  // namespace

IndexedMesh close_holes_with_patches(const IndexedMesh& mesh, const CornerTable& table,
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

namespace {

// How much of each triangloid lies on M and on each patch.
struct TriangloidAreas {
  std::vector<double> real, all;                     // per triangle: area on M, area in all
  std::vector<std::map<uint32_t, double>> by_patch;  // per triangle: area on each patch
  std::vector<int64_t> patch;                        // per triangle: its dominant patch, or -1
  size_t num_patches = 0;
};

TriangloidAreas triangloid_areas(const Surface& surface, size_t real_faces,
                                 const std::vector<uint32_t>& patch_of_face, size_t n) {
  TriangloidAreas t;
  t.real.assign(n, 0.0);
  t.all.assign(n, 0.0);
  for (FH f : surface.mesh().faces()) {
    const int32_t id = surface.triangloid(f);
    if (id < 0) continue;
    const double a = surface.face_area(f);
    t.all[static_cast<size_t>(id)] += a;
    if (surface.original_face(f) < real_faces) t.real[static_cast<size_t>(id)] += a;
  }
  // Each triangle's dominant hole (by virtual area).
  t.num_patches =
      patch_of_face.empty() ? 0 : *std::max_element(patch_of_face.begin(), patch_of_face.end()) + 1;
  t.by_patch.resize(n);
  for (FH f : surface.mesh().faces()) {
    const int32_t id = surface.triangloid(f);
    const uint32_t original = surface.original_face(f);
    if (id < 0 || original < real_faces) continue;
    t.by_patch[static_cast<size_t>(id)][patch_of_face[original - real_faces]] +=
        surface.face_area(f);
  }
  t.patch.assign(n, -1);
  for (size_t f = 0; f < n; ++f) {
    double best = 0;
    for (const auto& [p, a] : t.by_patch[f]) {
      if (a > best) {
        best = a;
        t.patch[f] = p;
      }
    }
  }
  return t;
}

// Per hole triangle: its group of edge-connected hole triangles of the same patch.
struct HoleGroups {
  std::vector<int64_t> group;  // per triangle, -1 for none
  std::vector<size_t> size;
  std::vector<int64_t> patch;
};

HoleGroups hole_groups(const std::vector<Triangle>& tris, const std::vector<uint8_t>& holes,
                       const std::vector<int64_t>& patch) {
  const size_t n = tris.size();
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> face_of_edge;
  for (size_t f = 0; f < n; ++f) {
    for (size_t k = 0; k < 3; ++k)
      face_of_edge[{tris[f][k], tris[f][(k + 1) % 3]}] = static_cast<uint32_t>(f);
  }
  HoleGroups groups;
  groups.group.assign(n, -1);
  for (size_t f = 0; f < n; ++f) {
    if (!holes[f] || groups.group[f] >= 0) continue;
    const auto g = static_cast<int64_t>(groups.size.size());
    groups.size.push_back(0);
    groups.patch.push_back(patch[f]);
    std::vector<size_t> stack{f};
    groups.group[f] = g;
    while (!stack.empty()) {
      const size_t x = stack.back();
      stack.pop_back();
      ++groups.size[static_cast<size_t>(g)];
      for (size_t k = 0; k < 3; ++k) {
        auto it = face_of_edge.find({tris[x][(k + 1) % 3], tris[x][k]});
        if (it == face_of_edge.end()) continue;
        const size_t y = it->second;
        if (holes[y] && groups.group[y] < 0 && patch[y] == patch[f]) {
          groups.group[y] = g;
          stack.push_back(y);
        }
      }
    }
  }
  return groups;
}

// One hole of M' per hole of M: of each hole's dropped faces keep only the largest
// edge-connected group, and drop at least the most virtual triangle of every hole.
void one_hole_per_patch(const std::vector<Triangle>& tris, const TriangloidAreas& areas,
                        std::vector<uint8_t>* holes) {
  const size_t n = tris.size();
  const HoleGroups groups = hole_groups(tris, *holes, areas.patch);
  std::vector<int64_t> largest(areas.num_patches, -1);
  for (size_t g = 0; g < groups.size.size(); ++g) {
    const int64_t p = groups.patch[g];
    if (p < 0) continue;
    int64_t& best = largest[static_cast<size_t>(p)];
    if (best < 0 || groups.size[g] > groups.size[static_cast<size_t>(best)])
      best = static_cast<int64_t>(g);
  }
  for (size_t f = 0; f < n; ++f) {
    const int64_t p = areas.patch[f];
    if ((*holes)[f] && (p < 0 || groups.group[f] != largest[static_cast<size_t>(p)]))
      (*holes)[f] = 0;
  }
  for (size_t p = 0; p < areas.num_patches; ++p) {
    if (largest[p] >= 0) continue;
    size_t best = n;
    double best_share = 0;
    for (size_t f = 0; f < n; ++f) {
      const auto it = areas.by_patch[f].find(static_cast<uint32_t>(p));
      if (it != areas.by_patch[f].end() && areas.all[f] > 0 &&
          it->second / areas.all[f] > best_share) {
        best_share = it->second / areas.all[f];
        best = f;
      }
    }
    if (best < n) (*holes)[best] = 1;
  }
}

// Keeps the hole triangles at vertices that dropping them would leave non-manifold.
void keep_manifold(const std::vector<Triangle>& tris, size_t num_vertices,
                   std::vector<uint8_t>* holes) {
  for (int round = 0; round < 8; ++round) {
    std::vector<Triangle> kept;
    for (size_t f = 0; f < tris.size(); ++f) {
      if (!(*holes)[f]) kept.push_back(tris[f]);
    }
    Result<CornerTable> table = CornerTable::build(kept, static_cast<uint32_t>(num_vertices));
    if (!table.is_ok()) break;
    const std::vector<uint32_t> bad = table->non_manifold_vertices();
    if (bad.empty()) break;
    std::vector<uint8_t> is_bad(num_vertices, 0);
    for (uint32_t v : bad) is_bad[v] = 1;
    for (size_t f = 0; f < tris.size(); ++f) {
      if ((*holes)[f] && (is_bad[tris[f][0]] || is_bad[tris[f][1]] || is_bad[tris[f][2]]))
        (*holes)[f] = 0;
    }
  }
}

}  // namespace

std::vector<uint8_t> patch_hole_faces(const Surface& surface, size_t real_faces,
                                      size_t real_vertices,
                                      const std::vector<uint32_t>& patch_of_face,
                                      const std::vector<Triangle>& triangles, size_t num_vertices) {
  const size_t n = triangles.size();
  std::vector<uint8_t> holes(n, 0);
  // No patch faces (M was closed; patch_of_face has one entry per virtual face): no hole. The
  // surface's own face count says nothing here, the paths' edge splits have raised it.
  if (patch_of_face.empty()) return holes;
  const SurfaceMesh& m = surface.mesh();
  if (real_faces == m.n_faces() && real_vertices == m.n_vertices()) {
    bool any_virtual = false;
    for (FH f : m.faces()) any_virtual = any_virtual || surface.original_face(f) >= real_faces;
    if (!any_virtual) return holes;
  }
  const TriangloidAreas areas = triangloid_areas(surface, real_faces, patch_of_face, n);
  for (size_t f = 0; f < n; ++f) holes[f] = areas.real[f] < 0.5 * areas.all[f] ? 1 : 0;
  one_hole_per_patch(triangles, areas, &holes);
  keep_manifold(triangles, num_vertices, &holes);
  return holes;
}

}  // namespace sww::retiling
