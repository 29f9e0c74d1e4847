// Fitting the lift strength by least squares against M.
#include "codec/lift_fit.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <vector>

#include "geometry/lift.h"
#include "metrics/triangle_bvh.h"
#include "retile/retiler.h"

namespace sww {
namespace {

// Barycentric weights of the samples in a triangle, each standing for a quarter of its area.
constexpr std::array<std::array<double, 3>, 4> kSamples = {{{1.0 / 3, 1.0 / 3, 1.0 / 3},
                                                            {2.0 / 3, 1.0 / 6, 1.0 / 6},
                                                            {1.0 / 6, 2.0 / 3, 1.0 / 6},
                                                            {1.0 / 6, 1.0 / 6, 2.0 / 3}}};

// Samples per side of the symmetric check (4 per triangle, every n-th triangle).
constexpr size_t kCheckSamples = 20'000;

glm::dvec3 face_unit_normal(const IndexedMesh& mesh, uint32_t face) {
  const Triangle& t = mesh.triangles[face];
  const glm::dvec3 n = glm::cross(mesh.positions[t[1]] - mesh.positions[t[0]],
                                  mesh.positions[t[2]] - mesh.positions[t[0]]);
  const double length = std::sqrt(glm::dot(n, n));
  return length > 0 ? n / length : glm::dvec3(0.0);
}

// One Gauss-Newton step from strength c: the c that zeroes the linearised signed distances.
double refine(const IndexedMesh& original, const TriangleBvh& bvh, const IndexedMesh& decoded,
              const std::vector<glm::dvec3>& offsets, double c) {
  double sg = 0, gg = 0;
  uint32_t hint = 0;
  for (const Triangle& t : decoded.triangles) {
    const glm::dvec3 p[3] = {decoded.positions[t[0]] + c * offsets[t[0]],
                             decoded.positions[t[1]] + c * offsets[t[1]],
                             decoded.positions[t[2]] + c * offsets[t[2]]};
    const glm::dvec3 cr = glm::cross(p[1] - p[0], p[2] - p[0]);
    const double area = std::sqrt(glm::dot(cr, cr));
    if (!(area > 0)) continue;
    for (const std::array<double, 3>& b : kSamples) {
      const glm::dvec3 x = b[0] * p[0] + b[1] * p[1] + b[2] * p[2];
      const glm::dvec3 o = b[0] * offsets[t[0]] + b[1] * offsets[t[1]] + b[2] * offsets[t[2]];
      const ClosestPoint q = bvh.closest_point(x, hint);
      if (q.face == kInvalidIndex) continue;
      hint = q.face;
      const glm::dvec3 nu = face_unit_normal(original, q.face);
      const double g = glm::dot(o, nu);
      sg += area * glm::dot(x - q.point, nu) * g;
      gg += area * g * g;
    }
  }
  return gg > 0 ? c - sg / gg : c;
}

// Mean squared distance from the area samples of `from` to the surface `to`.
double mean_square_distance(const IndexedMesh& from, size_t stride, const TriangleBvh& to) {
  double sum = 0, weight = 0;
  uint32_t hint = 0;
  for (size_t f = 0; f < from.triangles.size(); f += stride) {
    const Triangle& t = from.triangles[f];
    const glm::dvec3 &a = from.positions[t[0]], &b = from.positions[t[1]],
                     &c = from.positions[t[2]];
    const glm::dvec3 cr = glm::cross(b - a, c - a);
    const double area = std::sqrt(glm::dot(cr, cr));
    if (!(area > 0)) continue;
    for (const std::array<double, 3>& w : kSamples) {
      const ClosestPoint q = to.closest_point(w[0] * a + w[1] * b + w[2] * c, hint);
      if (q.face == kInvalidIndex) continue;
      hint = q.face;
      sum += area * q.distance * q.distance;
      weight += area;
    }
  }
  return weight > 0 ? sum / weight : 0;
}

// The symmetric error (the larger direction's mean square) of `decoded` lifted by c.
double symmetric_error(const IndexedMesh& original, const TriangleBvh& bvh,
                       const IndexedMesh& decoded, const std::vector<glm::dvec3>& offsets,
                       double c) {
  IndexedMesh lifted = decoded;
  for (size_t v = 0; v < lifted.positions.size(); ++v) lifted.positions[v] += c * offsets[v];
  Result<TriangleBvh> lifted_bvh = TriangleBvh::build(lifted);
  if (!lifted_bvh.is_ok()) return HUGE_VAL;
  // About kCheckSamples samples on each side.
  const auto stride = [](const IndexedMesh& m) {
    return std::max<size_t>(1, 4 * m.triangles.size() / kCheckSamples);
  };
  return std::max(mean_square_distance(lifted, stride(lifted), bvh),
                  mean_square_distance(original, stride(original), *lifted_bvh));
}

}  // namespace

uint8_t fit_lift_code(const IndexedMesh& original, const TriangleBvh& bvh,
                      const IndexedMesh& decoded) {
  const std::vector<glm::dvec3> offsets = lift_offsets(decoded.positions, decoded.triangles);
  double c = 0;
  for (int step = 0; step < 2; ++step) {
    c = std::clamp(refine(original, bvh, decoded, offsets, c), 0.0, 1.0);
  }
  // The steps fit M' to M; M's side is not in them, so a lift that would take M' away from
  // parts of M that it covers badly is dropped.
  if (c > 0 && symmetric_error(original, bvh, decoded, offsets, c) >=
                   symmetric_error(original, bvh, decoded, offsets, 0)) {
    c = 0;
  }
  const double code = std::round(c * static_cast<double>(kLiftSteps));
  return static_cast<uint8_t>(std::clamp(code, 0.0, static_cast<double>(kLiftSteps - 1)));
}

Result<uint8_t> fit_lift(const IndexedMesh& original, const RetileResult& retiled) {
  Result<TriangleBvh> bvh = TriangleBvh::build(original);
  if (!bvh.is_ok()) return bvh.status();
  return fit_lift_code(original, *bvh, without_holes(retiled));
}

}  // namespace sww
