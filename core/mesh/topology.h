// Topology of a manifold triangle mesh from its corner table: connected components, boundary
// loops, Euler characteristic and genus, per component and summed.
//
// For a component with V vertices, E edges, F faces and b boundary loops,
// chi = V - E + F and genus g = (2 - chi - b) / 2 (a closed sphere has chi 2, g 0; a torus chi 0,
// g 1; a disk chi 1, b 1, g 0).
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/corner_table.h"

namespace sww {

struct ComponentTopology {
  uint32_t num_vertices = 0;  // vertices referenced by the component's faces
  uint32_t num_edges = 0;
  uint32_t num_faces = 0;
  uint32_t num_boundary_loops = 0;
  int64_t euler_characteristic = 0;
  int64_t genus = 0;
};

struct TopologyInfo {
  uint32_t num_components = 0;
  uint32_t num_boundary_loops = 0;
  int64_t euler_characteristic = 0;  // sum over components
  int64_t genus = 0;                 // sum over components
  std::vector<ComponentTopology> components;
  std::vector<uint32_t> face_component;  // component id of each face, ids 0..num_components-1
  // Each boundary loop as a vertex cycle, in the direction of its faces' orientation (the first
  // vertex is not repeated at the end), and the component it belongs to.
  std::vector<std::vector<uint32_t>> boundary_loops;
  std::vector<uint32_t> boundary_loop_component;
};

// Computes the topology of `table`. Components are connected through shared edges (O array).
// Never fails; on a table with non-manifold vertices a vertex shared by two components is counted
// in both, and boundary loops through such a vertex are still closed cycles. O(corners).
TopologyInfo compute_topology(const CornerTable& table);

}  // namespace sww
