// Helpers for the mesh tests: small meshes built in code, a per-test temporary folder and
// writing raw bytes to files there.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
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

}  // namespace sww::test

// Expects `part` to occur in the string `text` (gmock is not linked).
#define EXPECT_HAS_SUBSTR(text, part) EXPECT_PRED_FORMAT2(::testing::IsSubstring, part, text)
