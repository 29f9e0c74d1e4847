// Small meshes built in code for the metrics tests: subdivided squares (icospheres come from
// the asset generator).
#pragma once

#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>

#include "asset_shapes.h"
#include "mesh/indexed_mesh.h"

namespace sww::test {

// Spheres come from the asset generator: assets::make_icosphere(levels, radius, kOrigin).
inline const glm::dvec3 kOrigin(0.0);

// The square [x0, x1] x [y0, y1] at height z, as an n x n grid of quads split in two triangles.
inline IndexedMesh make_square(double x0, double y0, double x1, double y1, double z, uint32_t n) {
  IndexedMesh mesh;
  for (uint32_t j = 0; j <= n; ++j) {
    for (uint32_t i = 0; i <= n; ++i) {
      const double u = static_cast<double>(i) / n;
      const double v = static_cast<double>(j) / n;
      mesh.positions.push_back({x0 + (x1 - x0) * u, y0 + (y1 - y0) * v, z});
    }
  }
  for (uint32_t j = 0; j < n; ++j) {
    for (uint32_t i = 0; i < n; ++i) {
      const uint32_t a = j * (n + 1) + i;
      mesh.triangles.push_back({a, a + 1, a + n + 2});
      mesh.triangles.push_back({a, a + n + 2, a + n + 1});
    }
  }
  return mesh;
}

inline IndexedMesh scaled(IndexedMesh mesh, double factor) {
  for (glm::dvec3& p : mesh.positions) p *= factor;
  return mesh;
}

}  // namespace sww::test
