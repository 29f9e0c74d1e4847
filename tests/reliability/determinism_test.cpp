// Determinism: the same input and options give the same .swg bytes on every run and in every
// build. The CRC-32 of the whole file of fixed inputs is pinned here; the release and the
// sanitizer (ASan + UBSan, RelWithDebInfo) trees run this same test, so both must produce
// exactly these bytes.
//
// A deliberate format or encoder change updates the golden values below in the same commit
// (print them with --gtest_also_run_disabled_tests --gtest_filter=*PrintGolden*).
#include <gtest/gtest.h>

#include <cstdio>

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
// commit (print them with the disabled PrintGolden test).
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

TEST(Determinism, LosslessGoldenBytesInEveryBuild) {
  const Encoded e = encode_fixed_inputs();
  EXPECT_EQ(e.lossless_torus.size(), kTorusSize);
  EXPECT_EQ(crc(e.lossless_torus), kTorusCrc);
  EXPECT_EQ(e.lossless_q16.size(), kSphereQ16Size);
  EXPECT_EQ(crc(e.lossless_q16), kSphereQ16Crc);
  // The dummy vertices and fans that close the holes are part of the stream.
  EXPECT_EQ(e.lossless_holes.size(), kHolesSize);
  EXPECT_EQ(crc(e.lossless_holes), kHolesCrc);
}

TEST(Determinism, SwingWrapperGoldenBytesInEveryBuild) {
  if (kSwingWrapperSize == 0) GTEST_SKIP() << "SwingWrapper golden values not pinned yet";
  const std::vector<uint8_t> file = test::small_swingwrapper_file();
  EXPECT_EQ(file.size(), kSwingWrapperSize)
      << "the SwingWrapper encoder or retiler output changed: update the golden values";
  EXPECT_EQ(crc(file), kSwingWrapperCrc);
}

TEST(Determinism, DISABLED_PrintGolden) {
  const Encoded e = encode_fixed_inputs();
  const std::vector<uint8_t> sw = test::small_swingwrapper_file();
  std::printf(
      "torus %zu 0x%08X\nsphere_q16 %zu 0x%08X\nholes %zu 0x%08X\nswingwrapper %zu 0x%08X\n",
      e.lossless_torus.size(), crc(e.lossless_torus), e.lossless_q16.size(), crc(e.lossless_q16),
      e.lossless_holes.size(), crc(e.lossless_holes), sw.size(), crc(sw));
}

}  // namespace
}  // namespace sww
