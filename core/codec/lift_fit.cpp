// Fitting the lift strength by least squares against M.
#include "codec/lift_fit.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <vector>

#include "codec/surface_probe.h"
#include "geometry/lift.h"
#include "metrics/triangle_bvh.h"

namespace sww {
namespace {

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
    for (const std::array<double, 3>& b : kProbeBarycentrics) {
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

// `decoded` lifted by c.
IndexedMesh lifted(const IndexedMesh& decoded, const std::vector<glm::dvec3>& offsets, double c) {
  IndexedMesh m = decoded;
  for (size_t v = 0; v < m.positions.size(); ++v) m.positions[v] += c * offsets[v];
  return m;
}

}  // namespace

uint8_t fit_lift_code(const SurfaceProbe& probe, const IndexedMesh& decoded) {
  const std::vector<glm::dvec3> offsets = lift_offsets(decoded.positions, decoded.triangles);
  double c = 0;
  for (int step = 0; step < 2; ++step) {
    c = std::clamp(refine(probe.original(), probe.bvh(), decoded, offsets, c), 0.0, 1.0);
  }
  // The steps fit M' to M; M's side is not in them, so a lift that would take M' away from
  // parts of M that it covers badly is dropped.
  if (c > 0 &&
      probe.symmetric_error(lifted(decoded, offsets, c)) >= probe.symmetric_error(decoded)) {
    c = 0;
  }
  const double code = std::round(c * static_cast<double>(kLiftSteps));
  return static_cast<uint8_t>(std::clamp(code, 0.0, static_cast<double>(kLiftSteps - 1)));
}

}  // namespace sww
