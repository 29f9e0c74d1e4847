// Hostile and broken meshes: the loader, the lossless encoder (core API, no loader in front)
// and the command-line tool each name the problem and where it is; the tool exits non-zero.
//
// Files come from assets/broken/ (see assets/README.md) or are written here for the cases the
// assets do not cover (infinite coordinate, duplicate face, isolated vertex, a cut OBJ, a cut
// PLY triangle strip).
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "codec/stream_decoder.h"
#include "mesh/mesh_io.h"
#include "reliability_util.h"

namespace sww {
namespace {

namespace fs = std::filesystem;

struct BrokenCase {
  const char* name;   // asset in assets/broken/, or a file written from `text`
  const char* text;   // null for an asset
  const char* what;   // must appear in the message: the problem
  const char* where;  // must appear in the message: the element or line
};

const BrokenCase kCases[] = {
    {"nonmanifold_edge.obj", nullptr, "non-manifold edge", "edge (0, 1)"},
    {"bowtie_vertex.obj", nullptr, "non-manifold vertex", "vertex 0"},
    {"moebius.obj", nullptr, "not orientable", "faces 11 and 12"},
    {"nan_coord.obj", nullptr, "NaN", "line 6: vertex 4"},
    {"index_out_of_range.obj", nullptr, "references vertex 6 of 4", "line 9"},
    {"repeated_index.obj", nullptr, "repeats vertex", "line 10: face 4"},
    {"no_faces.obj", nullptr, "no faces", "no_faces.obj"},
    {"truncated.ply", nullptr, "file ends after", "12 faces"},
    {"infinite.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 inf\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n",
     "infinite coordinate", "line 4: vertex 3"},
    {"duplicate_face.obj",
     "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\nf 2 3 4\n",
     "duplicate face", "face 4 repeats face 3"},
    {"cut_in_the_middle.obj",
     "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3", "has 2 corners",
     "line 8: face 3"},
    {"huge_exponent.obj",
     "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 -1e400\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n",
     "not a number", "line 4: vertex 3"},
    {"cut_strip.ply",
     "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
     "property float z\nelement tristrips 1\nproperty list int int vertex_indices\nend_header\n"
     "0 0 0\n1 0 0\n0 1 0\n0 0 1\n6 0 2 1 3\n",
     "declares 6 entries, the file ends after 4", "line 14: tristrips 0"},
    {"negative_index.obj",
     "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 -9\n",
     "relative index -9", "line 8: face 3"},
};

class BrokenFile : public ::testing::TestWithParam<BrokenCase> {
 protected:
  fs::path path_of(const BrokenCase& c) {
    if (c.text == nullptr) return test::assets_dir() / "broken" / c.name;
    dir_ = test::scratch_dir(std::string("broken_") + c.name);
    const fs::path path = dir_ / c.name;
    std::ofstream(path, std::ios::binary) << c.text;
    return path;
  }
  fs::path dir_;
};

TEST_P(BrokenFile, LoaderNamesTheProblemAndWhere) {
  const BrokenCase& c = GetParam();
  Result<IndexedMesh> mesh = load_mesh(path_of(c).string(), LoadOptions{}, nullptr);
  ASSERT_FALSE(mesh.is_ok());
  const std::string& message = mesh.status().message();
  EXPECT_NE(message.find(c.what), std::string::npos) << message;
  EXPECT_NE(message.find(c.where), std::string::npos) << message;
}

TEST_P(BrokenFile, CliFailsNonZeroWithTheMessage) {
  const BrokenCase& c = GetParam();
  if (!fs::exists(test::bin_dir() / "swingwrapper")) GTEST_SKIP() << "swingwrapper not built";
  const fs::path input = path_of(c);
  const fs::path dir = test::scratch_dir(std::string("cli_") + c.name);
  const test::CliRun run = test::run_cli(
      "retile '" + input.string() + "' -o '" + (dir / "out.obj").string() + "' --length 0.1", dir);
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.err.find("swingwrapper: error: " + input.string()), std::string::npos) << run.err;
  EXPECT_NE(run.err.find(c.what), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(dir / "out.obj"));
}

INSTANTIATE_TEST_SUITE_P(Reliability, BrokenFile, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<BrokenCase>& param) {
                           std::string name = param.param.name;
                           for (char& ch : name) {
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           }
                           return name;
                         });

// A .swg file cut in the middle, or with its mode byte changed: `decode` names the problem,
// exits non-zero and writes nothing.
TEST(HostileMesh, CliDecodeOfDamagedSwg) {
  if (!fs::exists(test::bin_dir() / "swingwrapper")) GTEST_SKIP() << "swingwrapper not built";
  const fs::path dir = test::scratch_dir("cli_decode");
  const std::vector<uint8_t> file = test::small_lossless_file();
  ASSERT_GT(file.size(), 40u);
  struct Damage {
    const char* name;
    std::vector<uint8_t> bytes;
    const char* expected;
  };
  std::vector<uint8_t> flipped = file;
  flipped[5] ^= 1;  // lossless -> swingwrapper: a valid mode, caught by the CRC
  const Damage cases[] = {
      {"cut.swg", std::vector<uint8_t>(file.begin(), file.begin() + 40), "bytes, 24 remain"},
      {"mode.swg", flipped, "CRC mismatch"},
  };
  for (const Damage& d : cases) {
    const fs::path input = dir / d.name;
    std::ofstream(input, std::ios::binary)
        .write(reinterpret_cast<const char*>(d.bytes.data()), static_cast<long>(d.bytes.size()));
    const fs::path out = dir / "out.obj";
    const test::CliRun run =
        test::run_cli("decode '" + input.string() + "' -o '" + out.string() + "'", dir);
    EXPECT_NE(run.exit_code, 0) << d.name;
    EXPECT_NE(run.err.find("swingwrapper: error: " + input.string()), std::string::npos) << run.err;
    EXPECT_NE(run.err.find(d.expected), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(out)) << d.name;
  }
}

// Mixed polygons are valid: triangulated, not refused.
TEST(HostileMesh, MixedPolygonsLoadAsTriangles) {
  MeshReport report;
  Result<IndexedMesh> mesh = load_mesh(
      (test::assets_dir() / "broken" / "mixed_polygons.obj").string(), LoadOptions{}, &report);
  ASSERT_TRUE(mesh.is_ok()) << mesh.status().message();
  EXPECT_EQ(mesh->num_triangles(), 6u);
  EXPECT_EQ(report.polygons_triangulated, 2u);
}

// The loader drops isolated vertices and says so; the encoder, given them directly, refuses.
TEST(HostileMesh, IsolatedVertex) {
  const fs::path dir = test::scratch_dir("isolated");
  const fs::path path = dir / "isolated.obj";
  std::ofstream(path) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 5 5 5\n"
                         "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  MeshReport report;
  Result<IndexedMesh> mesh = load_mesh(path.string(), LoadOptions{}, &report);
  ASSERT_TRUE(mesh.is_ok()) << mesh.status().message();
  EXPECT_EQ(mesh->num_vertices(), 4u);
  ASSERT_FALSE(report.warnings.empty());
  EXPECT_NE(report.warnings[0].find("unreferenced vertex"), std::string::npos);

  IndexedMesh raw = test::tetrahedron();
  raw.positions.push_back({5, 5, 5});
  Result<std::vector<uint8_t>> file = encode_lossless(raw, {});
  ASSERT_FALSE(file.is_ok());
  EXPECT_NE(file.status().message().find("vertex 4 is not used by any face"), std::string::npos)
      << file.status().message();
}

// The core API without the loader: each hostile mesh is refused with a message naming it.
TEST(HostileMesh, EncoderRefusesWhatTheLoaderWouldCatch) {
  struct Case {
    const char* label;
    IndexedMesh mesh;
    const char* expected;
  };
  std::vector<Case> cases;
  cases.push_back({"no faces", IndexedMesh{test::tetrahedron().positions, {}}, "no faces"});
  IndexedMesh nan = test::tetrahedron();
  nan.positions[2].y = std::nan("");
  cases.push_back({"NaN", nan, "vertex 2 has a non-finite coordinate"});
  IndexedMesh inf = test::tetrahedron();
  inf.positions[1].z = -HUGE_VAL;
  cases.push_back({"infinity", inf, "vertex 1 has a non-finite coordinate"});
  IndexedMesh out_of_range = test::tetrahedron();
  out_of_range.triangles[3][1] = 9;
  cases.push_back({"index out of range", out_of_range, "face 3 references vertex 9 of 4"});
  IndexedMesh repeated = test::tetrahedron();
  repeated.triangles[2] = {1, 1, 3};
  cases.push_back({"repeated index", repeated, "repeats vertex 1"});
  IndexedMesh fin = test::tetrahedron();
  fin.positions.push_back({1, 1, 1});
  fin.triangles.push_back({0, 1, 4});
  cases.push_back({"non-manifold edge", fin, "non-manifold edge (0, 1) is shared by 3 faces"});
  IndexedMesh duplicate = test::tetrahedron();
  duplicate.triangles.push_back(duplicate.triangles[0]);
  cases.push_back({"duplicate face", duplicate, "edge"});
  IndexedMesh bowtie;
  bowtie.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
  bowtie.triangles = {{0, 1, 2}, {0, 3, 4}};
  cases.push_back({"non-manifold vertex", bowtie, "non-manifold vertices, e.g. vertex 0"});
  IndexedMesh flipped = test::tetrahedron();
  std::swap(flipped.triangles[0][0], flipped.triangles[0][1]);
  cases.push_back({"inconsistent orientation", flipped, "inconsistent orientation at edge"});
  for (const Case& c : cases) {
    Result<std::vector<uint8_t>> file = encode_lossless(c.mesh, {});
    ASSERT_FALSE(file.is_ok()) << c.label;
    EXPECT_NE(file.status().code(), StatusCode::kOk);
    EXPECT_NE(file.status().message().find(c.expected), std::string::npos)
        << c.label << ": " << file.status().message();
  }
}

// A high-valence vertex (a cone over a 1500-gon, closed by a second apex): every face comes
// back; fans longer than the old 1024-corner walk limit lost faces on decoding.
TEST(HostileMesh, HighValenceVerticesRoundTrip) {
  constexpr uint32_t kRim = 1500;
  IndexedMesh cone;
  for (uint32_t i = 0; i < kRim; ++i) {
    const double a = 2 * 3.14159265358979323846 * i / kRim;
    cone.positions.push_back({std::cos(a), std::sin(a), 0});
  }
  cone.positions.push_back({0, 0, 1});
  cone.positions.push_back({0, 0, -1});
  for (uint32_t i = 0; i < kRim; ++i) {
    const uint32_t j = (i + 1) % kRim;
    cone.triangles.push_back({i, j, kRim});
    cone.triangles.push_back({j, i, kRim + 1});
  }
  Result<std::vector<uint8_t>> file = encode_lossless(cone, {});
  ASSERT_TRUE(file.is_ok()) << file.status().message();
  Result<IndexedMesh> decoded = decode_swg(*file);
  ASSERT_TRUE(decoded.is_ok()) << decoded.status().message();
  EXPECT_EQ(decoded->num_triangles(), cone.num_triangles());
  EXPECT_TRUE(test::well_formed(*decoded));
}

}  // namespace
}  // namespace sww
