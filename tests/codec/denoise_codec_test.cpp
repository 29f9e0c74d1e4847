// The denoiser in the stream: the header carries the code, the decoder applies it last (whole
// and byte by byte, bit for bit what the encoder's replay gives), a damaged code is refused, and
// the encoder flags it where it lowers the error: on a CAD part (fandisk) by a fifth.
#include <gtest/gtest.h>

#include <vector>

#include "bitstream/container.h"
#include "codec/lift_fit.h"
#include "codec/rate_control.h"
#include "codec/sharpen_fit.h"
#include "codec/stream_decoder.h"
#include "codec/surface_probe.h"
#include "codec/swingwrapper_codec.h"
#include "geometry/denoise.h"
#include "mesh/mesh_io.h"
#include "metrics/surface_distance.h"
#include "sharpen/sharpen.h"
#include "support/retile_support.h"
#include "support/swg_files.h"
#include "support/synthetic_meshes.h"
#include "support/test_support.h"

namespace sww {
namespace {

constexpr uint8_t kCode = denoise_code(5, 2, 1);

std::vector<uint8_t> encode_with(const RetileResult& r, uint8_t lift, uint8_t sharpen,
                                 uint8_t denoise) {
  SwingWrapperEncodeOptions options;
  options.angle_bits = 8;
  options.lift = lift;
  options.sharpen = sharpen;
  options.denoise = denoise;
  Result<std::vector<uint8_t>> file = encode_swingwrapper(r, options);
  EXPECT_TRUE(file.is_ok()) << file.status().message();
  return file.is_ok() ? *file : std::vector<uint8_t>{};
}

using test::payload_of;

TEST(DenoiseCodec, DecoderAppliesTheHeadersCodeLastBitForBit) {
  const RetileResult r = test::retile_or_die(test::grid_cube(4), 1200);
  for (uint8_t sharpen : {uint8_t{0}, sharpen_code(56, SharpenPlan::kCreasesThenFaces)}) {
    const std::vector<uint8_t> file = encode_with(r, 20, sharpen, kCode);
    const std::vector<uint8_t> payload = payload_of(file);
    Result<SwingWrapperHeader> h =
        parse_swingwrapper_header(payload.data(), payload.size(), payload.size());
    ASSERT_TRUE(h.is_ok()) << h.status().message();
    EXPECT_EQ(h->denoise, kCode);
    EXPECT_EQ(h->sharpen, sharpen);
    EXPECT_EQ(h->angle_bits, 8);
    Result<IndexedMesh> decoded = decode_swg(file);
    ASSERT_TRUE(decoded.is_ok()) << decoded.status().message();
    const IndexedMesh expected = decoded_mesh(r, 20, sharpen, kCode);
    EXPECT_TRUE(test::same_mesh(*decoded, expected));
    EXPECT_FALSE(test::same_mesh(*decoded, decoded_mesh(r, 20, sharpen, 0)))
        << "the code moved the vertices";
    StreamDecoder stream;
    for (uint8_t byte : file) ASSERT_TRUE(stream.feed(&byte, 1).is_ok());
    ASSERT_TRUE(stream.done());
    EXPECT_TRUE(test::same_mesh(stream.mesh(), expected));
    EXPECT_EQ(file.size(), encode_with(r, 20, sharpen, 0).size() + 1)
        << "the flag costs one header byte";
  }
}

TEST(DenoiseCodec, DamagedCodesAreRefused) {
  const RetileResult r = test::retile_or_die(test::grid_cube(4), 800);
  std::vector<uint8_t> payload = payload_of(encode_with(r, 0, 0, kCode));
  ASSERT_NE(payload[1] & 0x20, 0);
  for (uint8_t bad : {uint8_t{0}, uint8_t{0x30}}) {
    std::vector<uint8_t> damaged = payload;
    damaged[2] = bad;
    Result<SwingWrapperHeader> h =
        parse_swingwrapper_header(damaged.data(), damaged.size(), damaged.size());
    ASSERT_FALSE(h.is_ok()) << "code " << int(bad);
    EXPECT_EQ(h.status().code(), StatusCode::kCorruptData);
    EXPECT_NE(h.status().message().find("denois"), std::string::npos) << h.status().message();
  }
  Result<SwingWrapperHeader> cut = parse_swingwrapper_header(payload.data(), 2, payload.size());
  ASSERT_FALSE(cut.is_ok());
  EXPECT_EQ(cut.status().code(), StatusCode::kTruncated);
}

double l2(const IndexedMesh& input, const IndexedMesh& decoded) {
  Result<SurfaceDistance> d = measure_surface_distance(input, decoded);
  EXPECT_TRUE(d.is_ok()) << d.status().message();
  return d.is_ok() ? d->symmetric.rms : 0;
}

// A CAD part at 4,000 B with the encoder's own choices (every last step decided).
Result<TargetSizeResult> encode_at_4000(const IndexedMesh& input) {
  TargetSizeOptions target;
  target.target_bytes = 4000;
  return encode_to_size(input, SwingWrapperEncodeSettings{}, target);
}

// Measured at 4,000 B (k = 6, sharpened): 0.0321 % of the diagonal without the denoiser,
// 0.0256 % with it (0.80x). The noise of the angles is most of the error on the flat parts.
TEST(DenoiseCodec, FlaggedOnACadPartAndLowersItsError) {
  SWW_REQUIRE_MODEL(path, "fandisk.obj");
  Result<IndexedMesh> input = load_mesh(path.string(), {}, nullptr);
  ASSERT_TRUE(input.is_ok()) << input.status().message();
  Result<TargetSizeResult> r = encode_at_4000(*input);
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  const SwingWrapperEncodeStats& s = r->best.stats;
  ASSERT_NE(s.denoise, 0) << "fandisk gains from the denoiser";
  EXPECT_LT(r->best.denoise.rms_after, r->best.denoise.rms_before);
  Result<IndexedMesh> decoded = decode_swg(r->best.file);
  ASSERT_TRUE(decoded.is_ok()) << decoded.status().message();
  EXPECT_TRUE(
      test::same_mesh(*decoded, decoded_mesh(r->best.retiled, s.lift, s.sharpen, s.denoise)));
  const double with = l2(*input, *decoded);
  const double without = l2(*input, decoded_mesh(r->best.retiled, s.lift, s.sharpen, 0));
  EXPECT_LT(with, 0.88 * without) << with << " against " << without;
}

// With sharpening flagged the encoder weighs its last steps with the lift and without it, and
// keeps what ends closer to M: the file's choice is the better of the two by the probe. Fandisk
// at 4,000 B: 0.0235% before this choice, 0.0219% now.
TEST(DenoiseCodec, LiftIsDroppedWhenTheSharpenedPartIsCloserWithoutIt) {
  SWW_REQUIRE_MODEL(path, "fandisk.obj");
  Result<IndexedMesh> input = load_mesh(path.string(), {}, nullptr);
  ASSERT_TRUE(input.is_ok()) << input.status().message();
  Result<SurfaceProbe> probe = SurfaceProbe::build(*input);
  ASSERT_TRUE(probe.is_ok());
  // One size (the test runs under the sanitizers too): at 4,000 B the same retiling sharpened
  // is closer to M without the lift.
  Result<TargetSizeResult> r = encode_at_4000(*input);
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  const SwingWrapperEncodeStats& s = r->best.stats;
  ASSERT_NE(s.sharpen, 0) << "fandisk is sharpened";
  const double chosen =
      probe->symmetric_error(decoded_mesh(r->best.retiled, s.lift, s.sharpen, s.denoise));
  // The other branch, its sharpening and denoising decided the same way: no lift if the file
  // has one, else the lift fitted to the retiling.
  SwingWrapperEncodeOptions other;
  SwingWrapperEncodeSettings refit;
  refit.auto_lift = false;
  other.lift = s.lift != 0 ? 0 : fit_lift_code(*probe, without_holes(r->best.retiled));
  ASSERT_NE(other.lift, s.lift);
  SharpenFit sharpen;
  DenoiseFit denoise;
  ASSERT_TRUE(fit_last_steps(*input, refit, r->best.retiled, other, &sharpen, &denoise).is_ok());
  const double alternative = probe->symmetric_error(
      decoded_mesh(r->best.retiled, other.lift, other.sharpen, other.denoise));
  EXPECT_LE(chosen, alternative * (1 + 1e-9)) << "lift " << int{s.lift};
}

// Issue 12's bits goal: at about 7,000 triangles of the bunny, 5-bit angles with the lift and
// the denoiser cost at most 1.7 bits per triangle in all for an L2 no worse than the 6-bit coder
// without them (2.09 bits). Measured: 1.66 bits, 0.0900 % against 0.0943 % of the diagonal.
TEST(DenoiseCodec, FiveBitAnglesWithLastStepsBeatSixBitsBelowOnePointSevenBits) {
  SWW_REQUIRE_MODEL(path, "glmark2-bunny.obj");
  Result<IndexedMesh> input = load_mesh(path.string(), {}, nullptr);
  ASSERT_TRUE(input.is_ok()) << input.status().message();
  auto encode = [&](int bits, bool last_steps) {
    SwingWrapperEncodeSettings settings;
    settings.retile.edge_length = 0.054;
    settings.auto_angle_bits = false;
    settings.retile.angle_bits = bits;
    settings.auto_lift = settings.auto_sharpen = settings.auto_denoise = last_steps;
    Result<SwingWrapperEncoding> e = encode_mesh_swingwrapper(*input, settings);
    EXPECT_TRUE(e.is_ok()) << e.status().message();
    return e;
  };
  Result<SwingWrapperEncoding> six = encode(6, false), five = encode(5, true);
  ASSERT_TRUE(six.is_ok() && five.is_ok());
  const auto bits_per_triangle = [](const SwingWrapperEncoding& e) {
    return 8.0 * static_cast<double>(e.file.size()) / static_cast<double>(e.stats.triangles);
  };
  EXPECT_GT(five->stats.triangles, 6500u);
  EXPECT_LT(five->stats.triangles, 8000u);
  EXPECT_LE(bits_per_triangle(*five), 1.7);
  EXPECT_GT(bits_per_triangle(*six), 2.0);
  EXPECT_NE(five->stats.denoise, 0);
  Result<IndexedMesh> a = decode_swg(six->file), b = decode_swg(five->file);
  ASSERT_TRUE(a.is_ok() && b.is_ok());
  EXPECT_LT(l2(*input, *b), l2(*input, *a));
}

TEST(DenoiseCodec, SmoothSphereGetsNoWorse) {
  const IndexedMesh sphere = test::sphere(4);
  SwingWrapperEncodeSettings settings;
  settings.retile.edge_length = edge_length_for_triangles(sphere, 600);
  Result<SwingWrapperEncoding> e = encode_mesh_swingwrapper(sphere, settings);
  ASSERT_TRUE(e.is_ok()) << e.status().message();
  EXPECT_LE(e->denoise.rms_after, e->denoise.rms_before);
  if (e->stats.denoise == 0) {
    EXPECT_EQ(e->denoise.rms_after, e->denoise.rms_before);
  }
}

}  // namespace
}  // namespace sww
