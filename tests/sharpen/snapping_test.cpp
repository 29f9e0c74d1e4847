// Snapping on its own: on a cube with one chamfered edge, the strip vertices are the chamfer's
// two rows of vertices, each on the nearest of the cube's planes, and one vertex at each end of
// the chamfer goes onto the cube's corner there; on a rounded edge, the vertices between the
// two planes go onto one of them.
#include "sharpen/snapping.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sharpen/guards.h"
#include "sharpen/sharpen_test_meshes.h"

namespace sww::sharpening {
namespace {

const double kCos29 = sharpen_cos_threshold(64);
const double kInner = -1 + 2.0 * 5 / 6;  // chamfered_cube(6)'s chamfer runs from here to 1

struct Strip {
  IndexedMesh mesh;
  Topology topo;
  FaceGeometry geometry;
  FaceClasses classes;
};

Strip classified(IndexedMesh m) {
  Strip s{std::move(m), {}, {}, {}};
  s.topo = build_topology(s.mesh.positions.size(), s.mesh.triangles);
  s.geometry = face_geometry(s.mesh.positions, s.mesh.triangles, s.topo);
  s.classes = classify_faces(s.topo, s.geometry, kCos29);
  return s;
}

bool on_chamfer(const glm::dvec3& p) {
  return (p.y == 1 && p.z == kInner) || (p.y == kInner && p.z == 1);
}

TEST(SharpenSnapping, StripVerticesGoOntoTheNearestPlaneAndTheCorners) {
  Strip s = classified(test::chamfered_cube(6));
  std::vector<glm::dvec3> p = s.mesh.positions;
  SharpenStats stats;
  const StripLabels labels =
      label_strip_vertices(p, s.mesh.triangles, s.topo, s.geometry, s.classes.kind, kCos29, stats);
  size_t strip = 0, corners = 0;
  for (uint32_t v = 0; v < p.size(); ++v) {
    const glm::dvec3& was = s.mesh.positions[v];
    ASSERT_EQ(labels.labelled[v] != 0, on_chamfer(was)) << "vertex " << v;
    if (labels.labelled[v] == 0) {
      EXPECT_EQ(p[v], was);
      continue;
    }
    ++strip;
    if (labels.corner[v] != 0) {
      // The end of the chamfer nearest the cube's corner (ties: the first vertex) takes it.
      EXPECT_EQ(p[v], glm::dvec3(was.x, 1, 1)) << "vertex " << v;
      ++corners;
      continue;
    }
    EXPECT_EQ(p[v], was) << "already on its plane";
    const Side& plane = labels.plane(v);
    EXPECT_NEAR(glm::dot(plane.unit, was) - plane.offset, 0.0, 1e-12);
    if (std::abs(was.x) < 1) {
      // Inside the chamfer: y = 1 or z = 1, whichever the vertex lies on.
      EXPECT_NEAR(plane.unit.y, was.y == 1 ? 1.0 : 0.0, 1e-12);
      EXPECT_NEAR(plane.unit.z, was.z == 1 ? 1.0 : 0.0, 1e-12);
    }
  }
  EXPECT_EQ(strip, 14u);   // two rows of 7
  EXPECT_EQ(corners, 2u);  // one for each end
  EXPECT_EQ(stats.snapped_vertices, 14u);
}

TEST(SharpenSnapping, AVertexBetweenTwoPlanesGoesOntoOneOfThem) {
  // At 16 degrees (256 sin 8.1° = 36), the rounded edge's two rows are chamfer faces.
  const double cos16 = sharpen_cos_threshold(36);
  const IndexedMesh m = test::rounded_cube(6);
  const double inset = 1 - 1.0 / 12;
  Topology topo = build_topology(m.positions.size(), m.triangles);
  const FaceGeometry g = face_geometry(m.positions, m.triangles, topo);
  const FaceClasses classes = classify_faces(topo, g, cos16);
  ASSERT_EQ(std::count(classes.kind.begin(), classes.kind.end(), kChamfer), 24);
  std::vector<glm::dvec3> p = m.positions;
  const std::vector<uint32_t> moved =
      snap_strip_vertices(p, m.triangles, topo, g, classes.kind, cos16, kMinPartShape);
  size_t middle = 0;
  for (uint32_t v = 0; v < p.size(); ++v) {
    const glm::dvec3& was = m.positions[v];
    if (!(was.y == inset && was.z == inset && std::abs(was.x) < 1)) continue;
    ++middle;
    EXPECT_NE(std::find(moved.begin(), moved.end(), v), moved.end()) << "vertex " << v;
    // 1 / 12 from both planes: onto one of them, straight across.
    EXPECT_EQ(p[v].x, was.x);
    const bool onto_y = std::abs(p[v].y - 1) < 1e-12 && p[v].z == was.z;
    const bool onto_z = std::abs(p[v].z - 1) < 1e-12 && p[v].y == was.y;
    EXPECT_TRUE(onto_y || onto_z) << "vertex " << v << " at " << p[v].y << ", " << p[v].z;
  }
  EXPECT_EQ(middle, 5u);
}

TEST(SharpenSnapping, TheNearestVertexTakesACornerOthersNearItAreTheSame) {
  // (vertex, candidate): the corner, its distance squared, the vertex's shortest edge squared.
  const std::vector<std::pair<uint32_t, CornerCandidate>> candidates = {
      {3, {{1, 1, 1}, 0.09, 0.04}},      // 0.3 from the corner
      {5, {{1.05, 1, 1}, 0.04, 0.04}},   // the same corner seen 0.05 away, 0.2 from it
      {8, {{-1, 1, 1}, 0.16, 0.04}},     // another corner
      {9, {{-1, 1, 1.5}, 0.01, 0.04}}};  // 0.5 from that one: farther than 2 x 0.2
  EXPECT_EQ(take_corners(candidates), (std::vector<uint32_t>{3, 1, 2}));
}

TEST(SharpenSnapping, OnlyVerticesOfChamferFacesHaveATarget) {
  Strip s = classified(test::chamfered_cube(6));
  SideSet sides(s.geometry, s.mesh.positions.size(), kCos29);
  for (uint32_t v = 0; v < s.mesh.positions.size(); ++v) {
    glm::dvec3 target;
    const bool has =
        snap_target(s.mesh.positions, s.mesh.triangles, s.topo, s.classes.kind, v, sides, target);
    EXPECT_EQ(has, on_chamfer(s.mesh.positions[v])) << "vertex " << v;
  }
}

}  // namespace
}  // namespace sww::sharpening
