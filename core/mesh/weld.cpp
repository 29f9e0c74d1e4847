// Welding by exact position (see weld.h): the used vertices sorted by position give groups; each
// pass replaces every vertex by its group's first, then finds the edges with more than two faces
// and the faces alike, and keeps apart the groups at them. Splitting a group never adds a face
// to an edge, so the passes only remove problems and end.
#include "mesh/weld.h"

#include <algorithm>
#include <numeric>

namespace sww {
namespace {

// The used vertices sharing a position, each group in index order; groups of one are left out.
std::vector<std::vector<uint32_t>> position_groups(const IndexedMesh& mesh) {
  std::vector<uint8_t> used(mesh.positions.size(), 0);
  for (const Triangle& t : mesh.triangles) {
    for (uint32_t v : t) used[v] = 1;
  }
  std::vector<uint32_t> order;
  for (uint32_t v = 0; v < used.size(); ++v) {
    if (used[v] != 0) order.push_back(v);
  }
  const auto& p = mesh.positions;
  std::sort(order.begin(), order.end(), [&p](uint32_t a, uint32_t b) {
    if (p[a].x != p[b].x) return p[a].x < p[b].x;
    if (p[a].y != p[b].y) return p[a].y < p[b].y;
    if (p[a].z != p[b].z) return p[a].z < p[b].z;
    return a < b;
  });
  std::vector<std::vector<uint32_t>> groups;
  for (size_t i = 0; i < order.size();) {
    size_t j = i + 1;
    while (j < order.size() && p[order[j]] == p[order[i]]) ++j;
    if (j - i > 1)
      groups.emplace_back(order.begin() + static_cast<std::ptrdiff_t>(i),
                          order.begin() + static_cast<std::ptrdiff_t>(j));
    i = j;
  }
  return groups;
}

Triangle welded_face(const Triangle& t, const std::vector<uint32_t>& rep) {
  return {rep[t[0]], rep[t[1]], rep[t[2]]};
}

bool collapsed(const Triangle& t) {
  return t[0] == t[1] || t[1] == t[2] || t[2] == t[0];
}

// Marks in `spoiled` the welded vertices at edges with more than two faces and at faces with the
// vertex set of another, for the faces as `rep` welds them. Returns whether it marked any.
bool mark_spoiled(const std::vector<Triangle>& triangles, const std::vector<uint32_t>& rep,
                  const std::vector<uint8_t>& joined, std::vector<uint8_t>& spoiled) {
  std::vector<std::array<uint32_t, 2>> edges;
  std::vector<Triangle> faces;
  edges.reserve(3 * triangles.size());
  faces.reserve(triangles.size());
  for (const Triangle& original : triangles) {
    Triangle t = welded_face(original, rep);
    if (collapsed(t)) continue;
    for (size_t k = 0; k < 3; ++k) {
      edges.push_back({std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])});
    }
    std::sort(t.begin(), t.end());
    faces.push_back(t);
  }
  std::sort(edges.begin(), edges.end());
  std::sort(faces.begin(), faces.end());
  bool marked = false;
  const auto mark = [&](uint32_t v) {
    if (joined[v] == 0 || spoiled[v] != 0) return;
    spoiled[v] = 1;
    marked = true;
  };
  for (size_t i = 0; i + 2 < edges.size(); ++i) {
    if (edges[i] != edges[i + 2]) continue;
    for (uint32_t v : edges[i]) mark(v);
  }
  for (size_t i = 0; i + 1 < faces.size(); ++i) {
    if (faces[i] != faces[i + 1]) continue;
    for (uint32_t v : faces[i]) mark(v);
  }
  return marked;
}

}  // namespace

WeldResult weld_by_position(IndexedMesh& mesh) {
  WeldResult result;
  const size_t n = mesh.positions.size();
  result.joined.assign(n, 0);
  const std::vector<std::vector<uint32_t>> groups = position_groups(mesh);
  if (groups.empty()) return result;
  // Every group welded to its first vertex.
  std::vector<uint32_t> rep(n);
  std::iota(rep.begin(), rep.end(), 0u);
  for (const std::vector<uint32_t>& group : groups) {
    for (uint32_t v : group) rep[v] = group[0];
    result.joined[group[0]] = 1;
  }
  // Passes that keep apart the groups where welding spoiled an edge or a face.
  std::vector<uint8_t> spoiled(n, 0);
  int passes = 0;
  while (mark_spoiled(mesh.triangles, rep, result.joined, spoiled)) {
    const bool give_up = ++passes >= kMaxWeldPasses;
    for (const std::vector<uint32_t>& group : groups) {
      if (result.joined[group[0]] == 0 || (spoiled[group[0]] == 0 && !give_up)) continue;
      result.joined[group[0]] = 0;
      for (uint32_t v : group) rep[v] = v;
    }
    if (give_up) break;
  }
  // The faces welded, and the counts.
  for (Triangle& t : mesh.triangles) t = welded_face(t, rep);
  for (const std::vector<uint32_t>& group : groups) {
    const size_t others = group.size() - 1;
    if (result.joined[group[0]] != 0) {
      result.vertices_welded += others;
    } else {
      result.vertices_kept_apart += others;
    }
  }
  return result;
}

}  // namespace sww
