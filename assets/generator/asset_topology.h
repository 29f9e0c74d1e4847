// Topology summary of a triangle mesh (Euler characteristic, genus, boundary loops,
// components), for the asset generator's report and its tests.
//
// Based on the Euler-Poincare formula for orientable surfaces: per component
// V - E + F = 2 - 2g - b, so over the whole mesh g = (2C - B - (V - E + F)) / 2.
#pragma once

#include <cstdint>

#include "common/status.h"
#include "mesh/indexed_mesh.h"

namespace sww::assets {

struct TopologySummary {
  uint32_t vertices = 0;  // used by a triangle
  uint32_t edges = 0;
  uint32_t faces = 0;
  uint32_t components = 0;  // connected through shared vertices
  uint32_t boundary_loops = 0;
  uint32_t non_manifold_vertices = 0;
  int64_t euler_characteristic = 0;
  int64_t genus = 0;  // summed over components; meaningful when non_manifold_vertices == 0
};

// Builds a corner table and counts. Fails (kInvalidMesh) where CornerTable::build does:
// non-manifold or inconsistently oriented edges, bad indices, repeated indices.
Result<TopologySummary> summarize_topology(const IndexedMesh& mesh);

}  // namespace sww::assets
