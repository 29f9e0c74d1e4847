// Quadric error of a point: the sum of weighted squared distances to a set of planes
// (M. Garland and P. Heckbert, "Surface simplification using quadric error metrics", 1997), the
// simplifier's cost and its placement rule. Header-only: it is a few lines of arithmetic.
#pragma once

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace sww {

// Below this |det| / trace^3 the regularised system of Quadric::minimiser counts as singular.
constexpr double kMinRelativeDeterminant = 1e-15;

// error(x) = x^T A x + 2 b^T x + c, A symmetric: a sum of w (n . x + d)^2 over planes.
struct Quadric {
  double a00 = 0, a01 = 0, a02 = 0, a11 = 0, a12 = 0, a22 = 0;
  double b0 = 0, b1 = 0, b2 = 0, c = 0;

  // w (n . x + d)^2 for a unit normal n.
  static Quadric plane(const glm::dvec3& n, double d, double w) {
    Quadric q;
    q.a00 = w * n.x * n.x;
    q.a01 = w * n.x * n.y;
    q.a02 = w * n.x * n.z;
    q.a11 = w * n.y * n.y;
    q.a12 = w * n.y * n.z;
    q.a22 = w * n.z * n.z;
    q.b0 = w * d * n.x;
    q.b1 = w * d * n.y;
    q.b2 = w * d * n.z;
    q.c = w * d * d;
    return q;
  }

  Quadric& operator+=(const Quadric& q) {
    a00 += q.a00, a01 += q.a01, a02 += q.a02, a11 += q.a11, a12 += q.a12, a22 += q.a22;
    b0 += q.b0, b1 += q.b1, b2 += q.b2, c += q.c;
    return *this;
  }
  friend Quadric operator+(Quadric p, const Quadric& q) { return p += q; }

  double error(const glm::dvec3& p) const {
    const double x = p.x, y = p.y, z = p.z;
    const double e = x * (a00 * x + 2 * (a01 * y + a02 * z + b0)) +
                     y * (a11 * y + 2 * (a12 * z + b1)) + z * (a22 * z + 2 * b2) + c;
    return std::max(e, 0.0);
  }

  // The minimiser of error(x) + lambda |x - m|^2 with lambda = pull * trace(A), or false when
  // that system is singular (an empty quadric).
  bool minimiser(const glm::dvec3& m, double pull, glm::dvec3* x) const {
    const double trace = a00 + a11 + a22;
    const double lambda = pull * trace;
    const double m00 = a00 + lambda, m11 = a11 + lambda, m22 = a22 + lambda;
    const double r0 = lambda * m.x - b0, r1 = lambda * m.y - b1, r2 = lambda * m.z - b2;
    const double c00 = m11 * m22 - a12 * a12;
    const double c01 = a02 * a12 - a01 * m22;
    const double c02 = a01 * a12 - a02 * m11;
    const double det = m00 * c00 + a01 * c01 + a02 * c02;
    const double scale = trace + 3 * lambda;
    if (!(std::abs(det) > kMinRelativeDeterminant * scale * scale * scale)) return false;
    const double c11 = m00 * m22 - a02 * a02;
    const double c12 = a01 * a02 - m00 * a12;
    const double c22 = m00 * m11 - a01 * a01;
    *x = glm::dvec3(c00 * r0 + c01 * r1 + c02 * r2, c01 * r0 + c11 * r1 + c12 * r2,
                    c02 * r0 + c12 * r1 + c22 * r2) /
         det;
    return std::isfinite(x->x) && std::isfinite(x->y) && std::isfinite(x->z);
  }
};

}  // namespace sww
