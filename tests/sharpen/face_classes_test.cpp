// Face geometry and face classes on their own: on a cube with one chamfered edge and on a
// cylinder with a chamfered rim, the chamfer faces are exactly the chamfer's row; the classes
// found again around moved vertices are those a full classification finds.
#include "sharpen/face_classes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sharpen/sharpen.h"
#include "sharpen/sharpen_test_meshes.h"

namespace sww::sharpening {
namespace {

// About 29 degrees: below the chamfers' 45.
const double kCos29 = sharpen_cos_threshold(64);

struct Classified {
  Topology topo;
  FaceGeometry geometry;
  FaceClasses classes;
};

Classified classify(const IndexedMesh& m, double cos_t) {
  Classified c;
  c.topo = build_topology(m.positions.size(), m.triangles);
  c.geometry = face_geometry(m.positions, m.triangles, c.topo);
  c.classes = classify_faces(c.topo, c.geometry, cos_t);
  return c;
}

TEST(SharpenFaceClasses, FaceGeometryHasNormalCentroidAndTwiceTheArea) {
  IndexedMesh m;
  m.positions = {{0, 0, 0}, {2, 0, 0}, {0, 3, 0}, {4, 0, 0}};
  m.triangles = {{0, 1, 2}, {0, 1, 3}};  // the second has no area
  Topology topo = build_topology(m.positions.size(), m.triangles);
  topo.fixed.assign(2, 0);
  const FaceGeometry g = face_geometry(m.positions, m.triangles, topo);
  EXPECT_EQ(g.unit_normal[0], glm::dvec3(0, 0, 1));
  EXPECT_EQ(g.area2[0], 6.0);
  EXPECT_DOUBLE_EQ(g.centroid[0].x, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(g.centroid[0].y, 1.0);
  EXPECT_EQ(topo.fixed[0], 0);
  EXPECT_EQ(g.area2[1], 0.0);
  EXPECT_NE(topo.fixed[1], 0) << "a face without area is never changed";
}

TEST(SharpenFaceClasses, TheChamferOfACubeEdgeIsExactlyItsChamferFaces) {
  const IndexedMesh m = test::chamfered_cube(6);
  const Classified c = classify(m, kCos29);
  const glm::dvec3 chamfer_normal = glm::dvec3(0, 1, 1) / std::sqrt(2.0);
  size_t chamfers = 0;
  for (size_t f = 0; f < m.triangles.size(); ++f) {
    const bool in_chamfer = glm::dot(c.geometry.unit_normal[f], chamfer_normal) > 1 - 1e-12;
    EXPECT_EQ(c.classes.kind[f] == kChamfer, in_chamfer) << "face " << f;
    chamfers += in_chamfer ? 1 : 0;
    // The cube's own edges are 90 degrees, but the faces along them join flat faces.
    if (!in_chamfer) {
      EXPECT_TRUE(test::on_axis(c.geometry.unit_normal[f]));
    }
  }
  EXPECT_EQ(chamfers, 12u);  // the row of 6 squares, two triangles each
  EXPECT_EQ(std::count(c.classes.kind.begin(), c.classes.kind.end(), kFixed), 0);
}

TEST(SharpenFaceClasses, AChamferFlatterThanTheThresholdIsNoChamfer) {
  const IndexedMesh m = test::chamfered_cube(6);
  // 60 degrees (256 sin 30° = 128): the chamfer's 45-degree edges are not sharp.
  const Classified c = classify(m, sharpen_cos_threshold(128));
  EXPECT_EQ(std::count(c.classes.kind.begin(), c.classes.kind.end(), kChamfer), 0);
  // A plain cube has none at any threshold below 90 degrees.
  const Classified cube = classify(test::grid_cube(6), kCos29);
  EXPECT_EQ(std::count(cube.classes.kind.begin(), cube.classes.kind.end(), kChamfer), 0);
}

TEST(SharpenFaceClasses, TheChamferOfACylindersRimIsExactlyItsChamferFaces) {
  constexpr uint32_t kSegments = 64;
  constexpr double kWidth = 0.1;
  const IndexedMesh m = test::chamfered_cylinder(kSegments, kWidth);
  const Classified c = classify(m, kCos29);
  size_t chamfers = 0;
  for (size_t f = 0; f < m.triangles.size(); ++f) {
    // The rim's ring runs from the wall's top ring to the cap's outer ring.
    bool in_rim = true;
    for (uint32_t v : m.triangles[f]) {
      const glm::dvec3& p = m.positions[v];
      in_rim = in_rim && p.z > 1 - kWidth - 1e-9 && std::hypot(p.x, p.y) > 1 - kWidth - 1e-9;
    }
    EXPECT_EQ(c.classes.kind[f] == kChamfer, in_rim) << "face " << f;
    chamfers += in_rim ? 1 : 0;
  }
  EXPECT_EQ(chamfers, 2 * kSegments);
  // The wall's faces turn by 360 / 64 degrees from segment to segment: flat, except along the
  // rims.
  EXPECT_GT(std::count(c.classes.kind.begin(), c.classes.kind.end(), kFlat), 1500);
}

TEST(SharpenFaceClasses, ClassesFoundAgainAroundMovedVerticesAreAFullClassification) {
  IndexedMesh m = test::chamfered_cube(6);
  Classified c = classify(m, kCos29);
  // Move the chamfer's vertices on the face y = 1 onto the old edge (a move that turns the
  // chamfer faces and the faces beside them), and one vertex of the face x = -1 outwards.
  std::vector<uint32_t> moved;
  for (uint32_t v = 0; v < m.positions.size(); ++v) {
    glm::dvec3& p = m.positions[v];
    if (p.y == 1 && p.z == -1 + 2.0 * 5 / 6 && std::abs(p.x) < 1) {
      p.z = 1;
      moved.push_back(v);
    } else if (p.x == -1 && p.y == 0 && p.z == 0) {
      p.x = -1.2;
      moved.push_back(v);
    }
  }
  ASSERT_EQ(moved.size(), 6u);
  update_face_geometry(m.positions, m.triangles, moved, c.geometry, c.topo);
  reclassify_faces(c.topo, c.geometry, kCos29, moved, c.classes);
  const Classified full = classify(m, kCos29);
  EXPECT_EQ(c.classes.sharp, full.classes.sharp);
  EXPECT_EQ(c.classes.flat, full.classes.flat);
  EXPECT_EQ(c.classes.kind, full.classes.kind);
  EXPECT_NE(c.classes.kind, classify(test::chamfered_cube(6), kCos29).classes.kind)
      << "the moves changed some classes";
}

}  // namespace
}  // namespace sww::sharpening
