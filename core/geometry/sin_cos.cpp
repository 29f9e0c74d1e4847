// Double-double sine and cosine (see sin_cos.h). A double-double value is hi + lo with
// |lo| <= ulp(hi) / 2; the error-free transformations below are Knuth's two-sum and Dekker's
// split product, exact in IEEE-754 double arithmetic without fused multiply-add (CMakeLists.txt
// turns FP contraction off everywhere).
#include "geometry/sin_cos.h"

#include <cmath>
#include <limits>

namespace sww {
namespace {

struct DoubleDouble {
  double hi = 0, lo = 0;
};

DoubleDouble two_sum(double a, double b) {
  const double s = a + b;
  const double bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}

// For |a| >= |b| (or a == 0).
DoubleDouble fast_two_sum(double a, double b) {
  const double s = a + b;
  return {s, b - (s - a)};
}

// a = hi + lo with both halves of 26 significant bits.
void split(double a, double& hi, double& lo) {
  constexpr double kSplitter = 134217729.0;  // 2^27 + 1
  const double c = kSplitter * a;
  hi = c - (c - a);
  lo = a - hi;
}

DoubleDouble two_product(double a, double b) {
  const double p = a * b;
  double ah = 0, al = 0, bh = 0, bl = 0;
  split(a, ah, al);
  split(b, bh, bl);
  return {p, ((ah * bh - p) + ah * bl + al * bh) + al * bl};
}

DoubleDouble add(const DoubleDouble& a, const DoubleDouble& b) {
  DoubleDouble s = two_sum(a.hi, b.hi);
  const DoubleDouble t = two_sum(a.lo, b.lo);
  s = fast_two_sum(s.hi, s.lo + t.hi);
  return fast_two_sum(s.hi, s.lo + t.lo);
}

DoubleDouble multiply(const DoubleDouble& a, const DoubleDouble& b) {
  const DoubleDouble p = two_product(a.hi, b.hi);
  return fast_two_sum(p.hi, p.lo + (a.hi * b.lo + a.lo * b.hi));
}

DoubleDouble divide(const DoubleDouble& a, double b) {
  const double q1 = a.hi / b;
  const DoubleDouble p = two_product(q1, b);
  const DoubleDouble r = two_sum(a.hi, -p.hi);
  const double q2 = ((r.hi + r.lo) + (a.lo - p.lo)) / b;
  return fast_two_sum(q1, q2);
}

// π/2 as the sum of three doubles (161 bits).
constexpr double kHalfPi1 = 0x1.921fb54442d18p+0;
constexpr double kHalfPi2 = 0x1.1a62633145c07p-54;
constexpr double kHalfPi3 = -0x1.f1976b7ed8fbcp-110;
constexpr double kMaxArgument = 1048576.0;  // 2^20
// Taylor terms up to x^31 / 31! for |x| <= π/4: the first omitted term is below 2^-130.
constexpr int kTerms = 15;

}  // namespace

SinCos exact_sin_cos(double x) {
  if (!(std::abs(x) <= kMaxArgument)) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan};
  }
  // x = j·π/2 + r with |r| <= π/4 (a little more where x / (π/2) rounds at a half-way point).
  // j has at most 21 bits, so j times each part of π/2 is exact in double-double.
  const double j = std::nearbyint(x / kHalfPi1);
  DoubleDouble r{x, 0};
  r = add(r, two_product(-j, kHalfPi1));
  r = add(r, two_product(-j, kHalfPi2));
  r = add(r, two_product(-j, kHalfPi3));

  // sin r = Σ (-1)^n r^(2n+1) / (2n+1)!,  cos r = Σ (-1)^n r^(2n) / (2n)!
  const DoubleDouble r2 = multiply(r, r);
  DoubleDouble sin_r = r, cos_r{1, 0}, sin_term = r, cos_term{1, 0};
  for (int n = 1; n <= kTerms; ++n) {
    const double two_n = 2.0 * n;
    sin_term = divide(multiply(sin_term, r2), -two_n * (two_n + 1));
    cos_term = divide(multiply(cos_term, r2), -(two_n - 1) * two_n);
    sin_r = add(sin_r, sin_term);
    cos_r = add(cos_r, cos_term);
  }
  const double s = sin_r.hi + sin_r.lo, c = cos_r.hi + cos_r.lo;

  // Back to x's quadrant.
  const long quadrant = static_cast<long>(j) & 3;
  switch (quadrant) {
    case 0:
      return {s, c};
    case 1:
      return {c, -s};
    case 2:
      return {-s, -c};
    default:
      return {-c, s};
  }
}

}  // namespace sww
