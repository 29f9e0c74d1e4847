// Loading and saving synthetic meshes in every format, and hostile files: truncated, huge
// counts, NaN, bad indices, empty, unknown extension, missing. Each failure names its problem.
#include "mesh/mesh_io.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <sstream>

#include "mesh_test_util.h"

namespace sww {
namespace {

using test::TempDir;
using test::tetrahedron;

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

Result<IndexedMesh> load(const std::string& path, MeshReport* report = nullptr,
                         bool repair = false) {
  LoadOptions options;
  options.repair = repair;
  return load_mesh(path, options, report);
}

// Loads `path` and expects failure with `code` and `part` in the message.
void expect_load_error(const std::string& path, StatusCode code, const std::string& part) {
  Result<IndexedMesh> mesh = load(path);
  ASSERT_FALSE(mesh) << path << " loaded";
  EXPECT_EQ(mesh.status().code(), code) << mesh.status().message();
  EXPECT_HAS_SUBSTR(mesh.status().message(), part);
}

template <typename T>
void put(std::string& out, T value) {
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  out.append(raw, sizeof(T));
}

// A binary little-endian PLY with float coordinates and uchar/int face lists.
std::string binary_ply(const IndexedMesh& mesh, size_t declared_vertices) {
  std::string out = "ply\nformat binary_little_endian 1.0\nelement vertex " +
                    std::to_string(declared_vertices) +
                    "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
                    std::to_string(mesh.num_triangles()) +
                    "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const glm::dvec3& p : mesh.positions) {
    for (int k = 0; k < 3; ++k) put(out, static_cast<float>(p[k]));
  }
  for (const Triangle& t : mesh.triangles) {
    put(out, static_cast<uint8_t>(3));
    for (uint32_t v : t) put(out, static_cast<int32_t>(v));
  }
  return out;
}

class RoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(RoundTrip, TetrahedronIsExact) {
  TempDir dir;
  const std::string path = dir.file("tetra" + GetParam());
  SaveOptions options;
  if (GetParam() == ".ascii.ply") options.ply_encoding = PlyEncoding::kAscii;
  if (GetParam() == ".float.ply") options.ply_precision = PlyPrecision::kFloat;
  ASSERT_TRUE(save_mesh(path, tetrahedron(), options).is_ok());
  MeshReport report;
  Result<IndexedMesh> mesh = load(path, &report);
  ASSERT_TRUE(mesh) << mesh.status().message();
  EXPECT_EQ(mesh->positions, tetrahedron().positions);
  EXPECT_EQ(mesh->triangles, tetrahedron().triangles);
  EXPECT_TRUE(report.warnings.empty());
  EXPECT_EQ(report.topology.genus, 0);
}

INSTANTIATE_TEST_SUITE_P(MeshIo, RoundTrip,
                         ::testing::Values(".obj", ".off", ".ply", ".ascii.ply", ".float.ply"),
                         [](const auto& param_info) {
                           std::string name = param_info.param.substr(1);
                           for (char& c : name) c = c == '.' ? '_' : c;
                           return name;
                         });

TEST(MeshIo, LoadsBinaryAndAsciiStl) {
  TempDir dir;
  std::string binary(80, '\0');
  const IndexedMesh tetra = tetrahedron();
  put(binary, static_cast<uint32_t>(tetra.num_triangles()));
  std::string ascii = "solid t\n";
  for (const Triangle& t : tetra.triangles) {
    for (int k = 0; k < 3; ++k) put(binary, 0.0f);
    ascii += "facet normal 0 0 0\nouter loop\n";
    for (uint32_t v : t) {
      for (int k = 0; k < 3; ++k) put(binary, static_cast<float>(tetra.positions[v][k]));
      ascii += "vertex " + std::to_string(tetra.positions[v].x) + " " +
               std::to_string(tetra.positions[v].y) + " " + std::to_string(tetra.positions[v].z) +
               "\n";
    }
    put(binary, static_cast<uint16_t>(0));
    ascii += "endloop\nendfacet\n";
  }
  ascii += "endsolid t\n";
  for (const std::string& path : {dir.write("b.stl", binary), dir.write("a.stl", ascii)}) {
    MeshReport report;
    Result<IndexedMesh> mesh = load(path, &report);
    ASSERT_TRUE(mesh) << mesh.status().message();
    EXPECT_EQ(mesh->num_vertices(), 4u) << path;  // corners merged by position
    EXPECT_EQ(mesh->num_triangles(), 4u);
    EXPECT_EQ(report.topology.num_boundary_loops, 0u);
  }
  expect_load_error(dir.write("t.stl", binary.substr(0, binary.size() - 30)),
                    StatusCode::kParseError, "header declares 4 triangles, file ends after 3");
  expect_load_error(dir.write("t_ascii.stl", ascii.substr(0, ascii.size() - 40)),
                    StatusCode::kParseError, "line 27: vertex 11 has fewer than three coordinates");
  expect_load_error(dir.write("t_lines.stl", ascii.substr(0, ascii.rfind("endloop"))),
                    StatusCode::kParseError, "file ends after 3 facets without 'endsolid'");
}

TEST(MeshIo, PlyFaceIdsAndColorsAreWrittenAndSkippedOnLoad) {
  TempDir dir;
  SaveOptions options;
  options.face_ids = {7, 7, -1, 3};
  options.face_colors = {{{255, 0, 0}}, {{255, 0, 0}}, {{0, 0, 0}}, {{1, 2, 3}}};
  for (PlyEncoding encoding : {PlyEncoding::kBinaryLittleEndian, PlyEncoding::kAscii}) {
    options.ply_encoding = encoding;
    const std::string path = dir.file("ids.ply");
    ASSERT_TRUE(save_mesh(path, tetrahedron(), options).is_ok());
    const std::string text = read_text(path);
    EXPECT_HAS_SUBSTR(text, "property int triangloid\nproperty uchar red\n");
    Result<IndexedMesh> mesh = load(path);
    ASSERT_TRUE(mesh) << mesh.status().message();
    EXPECT_EQ(mesh->triangles, tetrahedron().triangles);
  }
  options.face_ids.pop_back();
  Status status = save_mesh(dir.file("bad.ply"), tetrahedron(), options);
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  EXPECT_HAS_SUBSTR(status.message(), "3 face ids for 4 faces");
  status = save_mesh(dir.file("bad.obj"), tetrahedron(), options);
  EXPECT_HAS_SUBSTR(status.message(), "only be written to PLY");
}

TEST(MeshIo, TextCoordinatesRoundTripEveryDouble) {
  TempDir dir;
  IndexedMesh mesh = tetrahedron();
  mesh.positions[1] = {0.1, 1.0 / 3.0, -2.718281828459045e-300};
  for (const char* ext : {".obj", ".off", ".ply"}) {
    const std::string path = dir.file(std::string("d") + ext);
    ASSERT_TRUE(save_mesh(path, mesh).is_ok());
    // OpenMesh reads single precision: the file holds the exact doubles, the load rounds them.
    const std::string text = read_text(path);
    if (std::string(ext) != ".ply") {
      EXPECT_HAS_SUBSTR(text, "0.1 0.3333333333333333 -2.718281828459045e-300\n");
    }
    Result<IndexedMesh> loaded = load(path);
    ASSERT_TRUE(loaded) << loaded.status().message();
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(loaded->positions[1][k],
                static_cast<double>(static_cast<float>(mesh.positions[1][k])));
    }
  }
}

TEST(MeshIo, LoadRoundsToSinglePrecision) {
  TempDir dir;
  IndexedMesh mesh = tetrahedron();
  mesh.positions[1].x = 0.1;
  const std::string path = dir.file("f.ply");
  ASSERT_TRUE(save_mesh(path, mesh).is_ok());
  Result<IndexedMesh> loaded = load(path);
  ASSERT_TRUE(loaded) << loaded.status().message();
  EXPECT_EQ(loaded->positions[1].x, static_cast<double>(0.1f));
}

TEST(MeshIo, TriangulatesQuadsAndNonConvexPolygons) {
  TempDir dir;
  // A cube of quads, and an L-shaped hexagon (non-convex) closed by a second copy underneath.
  const std::string cube =
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
      "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
  MeshReport report;
  Result<IndexedMesh> mesh = load(dir.write("cube.obj", cube), &report);
  ASSERT_TRUE(mesh) << mesh.status().message();
  EXPECT_EQ(report.input_faces, 6u);
  EXPECT_EQ(report.polygons_triangulated, 6u);
  EXPECT_EQ(mesh->num_triangles(), 12u);
  EXPECT_EQ(report.topology.genus, 0);
  EXPECT_EQ(report.topology.num_boundary_loops, 0u);

  const std::string ell =
      "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\n"
      "f 1 2 3 4 5 6\n";
  mesh = load(dir.write("ell.obj", ell), &report);
  ASSERT_TRUE(mesh) << mesh.status().message();
  ASSERT_EQ(mesh->num_triangles(), 4u);
  EXPECT_EQ(report.degenerate_faces_removed, 0u);
  double area = 0.0;
  for (const Triangle& t : mesh->triangles) {
    const glm::dvec3 a = mesh->positions[t[0]], b = mesh->positions[t[1]],
                     c = mesh->positions[t[2]];
    const double z = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    EXPECT_GT(z, 0.0);  // every triangle keeps the polygon's orientation
    area += 0.5 * z;
  }
  EXPECT_DOUBLE_EQ(area, 3.0);
  EXPECT_EQ(report.topology.num_boundary_loops, 1u);
  EXPECT_EQ(report.topology.boundary_loops[0].size(), 6u);
}

TEST(MeshIo, ObjVariantsInTheWildLoadTheTetrahedron) {
  // Texture and normal references, relative indices (vertices interleaved with faces too),
  // colour and w after the coordinates, groups and materials, tabs and CRLF line ends.
  TempDir dir;
  const std::string v = "v 0 0 0\nv 1.5 0 0\nv 0 1.25 0\nv 0 0 0.375\n";
  const std::string vt = "vt 0 0\nvt 1 0\nvt 0 1\nvt 1 1\n";
  const std::vector<std::pair<std::string, std::string>> variants = {
      {"v/vt/vn", v + vt +
                      "vn 0 0 1\nf 1/1/1 3/3/1 2/2/1\nf 1/1/1 2/2/1 4/4/1\n"
                      "f 2/2/1 3/3/1 4/4/1\nf 1/1/1 4/4/1 3/3/1\n"},
      {"v//vn", v + "vn 0 0 1\nf 1//1 3//1 2//1\nf 1//1 2//1 4//1\nf 2//1 3//1 4//1\n"
                    "f 1//1 4//1 3//1\n"},
      {"v/vt", v + vt + "f 1/1 3/3 2/2\nf 1/1 2/2 4/4\nf 2/2 3/3 4/4\nf 1/1 4/4 3/3\n"},
      {"relative v/vt/vn", v + vt +
                               "vn 0 0 1\nf -4/-4/-1 -2/-2/-1 -3/-3/-1\n"
                               "f -4/-4/-1 -3/-3/-1 -1/-1/-1\nf -3/-3/-1 -2/-2/-1 -1/-1/-1\n"
                               "f -4/-4/-1 -1/-1/-1 -2/-2/-1\n"},
      {"interleaved relative",
       "v 0 0 0\nv 1.5 0 0\nv 0 1.25 0\nf -3 -1 -2\nv 0 0 0.375\nf -4 -3 -1\nf -3 -2 -1\n"
       "f -4 -1 -2\n"},
      {"colour and w",
       "v 0 0 0 1 0 0\nv 1.5 0 0 0 1 0\nv 0 1.25 0 0 0 1\nv 0 0 0.375 1.0\n"
       "f 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n"},
      {"groups", "mtllib t.mtl\no tetra\n" + v +
                     "g side\nusemtl red\ns 1\nf 1 3 2\nf 1 2 4\n"
                     "s off\nf 2 3 4\nf 1 4 3\n"},
      {"tabs and CRLF",
       "v\t0 0 0\r\nv 1.5\t0 0\r\nv 0 1.25 0\r\nv 0 0 0.375\r\n"
       "f 1 3 2\r\nf\t1 2 4\r\nf 2 3 4\r\nf 1 4 3\r\n"},
  };
  for (const auto& [what, text] : variants) {
    MeshReport report;
    Result<IndexedMesh> mesh = load(dir.write("variant.obj", text), &report);
    ASSERT_TRUE(mesh) << what << ": " << mesh.status().message();
    EXPECT_EQ(mesh->positions, tetrahedron().positions) << what;
    EXPECT_EQ(mesh->triangles, tetrahedron().triangles) << what;
    EXPECT_TRUE(report.warnings.empty()) << what;
  }
}

TEST(MeshIo, RefusesNaNAndInfinity) {
  TempDir dir;
  expect_load_error(dir.write("nan.obj", "v 0 0 0\nv 1 0 0\nv 0 nan 0\nf 1 2 3\n"),
                    StatusCode::kInvalidMesh, "line 3: vertex 2 has a NaN coordinate");
  expect_load_error(dir.write("inf.off", "OFF\n3 1 0\n0 0 0\n1 -inf 0\n0 1 0\n3 0 1 2\n"),
                    StatusCode::kInvalidMesh, "line 4: vertex 1 has an infinite coordinate");
  expect_load_error(
      dir.write("nan.ply",
                "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                "end_header\n0 0 0\n1 0 NaN\n0 1 0\n3 0 1 2\n"),
      StatusCode::kInvalidMesh, "line 11: vertex 1 has a NaN coordinate");
  IndexedMesh tetra = tetrahedron();
  tetra.positions[2].z = std::numeric_limits<double>::quiet_NaN();
  std::string ply = binary_ply(tetra, 4);
  expect_load_error(dir.write("nan_bin.ply", ply), StatusCode::kInvalidMesh,
                    "vertex 2 has a NaN z coordinate");
}

TEST(MeshIo, RefusesBadIndices) {
  TempDir dir;
  const std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  expect_load_error(dir.write("range.obj", v + "f 1 2 9\n"), StatusCode::kInvalidMesh,
                    "line 4: face 0 references vertex 8 of 3");
  expect_load_error(dir.write("zero.obj", v + "f 0 1 2\n"), StatusCode::kInvalidMesh,
                    "uses vertex index 0 (OBJ counts from 1)");
  expect_load_error(dir.write("repeat.obj", v + "f 1 2 3\nf 1 2 2 3\n"), StatusCode::kInvalidMesh,
                    "line 5: face 1 repeats vertex 1");
  expect_load_error(dir.write("range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"),
                    StatusCode::kInvalidMesh, "line 6: face 0 references vertex 3 of 3");
  expect_load_error(dir.write("repeat.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 1\n"),
                    StatusCode::kInvalidMesh, "face 0 repeats vertex 1");
  IndexedMesh tetra = tetrahedron();
  tetra.triangles[3][0] = 4000;
  expect_load_error(dir.write("range.ply", binary_ply(tetra, 4)), StatusCode::kInvalidMesh,
                    "face 3 references vertex 4000 of 4");
  // OBJ's relative indices work.
  Result<IndexedMesh> mesh = load(dir.write("relative.obj", v + "f -3 -2 -1\n"));
  ASSERT_TRUE(mesh) << mesh.status().message();
  EXPECT_EQ(mesh->triangles[0], (Triangle{0, 1, 2}));
}

TEST(MeshIo, RefusesFilesWithoutFaces) {
  TempDir dir;
  expect_load_error(dir.write("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"),
                    StatusCode::kInvalidMesh, "points.obj: the file has no faces");
  expect_load_error(dir.write("points.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"),
                    StatusCode::kInvalidMesh, "the file has no faces");
}

TEST(MeshIo, TruncatedFilesSayWhereTheyEnd) {
  TempDir dir;
  const std::string ply = binary_ply(tetrahedron(), 4);
  expect_load_error(dir.write("cut_faces.ply", ply.substr(0, ply.size() - 5)),
                    StatusCode::kParseError, "header declares 4 faces, file ends after 3");
  const size_t header = ply.find("end_header\n") + 11;
  expect_load_error(dir.write("cut_vertices.ply", ply.substr(0, header + 12 * 2 + 5)),
                    StatusCode::kParseError, "header declares 4 vertices, file ends after 2");
  const std::string off = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n";
  expect_load_error(dir.write("cut.off", off), StatusCode::kParseError,
                    "header declares 4 faces, file ends after 2");
  expect_load_error(dir.write("cut_line.off", off + "3 1 2"), StatusCode::kParseError,
                    "line 9: face 2 declares 3 corners, the line has 2");
  const std::string ascii_ply =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n3 0 1\n";
  expect_load_error(dir.write("cut_ascii.ply", ascii_ply), StatusCode::kParseError,
                    "header declares 1 faces, file ends after 0");
}

TEST(MeshIo, HugeDeclaredCountIsRefusedWithoutAllocating) {
  TempDir dir;
  std::string ply =
      "ply\nformat binary_little_endian 1.0\nelement vertex 2147483648\nproperty float x\n"
      "property float y\nproperty float z\nelement face 1\nproperty list uchar int "
      "vertex_indices\nend_header\n";
  ply.resize(std::max<size_t>(ply.size(), 100) + 8, '\0');
  expect_load_error(dir.write("huge.ply", ply), StatusCode::kParseError,
                    "header declares 2147483648 vertices, file ends after 0");
  expect_load_error(dir.write("huge.off", "OFF\n3 2000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
                    StatusCode::kParseError, "header declares 2000000000 faces, file ends after 1");
  std::string stl(80, '\0');
  put(stl, static_cast<uint32_t>(1u << 31));
  stl.resize(100, '\0');
  expect_load_error(dir.write("huge.stl", stl), StatusCode::kParseError,
                    "header declares 2147483648 triangles, file ends after 0");
}

TEST(MeshIo, RefusesEmptyUnknownAndMissingFiles) {
  TempDir dir;
  expect_load_error(dir.write("empty.obj", ""), StatusCode::kParseError,
                    "empty.obj: the file is empty");
  expect_load_error(dir.write("mesh.xyz", "v 0 0 0\n"), StatusCode::kUnsupported,
                    "unknown extension '.xyz'");
  expect_load_error(dir.file("missing.obj"), StatusCode::kIoError, "missing.obj");
  expect_load_error(dir.write("garbage.ply", "not a ply\n"), StatusCode::kParseError,
                    "no 'ply' magic");
  expect_load_error(dir.write("binary.off", "OFF BINARY\n"), StatusCode::kUnsupported,
                    "binary OFF");
  // A face list OpenMesh cannot skip goes to our own reader, which finds the body missing.
  expect_load_error(
      dir.write("list.ply",
                "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                "property list uchar float texcoord\nend_header\n"),
      StatusCode::kParseError, "list.ply: header declares 3 vertices, file ends after 0");
  // Declaring no faces: refused before OpenMesh's OFF reader, which misreads this header and
  // allocates without bound (found by fuzz_mesh_readers).
  expect_load_error(dir.write("none.off", "OFF 0 0\v12  krma"), StatusCode::kInvalidMesh,
                    "none.off: the file has no faces");
}

TEST(MeshIo, SaveFailureLeavesTheOldFileIntact) {
  TempDir dir;
  const std::string path = dir.file("keep.obj");
  ASSERT_TRUE(save_mesh(path, tetrahedron()).is_ok());
  const std::string before = read_text(path);
  // A mesh that cannot be saved: nothing is written.
  IndexedMesh bad = tetrahedron();
  bad.triangles[0][0] = 99;
  Status status = save_mesh(path, bad);
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  EXPECT_HAS_SUBSTR(status.message(), "face 0 references vertex 99 of 4");
  EXPECT_EQ(read_text(path), before);
  // The temporary file cannot be created (its names are taken by folders; this works as root
  // too, unlike a read-only folder): the save fails and the old file stays. The names count
  // up per process from 0; this process has saved far fewer than 1000 files so far.
  for (int counter = 0; counter < 1000; ++counter) {
    std::filesystem::create_directory(path + ".tmp-" + std::to_string(::getpid()) + "-" +
                                      std::to_string(counter));
  }
  status = save_mesh(path, tetrahedron(), SaveOptions());
  EXPECT_EQ(status.code(), StatusCode::kIoError);
  EXPECT_EQ(read_text(path), before);
  // Targets that cannot be written: a folder, a path through a regular file, a missing folder.
  std::filesystem::create_directory(dir.file("folder.ply"));
  EXPECT_EQ(save_mesh(dir.file("folder.ply"), tetrahedron()).code(), StatusCode::kIoError);
  EXPECT_EQ(save_mesh(path + "/inside.obj", tetrahedron()).code(), StatusCode::kIoError);
  EXPECT_EQ(save_mesh(dir.file("no/such/folder.obj"), tetrahedron()).code(), StatusCode::kIoError);
  EXPECT_EQ(save_mesh(dir.file("x.stl"), tetrahedron()).code(), StatusCode::kUnsupported);
  EXPECT_EQ(read_text(path), before);
}

}  // namespace
}  // namespace sww
