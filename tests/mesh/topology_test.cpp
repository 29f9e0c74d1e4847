// compute_topology on meshes built in code, grouped by topology: closed genus 0, torus, open
// cylinder, disk, several components.
#include "mesh/topology.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "mesh/corner_table.h"
#include "mesh_test_util.h"

namespace sww {
namespace {

// An n x m grid of quads on the parameter rectangle, glued into a torus (wrap both ways) or a
// cylinder (wrap in u only). Positions do not matter to topology.
std::vector<Triangle> grid(uint32_t n, uint32_t m, bool wrap_v, uint32_t& num_vertices) {
  const uint32_t rows = wrap_v ? m : m + 1;
  num_vertices = n * rows;
  const auto id = [&](uint32_t i, uint32_t j) { return (i % n) * rows + (j % rows); };
  std::vector<Triangle> triangles;
  for (uint32_t i = 0; i < n; ++i) {
    for (uint32_t j = 0; j < m; ++j) {
      triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  return triangles;
}

TopologyInfo topology_of(const std::vector<Triangle>& triangles, uint32_t num_vertices) {
  Result<CornerTable> table = CornerTable::build(triangles, num_vertices);
  EXPECT_TRUE(table) << table.status().message();
  return table ? compute_topology(*table) : TopologyInfo();
}

TEST(MeshTopology, TetrahedronIsASphere) {
  const IndexedMesh tetra = test::tetrahedron();
  const TopologyInfo info = topology_of(tetra.triangles, 4);
  EXPECT_EQ(info.num_components, 1u);
  EXPECT_EQ(info.num_boundary_loops, 0u);
  EXPECT_EQ(info.euler_characteristic, 2);
  EXPECT_EQ(info.genus, 0);
  ASSERT_EQ(info.components.size(), 1u);
  EXPECT_EQ(info.components[0].num_edges, 6u);
  EXPECT_EQ(info.face_component, (std::vector<uint32_t>{0, 0, 0, 0}));
}

TEST(MeshTopology, TorusHasGenus1) {
  uint32_t num_vertices = 0;
  const std::vector<Triangle> torus = grid(6, 4, true, num_vertices);
  const TopologyInfo info = topology_of(torus, num_vertices);
  EXPECT_EQ(info.num_components, 1u);
  EXPECT_EQ(info.num_boundary_loops, 0u);
  EXPECT_EQ(info.euler_characteristic, 0);
  EXPECT_EQ(info.genus, 1);
}

TEST(MeshTopology, CylinderHasTwoBoundaryLoops) {
  uint32_t num_vertices = 0;
  const std::vector<Triangle> cylinder = grid(5, 3, false, num_vertices);
  const TopologyInfo info = topology_of(cylinder, num_vertices);
  EXPECT_EQ(info.num_boundary_loops, 2u);
  EXPECT_EQ(info.euler_characteristic, 0);
  EXPECT_EQ(info.genus, 0);
  ASSERT_EQ(info.boundary_loops.size(), 2u);
  for (const std::vector<uint32_t>& loop : info.boundary_loops) EXPECT_EQ(loop.size(), 5u);
}

TEST(MeshTopology, DiskLoopFollowsFaceOrientation) {
  // A square of two triangles, counter-clockwise seen from +z.
  const std::vector<Triangle> square = {{0, 1, 2}, {0, 2, 3}};
  const TopologyInfo info = topology_of(square, 4);
  EXPECT_EQ(info.num_boundary_loops, 1u);
  EXPECT_EQ(info.euler_characteristic, 1);
  EXPECT_EQ(info.genus, 0);
  ASSERT_EQ(info.boundary_loops.size(), 1u);
  std::vector<uint32_t> loop = info.boundary_loops[0];
  std::rotate(loop.begin(), std::min_element(loop.begin(), loop.end()), loop.end());
  EXPECT_EQ(loop, (std::vector<uint32_t>{0, 1, 2, 3}));
  EXPECT_EQ(info.boundary_loop_component, (std::vector<uint32_t>{0}));
}

TEST(MeshTopology, ComponentsAreCountedAndSummed) {
  IndexedMesh tetra = test::tetrahedron();
  std::vector<Triangle> triangles = tetra.triangles;
  uint32_t torus_vertices = 0;
  for (Triangle t : grid(4, 3, true, torus_vertices)) {
    for (uint32_t& v : t) v += 4;
    triangles.push_back(t);
  }
  triangles.push_back({4 + torus_vertices, 5 + torus_vertices, 6 + torus_vertices});
  const TopologyInfo info = topology_of(triangles, 7 + torus_vertices);
  EXPECT_EQ(info.num_components, 3u);
  EXPECT_EQ(info.genus, 1);
  EXPECT_EQ(info.euler_characteristic, 2 + 0 + 1);
  EXPECT_EQ(info.num_boundary_loops, 1u);
  ASSERT_EQ(info.components.size(), 3u);
  EXPECT_EQ(info.components[1].genus, 1);
  EXPECT_EQ(info.components[2].num_boundary_loops, 1u);
  EXPECT_EQ(info.face_component.back(), 2u);
}

TEST(MeshTopology, EmptyTable) {
  const TopologyInfo info = topology_of({}, 3);
  EXPECT_EQ(info.num_components, 0u);
  EXPECT_EQ(info.genus, 0);
}

}  // namespace
}  // namespace sww
