// Helpers for the mesh tests: small meshes built in code, a per-test temporary folder and
// writing raw bytes to files there.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "mesh/indexed_mesh.h"

namespace sww::test {

// A folder unique to the running test, removed when the object dies.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "_" + info->name();
    std::replace(name.begin(), name.end(), '/', '_');  // parameterised tests
    path_ = std::filesystem::temp_directory_path() /
            ("sww_mesh_" + std::to_string(::getpid()) + "_" + name);
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  std::string file(const std::string& name) const { return (path_ / name).string(); }

  // Writes `bytes` to `name` and returns its path.
  std::string write(const std::string& name, const std::string& bytes) const {
    const std::string path = file(name);
    std::ofstream out(path, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return path;
  }

 private:
  std::filesystem::path path_;
};

// A regular tetrahedron-like solid with coordinates exact in float, outward-facing faces.
inline IndexedMesh tetrahedron() {
  IndexedMesh mesh;
  mesh.positions = {{0.0, 0.0, 0.0}, {1.5, 0.0, 0.0}, {0.0, 1.25, 0.0}, {0.0, 0.0, 0.375}};
  mesh.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  return mesh;
}

// A unit cube as glTF and OBJ exporters write it with per-face normals: every face has its own
// four vertices (24, where the solid has 8), two triangles each, outward-facing.
inline IndexedMesh seamed_cube() {
  IndexedMesh mesh;
  // Each face: its fixed axis, the side, and two in-plane axes ordered for an outward normal.
  const int faces[6][4] = {{0, 1, 1, 2}, {0, 0, 2, 1}, {1, 1, 2, 0},
                           {1, 0, 0, 2}, {2, 1, 0, 1}, {2, 0, 1, 0}};
  for (const auto& f : faces) {
    const auto base = static_cast<uint32_t>(mesh.positions.size());
    const double corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (const auto& c : corner) {
      glm::dvec3 p(0.0);
      p[f[0]] = f[1];
      p[f[2]] = c[0];
      p[f[3]] = c[1];
      mesh.positions.push_back(p);
    }
    mesh.triangles.push_back({base, base + 1, base + 2});
    mesh.triangles.push_back({base, base + 2, base + 3});
  }
  return mesh;
}

// A UV sphere of radius 1 as texturing exporters write it: `rings` bands from pole to pole and
// `segments` around, one more column than segments (the UV seam's copy of the first) and a
// pole vertex per column; one triangle per pole quad. Welded, it is a closed genus-0 surface of
// (rings - 1) * segments + 2 vertices and 2 * segments * (rings - 1) triangles.
inline IndexedMesh seamed_uv_sphere(uint32_t rings, uint32_t segments) {
  IndexedMesh mesh;
  const double pi = 3.14159265358979323846;
  const auto id = [segments](uint32_t i, uint32_t j) { return i * (segments + 1) + j; };
  for (uint32_t i = 0; i <= rings; ++i) {
    const double theta = pi * i / rings;
    for (uint32_t j = 0; j <= segments; ++j) {
      const double phi = 2 * pi * (j % segments) / segments;  // the seam: the same doubles
      if (i == 0 || i == rings) {
        mesh.positions.emplace_back(0.0, 0.0, i == 0 ? 1.0 : -1.0);
      } else {
        mesh.positions.emplace_back(std::sin(theta) * std::cos(phi),
                                    std::sin(theta) * std::sin(phi), std::cos(theta));
      }
    }
  }
  for (uint32_t i = 0; i < rings; ++i) {
    for (uint32_t j = 0; j < segments; ++j) {
      if (i + 1 < rings) mesh.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      if (i > 0) mesh.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  return mesh;
}

}  // namespace sww::test

// Expects `part` to occur in the string `text` (gmock is not linked).
#define EXPECT_HAS_SUBSTR(text, part) EXPECT_PRED_FORMAT2(::testing::IsSubstring, part, text)
