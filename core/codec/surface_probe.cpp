// The encoder's cheap symmetric error against M (see surface_probe.h).
#include "codec/surface_probe.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <system_error>
#include <thread>

#include "metrics/triangle_bvh.h"

namespace sww {
namespace {

constexpr int kMaxProbeLevel = 16;

// Calls visit(point, weight) for about kProbeSamples area samples of `mesh`: on a fine mesh the
// four kProbeBarycentrics points of every n-th triangle, on a coarse one the centroids of the
// n x n sub-triangles of every triangle (n up to kMaxProbeLevel).
template <class Visit>
void visit_samples(const IndexedMesh& mesh, Visit&& visit) {
  const size_t faces = std::max<size_t>(1, mesh.triangles.size());
  const size_t stride = std::max<size_t>(1, kProbeBarycentrics.size() * faces / kProbeSamples);
  const auto level = static_cast<int>(std::clamp(
      std::ceil(std::sqrt(static_cast<double>(kProbeSamples) / static_cast<double>(faces))), 1.0,
      static_cast<double>(kMaxProbeLevel)));
  for (size_t f = 0; f < mesh.triangles.size(); f += stride) {
    const Triangle& t = mesh.triangles[f];
    const glm::dvec3 &a = mesh.positions[t[0]], &b = mesh.positions[t[1]],
                     &c = mesh.positions[t[2]];
    const glm::dvec3 cr = glm::cross(b - a, c - a);
    const double area = std::sqrt(glm::dot(cr, cr));
    if (!(area > 0)) continue;
    if (level <= 2) {
      for (const std::array<double, 3>& w : kProbeBarycentrics) {
        visit(w[0] * a + w[1] * b + w[2] * c, area);
      }
      continue;
    }
    // Sub-triangle centroids: (i + 1/3, j + 1/3) and (i + 2/3, j + 2/3) over the level grid.
    const double n = level;
    for (int i = 0; i < level; ++i) {
      for (int j = 0; i + j < level; ++j) {
        for (int up = 0; up < (i + j + 1 < level ? 2 : 1); ++up) {
          const double u = (i + (up ? 2.0 : 1.0) / 3) / n, v = (j + (up ? 2.0 : 1.0) / 3) / n;
          visit(a + u * (b - a) + v * (c - a), area);
        }
      }
    }
  }
}

}  // namespace

Result<SurfaceProbe> SurfaceProbe::build(const IndexedMesh& original) {
  Result<TriangleBvh> bvh = TriangleBvh::build(original);
  if (!bvh.is_ok()) return bvh.status();
  SurfaceProbe probe;
  probe.original_ = &original;
  probe.bvh_ = std::make_unique<const TriangleBvh>(std::move(*bvh));
  visit_samples(original, [&](const glm::dvec3& p, double weight) {
    probe.samples_.push_back({p, weight});
  });
  return probe;
}

SurfaceProbe::SurfaceProbe(SurfaceProbe&&) noexcept = default;
SurfaceProbe& SurfaceProbe::operator=(SurfaceProbe&&) noexcept = default;
SurfaceProbe::~SurfaceProbe() = default;

double SurfaceProbe::symmetric_error(const IndexedMesh& test) const {
  const auto mean_square = [](const auto& each_sample, const TriangleBvh& to) {
    double sum = 0, weight = 0;
    uint32_t hint = 0;
    each_sample([&](const glm::dvec3& p, double w) {
      const ClosestPoint q = to.closest_point(p, hint);
      if (q.face == kInvalidIndex) return;
      hint = q.face;
      sum += w * q.distance * q.distance;
      weight += w;
    });
    return weight > 0 ? sum / weight : 0.0;
  };
  // The two directions on two threads when one can be started: each is the same sequential sum
  // on either, so the result does not depend on it.
  double from_test = 0;
  const auto test_to_original = [&] {
    from_test = mean_square([&](const auto& visit) { visit_samples(test, visit); }, *bvh_);
  };
  std::thread worker;
  try {
    worker = std::thread(test_to_original);
  } catch (const std::system_error&) {
    test_to_original();
  }
  Result<TriangleBvh> test_bvh = TriangleBvh::build(test);
  double from_original = HUGE_VAL;
  if (test_bvh.is_ok()) {
    from_original = mean_square(
        [&](const auto& visit) {
          for (const Sample& s : samples_) visit(s.point, s.weight);
        },
        *test_bvh);
  }
  if (worker.joinable()) worker.join();
  if (!test_bvh.is_ok()) return HUGE_VAL;
  return std::max(from_test, from_original);
}

}  // namespace sww
