// The crease pass on its own: an edge is cut where its ends' planes meet, nearest its midpoint,
// if they meet at more than the threshold angle and near enough; on a cube with one chamfered
// edge, the chamfer's edges are cut where the cube's two planes meet and the faces along the
// cuts, which gives back the cube's flat faces; on a cylinder, the cuts follow the rim.
#include "sharpen/crease_pass.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sharpen/sharpen_test_meshes.h"

namespace sww::sharpening {
namespace {

const double kCos29 = sharpen_cos_threshold(64);

// A unit square of two faces across its diagonal from vertex 0 to vertex 2, whose ends are
// labelled with planes through the vertical line at `line` (x, y), at angles a0 and a2 (in
// degrees) around it.
struct Square {
  IndexedMesh mesh;
  Topology topo;
  StripLabels labels;
};

Square labelled_square(double a0, double a2, const glm::dvec3& line) {
  Square s;
  s.mesh.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  s.mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  s.topo = build_topology(4, s.mesh.triangles);
  s.labels = {{1, 0, 1, 0}, {0, 0, 0, 0}, {0, kNone, 1, kNone}, {}};
  for (double a : {a0, a2}) {
    Side plane;
    plane.unit = {std::cos(a * M_PI / 180), std::sin(a * M_PI / 180), 0};
    plane.offset = glm::dot(plane.unit, line);
    s.labels.planes.push_back(plane);
  }
  return s;
}

// The corner of face 0 that runs along the diagonal (from vertex 2 to vertex 0).
constexpr uint32_t kDiagonal = 2;

TEST(SharpenCreasePass, AnEdgeIsCutWhereItsEndsPlanesMeetNearestItsMidpoint) {
  Square s = labelled_square(-45, 45, {0.5, 0.5, 0});
  CreasePoints cp = crease_points(s.mesh.positions, s.mesh.triangles, s.topo, s.labels, kCos29);
  ASSERT_EQ(cp.points.size(), 1u) << "only the diagonal has two labelled ends";
  EXPECT_EQ(cp.point_of[kDiagonal], 0u);
  EXPECT_EQ(cp.point_of[s.topo.opposite[kDiagonal]], 0u);
  EXPECT_NEAR(cp.points[0].x, 0.5, 1e-12);
  EXPECT_NEAR(cp.points[0].y, 0.5, 1e-12);
  EXPECT_NEAR(cp.points[0].z, 0.0, 1e-12);
  // Off the midpoint, within the edge's length (sqrt 2) of it.
  s = labelled_square(-45, 45, {1.2, 0.2, 0});
  cp = crease_points(s.mesh.positions, s.mesh.triangles, s.topo, s.labels, kCos29);
  ASSERT_EQ(cp.points.size(), 1u);
  EXPECT_NEAR(cp.points[0].x, 1.2, 1e-12);
  EXPECT_NEAR(cp.points[0].y, 0.2, 1e-12);
}

TEST(SharpenCreasePass, AnEdgeIsNotCutBelowTheThresholdOutOfReachOrAtACorner) {
  // Planes 20 degrees apart: below the threshold of 29.
  Square s = labelled_square(35, 55, {0.5, 0.5, 0});
  EXPECT_TRUE(
      crease_points(s.mesh.positions, s.mesh.triangles, s.topo, s.labels, kCos29).points.empty());
  // At 40 degrees they are cut.
  s = labelled_square(25, 65, {0.5, 0.5, 0});
  EXPECT_EQ(
      crease_points(s.mesh.positions, s.mesh.triangles, s.topo, s.labels, kCos29).points.size(),
      1u);
  // The planes' line farther than the edge's length from its midpoint.
  s = labelled_square(-45, 45, {2, -1, 0});
  EXPECT_TRUE(
      crease_points(s.mesh.positions, s.mesh.triangles, s.topo, s.labels, kCos29).points.empty());
  // An end on a corner.
  s = labelled_square(-45, 45, {0.5, 0.5, 0});
  s.labels.corner[2] = 1;
  EXPECT_TRUE(
      crease_points(s.mesh.positions, s.mesh.triangles, s.topo, s.labels, kCos29).points.empty());
}

TEST(SharpenCreasePass, ChamferEdgesAreCutWhereThePlanesLinePasses) {
  const IndexedMesh m = test::chamfered_cube(6);
  Topology topo = build_topology(m.positions.size(), m.triangles);
  const FaceGeometry g = face_geometry(m.positions, m.triangles, topo);
  const FaceClasses classes = classify_faces(topo, g, kCos29);
  std::vector<glm::dvec3> p = m.positions;
  SharpenStats stats;
  const StripLabels labels =
      label_strip_vertices(p, m.triangles, topo, g, classes.kind, kCos29, stats);
  const CreasePoints cp = crease_points(p, m.triangles, topo, labels, kCos29);
  const double inner = -1 + 2.0 * 5 / 6;
  size_t across = 0, cut = 0;
  for (uint32_t c = 0; c < cp.point_of.size(); ++c) {
    const uint32_t o = topo.opposite[c];
    if (o < c) continue;
    const Triangle& t = m.triangles[c / 3];
    const uint32_t u = t[c % 3], w = t[(c % 3 + 1) % 3];
    // The edges across the chamfer, from the row (y = 1, z = inner) to (y = inner, z = 1).
    const glm::dvec3 &a = m.positions[u], &b = m.positions[w];
    const bool crosses = (a.y == 1 && a.z == inner && b.y == inner && b.z == 1) ||
                         (b.y == 1 && b.z == inner && a.y == inner && a.z == 1);
    if (!crosses) continue;
    ++across;
    // Those of the two vertices that went onto the cube's corners are not cut.
    if (labels.corner[u] != 0 || labels.corner[w] != 0) {
      EXPECT_EQ(cp.point_of[c], kNone);
      continue;
    }
    ASSERT_NE(cp.point_of[c], kNone);
    EXPECT_EQ(cp.point_of[o], cp.point_of[c]);
    ++cut;
    // On the line y = z = 1, at the point nearest the edge's midpoint.
    const glm::dvec3 mid = 0.5 * (p[u] + p[w]);
    const glm::dvec3& x = cp.points[cp.point_of[c]];
    EXPECT_NEAR(x.y, 1.0, 1e-12);
    EXPECT_NEAR(x.z, 1.0, 1e-12);
    EXPECT_NEAR(x.x, mid.x, 1e-12);
  }
  EXPECT_EQ(across, 13u);  // 7 rungs and 6 diagonals
  EXPECT_EQ(cut, 9u);
  // The two others: at each end, an edge of the chamfer's outline between a vertex on the
  // plane x = -1 or 1 and one on y = 1 or z = 1, cut where those two planes meet, at one of
  // its ends (the crease pass drops them, whose parts would have no area).
  EXPECT_EQ(cp.points.size(), 11u);
}

TEST(SharpenCreasePass, CutsGiveBackTheCubesFlatFaces) {
  IndexedMesh m = test::chamfered_cube(6);
  const size_t nv = m.positions.size(), nf = m.triangles.size();
  SharpenStats stats;
  crease_pass(m.positions, m.triangles, kCos29, stats);
  EXPECT_EQ(stats.chamfer_faces, 12u);
  EXPECT_EQ(stats.snapped_vertices, 14u);
  EXPECT_EQ(m.positions.size(), nv + 9);
  // 10 of the 12 chamfer faces are cut: 8 along two edges into three parts, 2 along one into
  // two; the cuts at the chamfer's ends are dropped.
  EXPECT_EQ(stats.split_faces, 10u);
  EXPECT_EQ(m.triangles.size(), nf + 8 * 2 + 2);
  for (size_t v = nv; v < m.positions.size(); ++v) {
    EXPECT_NEAR(m.positions[v].y, 1.0, 1e-12);
    EXPECT_NEAR(m.positions[v].z, 1.0, 1e-12);
  }
  for (size_t f = 0; f < m.triangles.size(); ++f) {
    EXPECT_TRUE(test::on_axis(test::face_normal(m, f))) << "face " << f;
  }
  const Topology topo = build_topology(m.positions.size(), m.triangles);
  EXPECT_EQ(std::count(topo.fixed.begin(), topo.fixed.end(), 1), 0) << "still closed";
}

TEST(SharpenCreasePass, CutsFollowACylindersRim) {
  IndexedMesh m = test::chamfered_cylinder(64, 0.1);
  const size_t nv = m.positions.size();
  SharpenStats stats;
  crease_pass(m.positions, m.triangles, kCos29, stats);
  EXPECT_EQ(stats.chamfer_faces, 128u);
  EXPECT_EQ(stats.split_faces, 128u) << "every face of the rim's ring";
  ASSERT_EQ(m.positions.size(), nv + 128);
  // The wall is a prism of 64 sides, whose planes run up to cos(pi / 64) = 0.9988 from the
  // axis; the chamfer's faces were 0.07 from the rim.
  for (size_t v = nv; v < m.positions.size(); ++v) {
    const glm::dvec3& x = m.positions[v];
    EXPECT_NEAR(x.z, 1.0, 1e-9);
    EXPECT_NEAR(std::hypot(x.x, x.y), 1.0, 0.004);
  }
}

}  // namespace
}  // namespace sww::sharpening
