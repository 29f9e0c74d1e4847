// Small meshes built in code for the metrics tests: subdivided squares and icospheres.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <map>
#include <utility>

#include "mesh/indexed_mesh.h"

namespace sww::test {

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

// An icosahedron subdivided `levels` times (20 * 4^levels triangles) with its vertices on the
// sphere of the given radius around the origin.
inline IndexedMesh make_icosphere(uint32_t levels, double radius) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  IndexedMesh mesh;
  mesh.positions = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                    {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  mesh.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                    {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                    {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                    {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (uint32_t level = 0; level < levels; ++level) {
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> midpoints;
    auto midpoint = [&](uint32_t a, uint32_t b) {
      const auto key = std::minmax(a, b);
      auto [it, inserted] = midpoints.try_emplace({key.first, key.second}, 0u);
      if (inserted) {
        it->second = static_cast<uint32_t>(mesh.positions.size());
        mesh.positions.push_back((mesh.positions[a] + mesh.positions[b]) * 0.5);
      }
      return it->second;
    };
    std::vector<Triangle> finer;
    for (const Triangle& f : mesh.triangles) {
      const uint32_t ab = midpoint(f[0], f[1]);
      const uint32_t bc = midpoint(f[1], f[2]);
      const uint32_t ca = midpoint(f[2], f[0]);
      finer.push_back({f[0], ab, ca});
      finer.push_back({f[1], bc, ab});
      finer.push_back({f[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    mesh.triangles = std::move(finer);
  }
  for (glm::dvec3& p : mesh.positions) p = glm::normalize(p) * radius;
  return mesh;
}

inline IndexedMesh scaled(IndexedMesh mesh, double factor) {
  for (glm::dvec3& p : mesh.positions) p *= factor;
  return mesh;
}

}  // namespace sww::test
