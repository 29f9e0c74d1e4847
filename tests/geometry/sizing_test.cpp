// The sizing field of the adaptive edge length (geometry/sizing.h): the cube root, the
// reference's log scale, the parameter checks, and the field's clamp and grading on a curved
// surface fed face by face.
#include "geometry/sizing.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/synthetic_meshes.h"

namespace sww {
namespace {

SizingParams adaptive_params() {
  SizingOptions o;
  o.strength = 1;
  o.range = 2;
  o.grading = 1.25;
  o.reference_curvature = 1;
  Result<SizingParams> p = sizing_params(o, 0.2);
  EXPECT_TRUE(p.is_ok()) << p.status().message();
  return p.is_ok() ? *p : SizingParams{};
}

TEST(Sizing, NewtonCubeRoot) {
  for (double c : {1e-6, 0.001, 0.3, 1.0, 2.0, 27.0, 1e6}) {
    EXPECT_NEAR(newton_cbrt(c), std::cbrt(c), 1e-14 * std::cbrt(c)) << c;
  }
  EXPECT_EQ(newton_cbrt(0), 0);
}

TEST(Sizing, ReferenceScale) {
  for (int code = 1; code <= 255; ++code) {
    const auto c = static_cast<uint8_t>(code);
    EXPECT_EQ(sizing_reference_code(sizing_reference_value(c)), c);
  }
  EXPECT_EQ(sizing_reference_value(160), 1.0);
  EXPECT_EQ(sizing_reference_value(152), 0.5);
}

TEST(Sizing, ParamsOutOfRangeAreRejected) {
  const SizingParams good = adaptive_params();
  EXPECT_TRUE(check_sizing_params(good).is_ok());
  EXPECT_TRUE(check_sizing_params(SizingParams{}).is_ok());  // strength 0: uniform
  auto with = [&](auto edit) {
    SizingParams p = good;
    edit(p);
    return check_sizing_params(p);
  };
  EXPECT_EQ(with([](SizingParams& p) { p.strength = 101; }).message(),
            "sizing strength must be in 0..100, got 101");
  EXPECT_EQ(with([](SizingParams& p) { p.range = 10; }).code(), StatusCode::kCorruptData);
  EXPECT_EQ(with([](SizingParams& p) { p.range = 81; }).code(), StatusCode::kCorruptData);
  EXPECT_EQ(with([](SizingParams& p) { p.reference = 0; }).code(), StatusCode::kCorruptData);
  EXPECT_EQ(with([](SizingParams& p) { p.grading = 0; }).code(), StatusCode::kCorruptData);
  EXPECT_EQ(with([](SizingParams& p) { p.grading = 65; }).code(), StatusCode::kCorruptData);
  EXPECT_EQ(with([](SizingParams& p) { p.rule = 3; }).code(), StatusCode::kCorruptData);
  EXPECT_TRUE(with([](SizingParams& p) { p.rule = 0x10; }).is_ok());  // kCodes
  // The retired combined signal, by name.
  EXPECT_EQ(with([](SizingParams& p) { p.rule = 0x20; }).code(), StatusCode::kUnsupported);
  EXPECT_EQ(with([](SizingParams& p) { p.rule = 0x20; }).message(),
            "sizing signal 'combined' (2) is no longer supported");
  EXPECT_TRUE(with([](SizingParams& p) { p.rule = 0x30; }).is_ok());  // kDerivedSteps
  EXPECT_TRUE(with([](SizingParams& p) { p.rule = 0x40; }).is_ok());  // matched angles
  EXPECT_EQ(with([](SizingParams& p) { p.rule = 0x80; }).code(), StatusCode::kCorruptData);
  SizingOptions o;
  o.strength = 1;
  EXPECT_EQ(sizing_params(o, 1).status().code(), StatusCode::kInvalidArgument);  // no reference
  o.reference_curvature = 1;
  o.range = 9;
  EXPECT_EQ(sizing_params(o, 1).status().code(), StatusCode::kInvalidArgument);
  o.strength = 0;
  EXPECT_FALSE(sizing_params(o, 1)->enabled());
}

// One bit more from L_g = 2^(1/4) L, one fewer from 2^(-1/4) L, within the bits' range.
TEST(Sizing, MatchedAngleBits) {
  const double q = std::sqrt(std::sqrt(2.0));  // 2^(1/4), rounded
  EXPECT_EQ(matched_angle_bits(1.0, 1.0, 6), 6);
  EXPECT_EQ(matched_angle_bits(1.1, 1.0, 6), 6);
  EXPECT_EQ(matched_angle_bits(0.9, 1.0, 6), 6);
  EXPECT_EQ(matched_angle_bits(1.2 * 0.5, 0.5, 6), 7);
  EXPECT_EQ(matched_angle_bits(0.8 * 0.5, 0.5, 6), 5);
  EXPECT_EQ(matched_angle_bits(1.02 * q, 1.0, 6), 7);
  EXPECT_EQ(matched_angle_bits(0.98 * q, 1.0, 6), 6);
  EXPECT_EQ(matched_angle_bits(2.8, 1.0, 6), 7);  // one bit at most
  EXPECT_EQ(matched_angle_bits(0.3, 1.0, kMinAngleBits), kMinAngleBits);
  EXPECT_EQ(matched_angle_bits(3.0, 1.0, kMaxAngleBits), kMaxAngleBits);
  SizingOptions o;
  o.strength = 1;
  o.reference_curvature = 1;
  o.match_angle_step = true;
  Result<SizingParams> p = sizing_params(o, 0.1);
  ASSERT_TRUE(p.is_ok()) << p.status().message();
  EXPECT_TRUE(p->matched_angles());
  o.match_angle_step = false;
  EXPECT_FALSE(sizing_params(o, 0.1)->matched_angles());
}

TEST(Sizing, UniformWhenOff) {
  SizingField field(SizingParams{}, 0.3);
  const IndexedMesh mesh = test::sphere(2);
  for (const Triangle& t : mesh.triangles) {
    field.add_face(t[0], t[1], t[2], mesh.positions[t[0]], mesh.positions[t[1]],
                   mesh.positions[t[2]]);
  }
  EXPECT_EQ(field.gate_length(0, 1, 2), 0.3);
}

// Faces of a sphere fed in order, each vertex's length from its first face's gate as the
// traversal would: every L_g within the clamp and within the grading of its gate's lengths.
TEST(Sizing, FieldIsClampedAndGraded) {
  const SizingParams params = adaptive_params();
  const double l = 0.2, g = 1 + params.grading / 64.0, half = std::sqrt(params.range / 10.0);
  for (double radius : {0.05, 1.0, 100.0}) {
    IndexedMesh mesh = test::sphere(3);
    for (glm::dvec3& p : mesh.positions) p *= radius;
    SizingField field(params, l);
    std::vector<bool> seen(mesh.num_vertices(), false);
    double lo = HUGE_VAL, hi = 0;
    for (const Triangle& t : mesh.triangles) {
      for (int k = 0; k < 3; ++k) {
        if (seen[t[k]]) continue;
        const uint32_t a = t[(k + 1) % 3], b = t[(k + 2) % 3];
        const double base = (field.vertex_length(a) + field.vertex_length(b)) / 2;
        const double lg = field.gate_length(a, b, t[k]);
        EXPECT_GE(lg, l / half * (1 - 1e-12));
        EXPECT_LE(lg, l * half * (1 + 1e-12));
        EXPECT_GE(lg, base / g * (1 - 1e-12));
        EXPECT_LE(lg, base * g * (1 + 1e-12));
        field.set_vertex_length(t[k], lg);
        seen[t[k]] = true;
        lo = std::min(lo, lg);
        hi = std::max(hi, lg);
      }
      field.add_face(t[0], t[1], t[2], mesh.positions[t[0]], mesh.positions[t[1]],
                     mesh.positions[t[2]]);
    }
    // A tight sphere is curved everywhere (short edges), a wide one flat (long ones).
    if (radius < 0.1) {
      EXPECT_LT(lo, l);
    }
    if (radius > 10) {
      EXPECT_GT(hi, l);
    }
  }
}

}  // namespace
}  // namespace sww
