// Determinism: the same input and options give the same .swg bytes on every run and in every
// build. The CRC-32 of the whole file of fixed inputs is pinned here; the release and the
// sanitizer (ASan + UBSan, RelWithDebInfo) trees run this same test, so both must produce
// exactly these bytes.
//
// A deliberate format or encoder change updates the golden values below in the same commit
// (a failing golden check prints the new size and CRC).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "bitstream/crc32.h"
#include "mesh/mesh_io.h"
#include "reliability_util.h"

namespace sww {
namespace {

struct Encoded {
  std::vector<uint8_t> lossless_torus;  // assets/torus_g1.obj, default options
  std::vector<uint8_t> lossless_q16;    // a synthetic sphere, 16 bits
  std::vector<uint8_t> lossless_holes;  // assets/sphere_3holes.obj: three boundary loops closed
};

// The asset `name` encoded losslessly with default options; empty, with a failure, if it cannot be.
std::vector<uint8_t> lossless_asset(const char* name) {
  Result<IndexedMesh> mesh =
      load_mesh((test::assets_dir() / name).string(), LoadOptions{}, nullptr);
  EXPECT_TRUE(mesh.is_ok()) << name << ": " << mesh.status().message();
  if (!mesh.is_ok()) return {};
  Result<std::vector<uint8_t>> file = encode_lossless(*mesh, {});
  EXPECT_TRUE(file.is_ok()) << name << ": " << file.status().message();
  return file.is_ok() ? *file : std::vector<uint8_t>{};
}

Encoded encode_fixed_inputs() {
  Encoded e;
  e.lossless_torus = lossless_asset("torus_g1.obj");
  LosslessEncodeOptions q16;
  q16.quantization_bits = 16;
  Result<std::vector<uint8_t>> sphere = encode_lossless(test::sphere(3), q16);
  if (sphere.is_ok()) e.lossless_q16 = *sphere;
  e.lossless_holes = lossless_asset("sphere_3holes.obj");
  return e;
}

uint32_t crc(const std::vector<uint8_t>& bytes) {
  return crc32(bytes.data(), bytes.size());
}

// Golden values: size and CRC-32 of each whole file. A format change updates them in the same
// commit (a failing check prints the new ones).
constexpr size_t kTorusSize = 2151;
constexpr uint32_t kTorusCrc = 0xB95DF2BEu;
constexpr size_t kSphereQ16Size = 1234;
constexpr uint32_t kSphereQ16Crc = 0x1A6CC614u;
constexpr size_t kHolesSize = 3768;
constexpr uint32_t kHolesCrc = 0x2E87B5D3u;
constexpr size_t kSwingWrapperSize = 137;
constexpr uint32_t kSwingWrapperCrc = 0xCD445626u;

TEST(Determinism, SameBytesOnEveryRun) {
  const Encoded first = encode_fixed_inputs();
  const Encoded second = encode_fixed_inputs();
  EXPECT_EQ(first.lossless_torus, second.lossless_torus);
  EXPECT_EQ(first.lossless_q16, second.lossless_q16);
  EXPECT_EQ(first.lossless_holes, second.lossless_holes);
}

TEST(Determinism, SwingWrapperSameBytesOnEveryRun) {
  const std::vector<uint8_t> first = test::small_swingwrapper_file();
  EXPECT_EQ(first, test::small_swingwrapper_file());
}

// "size 0xCRC" of a file, which a failing golden check prints: the values to pin after an
// intended format change.
std::string golden(const std::vector<uint8_t>& file) {
  char text[48];
  std::snprintf(text, sizeof text, "%zu 0x%08X", file.size(), crc(file));
  return text;
}

TEST(Determinism, LosslessGoldenBytesInEveryBuild) {
  const Encoded e = encode_fixed_inputs();
  EXPECT_EQ(e.lossless_torus.size(), kTorusSize) << golden(e.lossless_torus);
  EXPECT_EQ(crc(e.lossless_torus), kTorusCrc) << golden(e.lossless_torus);
  EXPECT_EQ(e.lossless_q16.size(), kSphereQ16Size) << golden(e.lossless_q16);
  EXPECT_EQ(crc(e.lossless_q16), kSphereQ16Crc) << golden(e.lossless_q16);
  // The dummy vertices and fans that close the holes are part of the stream.
  EXPECT_EQ(e.lossless_holes.size(), kHolesSize) << golden(e.lossless_holes);
  EXPECT_EQ(crc(e.lossless_holes), kHolesCrc) << golden(e.lossless_holes);
}

TEST(Determinism, SwingWrapperGoldenBytesInEveryBuild) {
  if (kSwingWrapperSize == 0) GTEST_SKIP() << "SwingWrapper golden values not pinned yet";
  const std::vector<uint8_t> file = test::small_swingwrapper_file();
  EXPECT_EQ(file.size(), kSwingWrapperSize)
      << "the SwingWrapper encoder or retiler output changed: update the golden values to "
      << golden(file);
  EXPECT_EQ(crc(file), kSwingWrapperCrc) << golden(file);
}

}  // namespace
}  // namespace sww
