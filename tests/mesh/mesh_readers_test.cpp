// Our one-pass readers of OBJ, STL and PLY (read_obj, read_stl, read_ply) against OpenMesh's
// readers, which loaded those files before: the same vertices, bit for bit, in the same order,
// and the same polygons, on every shared model and asset and on each written as binary PLY
// (float and double), ASCII PLY and binary and ASCII STL, and on hand-made coordinates that
// round differently through double than straight to float.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/file_io.h"
#include "mesh/mesh_io.h"
#include "mesh/mesh_precheck.h"
#include "mesh/openmesh_reader.h"
#include "mesh/ply_reader.h"
#include "mesh_test_util.h"
#include "support/test_support.h"

namespace sww {
namespace {

// Our reader for `path`, as load_mesh() calls it.
Result<PolygonSoup> read_ours(const std::string& path) {
  Result<std::vector<uint8_t>> bytes = read_file(path);
  if (!bytes) return bytes.status();
  const std::string ext = std::filesystem::path(path).extension().string();
  const std::string_view text(reinterpret_cast<const char*>(bytes->data()), bytes->size());
  if (ext == ".obj") return scan::read_obj(text);
  if (ext == ".stl") return scan::read_stl(*bytes);
  return scan::read_ply(*bytes, /*check_binary_coordinates=*/false);
}

// Whether two doubles have the same bits (so -0 differs from +0).
bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

void expect_same_soup(const std::string& path) {
  Result<PolygonSoup> ours = read_ours(path);
  Result<PolygonSoup> theirs = read_with_openmesh(path);
  ASSERT_TRUE(ours) << path << ": " << ours.status().message();
  ASSERT_TRUE(theirs) << path << ": " << theirs.status().message();
  ASSERT_EQ(ours->positions.size(), theirs->positions.size()) << path;
  size_t differing = 0;
  for (size_t v = 0; v < ours->positions.size(); ++v) {
    for (int k = 0; k < 3; ++k) {
      if (!same_bits(ours->positions[v][k], theirs->positions[v][k])) ++differing;
    }
  }
  EXPECT_EQ(differing, 0u) << path << ": coordinates with other bits";
  EXPECT_EQ(ours->corners, theirs->corners) << path;
  EXPECT_EQ(ours->polygon_start, theirs->polygon_start) << path;
}

// The mesh written as STL, binary or ASCII (normals left zero).
std::string stl_file(const IndexedMesh& mesh, bool binary) {
  std::string out;
  if (binary) {
    out.assign(80, ' ');
    const auto count = static_cast<uint32_t>(mesh.num_triangles());
    out.append(reinterpret_cast<const char*>(&count), 4);
  } else {
    out = "solid test\n";
  }
  std::ostringstream text;
  text.precision(9);
  for (const Triangle& t : mesh.triangles) {
    if (binary) out.append(12, '\0');
    if (!binary) text << "facet normal 0 0 0\n outer loop\n";
    for (uint32_t v : t) {
      for (int k = 0; k < 3; ++k) {
        const auto x = static_cast<float>(mesh.positions[v][k]);
        if (binary) out.append(reinterpret_cast<const char*>(&x), 4);
      }
      if (!binary) {
        const glm::dvec3& p = mesh.positions[v];
        text << "  vertex " << p.x << " " << p.y << " " << p.z << "\n";
      }
    }
    if (binary) out.append(2, '\0');
    if (!binary) text << " endloop\nendfacet\n";
  }
  return binary ? out : out + text.str() + "endsolid test\n";
}

// Every shared model and OBJ asset as the file is, then in the other formats.
std::vector<std::filesystem::path> model_files() {
  std::vector<std::filesystem::path> files;
  for (const auto& dir : {test::models_dir(), test::assets_dir()}) {
    if (!std::filesystem::is_directory(dir)) continue;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      const std::string ext = entry.path().extension().string();
      if (ext == ".obj" || ext == ".ply" || ext == ".stl") files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(MeshReaders, ModelsAndAssetsReadAsOpenMeshReadThem) {
  const std::vector<std::filesystem::path> files = model_files();
  ASSERT_FALSE(files.empty());
  for (const auto& path : files) expect_same_soup(path.string());
}

// The shared models of up to 400 KB (OpenMesh's readers take minutes over all of them in five
// formats) and every asset.
TEST(MeshReaders, ModelsInEveryFormatReadAsOpenMeshReadThem) {
  const test::TempDir dir;
  for (const auto& path : model_files()) {
    if (std::filesystem::file_size(path) > 400'000) continue;
    LoadOptions options;
    options.repair = true;
    options.weld = false;
    Result<IndexedMesh> mesh = load_mesh(path.string(), options, nullptr);
    if (!mesh) continue;  // the broken assets are refused, as they should be
    const std::string stem = path.stem().string();
    SaveOptions as_float;
    as_float.ply_precision = PlyPrecision::kFloat;
    SaveOptions as_ascii;
    as_ascii.ply_encoding = PlyEncoding::kAscii;
    ASSERT_TRUE(save_mesh(dir.file(stem + ".f.ply"), *mesh, as_float).is_ok());
    ASSERT_TRUE(save_mesh(dir.file(stem + ".d.ply"), *mesh).is_ok());
    ASSERT_TRUE(save_mesh(dir.file(stem + ".a.ply"), *mesh, as_ascii).is_ok());
    for (const char* kind : {".f.ply", ".d.ply", ".a.ply"}) expect_same_soup(dir.file(stem + kind));
    expect_same_soup(dir.write(stem + ".b.stl", stl_file(*mesh, true)));
    expect_same_soup(dir.write(stem + ".a.stl", stl_file(*mesh, false)));
  }
}

// Decimals near the midpoint of two floats (which round one way through double and the other
// straight to float), below float's normal range, signed zeros, a leading plus, float's edge,
// CR LF line ends, relative indices and polygons.
TEST(MeshReaders, HardCoordinatesReadAsOpenMeshReadThem) {
  const test::TempDir dir;
  const std::string obj =
      "v 1.00000005960464477539062500001 0.10000000149011611938476562 -0\r\n"
      "v +2.5e-40 1e-45 1e-50\r\n"
      "v 3.4028234e38 -1.17549435e-38 0.333333333333333333333333\r\n"
      "v 7.0000004768371582031250 1e-3 -1e+2\r\n"
      "# a comment\r\n"
      "vt 0.5 0.5\r\n"
      "f 1/1 2/1 3/1\r\n"
      "f -4 -2 -1 -3\r\n";
  expect_same_soup(dir.write("hard.obj", obj));
  const std::string ascii_ply =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n"
      "1.00000005960464477539062500001 0.10000000149011611938476562 -0\n"
      "2.5e-40 1e-45 1e-50\n3.4028234e38 -1.17549435e-38 0.3333333333333333333\n"
      "7.0000004768371582031250 1e-3 -1e+2\n3 0 1 2\n4 0 2 3 1\n";
  expect_same_soup(dir.write("hard.ply", ascii_ply));
  const std::string ascii_stl =
      "solid s\nfacet normal 0 0 0\nouter loop\nvertex 0 -0 1e-50\n"
      "vertex 1.00000005960464477539062500001 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
      "facet normal 0 0 0\nouter loop\nvertex -0 0 0\nvertex 0 1 0\n"
      "vertex 0.10000000149011611938476562 2.5e-40 1\nendloop\nendfacet\nendsolid s\n";
  expect_same_soup(dir.write("hard.stl", ascii_stl));
}

}  // namespace
}  // namespace sww
