// The sharpener's topology on its own: opposite corners on a closed mesh, the faces it fixes
// (on a boundary, at a non-manifold edge, degenerate) and the vertex stars.
#include "sharpen/topology.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "sharpen/sharpen_test_meshes.h"
#include "support/synthetic_meshes.h"

namespace sww::sharpening {
namespace {

TEST(SharpenTopology, EveryCornerOfAClosedMeshHasItsOpposite) {
  const IndexedMesh m = test::chamfered_cube(6);
  const Topology topo = build_topology(m.positions.size(), m.triangles);
  ASSERT_EQ(topo.opposite.size(), 3 * m.triangles.size());
  for (uint32_t c = 0; c < topo.opposite.size(); ++c) {
    const uint32_t o = topo.opposite[c];
    ASSERT_NE(o, kNone) << "corner " << c;
    EXPECT_EQ(topo.opposite[o], c);
    // The same edge, the other way round.
    const Triangle& t = m.triangles[c / 3];
    const Triangle& u = m.triangles[o / 3];
    EXPECT_EQ(t[c % 3], u[(o % 3 + 1) % 3]);
    EXPECT_EQ(t[(c % 3 + 1) % 3], u[o % 3]);
  }
  EXPECT_EQ(std::count(topo.fixed.begin(), topo.fixed.end(), 1), 0);
}

TEST(SharpenTopology, StarsHoldEachFaceOfAVertexInFaceOrder) {
  const IndexedMesh m = test::tetrahedron();
  const Topology topo = build_topology(m.positions.size(), m.triangles);
  ASSERT_EQ(topo.star_start.size(), m.positions.size() + 1);
  for (uint32_t v = 0; v < m.positions.size(); ++v) {
    std::vector<uint32_t> expected;
    for (uint32_t f = 0; f < m.triangles.size(); ++f) {
      if (std::count(m.triangles[f].begin(), m.triangles[f].end(), v) != 0) expected.push_back(f);
    }
    const std::vector<uint32_t> star(topo.star_faces.begin() + topo.star_start[v],
                                     topo.star_faces.begin() + topo.star_start[v + 1]);
    EXPECT_EQ(star, expected) << "vertex " << v;
  }
}

TEST(SharpenTopology, BoundaryFacesAreFixed) {
  const IndexedMesh m = test::make_square(0, 0, 1, 1, 0, 3);
  const Topology topo = build_topology(m.positions.size(), m.triangles);
  for (uint32_t f = 0; f < m.triangles.size(); ++f) {
    bool on_boundary = false;
    for (uint32_t k = 0; k < 3; ++k) on_boundary = on_boundary || topo.opposite[3 * f + k] == kNone;
    EXPECT_EQ(topo.fixed[f] != 0, on_boundary) << "face " << f;
  }
  // 8 of the 3 x 3 grid's 18 faces touch no boundary edge.
  EXPECT_EQ(std::count(topo.fixed.begin(), topo.fixed.end(), 0), 8);
}

TEST(SharpenTopology, ANonManifoldEdgeFixesItsFaces) {
  // A tetrahedron with a third face on its edge 0-1: three faces share that edge.
  IndexedMesh m = test::tetrahedron();
  m.positions.push_back({0.5, -1, 0.5});
  m.triangles.push_back({1, 0, 4});
  const Topology topo = build_topology(m.positions.size(), m.triangles);
  // Faces 0 ({0, 2, 1}), 1 ({0, 1, 3}) and 4 hold the edge; faces 0 and 4 run along it the same
  // way.
  EXPECT_NE(topo.fixed[0], 0);
  EXPECT_NE(topo.fixed[1], 0);
  EXPECT_NE(topo.fixed[4], 0);
  EXPECT_EQ(topo.fixed[2], 0);
  EXPECT_EQ(topo.fixed[3], 0);
}

TEST(SharpenTopology, ADegenerateFaceIsFixed) {
  IndexedMesh m = test::tetrahedron();
  m.triangles.push_back({2, 2, 3});
  const Topology topo = build_topology(m.positions.size(), m.triangles);
  EXPECT_NE(topo.fixed[4], 0);
}

}  // namespace
}  // namespace sww::sharpening
