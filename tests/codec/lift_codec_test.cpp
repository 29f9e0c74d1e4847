// The lift in the stream: the header carries its strength, the decoder applies it last (whole
// and byte by byte, bit for bit what apply_lift() gives on the encoder's M'), holes' rims stay
// put, bad headers are refused, and the fitted strength lowers the error on real models.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <map>

#include "bitstream/container.h"
#include "codec/lift_fit.h"
#include "codec/rate_control.h"
#include "codec/sharpen_fit.h"
#include "codec/stream_decoder.h"
#include "codec/surface_probe.h"
#include "codec/swingwrapper_codec.h"
#include "geometry/lift.h"
#include "mesh/mesh_io.h"
#include "metrics/surface_distance.h"
#include "retile/retiler.h"
#include "support/retile_support.h"
#include "support/synthetic_meshes.h"
#include "support/test_support.h"

namespace sww {
namespace {

using test::retile_or_die;

std::vector<uint8_t> encode_with_lift(const RetileResult& r, uint8_t lift) {
  SwingWrapperEncodeOptions options;
  options.angle_bits = 8;
  options.lift = lift;
  Result<std::vector<uint8_t>> file = encode_swingwrapper(r, options);
  EXPECT_TRUE(file.is_ok()) << file.status().message();
  return file.is_ok() ? *file : std::vector<uint8_t>{};
}

// M' as the encoder has it, lifted by `lift` the way the decoder must (no sharpening).
IndexedMesh lifted(const RetileResult& r, uint8_t lift) {
  return decoded_mesh(r, lift, 0);
}

size_t differing_positions(const IndexedMesh& a, const IndexedMesh& b) {
  EXPECT_EQ(a.positions.size(), b.positions.size());
  size_t differing = 0;
  for (size_t v = 0; v < std::min(a.positions.size(), b.positions.size()); ++v) {
    differing += std::memcmp(&a.positions[v], &b.positions[v], sizeof(glm::dvec3)) != 0 ? 1 : 0;
  }
  return differing;
}

TEST(Lift, DecoderAppliesTheHeadersStrengthBitForBit) {
  const RetileResult r = retile_or_die(test::sphere(5), 800);
  const std::vector<uint8_t> file = encode_with_lift(r, 77);
  Result<ContainerView> view = parse_container(file.data(), file.size());
  ASSERT_TRUE(view.is_ok()) << view.status().message();
  Result<SwingWrapperHeader> h =
      parse_swingwrapper_header(view->payload, view->payload_size, view->payload_size);
  ASSERT_TRUE(h.is_ok()) << h.status().message();
  EXPECT_EQ(h->lift, 77);
  EXPECT_EQ(h->angle_bits, 8);
  Result<IndexedMesh> decoded = decode_swg(file);
  ASSERT_TRUE(decoded.is_ok()) << decoded.status().message();
  EXPECT_EQ(decoded->triangles, r.mesh.triangles);
  EXPECT_EQ(differing_positions(*decoded, lifted(r, 77)), 0u);
  EXPECT_EQ(differing_positions(*decoded, without_holes(r)), r.mesh.num_vertices());
  // Byte by byte: the same mesh once the last byte is in.
  StreamDecoder stream;
  for (uint8_t byte : file) ASSERT_TRUE(stream.feed(&byte, 1).is_ok());
  ASSERT_TRUE(stream.done());
  EXPECT_EQ(differing_positions(stream.mesh(), *decoded), 0u);
}

TEST(Lift, NoLiftIsTheStreamWithoutIt) {
  const RetileResult r = retile_or_die(test::sphere(4), 500);
  const std::vector<uint8_t> plain = encode_with_lift(r, 0), with = encode_with_lift(r, 1);
  EXPECT_EQ(with.size(), plain.size() + 1) << "the lift costs one header byte";
  Result<IndexedMesh> decoded = decode_swg(plain);
  ASSERT_TRUE(decoded.is_ok());
  EXPECT_EQ(differing_positions(*decoded, without_holes(r)), 0u);
}

TEST(Lift, RimsOfHolesStayWhereTheyWere) {
  Result<IndexedMesh> mesh =
      load_mesh((test::assets_dir() / "sphere_3holes.obj").string(), {}, nullptr);
  ASSERT_TRUE(mesh.is_ok()) << mesh.status().message();
  const RetileResult r = retile_or_die(*mesh, 900);
  Result<IndexedMesh> decoded = decode_swg(encode_with_lift(r, 100));
  ASSERT_TRUE(decoded.is_ok()) << decoded.status().message();
  const IndexedMesh plain = without_holes(r);
  EXPECT_EQ(differing_positions(*decoded, lifted(r, 100)), 0u);
  // Vertices on a rim (an edge with one face) did not move; interior ones did.
  std::vector<int> edge_faces_at(plain.num_vertices(), 0);
  std::map<std::pair<uint32_t, uint32_t>, int> edges;
  for (const Triangle& t : plain.triangles) {
    for (size_t k = 0; k < 3; ++k) ++edges[std::minmax(t[k], t[(k + 1) % 3])];
  }
  size_t rim = 0;
  for (const auto& [edge, faces] : edges) {
    if (faces != 1) continue;
    for (uint32_t v : {edge.first, edge.second}) {
      ++rim;
      EXPECT_EQ(std::memcmp(&decoded->positions[v], &plain.positions[v], sizeof(glm::dvec3)), 0)
          << "rim vertex " << v << " moved";
    }
  }
  EXPECT_GT(rim, 10u);
}

TEST(Lift, HeaderRefusesAFlagWithoutStrength) {
  const RetileResult r = retile_or_die(test::sphere(3), 200);
  std::vector<uint8_t> file = encode_with_lift(r, 9);
  Result<ContainerView> view = parse_container(file.data(), file.size());
  ASSERT_TRUE(view.is_ok());
  // The strength byte follows the angle-bits byte (no sizing parameters here).
  std::vector<uint8_t> payload(view->payload, view->payload + view->payload_size);
  ASSERT_EQ(payload[1], 8 | 0x80);
  ASSERT_EQ(payload[2], 9);
  payload[2] = 0;
  Result<IndexedMesh> decoded = decode_swg(wrap_container(ContainerMode::kSwingWrapper, payload));
  ASSERT_FALSE(decoded.is_ok());
  EXPECT_EQ(decoded.status().code(), StatusCode::kCorruptData);
  EXPECT_NE(decoded.status().message().find("lift"), std::string::npos)
      << decoded.status().message();
}

TEST(Lift, FittedStrengthHalvesTheChordalErrorOfASphere) {
  const IndexedMesh sphere = test::sphere(6);  // 32,768 faces: M is nearly the true sphere
  const RetileResult r = retile_or_die(sphere, 600);
  Result<SurfaceProbe> probe = SurfaceProbe::build(sphere);
  ASSERT_TRUE(probe.is_ok()) << probe.status().message();
  const uint8_t code = fit_lift_code(*probe, without_holes(r));
  EXPECT_GT(code, 0.15 * kLiftSteps);
  EXPECT_LT(code, 0.5 * kLiftSteps);
  MeasureOptions measure;
  measure.samples_per_direction = 100'000;
  Result<SurfaceDistance> before = measure_surface_distance(sphere, without_holes(r), measure);
  Result<SurfaceDistance> after = measure_surface_distance(sphere, lifted(r, code), measure);
  ASSERT_TRUE(before.is_ok() && after.is_ok());
  EXPECT_LT(after->symmetric.rms, 0.6 * before->symmetric.rms)
      << before->symmetric.rms << " -> " << after->symmetric.rms;
}

// Rate-distortion on a real model at a fixed size: deterministic, so pinned as a bound.
TEST(Lift, LowersTheErrorOfARealModelAtTheSameSize) {
  SWW_REQUIRE_MODEL(path, "rocker-arm.obj");
  Result<IndexedMesh> mesh = load_mesh(path.string(), {}, nullptr);
  ASSERT_TRUE(mesh.is_ok()) << mesh.status().message();
  TargetSizeOptions size;
  size.target_bytes = 1000;
  double rms[2] = {0, 0};
  for (int with_lift = 0; with_lift < 2; ++with_lift) {
    SwingWrapperEncodeSettings settings;
    settings.auto_lift = with_lift == 1;
    settings.auto_sharpen = false;  // the lift alone
    Result<TargetSizeResult> r = encode_to_size(*mesh, settings, size);
    ASSERT_TRUE(r.is_ok()) << r.status().message();
    EXPECT_TRUE(r->within_tolerance) << r->note;
    EXPECT_EQ(r->best.stats.lift != 0, with_lift == 1);
    Result<IndexedMesh> decoded = decode_swg(r->best.file);
    ASSERT_TRUE(decoded.is_ok()) << decoded.status().message();
    Result<SurfaceDistance> d = measure_surface_distance(*mesh, *decoded);
    ASSERT_TRUE(d.is_ok());
    rms[with_lift] = d->symmetric.rms_pct;
  }
  EXPECT_LT(rms[1], 0.9 * rms[0]) << "L2 " << rms[0] << "% without the lift, " << rms[1]
                                  << "% with";
}

}  // namespace
}  // namespace sww
