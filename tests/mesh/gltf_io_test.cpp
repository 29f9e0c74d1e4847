// glTF output and input: the layout our writer emits as tinygltf reads it (one TRIANGLES
// primitive, FLOAT VEC3 positions with min/max, index type by vertex count, buffer-view targets,
// 4-byte alignment, a self-contained .gltf), round trips through load_mesh(), atomic writes, and
// hostile files (made by editing the JSON of a valid one), each refused with its problem named.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mesh/mesh_io.h"
#include "mesh_test_util.h"
#include "support/gltf_reader.h"

namespace sww {
namespace {

using test::TempDir;

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// A tetrahedron whose coordinates are not exact in float, so that the rounding shows.
IndexedMesh inexact_tetrahedron() {
  IndexedMesh mesh = test::tetrahedron();
  for (glm::dvec3& p : mesh.positions) p = p * 0.1 + glm::dvec3(1.0 / 3.0, -0.7, 2.2);
  return mesh;
}

// A mesh of `n` vertices (at least 3) whose one triangle uses the last vertex; not a valid
// surface, but saveable, to probe the index type.
IndexedMesh many_vertices(size_t n) {
  IndexedMesh mesh;
  for (size_t i = 0; i < n; ++i) mesh.positions.emplace_back(static_cast<double>(i), 0.5, 0.25);
  const auto last = static_cast<uint32_t>(n - 1);
  mesh.triangles = {{0, 1, last}};
  return mesh;
}

class GltfLayout : public ::testing::TestWithParam<std::string> {};

TEST_P(GltfLayout, OneTrianglePrimitiveWithBoundsTargetsAndAlignment) {
  TempDir dir;
  const std::string path = dir.file("tetra" + GetParam());
  const IndexedMesh mesh = inexact_tetrahedron();
  ASSERT_TRUE(save_mesh(path, mesh).is_ok());
  test::GltfFile file;
  ASSERT_TRUE(test::read_gltf_file(path, GetParam() == ".glb", file));
  const tinygltf::Model& m = file.model;
  EXPECT_EQ(m.asset.version, "2.0");
  EXPECT_EQ(m.asset.generator, "SwingWrapper");
  ASSERT_EQ(m.buffers.size(), 1u);
  EXPECT_EQ(m.buffers[0].data.size() % 4, 0u);
  const tinygltf::Primitive& primitive = m.meshes[0].primitives[0];
  EXPECT_EQ(primitive.mode, TINYGLTF_MODE_TRIANGLES);
  const tinygltf::Accessor& position = m.accessors.at(primitive.attributes.at("POSITION"));
  EXPECT_EQ(position.componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
  EXPECT_EQ(position.type, TINYGLTF_TYPE_VEC3);
  const tinygltf::Accessor& indices = m.accessors.at(static_cast<size_t>(primitive.indices));
  EXPECT_EQ(indices.componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  EXPECT_EQ(indices.type, TINYGLTF_TYPE_SCALAR);
  EXPECT_EQ(m.bufferViews.at(static_cast<size_t>(position.bufferView)).target,
            TINYGLTF_TARGET_ARRAY_BUFFER);
  EXPECT_EQ(m.bufferViews.at(static_cast<size_t>(indices.bufferView)).target,
            TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  for (const tinygltf::BufferView& view : m.bufferViews) EXPECT_EQ(view.byteOffset % 4, 0u);
  // Positions are the doubles rounded to float, and min/max bound exactly those floats.
  const auto rounded = test::float_positions(mesh.positions);
  EXPECT_EQ(file.positions, rounded);
  EXPECT_EQ(file.triangles, mesh.triangles);
  ASSERT_EQ(position.minValues.size(), 3u);
  ASSERT_EQ(position.maxValues.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    float lo = rounded[0][k], hi = rounded[0][k];
    for (const auto& p : rounded) lo = std::min(lo, p[k]), hi = std::max(hi, p[k]);
    EXPECT_EQ(position.minValues[k], static_cast<double>(lo)) << k;
    EXPECT_EQ(position.maxValues[k], static_cast<double>(hi)) << k;
  }
  // One node showing the mesh, in the default scene.
  ASSERT_EQ(m.scenes.size(), 1u);
  EXPECT_EQ(m.defaultScene, 0);
  ASSERT_EQ(m.nodes.size(), 1u);
  EXPECT_EQ(m.nodes[0].mesh, 0);
}

INSTANTIATE_TEST_SUITE_P(Formats, GltfLayout, ::testing::Values(".glb", ".gltf"),
                         [](const auto& param_info) { return param_info.param.substr(1); });

TEST(GltfIo, GltfIsOneSelfContainedFile) {
  TempDir dir;
  const std::string path = dir.file("tetra.gltf");
  ASSERT_TRUE(save_mesh(path, inexact_tetrahedron()).is_ok());
  const nlohmann::json j = nlohmann::json::parse(read_text(path));
  ASSERT_EQ(j["buffers"].size(), 1u);
  const std::string uri = j["buffers"][0]["uri"].get<std::string>();
  EXPECT_EQ(uri.rfind("data:application/octet-stream;base64,", 0), 0u) << uri.substr(0, 60);
  size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.file(""))) {
    files += entry.is_regular_file() ? 1 : 0;
  }
  EXPECT_EQ(files, 1u);
  const std::string glb = dir.file("tetra.glb");
  ASSERT_TRUE(save_mesh(glb, inexact_tetrahedron()).is_ok());
  EXPECT_EQ(read_text(glb).substr(0, 4), "glTF");
}

TEST(GltfIo, IndexTypeFollowsTheVertexCount) {
  TempDir dir;
  for (size_t n : {size_t{65535}, size_t{65536}}) {
    const std::string path = dir.file("many" + std::to_string(n) + ".glb");
    const IndexedMesh mesh = many_vertices(n);
    ASSERT_TRUE(save_mesh(path, mesh).is_ok());
    test::GltfFile file;
    ASSERT_TRUE(test::read_gltf_file(path, true, file));
    const tinygltf::Primitive& primitive = file.model.meshes[0].primitives[0];
    EXPECT_EQ(
        file.model.accessors.at(static_cast<size_t>(primitive.indices)).componentType,
        n <= 65535 ? TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT : TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        << n;
    EXPECT_EQ(file.triangles, mesh.triangles) << n;
    EXPECT_EQ(file.positions.size(), n);
  }
}

TEST(GltfIo, LoadMeshReadsBackTheFloatRoundedMesh) {
  TempDir dir;
  const IndexedMesh mesh = inexact_tetrahedron();
  for (const char* ext : {".glb", ".gltf", ".GLB"}) {
    const std::string path = dir.file(std::string("tetra") + ext);
    ASSERT_TRUE(save_mesh(path, mesh).is_ok()) << ext;
    MeshReport report;
    Result<IndexedMesh> loaded = load_mesh(path, {}, &report);
    ASSERT_TRUE(loaded) << loaded.status().message();
    EXPECT_EQ(test::float_positions(loaded->positions), test::float_positions(mesh.positions));
    for (const glm::dvec3& p : loaded->positions) {
      EXPECT_EQ(p.x, static_cast<double>(static_cast<float>(p.x)));
    }
    EXPECT_EQ(loaded->triangles, mesh.triangles) << ext;
    EXPECT_TRUE(report.warnings.empty()) << report.warnings.front();
  }
}

TEST(GltfIo, FailedWriteLeavesNoFile) {
  TempDir dir;
  const std::string missing = dir.file("no_such_folder/tetra.glb");
  Status status = save_mesh(missing, inexact_tetrahedron());
  EXPECT_EQ(status.code(), StatusCode::kIoError);
  EXPECT_HAS_SUBSTR(status.message(), "no_such_folder/tetra.glb: cannot create");
  EXPECT_FALSE(std::filesystem::exists(missing));
  // A mesh that cannot be written leaves the previous file as it was, and no temporary file.
  const std::string keep = dir.write("keep.gltf", "previous contents");
  status = save_mesh(keep, IndexedMesh{});
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  EXPECT_HAS_SUBSTR(status.message(), "keep.gltf: ");
  EXPECT_EQ(read_text(keep), "previous contents");
  size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.file(""))) {
    files += entry.is_regular_file() ? 1 : 0;
  }
  EXPECT_EQ(files, 1u);
}

// Hostile and unusual files, made by editing the JSON of a valid .gltf of the tetrahedron:
// accessor 0 is POSITION (4 vertices), accessor 1 the 12 indices.
class GltfInput : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string path = dir_.file("valid.gltf");
    ASSERT_TRUE(save_mesh(path, inexact_tetrahedron()).is_ok());
    json_ = nlohmann::json::parse(read_text(path));
  }

  std::string write(const nlohmann::json& j, const std::string& name = "edited.gltf") const {
    return dir_.write(name, j.dump());
  }

  void expect_refused(const nlohmann::json& j, StatusCode code, const std::string& part) const {
    const std::string path = write(j);
    Result<IndexedMesh> mesh = load_mesh(path, {}, nullptr);
    ASSERT_FALSE(mesh) << "loaded";
    EXPECT_EQ(mesh.status().code(), code) << mesh.status().message();
    EXPECT_HAS_SUBSTR(mesh.status().message(), path + ": ");
    EXPECT_HAS_SUBSTR(mesh.status().message(), part);
  }

  TempDir dir_;
  nlohmann::json json_;
};

TEST_F(GltfInput, NotGltf) {
  const std::string text = dir_.write("text.gltf", "{ this is not json");
  Result<IndexedMesh> mesh = load_mesh(text, {}, nullptr);
  ASSERT_FALSE(mesh);
  EXPECT_EQ(mesh.status().code(), StatusCode::kParseError);
  EXPECT_HAS_SUBSTR(mesh.status().message(), text + ": not a valid glTF JSON file");
  const std::string glb = dir_.file("tetra.glb");
  ASSERT_TRUE(save_mesh(glb, inexact_tetrahedron()).is_ok());
  const std::string bytes = read_text(glb);
  for (size_t keep : {size_t{3}, size_t{12}, size_t{30}, bytes.size() / 2, bytes.size() - 4}) {
    const std::string cut = dir_.write("cut.glb", bytes.substr(0, keep));
    mesh = load_mesh(cut, {}, nullptr);
    ASSERT_FALSE(mesh) << keep;
    EXPECT_HAS_SUBSTR(mesh.status().message(), cut + ": ");
  }
  const std::string empty = dir_.write("empty.glb", "");
  EXPECT_FALSE(load_mesh(empty, {}, nullptr));
}

// Every prefix of a .glb, and the file with any one byte changed, loads or fails with a message;
// never crashes (run under ASan in the sanitizer tree).
TEST_F(GltfInput, EveryPrefixAndByteFlipFailsCleanly) {
  const std::string glb = dir_.file("tetra.glb");
  ASSERT_TRUE(save_mesh(glb, inexact_tetrahedron()).is_ok());
  const std::string bytes = read_text(glb);
  for (size_t keep = 1; keep < bytes.size(); ++keep) {
    const std::string cut = dir_.write("cut.glb", bytes.substr(0, keep));
    Result<IndexedMesh> mesh = load_mesh(cut, {}, nullptr);
    ASSERT_FALSE(mesh) << keep;
    EXPECT_HAS_SUBSTR(mesh.status().message(), cut + ": ");
  }
  for (size_t at = 0; at < bytes.size(); ++at) {
    std::string flipped = bytes;
    flipped[at] = static_cast<char>(flipped[at] ^ 0x5a);
    Result<IndexedMesh> mesh = load_mesh(dir_.write("flip.glb", flipped), {}, nullptr);
    if (!mesh) {
      EXPECT_FALSE(mesh.status().message().empty()) << at;
    }
  }
}

TEST_F(GltfInput, VersionOneIsRefused) {
  json_["asset"]["version"] = "1.0";
  expect_refused(json_, StatusCode::kUnsupported, "glTF version '1.0' (expected 2.x)");
}

TEST_F(GltfInput, IndexBeyondTheVertices) {
  json_["accessors"][0]["count"] = 3;
  json_["accessors"][0].erase("min");
  json_["accessors"][0].erase("max");
  expect_refused(json_, StatusCode::kInvalidMesh,
                 "mesh 0 primitive 0: index 5 is 3, beyond the 3 vertices");
}

TEST_F(GltfInput, AccessorPastItsBufferView) {
  json_["accessors"][1]["count"] = 1000000;
  expect_refused(json_, StatusCode::kParseError, "accessor 1 (1000000 elements");
  json_["accessors"][1]["count"] = 12;
  json_["accessors"][1]["byteOffset"] = 4000000000u;
  expect_refused(json_, StatusCode::kParseError, "runs past");
}

TEST_F(GltfInput, BufferViewPastItsBuffer) {
  json_["bufferViews"][1]["byteLength"] = 100000;
  expect_refused(json_, StatusCode::kParseError, "");
}

TEST_F(GltfInput, MissingOrWrongPositions) {
  nlohmann::json j = json_;
  j["meshes"][0]["primitives"][0]["attributes"].erase("POSITION");
  j["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 0;
  expect_refused(j, StatusCode::kParseError, "mesh 0 primitive 0: no POSITION attribute");
  j = json_;
  j["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 1;
  expect_refused(j, StatusCode::kUnsupported, "POSITION accessor 1 is not FLOAT VEC3");
  j = json_;
  j["meshes"][0]["primitives"][0]["indices"] = 0;
  expect_refused(j, StatusCode::kParseError, "indices accessor 0 is not an unsigned");
}

// Draco, meshopt and quantization are read (gltf_scene_test.cpp); an extension that places or
// changes positions otherwise is refused by name.
TEST_F(GltfInput, RequiredExtensionIsRefused) {
  json_["extensionsUsed"] = {"EXT_mesh_gpu_instancing", "KHR_materials_variants"};
  json_["extensionsRequired"] = {"EXT_mesh_gpu_instancing", "KHR_materials_variants"};
  expect_refused(json_, StatusCode::kUnsupported,
                 "requires the extension EXT_mesh_gpu_instancing, which the reader does not");
}

TEST_F(GltfInput, PointsAloneHaveNoTriangles) {
  json_["meshes"][0]["primitives"][0]["mode"] = 0;
  expect_refused(json_, StatusCode::kInvalidMesh,
                 "the file has no triangles (skipped 1 primitives of points, lines");
}

TEST_F(GltfInput, TrianglesNotAMultipleOfThree) {
  json_["accessors"][1]["count"] = 11;
  expect_refused(json_, StatusCode::kParseError, "11 indices for TRIANGLES");
}

// A square as a fan of its four corners, then as a strip; both give its two triangles, and a
// second primitive on the same POSITION accessor shares its vertices.
TEST_F(GltfInput, StripsFansAndSharedPositions) {
  const std::string square = dir_.file("square.gltf");
  IndexedMesh quad;
  quad.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  quad.triangles = {{0, 1, 2}, {0, 2, 3}};
  ASSERT_TRUE(save_mesh(square, quad).is_ok());
  nlohmann::json j = nlohmann::json::parse(read_text(square));
  // Without indices, a primitive runs over its vertices in order: fan 0 1 2 3.
  nlohmann::json fan = j;
  fan["meshes"][0]["primitives"][0].erase("indices");
  fan["meshes"][0]["primitives"][0]["mode"] = 6;
  Result<IndexedMesh> mesh = load_mesh(write(fan, "fan.gltf"), {}, nullptr);
  ASSERT_TRUE(mesh) << mesh.status().message();
  EXPECT_EQ(mesh->triangles, (std::vector<Triangle>{{1, 2, 0}, {2, 3, 0}}));
  // Strip 0 1 2 3: triangles (0 1 2) and (1 3 2), the spec's winding.
  nlohmann::json strip = fan;
  strip["meshes"][0]["primitives"][0]["mode"] = 5;
  mesh = load_mesh(write(strip, "strip.gltf"), {}, nullptr);
  ASSERT_TRUE(mesh) << mesh.status().message();
  EXPECT_EQ(mesh->num_triangles(), 2u);
  // Two primitives over one POSITION accessor: one triangle each, four shared vertices.
  nlohmann::json two = j;
  two["accessors"][1]["count"] = 3;
  nlohmann::json second = two["accessors"][1];
  second["byteOffset"] = 6;
  two["accessors"].push_back(second);
  two["meshes"][0]["primitives"].push_back(two["meshes"][0]["primitives"][0]);
  two["meshes"][0]["primitives"][1]["indices"] = 2;
  MeshReport report;
  mesh = load_mesh(write(two, "two.gltf"), {}, &report);
  ASSERT_TRUE(mesh) << mesh.status().message();
  EXPECT_EQ(mesh->num_vertices(), 4u);
  EXPECT_EQ(mesh->triangles, quad.triangles);
}

TEST_F(GltfInput, ExternalBufferBesideTheFile) {
  const std::string glb = dir_.file("tetra.glb");
  ASSERT_TRUE(save_mesh(glb, inexact_tetrahedron()).is_ok());
  test::GltfFile file;
  ASSERT_TRUE(test::read_gltf_file(glb, true, file));
  const std::vector<unsigned char>& data = file.model.buffers[0].data;
  dir_.write("tetra.bin", std::string(data.begin(), data.end()));
  json_["buffers"][0]["uri"] = "tetra.bin";
  Result<IndexedMesh> mesh = load_mesh(write(json_), {}, nullptr);
  ASSERT_TRUE(mesh) << mesh.status().message();
  EXPECT_EQ(mesh->triangles, inexact_tetrahedron().triangles);
  json_["buffers"][0]["uri"] = "missing.bin";
  expect_refused(json_, StatusCode::kParseError, "not a valid glTF JSON file");
}

}  // namespace
}  // namespace sww
