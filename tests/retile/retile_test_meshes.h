// Small meshes with known geometry for the retiler's piece tests.
#pragma once

#include <cstdint>

#include "mesh/indexed_mesh.h"

namespace sww::test {

// An n x n grid of unit squares in the plane z = 0, from (0, 0) to (n, n), each square split
// along its diagonal from (i, j) to (i + 1, j + 1); counter-clockwise seen from +z. Vertex
// (i, j) has index i + j * (n + 1).
inline IndexedMesh flat_grid(uint32_t n) {
  IndexedMesh m;
  for (uint32_t j = 0; j <= n; ++j) {
    for (uint32_t i = 0; i <= n; ++i) m.positions.push_back({double(i), double(j), 0.0});
  }
  auto id = [n](uint32_t i, uint32_t j) { return i + j * (n + 1); };
  for (uint32_t j = 0; j < n; ++j) {
    for (uint32_t i = 0; i < n; ++i) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  return m;
}

inline uint32_t grid_vertex(uint32_t n, uint32_t i, uint32_t j) {
  return i + j * (n + 1);
}

}  // namespace sww::test
