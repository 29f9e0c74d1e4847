// The path tracer (section 3.2) on its own: straight where M is flat, around what is marked,
// along M's boundary with dummy-vertex holes, and always a chain of mesh edges.
#include "retile/paths.h"

#include <algorithm>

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

double polyline_length(const Surface& surface, const std::vector<VH>& path) {
  double total = 0;
  for (size_t i = 0; i + 1 < path.size(); ++i)
    total += length(surface.point(path[i + 1]) - surface.point(path[i]));
  return total;
}

// Every consecutive pair of a committed path is an edge of M.
void expect_edge_chain(const Surface& surface, const std::vector<VH>& path) {
  for (size_t i = 0; i + 1 < path.size(); ++i)
    EXPECT_TRUE(surface.mesh().find_halfedge(path[i], path[i + 1]).is_valid()) << i;
}

// Marks the squares of column x = 4 from y = 0 up to y = rows as triangloid 0.
void mark_wall(Surface* surface, uint32_t rows) {
  for (uint32_t j = 0; j < rows; ++j) {
    for (int k = 0; k < 2; ++k)
      surface->set_triangloid(FH(static_cast<int>(2 * (4 + j * kN) + k)), 0);
  }
}

struct Fixture {
  explicit Fixture(bool boundary_arcs = false)
      : surface(flat_grid(kN)), tracer(surface, scratch, scale, 10, boundary_arcs) {
    scale.edge_length = 2.0;
  }
  Surface surface;
  SearchScratch scratch;
  Scale scale;
  PathTracer tracer;
};

TEST(Paths, AcrossFlatMIsTheStraightSegment) {
  Fixture fx;
  const VH a = at(1, 2), b = at(6, 5);  // not along grid lines or diagonals
  std::vector<VH> path;
  Rejection why;
  ASSERT_TRUE(fx.tracer.trace(a, b, &path, &why)) << why.reason;
  EXPECT_EQ(fx.tracer.plane_paths(), 1u);
  EXPECT_EQ(fx.tracer.fallback_paths(), 0u);
  ASSERT_GE(path.size(), 3u);
  EXPECT_EQ(path.front(), a);
  EXPECT_EQ(path.back(), b);
  expect_edge_chain(fx.surface, path);
  const glm::dvec3 pa = fx.surface.point(a), pb = fx.surface.point(b);
  EXPECT_NEAR(polyline_length(fx.surface, path), length(pb - pa), 1e-9);
  const glm::dvec3 dir = unit(pb - pa);
  for (VH v : path) {
    const glm::dvec3 x = fx.surface.point(v) - pa;
    EXPECT_NEAR(length(x - glm::dot(x, dir) * dir), 0.0, 1e-9);
  }
}

// A fallback path may run along an edge of M through several of its Steiner points: each is
// split onto the piece of the edge that holds it after the splits before it.
TEST(Paths, CommitsSeveralPointsOnOneEdgeInOrder) {
  for (bool from_a : {true, false}) {
    Fixture fx;
    const SurfaceMesh& m = fx.surface.mesh();
    const VH a = at(3, 3), x = at(4, 3);
    const HH ax = m.find_halfedge(a, x);
    ASSERT_TRUE(ax.is_valid());
    const EH e = m.edge_handle(ax);
    const bool a_first = m.halfedge_handle(e, 0) == ax;  // t runs from a to x
    // Points at a quarter, half and three quarters of the way from a, in the path's order.
    std::vector<double> along = {0.25, 0.5, 0.75};
    if (!from_a) std::reverse(along.begin(), along.end());
    std::vector<PathNode> nodes;
    for (double s : along) nodes.push_back({VH(), e, a_first ? s : 1 - s});
    const VH start = from_a ? a : x, end = from_a ? x : a;
    std::vector<VH> path;
    ASSERT_TRUE(fx.tracer.commit_path(start, end, nodes, &path));
    ASSERT_EQ(path.size(), 5u);
    EXPECT_EQ(path.front(), start);
    EXPECT_EQ(path.back(), end);
    expect_edge_chain(fx.surface, path);
    const glm::dvec3 pa = fx.surface.point(a), px = fx.surface.point(x);
    for (size_t k = 0; k < 3; ++k) {
      EXPECT_NEAR(length(fx.surface.point(path[k + 1]) - (pa + along[k] * (px - pa))), 0.0, 1e-12)
          << k;
    }
  }
}

TEST(Paths, NeighboursAreJoinedByTheirEdge) {
  Fixture fx;
  std::vector<VH> path;
  Rejection why;
  ASSERT_TRUE(fx.tracer.trace(at(3, 3), at(4, 3), &path, &why));
  EXPECT_EQ(path, (std::vector<VH>{at(3, 3), at(4, 3)}));
}

TEST(Paths, ShorteningStraightensAZigzag) {
  Fixture fx;
  const VH a = at(1, 4), b = at(7, 4);
  // Crossings of the grid's vertical edges x = i, alternately just above and just below the
  // line y = 4: a zigzag around the straight path.
  std::vector<PathNode> nodes;
  const SurfaceMesh& m = fx.surface.mesh();
  for (uint32_t i = 2; i <= 6; ++i) {
    const uint32_t j = (i % 2 == 0) ? 4 : 3;  // edges (i, j) -> (i, j + 1)
    const HH h = m.find_halfedge(at(i, j), at(i, j + 1));
    ASSERT_TRUE(h.is_valid());
    const EH e = m.edge_handle(h);
    const bool forward = m.halfedge_handle(e, 0) == h;
    nodes.push_back({VH(), e, forward ? 0.7 : 0.3});
  }
  fx.tracer.shorten(a, b, &nodes);
  for (const PathNode& node : nodes) {
    const HH h = m.halfedge_handle(node.edge, 0);
    const glm::dvec3 p0 = fx.surface.point(m.from_vertex_handle(h));
    const glm::dvec3 p1 = fx.surface.point(m.to_vertex_handle(h));
    EXPECT_NEAR((p0 + node.t * (p1 - p0)).y, 4.0, 0.02);  // kept off the edge's ends
  }
}

TEST(Paths, GoesAroundMarkedFacesByTheFallback) {
  Fixture fx;
  // A wall of marked squares across the straight line at x = 4, open above y = 6.
  mark_wall(&fx.surface, 6);
  const VH a = at(2, 2), b = at(6, 2);
  std::vector<VH> path;
  Rejection why;
  ASSERT_TRUE(fx.tracer.trace(a, b, &path, &why)) << why.reason;
  EXPECT_EQ(fx.tracer.fallback_paths(), 1u);
  expect_edge_chain(fx.surface, path);
  // It passes the wall's open end: at least up to y = 6, so longer than 2 * 4 + 4.
  double top = 0;
  for (VH v : path) top = std::max(top, fx.surface.point(v).y);
  EXPECT_GE(top, 6.0 - 1e-9);
  EXPECT_GT(polyline_length(fx.surface, path), 8.0);
  // No committed segment runs through a marked face.
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const glm::dvec3 mid = 0.5 * (fx.surface.point(path[i]) + fx.surface.point(path[i + 1]));
    EXPECT_FALSE(mid.x > 4.0 + 1e-9 && mid.x < 5.0 - 1e-9 && mid.y < 6.0 - 1e-9) << i;
  }
}

TEST(Paths, FailsWhenTheMarkedRegionCutsMInTwo) {
  Fixture fx;
  mark_wall(&fx.surface, kN);
  std::vector<VH> path;
  Rejection why;
  EXPECT_FALSE(fx.tracer.trace(at(2, 2), at(6, 2), &path, &why));
  EXPECT_EQ(why.stage, "path");
}

TEST(Paths, SamplesAreNotFreeForOtherPaths) {
  Fixture fx;
  EXPECT_TRUE(fx.tracer.vertex_free(at(3, 3)));
  fx.surface.set_sample(at(3, 3), 0);
  EXPECT_FALSE(fx.tracer.vertex_free(at(3, 3)));
  EXPECT_FALSE(fx.tracer.vertex_free(at(0, 3)));  // on M's boundary
}

TEST(Paths, BoundaryArcJoinsSamplesAlongAHole) {
  Fixture fx(true);
  const VH a = at(2, 0), b = at(4, 0);  // M lies left of the boundary running in +x at y = 0
  std::vector<VH> path;
  ASSERT_TRUE(fx.tracer.boundary_arc(a, b, &path));
  EXPECT_EQ(path, (std::vector<VH>{at(2, 0), at(3, 0), at(4, 0)}));
  Rejection why;
  ASSERT_TRUE(fx.tracer.trace(a, b, &path, &why));
  EXPECT_EQ(path.size(), 3u);
  // Not against the boundary's direction, and not past another sample.
  EXPECT_FALSE(fx.tracer.boundary_arc(b, a, &path));
  fx.surface.set_sample(at(3, 0), 5);
  EXPECT_FALSE(fx.tracer.boundary_arc(a, b, &path));
}

TEST(Paths, EdgePathsRunFromEitherEnd) {
  Fixture fx;
  EdgePaths paths;
  const std::vector<VH> path{at(1, 1), at(2, 1), at(3, 1)};
  paths.store(7, 3, path);  // runs from vertex 7 of M' to vertex 3
  EXPECT_TRUE(paths.has(3, 7));
  EXPECT_EQ(paths.between(7, 3), path);
  EXPECT_EQ(paths.between(3, 7), (std::vector<VH>{at(3, 1), at(2, 1), at(1, 1)}));
  paths.store_virtual(3, 7);  // keeps the path it has
  EXPECT_EQ(paths.between(7, 3), path);
  paths.store_virtual(3, 9);
  ASSERT_EQ(paths.polylines(fx.surface).size(), 1u);  // edges to a dummy have no polyline
  flag_path(fx.surface, path, +1);
  const HH h = fx.surface.mesh().find_halfedge(at(1, 1), at(2, 1));
  EXPECT_TRUE(fx.surface.is_path(fx.surface.mesh().edge_handle(h)));
  flag_path(fx.surface, path, -1);
  EXPECT_FALSE(fx.surface.is_path(fx.surface.mesh().edge_handle(h)));
}

}  // namespace
}  // namespace sww::retiling
