// Sides and plane meets on their own: a chamfer face of a cube's chamfered edge sees the cube's
// two face planes; a side's plane keeps to its faces near the mean normal; two planes meet in
// their line, three in their corner.
#include "sharpen/sides.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sharpen/sharpen.h"
#include "sharpen/sharpen_test_meshes.h"

namespace sww::sharpening {
namespace {

const double kCos29 = sharpen_cos_threshold(64);

Side plane(const glm::dvec3& normal, double offset) {
  Side s;
  s.unit = glm::normalize(normal);
  s.offset = offset;
  return s;
}

void expect_near(const glm::dvec3& a, const glm::dvec3& b, double tolerance = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST(SharpenSides, AChamferFaceSeesTheCubesTwoFacePlanes) {
  const IndexedMesh m = test::chamfered_cube(6);
  Topology topo = build_topology(m.positions.size(), m.triangles);
  const FaceGeometry g = face_geometry(m.positions, m.triangles, topo);
  const FaceClasses classes = classify_faces(topo, g, kCos29);
  SideSet sides(g, m.positions.size(), kCos29);
  size_t checked = 0;
  for (uint32_t f = 0; f < m.triangles.size(); ++f) {
    // Away from the cube's faces x = -1 and 1, which add a third side.
    if (classes.kind[f] != kChamfer || std::abs(g.centroid[f].x) > 0.6) continue;
    sides.clear();
    add_star_sides(topo, classes.kind, m.triangles[f], sides);
    ASSERT_EQ(sides.size(), 2u) << "face " << f;
    const std::vector<Side>& planes = sides.by_weight();
    ASSERT_EQ(planes.size(), 2u);
    // Whichever is heavier, one is y = 1 and the other z = 1.
    const bool y_first = planes[0].unit.y > 0.5;
    expect_near(planes[y_first ? 0 : 1].unit, {0, 1, 0});
    expect_near(planes[y_first ? 1 : 0].unit, {0, 0, 1});
    EXPECT_NEAR(planes[0].offset, 1.0, 1e-12);
    EXPECT_NEAR(planes[1].offset, 1.0, 1e-12);
    EXPECT_GE(planes[0].weight, planes[1].weight);
    ++checked;
  }
  EXPECT_EQ(checked, 8u);
}

TEST(SharpenSides, ASidesPlaneKeepsToItsFacesNearTheMeanNormal) {
  // Four faces: two in the plane z = 1, a lighter one tilted by 20 degrees (in the same side
  // at a threshold of 29, but 18 degrees from its mean normal, outside its plane's core) and
  // one at 40 degrees (a side of its own).
  FaceGeometry g;
  const double a20 = 20 * M_PI / 180, a40 = 40 * M_PI / 180;
  g.unit_normal = {
      {0, 0, 1}, {0, 0, 1}, {std::sin(a20), 0, std::cos(a20)}, {std::sin(a40), 0, std::cos(a40)}};
  g.centroid = {{0, 0, 1}, {1, 0, 1}, {0, 0, 5}, {0, 0, -3}};
  g.area2 = {1, 1, 0.2, 0.5};
  SideSet sides(g, 0, kCos29);
  for (uint32_t f = 0; f < 4; ++f) sides.add(f);
  sides.add(0);  // once per set
  ASSERT_EQ(sides.size(), 2u);
  const std::vector<Side>& planes = sides.by_weight();
  EXPECT_DOUBLE_EQ(planes[0].weight, 2.2);
  expect_near(planes[0].unit, {0, 0, 1});
  EXPECT_NEAR(planes[0].offset, 1.0, 1e-12) << "the tilted face at z = 5 stays out of the fit";
  EXPECT_DOUBLE_EQ(planes[1].weight, 0.5);
  expect_near(planes[1].unit, g.unit_normal[3]);
  // A new set forgets the faces.
  sides.clear();
  EXPECT_EQ(sides.size(), 0u);
  sides.add(3);
  EXPECT_EQ(sides.size(), 1u);
}

TEST(SharpenSides, TwoPlanesMeetInTheirLineNearestThePoint) {
  glm::dvec3 x;
  ASSERT_TRUE(meet_two(plane({0, 1, 0}, 1), plane({0, 0, 1}, 1), {0.3, 0.5, 0.2}, x));
  expect_near(x, {0.3, 1, 1});
  // Tilted planes through the line x = 2, y = 0 (along z).
  ASSERT_TRUE(
      meet_two(plane({1, 1, 0}, std::sqrt(2.0)), plane({1, -1, 0}, std::sqrt(2.0)), {0, 0, 7}, x));
  expect_near(x, {2, 0, 7});
  // At 45 degrees, through the line x = 1, y = 2.
  ASSERT_TRUE(meet_two(plane({1, 0, 0}, 1), plane({1, 1, 0}, 3 / std::sqrt(2.0)), {0, 0, 5}, x));
  expect_near(x, {1, 2, 5});
  EXPECT_FALSE(meet_two(plane({0, 0, 1}, 1), plane({0, 0, 1}, 2), {0, 0, 0}, x))
      << "parallel planes do not meet";
}

TEST(SharpenSides, ThreePlanesMeetInTheirCorner) {
  glm::dvec3 x;
  ASSERT_TRUE(meet_three(plane({1, 0, 0}, 1), plane({0, 1, 0}, 1), plane({0, 0, 1}, 1), x));
  expect_near(x, {1, 1, 1});
  // Three planes through (0.5, -2, 3) that are not at right angles (triple product 1/2).
  const glm::dvec3 q(0.5, -2, 3);
  const glm::dvec3 n1(1, 0, 0), n2 = glm::normalize(glm::dvec3(1, 1, 0)),
                                n3 = glm::normalize(glm::dvec3(0, 1, 1));
  ASSERT_TRUE(meet_three(plane(n1, glm::dot(n1, q)), plane(n2, glm::dot(n2, q)),
                         plane(n3, glm::dot(n3, q)), x));
  expect_near(x, q);
  // Three planes around one line, and three nearly so, make no corner.
  EXPECT_FALSE(meet_three(plane({1, 0, 0}, 1), plane({0, 1, 0}, 1), plane({1, 1, 0}, 1), x));
  const double a = 5 * M_PI / 180;
  EXPECT_FALSE(meet_three(plane({1, 0, 0}, 1), plane({0, 1, 0}, 1),
                          plane({std::cos(a), 0, std::sin(a)}, 1), x));
}

}  // namespace
}  // namespace sww::sharpening
