// The lift's offsets: outward on a convex surface with the size the umbrella predicts, zero on
// flat regions and boundaries, and a lifted sphere closer to the true sphere than its chords.
#include "geometry/lift.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "support/synthetic_meshes.h"

namespace sww {
namespace {

// Area-weighted RMS of |p| - 1 over a barycentric grid of points on every triangle.
double sphere_rms_error(const IndexedMesh& m) {
  constexpr int kSteps = 8;
  double sum = 0, weight = 0;
  for (const Triangle& t : m.triangles) {
    const glm::dvec3 &a = m.positions[t[0]], &b = m.positions[t[1]], &c = m.positions[t[2]];
    const double area = glm::length(glm::cross(b - a, c - a));
    for (int i = 0; i <= kSteps; ++i) {
      for (int j = 0; i + j <= kSteps; ++j) {
        const glm::dvec3 p = a + (b - a) * (double(i) / kSteps) + (c - a) * (double(j) / kSteps);
        const double e = glm::length(p) - 1.0;
        sum += area * e * e;
        weight += area;
      }
    }
  }
  return std::sqrt(sum / weight);
}

TEST(Lift, OutwardOnASphereWithTheUmbrellaDepth) {
  const IndexedMesh s = test::sphere(4);
  const std::vector<glm::dvec3> offsets = lift_offsets(s.positions, s.triangles);
  ASSERT_EQ(offsets.size(), s.positions.size());
  // Edge length about pi/2 / 16 on the unit sphere: the umbrella's depth is about L^2 / 2.
  const double edge = glm::length(s.positions[s.triangles[0][0]] - s.positions[s.triangles[0][1]]);
  for (size_t v = 0; v < s.positions.size(); ++v) {
    const double along = glm::dot(offsets[v], s.positions[v]);
    EXPECT_GT(along, 0.1 * edge * edge) << "vertex " << v;
    EXPECT_LT(along, 1.5 * edge * edge) << "vertex " << v;
    // Along the normal only: no tangential part beyond the normal's own tilt.
    EXPECT_LT(glm::length(offsets[v] - along * s.positions[v]), 0.1 * along) << "vertex " << v;
  }
}

TEST(Lift, ZeroOnFlatRegionsAndBoundaries) {
  // A 6 x 6 grid of unit squares in z = 0; its rim is a boundary.
  IndexedMesh grid = test::make_square(0, 0, 6, 6, 0, 6);
  // Raise one interior vertex: it moves (further up), its boundary neighbours do not.
  grid.positions[1 * 7 + 1].z = 0.25;
  const std::vector<glm::dvec3> offsets = lift_offsets(grid.positions, grid.triangles);
  for (uint32_t y = 0; y <= 6; ++y) {
    for (uint32_t x = 0; x <= 6; ++x) {
      const uint32_t v = y * 7 + x;
      const bool rim = x == 0 || y == 0 || x == 6 || y == 6;
      const bool near_bump = x <= 2 && y <= 2;
      if (rim || !near_bump) {
        EXPECT_EQ(glm::length(offsets[v]), 0.0) << "vertex " << v << (rim ? " (rim)" : "");
      }
    }
  }
  EXPECT_GT(offsets[1 * 7 + 1].z, 0.1);
}

TEST(Lift, CodeZeroLeavesEveryBit) {
  IndexedMesh s = test::sphere(3);
  const std::vector<glm::dvec3> before = s.positions;
  apply_lift(s.positions, s.triangles, 0);
  EXPECT_EQ(s.positions, before);
  apply_lift(s.positions, s.triangles, 64);
  EXPECT_NE(s.positions, before);
}

TEST(Lift, LiftedSphereIsCloserThanItsChords) {
  for (int levels : {2, 3, 4}) {
    IndexedMesh s = test::sphere(levels);
    const double chords = sphere_rms_error(s);
    apply_lift(s.positions, s.triangles, static_cast<uint8_t>(0.3 * kLiftSteps));
    const double lifted = sphere_rms_error(s);
    EXPECT_LT(lifted, 0.7 * chords) << levels << " levels: " << chords << " -> " << lifted;
  }
}

TEST(Lift, UnreferencedAndDegenerateCornersStay) {
  // An unreferenced vertex and a degenerate face's corners do not move; the rest still does.
  IndexedMesh s = test::sphere(2);
  s.positions.push_back({5, 5, 5});
  const std::vector<glm::dvec3> offsets = lift_offsets(s.positions, s.triangles);
  EXPECT_EQ(glm::length(offsets.back()), 0.0);
  s.triangles.push_back({0, 0, 1});
  const std::vector<glm::dvec3> degenerate = lift_offsets(s.positions, s.triangles);
  EXPECT_EQ(glm::length(degenerate[0]), 0.0);
  EXPECT_GT(glm::length(degenerate[2]), 0.0);
}

}  // namespace
}  // namespace sww
