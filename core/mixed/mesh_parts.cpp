// The parts of a mesh for the mixed encoder: its components, the large ones each a part of its
// own (see split_into_parts() in mixed_encoder.h).
#include <algorithm>
#include <glm/geometric.hpp>
#include <numeric>

#include "codec/parts_codec.h"
#include "mixed/mixed_encoder.h"

namespace sww {

std::vector<IndexedMesh> split_into_parts(const IndexedMesh& mesh,
                                          std::vector<size_t>* components_per_part) {
  // Components by a union-find over the vertices of each face.
  std::vector<uint32_t> parent(mesh.positions.size());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](uint32_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (const Triangle& t : mesh.triangles) {
    const uint32_t a = find(t[0]);
    for (size_t k = 1; k < 3; ++k) {
      const uint32_t b = find(t[k]);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  }
  // Number the components in the order of their first face; their areas.
  std::vector<uint32_t> id_of_root(mesh.positions.size(), UINT32_MAX);
  std::vector<uint32_t> face_component(mesh.triangles.size());
  std::vector<double> area;
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const Triangle& t = mesh.triangles[f];
    uint32_t& id = id_of_root[find(t[0])];
    if (id == UINT32_MAX) {
      id = static_cast<uint32_t>(area.size());
      area.push_back(0);
    }
    face_component[f] = id;
    const glm::dvec3& p = mesh.positions[t[0]];
    area[id] += 0.5 * glm::length(glm::cross(mesh.positions[t[1]] - p, mesh.positions[t[2]] - p));
  }
  // The largest components with a large enough share are parts of their own, the rest one.
  const double total = std::accumulate(area.begin(), area.end(), 0.0);
  std::vector<uint32_t> by_area(area.size());
  std::iota(by_area.begin(), by_area.end(), 0u);
  std::stable_sort(by_area.begin(), by_area.end(),
                   [&](uint32_t a, uint32_t b) { return area[a] > area[b]; });
  const uint32_t rest = static_cast<uint32_t>(area.size());
  std::vector<uint32_t> group(area.size(), rest);
  size_t own = 0;
  for (uint32_t c : by_area) {
    if (own + 1 >= kMaxParts || area[c] < kOwnPartAreaShare * total) break;
    group[c] = c;
    ++own;
  }
  // Parts numbered in the order of their first face.
  std::vector<uint32_t> part_of_group(area.size() + 1, UINT32_MAX);
  std::vector<uint32_t> part_of_face(mesh.triangles.size());
  std::vector<size_t> counts;
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    uint32_t& p = part_of_group[group[face_component[f]]];
    if (p == UINT32_MAX) {
      p = static_cast<uint32_t>(counts.size());
      counts.push_back(0);
    }
    part_of_face[f] = p;
  }
  for (size_t c = 0; c < area.size(); ++c) ++counts[part_of_group[group[c]]];
  // Each part's vertices and faces in input order.
  std::vector<IndexedMesh> parts(counts.size());
  std::vector<std::vector<uint32_t>> vertex_maps(
      counts.size(), std::vector<uint32_t>(mesh.positions.size(), UINT32_MAX));
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    for (uint32_t v : mesh.triangles[f]) vertex_maps[part_of_face[f]][v] = 0;
  }
  for (size_t p = 0; p < parts.size(); ++p) {
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
      if (vertex_maps[p][v] == UINT32_MAX) continue;
      vertex_maps[p][v] = static_cast<uint32_t>(parts[p].positions.size());
      parts[p].positions.push_back(mesh.positions[v]);
    }
  }
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const std::vector<uint32_t>& map = vertex_maps[part_of_face[f]];
    const Triangle& t = mesh.triangles[f];
    parts[part_of_face[f]].triangles.push_back({map[t[0]], map[t[1]], map[t[2]]});
  }
  if (components_per_part != nullptr) *components_per_part = counts;
  return parts;
}

}  // namespace sww
