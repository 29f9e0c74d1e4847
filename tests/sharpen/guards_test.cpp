// The guards on their own: a face that would turn over or become a sliver is refused, and a
// refused move leaves the vertex where it was.
#include "sharpen/guards.h"

#include <gtest/gtest.h>

#include "support/synthetic_meshes.h"

namespace sww::sharpening {
namespace {

const glm::dvec3 kUp(0, 0, 1);

TEST(SharpenGuards, AFaceMustKeepFacingTheWayItDid) {
  const glm::dvec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_TRUE(keeps_facing(a, b, c, kUp));
  EXPECT_FALSE(keeps_facing(a, c, b, kUp)) << "turned over";
  // Standing up nearly on its edge: its normal at 89 degrees from the old one.
  EXPECT_FALSE(keeps_facing(a, b, {0, 0.01, 0.6}, kUp));
  EXPECT_TRUE(keeps_facing(a, b, {0, 0.1, 0.6}, kUp));  // 80.5 degrees
  EXPECT_FALSE(keeps_facing(a, b, {2, 0, 0}, kUp)) << "no area";
}

TEST(SharpenGuards, ASliverIsRefusedOnlyWithAMinimumShape) {
  const glm::dvec3 a(0, 0, 0), b(1, 0, 0), sliver(0.5, 1e-8, 0);
  EXPECT_TRUE(keeps_facing(a, b, sliver, kUp));
  EXPECT_FALSE(keeps_facing(a, b, sliver, kUp, kMinPartShape));
  EXPECT_TRUE(keeps_facing(a, b, {0.5, 1e-5, 0}, kUp, kMinPartShape));
}

TEST(SharpenGuards, AMoveThatFoldsAFaceIsRefusedAndUndone) {
  const IndexedMesh m = test::make_square(0, 0, 4, 4, 0, 4);
  Topology topo = build_topology(m.positions.size(), m.triangles);
  const FaceGeometry g = face_geometry(m.positions, m.triangles, topo);
  const uint32_t v = 2 * 5 + 2;  // the vertex at (2, 2)
  std::vector<glm::dvec3> p = m.positions;
  // Past its neighbour (3, 2): the faces between them turn over.
  EXPECT_FALSE(move_keeping_faces(p, m.triangles, topo, g, v, {3.5, 2, 0}, 0.0));
  EXPECT_EQ(p, m.positions) << "the vertex went back";
  // Lifted out of the plane by less than its edges: its faces tilt but none turns over.
  ASSERT_TRUE(move_keeping_faces(p, m.triangles, topo, g, v, {2.2, 2.1, 0.5}, 0.0));
  EXPECT_EQ(p[v], glm::dvec3(2.2, 2.1, 0.5));
}

TEST(SharpenGuards, AMoveThatLeavesASliverIsRefusedWithAMinimumShape) {
  const IndexedMesh m = test::make_square(0, 0, 4, 4, 0, 4);
  Topology topo = build_topology(m.positions.size(), m.triangles);
  const FaceGeometry g = face_geometry(m.positions, m.triangles, topo);
  const uint32_t v = 2 * 5 + 2;
  // Just inside the edge from (2, 1) to (3, 2) of its star: the face (2, 1), (3, 2), (2, 2)
  // keeps twice an area of 1e-9; the others stay well shaped.
  const glm::dvec3 target(2.5, 1.5 + 1e-9, 0);
  std::vector<glm::dvec3> p = m.positions;
  EXPECT_FALSE(move_keeping_faces(p, m.triangles, topo, g, v, target, kMinPartShape));
  EXPECT_EQ(p, m.positions);
  EXPECT_TRUE(move_keeping_faces(p, m.triangles, topo, g, v, target, 0.0));
}

TEST(SharpenGuards, ASplitMustStayWithinReachAndLeaveNoFoldNorSliver) {
  const std::vector<glm::dvec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const Triangle t{0, 1, 2};
  const glm::dvec3 centroid(1.0 / 3, 1.0 / 3, 0);
  EXPECT_TRUE(valid_split(p, t, kUp, centroid, centroid, kMinPartShape));
  // Above the face, within reach: its parts tilt but face up.
  EXPECT_TRUE(valid_split(p, t, kUp, centroid, {0.3, 0.3, 0.5}, kMinPartShape));
  // Within two longest edges (the longest is the hypotenuse, sqrt 2) of the centroid, and
  // farther.
  EXPECT_TRUE(valid_split(p, t, kUp, centroid, {1.0 / 3, 1.0 / 3, 2.5}, 0.0));
  EXPECT_FALSE(valid_split(p, t, kUp, centroid, {1.0 / 3, 1.0 / 3, 3.0}, 0.0));
  // Outside the edge from (0, 0) to (1, 0): that part turns over.
  EXPECT_FALSE(valid_split(p, t, kUp, centroid, {0.5, -0.01, 0}, 0.0));
  // Just inside it: a sliver, refused by version 3's passes only.
  EXPECT_TRUE(valid_split(p, t, kUp, centroid, {0.5, 1e-9, 0}, 0.0));
  EXPECT_FALSE(valid_split(p, t, kUp, centroid, {0.5, 1e-9, 0}, kMinPartShape));
}

}  // namespace
}  // namespace sww::sharpening
