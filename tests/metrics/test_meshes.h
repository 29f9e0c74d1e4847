// Small meshes built in code for the metrics tests (squares: support/synthetic_meshes.h;
// icospheres come from the asset generator).
#pragma once

#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>

#include "asset_shapes.h"
#include "mesh/indexed_mesh.h"
#include "support/synthetic_meshes.h"  // make_square()

namespace sww::test {

// Spheres come from the asset generator: assets::make_icosphere(levels, radius, kOrigin).
inline const glm::dvec3 kOrigin(0.0);

inline IndexedMesh scaled(IndexedMesh mesh, double factor) {
  for (glm::dvec3& p : mesh.positions) p *= factor;
  return mesh;
}

}  // namespace sww::test
