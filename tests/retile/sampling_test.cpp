// Sampling (section 3.1) on its own: the circle's intersections with M, snap candidates on the
// active border, and the points of M's boundary that tips move to with dummy-vertex holes.
#include "retile/sampling.h"

#include <cmath>

#include "retile/paths.h"
#include "retile/retile_test_meshes.h"
#include "support/test_support.h"

namespace sww::retiling {
namespace {

using test::flat_grid;
using test::grid_vertex;

constexpr uint32_t kN = 8;

VH at(uint32_t i, uint32_t j) {
  return VH(static_cast<int>(grid_vertex(kN, i, j)));
}

struct Fixture {
  explicit Fixture(bool boundary_tips = false, double edge_length = 2.0)
      : surface(flat_grid(kN)),
        border(true),
        sampler(surface, scratch, scale, border, boundary_tips) {
    scale.edge_length = edge_length;
    scale.height = edge_length * std::sqrt(3.0) / 2;
    scale.snap_radius = 0.5 * edge_length;
  }
  Surface surface;
  SearchScratch scratch;
  Scale scale;
  ActiveBoundary border;
  Sampler sampler;
};

TEST(Sampling, TheCircleMeetsFlatMOnBothSidesOfTheGate) {
  Fixture fx;
  // The gate from (3, 4) to (5, 4) along its path on M; the circle stands in the plane x = 4.
  const std::vector<VH> gate_path{at(3, 4), at(4, 4), at(5, 4)};
  const glm::dvec3 mid(4, 4, 0), axis(1, 0, 0);
  const std::vector<Candidate> c = fx.sampler.circle_candidates(mid, axis, gate_path);
  ASSERT_EQ(c.size(), 2u);
  std::vector<double> ys{c[0].point.y, c[1].point.y};
  std::sort(ys.begin(), ys.end());
  EXPECT_NEAR(ys[0], 4 - fx.scale.height, 1e-12);
  EXPECT_NEAR(ys[1], 4 + fx.scale.height, 1e-12);
  for (const Candidate& k : c) {
    EXPECT_NEAR(k.point.x, 4.0, 1e-12);
    EXPECT_EQ(k.point.z, 0.0);
    EXPECT_FALSE(k.on_boundary);
    int32_t which = 5;
    EXPECT_FALSE(fx.sampler.in_triangloid(k, &which));
  }
}

TEST(Sampling, ACircleLeavingMHasOneCandidateOrABoundaryTip) {
  // The gate along y = 1: below it M ends at y = 0, closer than the height (1.73).
  const std::vector<VH> gate_path{at(3, 1), at(4, 1), at(5, 1)};
  const glm::dvec3 mid(4, 1, 0), axis(1, 0, 0);
  {
    Fixture fx;
    const std::vector<Candidate> c = fx.sampler.circle_candidates(mid, axis, gate_path);
    ASSERT_EQ(c.size(), 1u);
    EXPECT_NEAR(c[0].point.y, 1 + fx.scale.height, 1e-12);
  }
  {
    Fixture fx(true);  // dummy-vertex holes: the walk leaving M puts a tip on its boundary
    const std::vector<Candidate> c = fx.sampler.circle_candidates(mid, axis, gate_path);
    ASSERT_EQ(c.size(), 2u);
    const Candidate& low = c[0].point.y < c[1].point.y ? c[0] : c[1];
    EXPECT_TRUE(low.on_boundary);
    EXPECT_NEAR(low.point.y, 0.0, 1e-12);
    EXPECT_NEAR(low.point.x, 4.0, 1e-12);
  }
}

TEST(Sampling, NoCandidateWhereTheGatePathMissesThePlane) {
  Fixture fx;
  const std::vector<VH> gate_path{at(3, 4), at(4, 4)};  // ends before x = 4.5
  EXPECT_TRUE(fx.sampler.circle_candidates({4.5, 4, 0}, {1, 0, 0}, gate_path).empty());
}

TEST(Sampling, BorderVerticesNearASampleComeNearestFirst) {
  Fixture fx;
  // M' so far: one triangle of grid vertices, all three on the active border.
  const VH v[3] = {at(2, 2), at(4, 2), at(3, 4)};
  for (uint32_t k = 0; k < 3; ++k) fx.surface.set_sample(v[k], static_cast<int32_t>(k));
  fx.border.start_component(0, 1, 2);
  Candidate c;
  c.point = {3.2, 2.6, 0};
  c.face = FH(static_cast<int>(2 * (3 + 2 * kN)));  // square (3, 2), lower triangle
  ASSERT_TRUE(fx.surface.mesh().is_valid_handle(c.face));
  const auto near = fx.sampler.border_vertices_near(c, 10.0, kInvalidIndex, kInvalidIndex);
  ASSERT_EQ(near.size(), 3u);
  for (size_t k = 0; k + 1 < near.size(); ++k) EXPECT_LE(near[k].first, near[k + 1].first);
  // Distances along edges, never shorter than the straight ones.
  for (const auto& [d, w] : near) {
    EXPECT_GE(d + 1e-12, length(fx.surface.point(v[w]) - c.point));
  }
  // The gate's own ends are left out, and the radius bounds the search.
  const auto others = fx.sampler.border_vertices_near(c, 10.0, 0, 1);
  ASSERT_EQ(others.size(), 1u);
  EXPECT_EQ(others[0].second, 2u);
  EXPECT_TRUE(fx.sampler.border_vertices_near(c, 0.5, kInvalidIndex, kInvalidIndex).empty());
}

TEST(Sampling, TheNearestBoundaryPointIsFoundAlongM) {
  Fixture fx(true);
  Candidate c;
  c.point = {2.5, 0.3, 0};
  c.face = FH(static_cast<int>(2 * 2));  // square (2, 0), lower triangle
  Candidate out;
  ASSERT_TRUE(fx.sampler.nearest_boundary_point(c, 0.7, &out));
  EXPECT_TRUE(out.on_boundary);
  EXPECT_NEAR(out.point.x, 2.5, 1e-12);
  EXPECT_NEAR(out.point.y, 0.0, 1e-12);
  EXPECT_FALSE(fx.sampler.nearest_boundary_point(c, 0.2, &out));  // farther than the radius
}

TEST(Sampling, AlongTheBoundaryToWhereItCrossesThePlane) {
  Fixture fx(true);
  Candidate out;
  // From (2, 0) forward (+x): the plane x = 3.5 is crossed 1.5 along, more than half a height
  // (0.87) from the origin (3.5, 1).
  ASSERT_TRUE(fx.sampler.along_boundary(at(2, 0), true, 2.0, {3.5, 1, 0}, {1, 0, 0}, &out));
  EXPECT_NEAR(out.point.x, 3.5, 1e-12);
  EXPECT_NEAR(out.point.y, 0.0, 1e-12);
  // A plane it never crosses: the point at the distance asked for.
  ASSERT_TRUE(fx.sampler.along_boundary(at(2, 0), true, 2.0, {0, 5, 0}, {1, 0, 0}, &out));
  EXPECT_NEAR(out.point.x, 4.0, 1e-12);
  EXPECT_FALSE(fx.sampler.along_boundary(at(3, 3), true, 2.0, {0, 5, 0}, {1, 0, 0}, &out));
}

}  // namespace
}  // namespace sww::retiling
