// The dihedral-angle construction of C tips: gate frames, tip angles, the angle quantizer and
// place_tip() (round trips within half a quantization step, bit-for-bit determinism), and the
// height and lateral codes of tips on a hole's boundary.
#include "geometry/dihedral.h"

#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <random>

namespace sww {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The angle a - b wrapped into [-pi, pi].
double angle_difference(double a, double b) {
  double d = std::fmod(a - b, 2 * kPi);
  if (d > kPi) d -= 2 * kPi;
  if (d < -kPi) d += 2 * kPi;
  return d;
}

bool same_bits(const glm::dvec3& p, const glm::dvec3& q) {
  return std::memcmp(&p, &q, sizeof(glm::dvec3)) == 0;
}

void expect_orthonormal(const GateFrame& f) {
  EXPECT_NEAR(glm::length(f.e), 1.0, 1e-14);
  EXPECT_NEAR(glm::length(f.u), 1.0, 1e-14);
  EXPECT_NEAR(glm::length(f.w), 1.0, 1e-14);
  EXPECT_NEAR(glm::dot(f.e, f.u), 0.0, 1e-12);
  EXPECT_NEAR(glm::dot(f.e, f.w), 0.0, 1e-12);
  EXPECT_NEAR(glm::dot(f.u, f.w), 0.0, 1e-12);
  const glm::dvec3 exu = glm::cross(f.e, f.u);
  EXPECT_EQ(exu, f.w) << "w = e x u";
}

TEST(GateFrame, KnownFrame) {
  // The gate (0,0,0) -> (2,0,0) with the triangle behind it below, in the plane z = 0.
  const GateFrame f = gate_frame({0, 0, 0}, {2, 0, 0}, {1, -1, 0});
  EXPECT_EQ(f.mid, glm::dvec3(1, 0, 0));
  EXPECT_EQ(f.e, glm::dvec3(1, 0, 0));
  EXPECT_EQ(f.u, glm::dvec3(0, 1, 0)) << "u continues the triangle behind, flat";
  EXPECT_EQ(f.w, glm::dvec3(0, 0, 1));
}

TEST(GateFrame, OrthonormalAndAwayFromBehind) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coordinate(-3, 3);
  const auto point = [&] { return glm::dvec3(coordinate(rng), coordinate(rng), coordinate(rng)); };
  for (int i = 0; i < 200; ++i) {
    const glm::dvec3 a = point(), b = point(), behind = point();
    const GateFrame f = gate_frame(a, b, behind);
    SCOPED_TRACE(i);
    expect_orthonormal(f);
    EXPECT_NEAR(glm::length(f.mid - (a + b) * 0.5), 0.0, 1e-15);
    EXPECT_NEAR(glm::length(f.e - glm::normalize(b - a)), 0.0, 1e-14);
    EXPECT_LT(glm::dot(f.u, behind - f.mid), 0.0);
    // u lies in the plane of the triangle behind.
    EXPECT_NEAR(glm::dot(f.u, glm::normalize(glm::cross(b - a, behind - a))), 0.0, 1e-12);
  }
}

TEST(GateFrame, DegenerateInputsStillGiveAFrame) {
  // The vertex behind exactly on the gate's line: any u perpendicular to the gate.
  const GateFrame flat = gate_frame({0, 0, 0}, {2, 0, 0}, {5, 0, 0});
  expect_orthonormal(flat);
  EXPECT_EQ(flat.e, glm::dvec3(1, 0, 0));
  // A gate of zero length: e falls back to the x axis.
  const GateFrame zero = gate_frame({1, 2, 3}, {1, 2, 3}, {0, 0, 0});
  EXPECT_EQ(zero.e, glm::dvec3(1, 0, 0));
  expect_orthonormal(zero);
}

// The vertex behind on a diagonal gate's line: rounding leaves a residue of about 1e-16 where
// the component perpendicular to the gate should be 0, which an absolute threshold took for a
// direction (u = -e, w = 0: every tip on the gate's line). A residue this small relative to the
// distance behind gives the perpendicular frame, as an exactly collinear vertex does.
TEST(GateFrame, BehindOnADiagonalGateLineStillGivesAFrame) {
  for (const glm::dvec3& behind :
       {glm::dvec3(2, 2, 0), glm::dvec3(-3, -3, 0), glm::dvec3(0.5, 0.5, 0)}) {
    SCOPED_TRACE(testing::Message() << behind.x);
    expect_orthonormal(gate_frame({0, 0, 0}, {1, 1, 0}, behind));
  }
  // At scales from 1e-6 to 1e6, on a gate along no axis.
  for (const double scale : {1e-6, 1e-3, 1.0, 1e3, 1e6}) {
    SCOPED_TRACE(scale);
    const glm::dvec3 a = scale * glm::dvec3(0.3, -1.7, 2.9), d = scale * glm::dvec3(1, 3, -2);
    expect_orthonormal(gate_frame(a, a + d, a + 2.5 * d));
  }
  // A vertex behind barely off the line still gives its own direction.
  const GateFrame f = gate_frame({0, 0, 0}, {2, 0, 0}, {5, -1e-9, 0});
  EXPECT_EQ(f.u, glm::dvec3(0, 1, 0));
}

TEST(TipAngle, QuarterTurnsAroundTheGate) {
  const GateFrame f = gate_frame({0, 0, 0}, {2, 0, 0}, {1, -1, 0});
  EXPECT_DOUBLE_EQ(tip_angle(f, f.mid + 0.7 * f.u), 0.0) << "flat: dihedral 180 degrees";
  EXPECT_DOUBLE_EQ(tip_angle(f, f.mid + 0.7 * f.w), kPi / 2);
  EXPECT_DOUBLE_EQ(tip_angle(f, f.mid - 0.7 * f.w), -kPi / 2);
  EXPECT_DOUBLE_EQ(tip_angle(f, f.mid - 0.7 * f.u), kPi) << "folded onto the triangle behind";
  // Moving along the gate does not change the angle.
  EXPECT_DOUBLE_EQ(tip_angle(f, f.mid + 0.7 * f.w + 5.0 * f.e), kPi / 2);
}

TEST(AngleQuantizer, CodesAndAngles) {
  for (int bits = kMinAngleBits; bits <= kMaxAngleBits; ++bits) {
    SCOPED_TRACE(bits);
    const AngleQuantizer q(bits);
    const uint32_t n = 1u << bits;
    EXPECT_EQ(q.bits(), bits);
    ASSERT_EQ(q.num_codes(), n);
    EXPECT_EQ(q.angle(0), 0.0);
    EXPECT_EQ(q.angle(n / 4), kPi / 2);
    EXPECT_EQ(q.angle(n / 2), -kPi) << "the upper half of the codes are negative angles";
    EXPECT_EQ(q.angle(3 * n / 4), -kPi / 2);
    for (uint32_t k = 0; k < n; ++k) {
      ASSERT_EQ(q.quantize(q.angle(k)), k);
      ASSERT_GE(q.angle(k), -kPi);
      ASSERT_LT(q.angle(k), kPi);
    }
    // pi and -pi are one code; whole turns change nothing.
    EXPECT_EQ(q.quantize(kPi), n / 2);
    EXPECT_EQ(q.quantize(-kPi), n / 2);
    EXPECT_EQ(q.quantize(0.3 + 2 * kPi), q.quantize(0.3));
    EXPECT_EQ(q.quantize(0.3 - 4 * kPi), q.quantize(0.3));
  }
}

TEST(AngleQuantizer, ErrorIsAtMostHalfAStep) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (int bits : {kMinAngleBits, 5, 8, 12, kMaxAngleBits}) {
    const AngleQuantizer q(bits);
    const double half_step = kPi / static_cast<double>(q.num_codes());
    for (int i = 0; i < 2000; ++i) {
      const double a = angle(rng);
      const uint32_t code = q.quantize(a);
      ASSERT_LT(code, q.num_codes());
      ASSERT_LE(std::abs(angle_difference(q.angle(code), a)), half_step * (1 + 1e-9))
          << bits << " bits, angle " << a;
    }
  }
}

TEST(AngleQuantizer, PlaceTipRoundTrip) {
  const GateFrame f = gate_frame({0.2, -0.1, 0.4}, {1.1, 0.3, 0.2}, {0.5, -0.9, 0.1});
  const double height = 0.75;
  for (int bits : {4, 8, 12}) {
    const AngleQuantizer q(bits);
    const double step = 2 * kPi / q.num_codes();
    for (uint32_t code = 0; code < q.num_codes(); code += 1 + q.num_codes() / 64) {
      const glm::dvec3 tip = q.place_tip(f, height, code);
      // On the circle of radius `height` around the gate's midpoint, in the bisecting plane, at
      // the code's angle.
      EXPECT_NEAR(glm::length(tip - f.mid), height, 1e-14);
      EXPECT_NEAR(glm::dot(tip - f.mid, f.e), 0.0, 1e-14);
      EXPECT_NEAR(angle_difference(tip_angle(f, tip), q.angle(code)), 0.0, 1e-13);
      EXPECT_EQ(q.quantize(tip_angle(f, tip)), code);
    }
    // A point anywhere in the bisecting plane comes back within half a step of its angle, so
    // within height * 2 sin(step / 4) of its position on the circle.
    for (double a = -3.1; a < 3.1; a += 0.37) {
      const glm::dvec3 p = f.mid + height * (std::cos(a) * f.u + std::sin(a) * f.w);
      const glm::dvec3 back = q.place_tip(f, height, q.quantize(tip_angle(f, p)));
      EXPECT_LE(glm::length(back - p), height * 2 * std::sin(step / 4) * (1 + 1e-9)) << a;
    }
  }
}

TEST(AngleQuantizer, Deterministic) {
  // Encoder and decoder build their own quantizer and frames: the tips must agree bit for bit,
  // and equal the formula mid + h (cos u + sin w) with the library's cos and sin.
  const glm::dvec3 a(0.123456789, -1.5, 2.25), b(0.9, -1.1, 2.0), behind(0.3, -2.0, 1.7);
  const AngleQuantizer q1(10), q2(10);
  const GateFrame f1 = gate_frame(a, b, behind), f2 = gate_frame(a, b, behind);
  ASSERT_TRUE(same_bits(f1.u, f2.u) && same_bits(f1.w, f2.w) && same_bits(f1.mid, f2.mid));
  for (uint32_t code = 0; code < q1.num_codes(); ++code) {
    const glm::dvec3 t1 = q1.place_tip(f1, 0.4, code), t2 = q2.place_tip(f2, 0.4, code);
    ASSERT_TRUE(same_bits(t1, t2)) << code;
    const double angle = q1.angle(code);
    const glm::dvec3 formula = f1.mid + 0.4 * (std::cos(angle) * f1.u + std::sin(angle) * f1.w);
    ASSERT_TRUE(same_bits(t1, formula)) << code;
  }
}

TEST(TipHeight, Codes) {
  const double h = 0.8;
  EXPECT_EQ(tip_height(h, 0), h) << "0: the full height, as every other tip";
  EXPECT_EQ(tip_height(h, kTipHeightSteps), h);
  EXPECT_EQ(tip_height(h, kTipHeightSteps / 2), h / 2);
  EXPECT_EQ(tip_height(h, kMaxTipHeightCode), 1.5 * h);
  EXPECT_EQ(tip_height(h, kMaxTipHeightCode + 1), h) << "beyond the range: the full height";
  EXPECT_EQ(tip_height_code(h, h), kTipHeightSteps);
  EXPECT_EQ(tip_height_code(h, h / 2), kTipHeightSteps / 2);
  EXPECT_EQ(tip_height_code(h, 0.0), 1u) << "never 0, which means the full height";
  EXPECT_EQ(tip_height_code(h, 10 * h), kMaxTipHeightCode);
  EXPECT_EQ(tip_height_code(h, std::nan("")), kTipHeightSteps);
  EXPECT_EQ(tip_height_code(0.0, 1.0), kTipHeightSteps);
  // Within the range a distance comes back within half a step.
  for (double d = h / kTipHeightSteps; d <= 1.5 * h; d += 0.013) {
    EXPECT_LE(std::abs(tip_height(h, tip_height_code(h, d)) - d), h / (2 * kTipHeightSteps) + 1e-15)
        << d;
  }
}

TEST(TipLateral, Codes) {
  const double h = 0.8;
  EXPECT_EQ(tip_lateral(h, 0), 0.0);
  EXPECT_EQ(tip_lateral(h, kMaxTipLateral), h);
  EXPECT_EQ(tip_lateral(h, -kMaxTipLateral), -h);
  EXPECT_EQ(tip_lateral_code(h, 0.0), 0);
  EXPECT_EQ(tip_lateral_code(h, h / 4), 4);
  EXPECT_EQ(tip_lateral_code(h, -h / 4), -4);
  EXPECT_EQ(tip_lateral_code(h, 3 * h), kMaxTipLateral);
  EXPECT_EQ(tip_lateral_code(h, -3 * h), -kMaxTipLateral);
  EXPECT_EQ(tip_lateral_code(h, std::nan("")), 0);
  EXPECT_EQ(tip_lateral_code(0.0, 1.0), 0);
  for (double l = -h; l <= h; l += 0.017) {
    EXPECT_LE(std::abs(tip_lateral(h, tip_lateral_code(h, l)) - l),
              h / (2 * kTipHeightSteps) + 1e-15)
        << l;
  }
}

}  // namespace
}  // namespace sww
