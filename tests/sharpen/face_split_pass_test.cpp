// The face-split pass on its own: on a cube with one chamfered edge, each chamfer face is split
// at a point of the line where the cube's two planes meet and the edges between split faces
// are flipped onto that line; on a cylinder, the new vertices follow the rim.
#include "sharpen/face_split_pass.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sharpen/guards.h"
#include "sharpen/sharpen_test_meshes.h"

namespace sww::sharpening {
namespace {

const double kCos29 = sharpen_cos_threshold(64);

TEST(SharpenFaceSplitPass, ChamferFacesSplitOnTheEdgeAndFlipAlongIt) {
  IndexedMesh m = test::chamfered_cube(6);
  const size_t nv = m.positions.size(), nf = m.triangles.size();
  SharpenStats stats;
  face_split_pass(m.positions, m.triangles, kCos29, kMinPartShape, stats);
  EXPECT_EQ(stats.chamfer_faces, 12u);
  EXPECT_GE(stats.split_faces, 8u);
  EXPECT_EQ(m.positions.size(), nv + stats.split_faces);
  EXPECT_EQ(m.triangles.size(), nf + 2 * stats.split_faces);
  EXPECT_GT(stats.flipped_edges, 0u);
  for (size_t v = nv; v < m.positions.size(); ++v) {
    EXPECT_NEAR(m.positions[v].y, 1.0, 1e-12);
    EXPECT_NEAR(m.positions[v].z, 1.0, 1e-12);
  }
  // Away from the chamfer's ends, the flips leave every face in one of the cube's planes.
  for (size_t f = 0; f < m.triangles.size(); ++f) {
    bool middle = true;
    for (uint32_t v : m.triangles[f]) middle = middle && std::abs(m.positions[v].x) < 0.5;
    if (middle) {
      EXPECT_TRUE(test::on_axis(test::face_normal(m, f))) << "face " << f;
    }
  }
  const Topology topo = build_topology(m.positions.size(), m.triangles);
  EXPECT_EQ(std::count(topo.fixed.begin(), topo.fixed.end(), 1), 0) << "still closed";
}

TEST(SharpenFaceSplitPass, NewVerticesFollowACylindersRim) {
  IndexedMesh m = test::chamfered_cylinder(64, 0.1);
  const size_t nv = m.positions.size();
  SharpenStats stats;
  face_split_pass(m.positions, m.triangles, kCos29, kMinPartShape, stats);
  EXPECT_EQ(stats.split_faces, 128u);
  EXPECT_EQ(stats.flipped_edges, 128u) << "every edge across the ring";
  for (size_t v = nv; v < m.positions.size(); ++v) {
    const glm::dvec3& x = m.positions[v];
    EXPECT_NEAR(x.z, 1.0, 1e-9);
    EXPECT_NEAR(std::hypot(x.x, x.y), 1.0, 0.004);
  }
}

}  // namespace
}  // namespace sww::sharpening
