// Helpers of the reliability suite: small valid .swg files of both modes, running the CLI, and
// checking that a decoded mesh is well formed.
#pragma once

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "codec/lossless_codec.h"
#include "codec/swingwrapper_codec.h"
#include "mesh/corner_table.h"
#include "retile/retiler.h"
#include "support/synthetic_meshes.h"
#include "support/test_support.h"

namespace sww::test {

inline std::vector<uint8_t> small_lossless_file() {
  Result<std::vector<uint8_t>> file = encode_lossless(torus(8, 5), {});
  EXPECT_TRUE(file.is_ok()) << file.status().message();
  return file.is_ok() ? *file : std::vector<uint8_t>{};
}

// A retiled unit sphere (about 60 triangles), empty with a test failure if encoding fails.
inline std::vector<uint8_t> small_swingwrapper_file() {
  RetileOptions options;
  options.edge_length = 0.4;
  Result<RetileResult> retiled = retile(sphere(3), options);
  EXPECT_TRUE(retiled.is_ok()) << retiled.status().message();
  if (!retiled.is_ok()) return {};
  SwingWrapperEncodeOptions encode;
  encode.angle_bits = options.angle_bits;
  Result<std::vector<uint8_t>> file = encode_swingwrapper(*retiled, encode);
  EXPECT_TRUE(file.is_ok()) << file.status().message();
  return file.is_ok() ? *file : std::vector<uint8_t>{};
}

// Faces index existing vertices, never repeat one, and build a corner table; coordinates are
// finite.
inline ::testing::AssertionResult well_formed(const IndexedMesh& mesh) {
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const Triangle& t = mesh.triangles[f];
    for (uint32_t v : t) {
      if (v >= mesh.positions.size()) {
        return ::testing::AssertionFailure() << "face " << f << " indexes vertex " << v;
      }
    }
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
      return ::testing::AssertionFailure() << "face " << f << " repeats a vertex";
    }
  }
  for (const glm::dvec3& p : mesh.positions) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      return ::testing::AssertionFailure() << "a coordinate is not finite";
    }
  }
  Result<CornerTable> table =
      CornerTable::build(mesh.triangles, static_cast<uint32_t>(mesh.positions.size()));
  if (!table.is_ok()) return ::testing::AssertionFailure() << table.status().message();
  return ::testing::AssertionSuccess();
}

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// A fresh, empty folder for one test.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("sww_reliability_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

struct CliRun {
  int exit_code = -1;
  std::string err;  // stderr
};

// Runs `swingwrapper ARGS` (args are shell-quoted by the caller), capturing stderr.
inline CliRun run_cli(const std::string& args, const std::filesystem::path& dir) {
  const std::filesystem::path cli = bin_dir() / "swingwrapper";
  CliRun run;
  const std::filesystem::path err = dir / "stderr.txt";
  const std::string command =
      "'" + cli.string() + "' " + args + " >/dev/null 2>'" + err.string() + "'";
  const int status = std::system(command.c_str());
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.err = read_text(err);
  std::filesystem::remove(err);
  return run;
}

}  // namespace sww::test
