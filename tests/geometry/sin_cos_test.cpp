// exact_sin_cos(): correctly rounded on every quantized angle of the decoder's table (checked
// against a long double reference), exact at the quadrant points, and independent of libm,
// which is not always correctly rounded.
#include "geometry/sin_cos.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "geometry/dihedral.h"

namespace sww {
namespace {

// π/2 in three parts of 32, 32 and 64 significant bits for a long double reduction: j times
// each of the first two is exact for |j| < 2^20, and so are the first two subtractions.
constexpr long double kHalfPiHi = 0x1.921fb544p+0L;
constexpr long double kHalfPiMid = 0x1.0b4611a6p-34L;
constexpr long double kHalfPiLo = 2.02226624879595073237651904284427727e-21L;

// sin and cos of x to about 2^-62 relative: the reduction to |r| <= π/4 in long double, then
// the long double functions, which are accurate on such small arguments.
void reference(double x, long double& s, long double& c) {
  const long double j = std::nearbyint(static_cast<long double>(x) / kHalfPiHi);
  const long double r =
      ((static_cast<long double>(x) - j * kHalfPiHi) - j * kHalfPiMid) - j * kHalfPiLo;
  const long double sr = std::sin(r), cr = std::cos(r);
  switch (static_cast<long>(j) & 3) {
    case 0:
      s = sr, c = cr;
      break;
    case 1:
      s = cr, c = -sr;
      break;
    case 2:
      s = -sr, c = -cr;
      break;
    default:
      s = -cr, c = sr;
      break;
  }
}

// Whether `value` is the double nearest to `exact`; true as well when `exact` is too close to
// half-way between two doubles for the reference to tell.
bool nearest_or_undecided(double value, long double exact) {
  const double below = std::nextafter(value, -HUGE_VAL), above = std::nextafter(value, HUGE_VAL);
  const long double d = std::abs(exact - value);
  const long double slack = std::abs(exact) * 0x1p-60L;
  return d <= std::abs(exact - below) + slack && d <= std::abs(exact - above) + slack;
}

TEST(ExactSinCos, CorrectlyRoundedOnEveryQuantizedAngle) {
  if (std::numeric_limits<long double>::digits < 64) {
    GTEST_SKIP() << "long double has " << std::numeric_limits<long double>::digits
                 << " bits here: no reference precise enough";
  }
  const AngleQuantizer q(kMaxAngleBits);
  int differs_from_libm = 0;
  for (uint32_t code = 0; code < q.num_codes(); ++code) {
    const double x = q.angle(code);
    const SinCos sc = exact_sin_cos(x);
    long double s = 0, c = 0;
    reference(x, s, c);
    ASSERT_TRUE(nearest_or_undecided(sc.sin, s)) << "sin of code " << code;
    ASSERT_TRUE(nearest_or_undecided(sc.cos, c)) << "cos of code " << code;
    differs_from_libm += sc.sin != std::sin(x) || sc.cos != std::cos(x);
  }
  // libm agrees almost everywhere, but not everywhere (the point of this function).
  EXPECT_LT(differs_from_libm, static_cast<int>(q.num_codes()) / 100);
}

TEST(ExactSinCos, HalfWayCaseWhereLibmCanMiss) {
  // sin(-31174 · 2π / 2^16) = -0.15222867196328306051703844..., 1.3e-19 from the midpoint
  // -0.15222867196328306038... between these two doubles (exact value from `bc -l`).
  const double x = -31174 * 6.283185307179586476925286766559 / 65536;
  EXPECT_EQ(exact_sin_cos(x).sin, -0x1.37c3aa7cc4399p-3);
}

TEST(ExactSinCos, QuadrantPointsAndSigns) {
  EXPECT_EQ(exact_sin_cos(0.0).sin, 0.0);
  EXPECT_EQ(exact_sin_cos(0.0).cos, 1.0);
  const double half_pi = 1.5707963267948966;
  EXPECT_EQ(exact_sin_cos(half_pi).sin, 1.0);
  EXPECT_EQ(exact_sin_cos(half_pi).cos, 6.123233995736766e-17);
  EXPECT_EQ(exact_sin_cos(-half_pi).sin, -1.0);
  const double pi = 3.141592653589793;
  EXPECT_EQ(exact_sin_cos(pi).sin, 1.2246467991473532e-16);
  EXPECT_EQ(exact_sin_cos(pi).cos, -1.0);
  EXPECT_EQ(exact_sin_cos(-pi).sin, -1.2246467991473532e-16);
  long double s = 0, c = 0;
  reference(1e6, s, c);
  EXPECT_TRUE(nearest_or_undecided(exact_sin_cos(1e6).sin, s)) << "the reduction works far out";
  EXPECT_TRUE(nearest_or_undecided(exact_sin_cos(1e6).cos, c));
}

TEST(ExactSinCos, OutOfRangeGivesNaN) {
  EXPECT_TRUE(std::isnan(exact_sin_cos(1e7).sin));
  EXPECT_TRUE(std::isnan(exact_sin_cos(std::numeric_limits<double>::infinity()).cos));
  EXPECT_TRUE(std::isnan(exact_sin_cos(std::numeric_limits<double>::quiet_NaN()).sin));
}

}  // namespace
}  // namespace sww
