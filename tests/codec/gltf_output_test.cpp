// glTF output of decoded shared models: the .glb and .gltf that save_mesh() writes for a decoded
// .swg read back with tinygltf alone as the decoded mesh, positions rounded to float, same
// triangles in the same order.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cctype>
#include <filesystem>

#include "codec/lossless_codec.h"
#include "codec/stream_decoder.h"
#include "mesh/mesh_io.h"
#include "support/gltf_reader.h"
#include "support/test_support.h"

namespace sww {
namespace {

class GltfOutput : public ::testing::TestWithParam<std::string> {};

TEST_P(GltfOutput, DecodedModelReadsBackWithTinygltf) {
  SWW_REQUIRE_MODEL(path, GetParam());
  Result<IndexedMesh> mesh = load_mesh(path.string(), {}, nullptr);
  ASSERT_TRUE(mesh) << mesh.status().message();
  Result<std::vector<uint8_t>> file = encode_lossless(*mesh, LosslessEncodeOptions{});
  ASSERT_TRUE(file) << file.status().message();
  Result<IndexedMesh> decoded = decode_swg(*file);
  ASSERT_TRUE(decoded) << decoded.status().message();
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("sww_gltf_" + std::to_string(::getpid()) + "_" +
                                                    fs::path(GetParam()).stem().string());
  fs::create_directories(dir);
  for (const char* ext : {".glb", ".gltf"}) {
    const std::string out = (dir / (std::string("decoded") + ext)).string();
    ASSERT_TRUE(save_mesh(out, *decoded).is_ok()) << ext;
    test::GltfFile gltf;
    ASSERT_TRUE(test::read_gltf_file(out, std::string(ext) == ".glb", gltf)) << ext;
    EXPECT_EQ(gltf.triangles.size(), decoded->num_triangles()) << ext;
    EXPECT_EQ(gltf.triangles, decoded->triangles) << ext;
    EXPECT_EQ(gltf.positions, test::float_positions(decoded->positions)) << ext;
  }
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(SharedModels, GltfOutput,
                         ::testing::Values("spot.obj", "glmark2-bunny.obj"),
                         [](const auto& param_info) {
                           std::string name = param_info.param;
                           for (char& c : name)
                             c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return name;
                         });

}  // namespace
}  // namespace sww
