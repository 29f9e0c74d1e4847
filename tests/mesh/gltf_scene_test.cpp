// glTF files from the wild, written by the tests: a seamed cube (per-face vertices) welded into
// one closed surface, a scene of two transformed instances, required extensions that do not
// touch positions (a note) and those that do (Draco, meshopt and quantized positions decoded),
// a sparse accessor, and external URIs that leave the file's folder (refused).
#include <draco/compression/encode.h>
#include <draco/mesh/triangle_soup_mesh_builder.h>
#include <gtest/gtest.h>
#include <meshoptimizer.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <glm/common.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mesh/mesh_io.h"
#include "mesh_test_util.h"

namespace sww {
namespace {

using Bytes = std::vector<unsigned char>;

std::string base64(const Bytes& data) {
  static const char* const kDigits =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < data.size(); i += 3) {
    const size_t n = std::min<size_t>(3, data.size() - i);
    uint32_t v = static_cast<uint32_t>(data[i]) << 16;
    if (n > 1) v |= static_cast<uint32_t>(data[i + 1]) << 8;
    if (n > 2) v |= data[i + 2];
    out.push_back(kDigits[(v >> 18) & 63]);
    out.push_back(kDigits[(v >> 12) & 63]);
    out.push_back(n > 1 ? kDigits[(v >> 6) & 63] : '=');
    out.push_back(n > 2 ? kDigits[v & 63] : '=');
  }
  return out;
}

template <typename T>
void append(Bytes& out, T value) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  out.insert(out.end(), b, b + sizeof(T));
}

nlohmann::json buffer_json(const Bytes& data) {
  return {{"byteLength", data.size()},
          {"uri", "data:application/octet-stream;base64," + base64(data)}};
}

// A .gltf of the seamed cube: accessor 0 FLOAT VEC3 positions, accessor 1 UNSIGNED_SHORT
// indices, one mesh, one node.
nlohmann::json cube_gltf() {
  const IndexedMesh cube = test::seamed_cube();
  Bytes data;
  for (const glm::dvec3& p : cube.positions) {
    for (int k = 0; k < 3; ++k) append(data, static_cast<float>(p[k]));
  }
  const size_t index_offset = data.size();
  for (const Triangle& t : cube.triangles) {
    for (uint32_t v : t) append(data, static_cast<uint16_t>(v));
  }
  nlohmann::json j = {
      {"asset", {{"version", "2.0"}}},
      {"buffers", nlohmann::json::array({buffer_json(data)})},
      {"bufferViews",
       {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", index_offset}},
        {{"buffer", 0}, {"byteOffset", index_offset}, {"byteLength", data.size() - index_offset}}}},
      {"accessors",
       {{{"bufferView", 0}, {"componentType", 5126}, {"count", 24}, {"type", "VEC3"}},
        {{"bufferView", 1}, {"componentType", 5123}, {"count", 36}, {"type", "SCALAR"}}}},
      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}}}}}}},
      {"nodes", {{{"mesh", 0}}}},
      {"scenes", {{{"nodes", {0}}}}},
      {"scene", 0}};
  return j;
}

class GltfScene : public ::testing::Test {
 protected:
  Result<IndexedMesh> load(const nlohmann::json& j, const std::string& name = "scene.gltf") {
    return load_mesh(dir_.write(name, j.dump()), {}, &report_);
  }
  std::string notes() const {
    std::string text;
    for (const std::string& w : report_.warnings) text += w + "\n";
    return text;
  }
  void expect_closed_cubes(const Result<IndexedMesh>& mesh, size_t cubes) {
    ASSERT_TRUE(mesh) << mesh.status().message();
    EXPECT_EQ(mesh->num_vertices(), 8 * cubes);
    EXPECT_EQ(mesh->num_triangles(), 12 * cubes);
    EXPECT_EQ(report_.topology.num_components, cubes);
    EXPECT_EQ(report_.topology.num_boundary_loops, 0u);
    EXPECT_EQ(report_.topology.genus, 0);
  }

  test::TempDir dir_;
  MeshReport report_;
};

TEST_F(GltfScene, SeamedCubeWeldsIntoOneClosedSurface) {
  expect_closed_cubes(load(cube_gltf()), 1);
  EXPECT_HAS_SUBSTR(notes(), "welded 16 seam vertices");
}

TEST_F(GltfScene, TwoNodesPlaceTwoTransformedInstances) {
  nlohmann::json j = cube_gltf();
  // Node 1 moves its child 5 along x and turns it a quarter about z; node 2 doubles it.
  j["nodes"] = {{{"mesh", 0}},
                {{"translation", {5, 0, 0}},
                 {"rotation", {0, 0, 0.70710678118654752, 0.70710678118654752}},
                 {"children", {2}}},
                {{"mesh", 0}, {"scale", {2, 2, 2}}}};
  j["scenes"][0]["nodes"] = {0, 1};
  const Result<IndexedMesh> mesh = load(j);
  expect_closed_cubes(mesh, 2);
  glm::dvec3 lo(1e9), hi(-1e9);
  for (size_t v = 8; v < mesh->num_vertices(); ++v) {
    lo = glm::min(lo, mesh->positions[v]);
    hi = glm::max(hi, mesh->positions[v]);
  }
  EXPECT_NEAR(lo.x, 3.0, 1e-12);
  EXPECT_NEAR(hi.x, 5.0, 1e-12);
  EXPECT_NEAR(lo.y, 0.0, 1e-12);
  EXPECT_NEAR(hi.y, 2.0, 1e-12);
  EXPECT_NEAR(hi.z, 2.0, 1e-12);
  // A mirroring node keeps the faces outward: still a consistently oriented closed cube.
  j["nodes"][2]["scale"] = {-1, 1, 1};
  expect_closed_cubes(load(j), 2);
  EXPECT_EQ(report_.faces_flipped, 0u);
  // Without a default scene every root node is read.
  j.erase("scene");
  expect_closed_cubes(load(j), 2);
}

TEST_F(GltfScene, MaterialExtensionsAreIgnoredWithANote) {
  nlohmann::json j = cube_gltf();
  j["extensionsUsed"] = {"KHR_materials_pbrSpecularGlossiness", "KHR_texture_transform"};
  j["extensionsRequired"] = j["extensionsUsed"];
  expect_closed_cubes(load(j), 1);
  EXPECT_HAS_SUBSTR(notes(),
                    "ignored the required extensions KHR_materials_pbrSpecularGlossiness, "
                    "KHR_texture_transform");
}

TEST_F(GltfScene, QuantizedPositionsAreDequantizedThenPlaced) {
  // KHR_mesh_quantization: normalized UNSIGNED_SHORT positions (stride 8), scaled by the node.
  nlohmann::json j = cube_gltf();
  Bytes data;
  for (const glm::dvec3& p : test::seamed_cube().positions) {
    for (int k = 0; k < 3; ++k) append(data, static_cast<uint16_t>(p[k] * 65535));
    append(data, uint16_t{0});
  }
  j["buffers"].push_back(buffer_json(data));
  j["bufferViews"].push_back(
      {{"buffer", 1}, {"byteOffset", 0}, {"byteLength", data.size()}, {"byteStride", 8}});
  j["accessors"][0] = {{"bufferView", 2},
                       {"componentType", 5123},
                       {"normalized", true},
                       {"count", 24},
                       {"type", "VEC3"}};
  j["nodes"][0]["scale"] = {2, 2, 2};
  j["extensionsUsed"] = {"KHR_mesh_quantization"};
  j["extensionsRequired"] = {"KHR_mesh_quantization"};
  const Result<IndexedMesh> mesh = load(j);
  expect_closed_cubes(mesh, 1);
  for (const glm::dvec3& p : mesh->positions) {
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(p[k] == 0.0 || p[k] == 2.0) << p[k];
  }
}

TEST_F(GltfScene, SparseAccessorSubstitutesPositions) {
  // Accessor 0 without a bufferView (zeros), every vertex substituted from sparse values.
  nlohmann::json j = cube_gltf();
  Bytes indices;
  for (uint16_t i = 0; i < 24; ++i) append(indices, i);
  j["buffers"].push_back(buffer_json(indices));
  j["bufferViews"].push_back({{"buffer", 1}, {"byteOffset", 0}, {"byteLength", indices.size()}});
  j["accessors"][0].erase("bufferView");
  j["accessors"][0]["sparse"] = {{"count", 24},
                                 {"indices", {{"bufferView", 2}, {"componentType", 5123}}},
                                 {"values", {{"bufferView", 0}}}};
  expect_closed_cubes(load(j), 1);
  // A sparse index beyond the accessor is refused, naming it.
  j["accessors"][0]["count"] = 20;
  const Result<IndexedMesh> bad = load(j);
  ASSERT_FALSE(bad);
  EXPECT_HAS_SUBSTR(bad.status().message(), "sparse index 20 is 20, beyond its 20 elements");
}

TEST_F(GltfScene, DracoPrimitiveIsDecoded) {
  const IndexedMesh cube = test::seamed_cube();
  draco::TriangleSoupMeshBuilder builder;
  builder.Start(static_cast<int>(cube.num_triangles()));
  const int attribute =
      builder.AddAttribute(draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32);
  for (size_t f = 0; f < cube.num_triangles(); ++f) {
    float corners[3][3];
    for (size_t c = 0; c < 3; ++c) {
      for (int k = 0; k < 3; ++k)
        corners[c][k] = static_cast<float>(cube.positions[cube.triangles[f][c]][k]);
    }
    builder.SetAttributeValuesForFace(attribute, draco::FaceIndex(static_cast<uint32_t>(f)),
                                      corners[0], corners[1], corners[2]);
  }
  std::unique_ptr<draco::Mesh> mesh = builder.Finalize();
  ASSERT_TRUE(mesh);
  draco::Encoder encoder;
  draco::EncoderBuffer encoded;
  ASSERT_TRUE(encoder.EncodeMeshToBuffer(*mesh, &encoded).ok());
  const Bytes data(encoded.data(), encoded.data() + encoded.size());
  const uint32_t id =
      mesh->attribute(mesh->GetNamedAttributeId(draco::GeometryAttribute::POSITION))->unique_id();
  nlohmann::json j = cube_gltf();
  j["buffers"] = nlohmann::json::array({buffer_json(data)});
  j["bufferViews"] =
      nlohmann::json::array({{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", data.size()}}});
  j["accessors"] = {{{"componentType", 5126}, {"count", mesh->num_points()}, {"type", "VEC3"}},
                    {{"componentType", 5123}, {"count", 36}, {"type", "SCALAR"}}};
  j["meshes"][0]["primitives"][0]["extensions"] = {
      {"KHR_draco_mesh_compression", {{"bufferView", 0}, {"attributes", {{"POSITION", id}}}}}};
  j["extensionsUsed"] = {"KHR_draco_mesh_compression"};
  j["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  expect_closed_cubes(load(j), 1);
  // Damaged Draco data is refused, naming the extension.
  Bytes damaged = data;
  damaged.resize(damaged.size() / 2);
  j["buffers"] = nlohmann::json::array({buffer_json(damaged)});
  j["bufferViews"][0]["byteLength"] = damaged.size();
  const Result<IndexedMesh> bad = load(j);
  ASSERT_FALSE(bad);
  EXPECT_HAS_SUBSTR(bad.status().message(), "KHR_draco_mesh_compression");
}

TEST_F(GltfScene, MeshoptBufferViewsAreDecoded) {
  const IndexedMesh cube = test::seamed_cube();
  std::vector<float> vertices;
  for (const glm::dvec3& p : cube.positions) {
    for (int k = 0; k < 3; ++k) vertices.push_back(static_cast<float>(p[k]));
  }
  std::vector<unsigned int> indices;
  for (const Triangle& t : cube.triangles) indices.insert(indices.end(), t.begin(), t.end());
  Bytes vb(meshopt_encodeVertexBufferBound(24, 12));
  vb.resize(meshopt_encodeVertexBuffer(vb.data(), vb.size(), vertices.data(), 24, 12));
  Bytes ib(meshopt_encodeIndexBufferBound(36, 24));
  ib.resize(meshopt_encodeIndexBuffer(ib.data(), ib.size(), indices.data(), 36));
  Bytes data = vb;
  data.insert(data.end(), ib.begin(), ib.end());
  nlohmann::json j = cube_gltf();
  // Buffer 1 is the fall-back the compressed views stand for (zeros here).
  j["buffers"] = {buffer_json(data), buffer_json(Bytes(24 * 12 + 36 * 4, 0))};
  const auto ext = [](size_t offset, size_t length, int stride, int count, const char* mode) {
    return nlohmann::json{{"EXT_meshopt_compression",
                           {{"buffer", 0},
                            {"byteOffset", offset},
                            {"byteLength", length},
                            {"byteStride", stride},
                            {"count", count},
                            {"mode", mode}}}};
  };
  j["bufferViews"] = {{{"buffer", 1},
                       {"byteOffset", 0},
                       {"byteLength", 288},
                       {"byteStride", 12},
                       {"extensions", ext(0, vb.size(), 12, 24, "ATTRIBUTES")}},
                      {{"buffer", 1},
                       {"byteOffset", 288},
                       {"byteLength", 144},
                       {"extensions", ext(vb.size(), ib.size(), 4, 36, "TRIANGLES")}}};
  j["accessors"][1]["componentType"] = 5125;
  j["extensionsUsed"] = {"EXT_meshopt_compression"};
  j["extensionsRequired"] = {"EXT_meshopt_compression"};
  expect_closed_cubes(load(j), 1);
}

TEST_F(GltfScene, UrisLeavingTheFolderAreRefused) {
  const std::filesystem::path inside = dir_.file("models");
  std::filesystem::create_directories(inside);
  const std::string outside = dir_.write("outside.bin", std::string(300, '\0'));
  std::filesystem::create_symlink(outside, inside / "link.bin");
  nlohmann::json j = cube_gltf();
  for (const auto& [uri, why] :
       {std::pair<std::string, std::string>{"/etc/passwd", "'/etc/passwd', an absolute path"},
        {"../outside.bin", "'../outside.bin', which climbs out of the glTF file's folder"},
        {"sub/../../outside.bin", "which climbs out"},
        {"link.bin", "'link.bin', a symbolic link to"}}) {
    j["buffers"][0]["uri"] = uri;
    const Result<IndexedMesh> mesh = load(j, "models/scene.gltf");
    ASSERT_FALSE(mesh) << uri;
    EXPECT_EQ(mesh.status().code(), StatusCode::kUnsupported) << mesh.status().message();
    EXPECT_HAS_SUBSTR(mesh.status().message(), why);
  }
}

}  // namespace
}  // namespace sww
