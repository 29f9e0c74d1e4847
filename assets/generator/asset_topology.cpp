// Topology summary through the corner table: edges from opposite links, boundary loops by
// walking boundary edges, components by union-find (see asset_topology.h).
#include "asset_topology.h"

#include <numeric>
#include <vector>

#include "mesh/corner_table.h"

namespace sww::assets {
namespace {

uint32_t find_root(std::vector<uint32_t>& parent, uint32_t x) {
  while (parent[x] != x) {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}

}  // namespace

Result<TopologySummary> summarize_topology(const IndexedMesh& mesh) {
  Result<CornerTable> built =
      CornerTable::build(mesh.triangles, static_cast<uint32_t>(mesh.positions.size()));
  if (!built) return built.status();
  const CornerTable& table = *built;
  TopologySummary s;
  s.faces = table.num_faces();

  // Vertices and components.
  std::vector<uint32_t> parent(mesh.positions.size());
  std::iota(parent.begin(), parent.end(), 0u);
  std::vector<bool> used(mesh.positions.size(), false);
  for (const Triangle& t : mesh.triangles) {
    for (uint32_t v : t) used[v] = true;
    parent[find_root(parent, t[1])] = find_root(parent, t[0]);
    parent[find_root(parent, t[2])] = find_root(parent, t[0]);
  }
  for (uint32_t v = 0; v < used.size(); ++v) {
    if (!used[v]) continue;
    ++s.vertices;
    if (find_root(parent, v) == v) ++s.components;
  }

  // Edges: an interior edge has two corners opposite it, a boundary edge one.
  uint32_t boundary_edges = 0;
  for (uint32_t c = 0; c < table.num_corners(); ++c) {
    if (table.is_boundary(c)) ++boundary_edges;
  }
  s.edges = (table.num_corners() - boundary_edges) / 2 + boundary_edges;

  // Boundary loops: the boundary edge opposite c runs V[next(c)] -> V[prev(c)]; the next one
  // along the loop starts at V[prev(c)].
  std::vector<uint32_t> boundary_from(mesh.positions.size(), kInvalidIndex);
  for (uint32_t c = 0; c < table.num_corners(); ++c) {
    if (table.is_boundary(c)) boundary_from[table.vertex(CornerTable::next(c))] = c;
  }
  std::vector<bool> visited(table.num_corners(), false);
  for (uint32_t c = 0; c < table.num_corners(); ++c) {
    if (!table.is_boundary(c) || visited[c]) continue;
    ++s.boundary_loops;
    for (uint32_t e = c; e != kInvalidIndex && !visited[e];) {
      visited[e] = true;
      e = boundary_from[table.vertex(CornerTable::prev(e))];
    }
  }

  s.non_manifold_vertices = static_cast<uint32_t>(table.non_manifold_vertices().size());
  s.euler_characteristic = static_cast<int64_t>(s.vertices) - static_cast<int64_t>(s.edges) +
                           static_cast<int64_t>(s.faces);
  s.genus = (2 * static_cast<int64_t>(s.components) - static_cast<int64_t>(s.boundary_loops) -
             s.euler_characteristic) /
            2;
  return s;
}

}  // namespace sww::assets
