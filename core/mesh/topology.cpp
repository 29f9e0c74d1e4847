// Components by a breadth-first walk over the O array; boundary loops by chaining boundary edges
// head to tail; Euler characteristic and genus per component from the counts.
#include "mesh/topology.h"

#include <deque>

namespace sww {
namespace {

// Labels faces by component and fills the per-component vertex, face and boundary-edge counts.
// `boundary_halfedges` receives, per component, the number of corners without an opposite.
void label_components(const CornerTable& table, TopologyInfo& info,
                      std::vector<uint32_t>& boundary_halfedges) {
  const uint32_t num_faces = table.num_faces();
  info.face_component.assign(num_faces, kInvalidIndex);
  std::vector<uint32_t> vertex_stamp(table.num_vertices(), kInvalidIndex);
  std::deque<uint32_t> queue;
  for (uint32_t seed = 0; seed < num_faces; ++seed) {
    if (info.face_component[seed] != kInvalidIndex) continue;
    const auto id = static_cast<uint32_t>(info.components.size());
    info.components.emplace_back();
    boundary_halfedges.push_back(0);
    ComponentTopology& component = info.components.back();
    info.face_component[seed] = id;
    queue.push_back(seed);
    while (!queue.empty()) {
      const uint32_t f = queue.front();
      queue.pop_front();
      ++component.num_faces;
      for (uint32_t c = 3 * f; c < 3 * f + 3; ++c) {
        const uint32_t v = table.vertex(c);
        if (vertex_stamp[v] != id) {
          vertex_stamp[v] = id;
          ++component.num_vertices;
        }
        const uint32_t o = table.opposite(c);
        if (o == kInvalidIndex) {
          ++boundary_halfedges[id];
        } else if (info.face_component[CornerTable::face(o)] == kInvalidIndex) {
          info.face_component[CornerTable::face(o)] = id;
          queue.push_back(CornerTable::face(o));
        }
      }
    }
  }
  info.num_components = static_cast<uint32_t>(info.components.size());
}

// Chains the boundary edges into loops. The boundary edge of corner c runs from V[next(c)] to
// V[prev(c)]; outgoing boundary edges are bucketed by their start vertex (CSR layout).
void trace_boundary_loops(const CornerTable& table, TopologyInfo& info) {
  const uint32_t num_vertices = table.num_vertices();
  std::vector<uint32_t> bucket_start(num_vertices + 1, 0);
  for (uint32_t c = 0; c < table.num_corners(); ++c) {
    if (table.is_boundary(c)) ++bucket_start[table.vertex(CornerTable::next(c)) + 1];
  }
  for (uint32_t v = 0; v < num_vertices; ++v) bucket_start[v + 1] += bucket_start[v];
  std::vector<uint32_t> fill(bucket_start.begin(), bucket_start.end() - 1);
  std::vector<uint32_t> bucket(bucket_start[num_vertices]);
  for (uint32_t c = 0; c < table.num_corners(); ++c) {
    if (table.is_boundary(c)) bucket[fill[table.vertex(CornerTable::next(c))]++] = c;
  }
  std::vector<bool> used(bucket.size(), false);
  for (size_t seed = 0; seed < bucket.size(); ++seed) {
    if (used[seed]) continue;
    std::vector<uint32_t> loop;
    size_t slot = seed;
    while (slot != bucket.size()) {
      used[slot] = true;
      const uint32_t c = bucket[slot];
      loop.push_back(table.vertex(CornerTable::next(c)));
      const uint32_t head = table.vertex(CornerTable::prev(c));
      slot = bucket.size();
      for (uint32_t s = bucket_start[head]; s < bucket_start[head + 1]; ++s) {
        if (!used[s]) {
          slot = s;
          break;
        }
      }
    }
    info.boundary_loop_component.push_back(info.face_component[CornerTable::face(bucket[seed])]);
    info.boundary_loops.push_back(std::move(loop));
  }
  info.num_boundary_loops = static_cast<uint32_t>(info.boundary_loops.size());
}

}  // namespace

TopologyInfo compute_topology(const CornerTable& table) {
  TopologyInfo info;
  std::vector<uint32_t> boundary_halfedges;
  label_components(table, info, boundary_halfedges);
  trace_boundary_loops(table, info);
  for (uint32_t component : info.boundary_loop_component) {
    ++info.components[component].num_boundary_loops;
  }
  for (size_t i = 0; i < info.components.size(); ++i) {
    ComponentTopology& component = info.components[i];
    component.num_edges = (3 * component.num_faces + boundary_halfedges[i]) / 2;
    component.euler_characteristic = static_cast<int64_t>(component.num_vertices) -
                                     static_cast<int64_t>(component.num_edges) +
                                     static_cast<int64_t>(component.num_faces);
    component.genus =
        (2 - component.euler_characteristic - static_cast<int64_t>(component.num_boundary_loops)) /
        2;
    info.euler_characteristic += component.euler_characteristic;
    info.genus += component.genus;
  }
  return info;
}

}  // namespace sww
