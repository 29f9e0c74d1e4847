// Small meshes built in code for the tests, grouped by topology (genus 0, torus, open, several
// components). Header-only so that every suite can use them.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>

#include "common/invalid_index.h"
#include "mesh/indexed_mesh.h"

namespace sww::test {

inline IndexedMesh tetrahedron() {
  IndexedMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  return m;
}

// A torus of nu x nv quads, each split in two; genus 1, closed.
inline IndexedMesh torus(uint32_t nu, uint32_t nv, double major = 1.0, double minor = 0.35) {
  IndexedMesh m;
  const double pi = 3.14159265358979323846;
  for (uint32_t i = 0; i < nu; ++i) {
    for (uint32_t j = 0; j < nv; ++j) {
      const double u = 2 * pi * i / nu, v = 2 * pi * j / nv;
      m.positions.push_back({(major + minor * std::cos(v)) * std::cos(u),
                             (major + minor * std::cos(v)) * std::sin(u), minor * std::sin(v)});
    }
  }
  auto id = [&](uint32_t i, uint32_t j) { return (i % nu) * nv + (j % nv); };
  for (uint32_t i = 0; i < nu; ++i) {
    for (uint32_t j = 0; j < nv; ++j) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  return m;
}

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

// The cube [-1, 1]^3, each face an n x n grid.
inline IndexedMesh grid_cube(uint32_t n) {
  IndexedMesh m;
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {-1.0, 1.0}) {
      const auto base = static_cast<uint32_t>(m.positions.size());
      for (uint32_t i = 0; i <= n; ++i) {
        for (uint32_t j = 0; j <= n; ++j) {
          glm::dvec3 p(0.0);
          p[axis] = sign;
          p[(axis + 1) % 3] = -1 + 2.0 * i / n;
          p[(axis + 2) % 3] = -1 + 2.0 * j / n;
          m.positions.push_back(p);
        }
      }
      for (uint32_t i = 0; i < n; ++i) {
        for (uint32_t j = 0; j < n; ++j) {
          const uint32_t v = base + i * (n + 1) + j;
          if (sign > 0) {
            m.triangles.push_back({v, v + n + 1, v + n + 2});
            m.triangles.push_back({v, v + n + 2, v + 1});
          } else {
            m.triangles.push_back({v, v + n + 2, v + n + 1});
            m.triangles.push_back({v, v + 1, v + n + 2});
          }
        }
      }
    }
  }
  // Weld the copies along the cube's edges (their coordinates are computed alike, so equal).
  std::map<std::array<double, 3>, uint32_t> index;
  IndexedMesh welded;
  std::vector<uint32_t> remap;
  for (const glm::dvec3& p : m.positions) {
    auto [it, added] = index.emplace(std::array<double, 3>{p.x, p.y, p.z},
                                     static_cast<uint32_t>(welded.positions.size()));
    if (added) welded.positions.push_back(p);
    remap.push_back(it->second);
  }
  for (Triangle t : m.triangles) {
    for (uint32_t& v : t) v = remap[v];
    welded.triangles.push_back(t);
  }
  return welded;
}

// An octahedron subdivided `levels` times and projected on the unit sphere; genus 0, closed.
inline IndexedMesh sphere(int levels) {
  IndexedMesh m;
  m.positions = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  m.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                 {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> mid;
    auto midpoint = [&](uint32_t a, uint32_t b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      const glm::dvec3 p = (m.positions[a] + m.positions[b]) * 0.5;
      m.positions.push_back(p / std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z));
      const auto id = static_cast<uint32_t>(m.positions.size() - 1);
      mid.emplace(key, id);
      return id;
    };
    std::vector<Triangle> next;
    for (const Triangle& t : m.triangles) {
      const uint32_t ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]),
                     ca = midpoint(t[2], t[0]);
      next.push_back({t[0], ab, ca});
      next.push_back({ab, t[1], bc});
      next.push_back({ca, bc, t[2]});
      next.push_back({ab, bc, ca});
    }
    m.triangles = std::move(next);
  }
  return m;
}

// sphere(levels) with z scaled by `z_scale`: an ellipsoid (a lens when thin), whose curvature
// varies.
inline IndexedMesh flattened_sphere(int levels, double z_scale) {
  IndexedMesh m = sphere(levels);
  for (glm::dvec3& p : m.positions) p.z *= z_scale;
  return m;
}

// sphere(levels) without the faces within 30 degrees of +x, +y and +z: three round holes, an
// open surface of genus 0 with three boundary loops.
inline IndexedMesh sphere_with_holes(int levels) {
  const IndexedMesh closed = sphere(levels);
  IndexedMesh open;
  std::vector<uint32_t> remap(closed.positions.size(), kInvalidIndex);
  for (const Triangle& t : closed.triangles) {
    const glm::dvec3 c =
        (closed.positions[t[0]] + closed.positions[t[1]] + closed.positions[t[2]]) / 3.0;
    const double cos30 = 0.8660254037844386 * std::sqrt(c.x * c.x + c.y * c.y + c.z * c.z);
    if (c.x > cos30 || c.y > cos30 || c.z > cos30) continue;
    Triangle kept = t;
    for (uint32_t& v : kept) {
      if (remap[v] == kInvalidIndex) {
        remap[v] = static_cast<uint32_t>(open.positions.size());
        open.positions.push_back(closed.positions[v]);
      }
      v = remap[v];
    }
    open.triangles.push_back(kept);
  }
  return open;
}

// Appends `b` to `a` as a separate component, shifted by `offset`.
inline IndexedMesh merged(IndexedMesh a, const IndexedMesh& b, const glm::dvec3& offset) {
  const auto base = static_cast<uint32_t>(a.positions.size());
  for (const glm::dvec3& p : b.positions) a.positions.push_back(p + offset);
  for (const Triangle& t : b.triangles)
    a.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  return a;
}

// A closed cylinder of `radius` around the z axis from z = -height/2 to height/2, oriented
// outward: `segments` around, `rings` bands of quads on the side, fans on the caps. Genus 0.
inline IndexedMesh capped_cylinder(double radius, double height, uint32_t segments,
                                   uint32_t rings) {
  IndexedMesh m;
  const double pi = 3.14159265358979323846;
  for (uint32_t j = 0; j <= rings; ++j) {
    for (uint32_t i = 0; i < segments; ++i) {
      const double u = 2 * pi * i / segments;
      m.positions.push_back({radius * std::cos(u), radius * std::sin(u),
                             height * (static_cast<double>(j) / rings - 0.5)});
    }
  }
  auto id = [&](uint32_t i, uint32_t j) { return j * segments + i % segments; };
  for (uint32_t j = 0; j < rings; ++j) {
    for (uint32_t i = 0; i < segments; ++i) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  const auto bottom = static_cast<uint32_t>(m.positions.size());
  m.positions.push_back({0, 0, -height / 2});
  m.positions.push_back({0, 0, height / 2});
  for (uint32_t i = 0; i < segments; ++i) {
    m.triangles.push_back({bottom, id(i + 1, 0), id(i, 0)});
    m.triangles.push_back({bottom + 1, id(i, rings), id(i + 1, rings)});
  }
  return m;
}

}  // namespace sww::test
