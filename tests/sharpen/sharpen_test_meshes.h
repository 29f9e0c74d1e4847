// Shapes with known sharp features for the sharpener's piece tests: a cube with one edge
// chamfered by a single row of faces or rounded by two, and a cylinder with a chamfered rim.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <map>
#include <utility>
#include <vector>

#include "mesh/indexed_mesh.h"
#include "support/synthetic_meshes.h"

namespace sww::test {

// Positions that are equal merged into one vertex, and the faces that then hold a vertex twice
// dropped.
inline IndexedMesh welded(const IndexedMesh& m) {
  std::map<std::array<double, 3>, uint32_t> index;
  IndexedMesh out;
  std::vector<uint32_t> remap;
  for (const glm::dvec3& p : m.positions) {
    auto [it, added] = index.emplace(std::array<double, 3>{p.x, p.y, p.z},
                                     static_cast<uint32_t>(out.positions.size()));
    if (added) out.positions.push_back(p);
    remap.push_back(it->second);
  }
  for (Triangle t : m.triangles) {
    for (uint32_t& v : t) v = remap[v];
    if (t[0] != t[1] && t[1] != t[2] && t[2] != t[0]) out.triangles.push_back(t);
  }
  return out;
}

// The cube [-1, 1]^3 of grid_cube(n) with its edge at y = z = 1 chamfered: the vertices on that
// edge move to y = 1 - 2 / n, so that the last row of the face y = 1 turns 45 degrees, running
// from the line (y = 1, z = 1 - 2 / n) to the line (y = 1 - 2 / n, z = 1), and the last row of
// the face z = 1 closes up. The chamfer faces are that row, 2 n triangles of unit normal
// (0, 1, 1) / sqrt(2); the sides' planes are y = 1 and z = 1, which meet along the old edge.
inline IndexedMesh chamfered_cube(uint32_t n) {
  IndexedMesh m = grid_cube(n);
  const double inner = -1 + 2.0 * (n - 1) / n;  // grid_cube's coordinate, bit for bit
  for (glm::dvec3& p : m.positions) {
    if (p.y == 1 && p.z == 1) p.y = inner;
  }
  return welded(m);
}

// The cube of grid_cube(n) with its edge at y = z = 1 rounded: the vertices on that edge move
// to y = z = 1 - 1 / (2 n), so that the last rows of the faces y = 1 and z = 1 turn by 18.4
// degrees each, 36.9 from each other: two rows of chamfer faces (4 n) at thresholds below
// 18.4 degrees, whose middle row of vertices lies 1 / (2 n) from both planes.
inline IndexedMesh rounded_cube(uint32_t n) {
  IndexedMesh m = grid_cube(n);
  const double inset = 1 - 1.0 / (2 * n);
  for (glm::dvec3& p : m.positions) {
    if (p.y == 1 && p.z == 1) p.y = p.z = inset;
  }
  return m;
}

// A closed cylinder of radius 1 around z from z = -1 to 1, `segments` around, whose top rim is
// chamfered by one ring of triangles (the chamfer faces, 2 segments of them) from the wall at
// z = 1 - c to the cap at radius 1 - c. Wall and caps are in rings, so that all their faces
// but those along the two rims are flat.
inline IndexedMesh chamfered_cylinder(uint32_t segments, double c) {
  const double pi = 3.14159265358979323846;
  constexpr uint32_t kWallRings = 8, kCapRings = 4;
  std::vector<std::pair<double, double>> rings;  // (radius, z) from the bottom centre up
  rings.emplace_back(0.0, -1.0);
  for (uint32_t j = 1; j <= kCapRings; ++j) rings.emplace_back(double(j) / kCapRings, -1.0);
  for (uint32_t k = 1; k <= kWallRings; ++k) {
    rings.emplace_back(1.0, -1.0 + (2.0 - c) * k / kWallRings);
  }
  for (uint32_t j = kCapRings; j >= 1; --j) rings.emplace_back((1.0 - c) * j / kCapRings, 1.0);
  rings.emplace_back(0.0, 1.0);
  IndexedMesh m;
  std::vector<uint32_t> first;  // each ring's first vertex; a centre has one vertex
  for (const auto& [r, z] : rings) {
    first.push_back(static_cast<uint32_t>(m.positions.size()));
    for (uint32_t s = 0; s < (r == 0 ? 1 : segments); ++s) {
      const double a = 2 * pi * s / segments;
      m.positions.push_back({r * std::cos(a), r * std::sin(a), z});
    }
  }
  const auto at = [&](size_t ring, uint32_t s) {
    return rings[ring].first == 0 ? first[ring] : first[ring] + s % segments;
  };
  for (size_t ring = 0; ring + 1 < rings.size(); ++ring) {
    for (uint32_t s = 0; s < segments; ++s) {
      const uint32_t a = at(ring, s), b = at(ring, s + 1);
      const uint32_t a_up = at(ring + 1, s), b_up = at(ring + 1, s + 1);
      if (a != b) m.triangles.push_back({a, b, b_up});
      if (a_up != b_up) m.triangles.push_back({a, b_up, a_up});
    }
  }
  return m;
}

// Face f's unit normal.
inline glm::dvec3 face_normal(const IndexedMesh& m, size_t f) {
  const Triangle& t = m.triangles[f];
  const glm::dvec3 n =
      glm::cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]]);
  return n / std::sqrt(glm::dot(n, n));
}

// Whether unit vector n is one of the six axis directions, within `tolerance`.
inline bool on_axis(const glm::dvec3& n, double tolerance = 1e-9) {
  return std::max({std::abs(n.x), std::abs(n.y), std::abs(n.z)}) >= 1 - tolerance;
}

}  // namespace sww::test
