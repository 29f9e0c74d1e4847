// Tests of the thickness map on shapes whose thickness is known: a cylinder measures its
// diameter away from its caps, a slab its thickness, a sphere and a torus's tube their
// diameters; an open sheet has none. And the point query, the options and determinism.
#include "metrics/thickness.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "metrics/test_meshes.h"
#include "metrics/triangle_bvh.h"

namespace sww {
namespace {

std::vector<double> map_of(const IndexedMesh& mesh, const ThicknessOptions& options = {}) {
  Result<std::vector<double>> map = thickness_map(mesh, options);
  EXPECT_TRUE(map.is_ok()) << map.status().message();
  return map.is_ok() ? *map : std::vector<double>(mesh.num_vertices(), -1.0);
}

TEST(Thickness, CylinderIsItsDiameterAwayFromTheCaps) {
  const double radius = 0.5;
  const IndexedMesh mesh = test::capped_cylinder(radius, 4.0, 64, 32);
  const std::vector<double> map = map_of(mesh);
  int checked = 0;
  for (uint32_t v = 0; v < mesh.num_vertices(); ++v) {
    if (std::abs(mesh.positions[v].z) > 1.0) continue;
    EXPECT_NEAR(map[v], 2 * radius, 0.05 * 2 * radius) << "vertex " << v;
    ++checked;
  }
  EXPECT_EQ(checked, 64 * 17);
}

TEST(Thickness, SlabIsItsThickness) {
  // The cube [-1, 1]^3 flattened to 4 x 4 x 0.4: its top and bottom away from the rim.
  IndexedMesh mesh = test::grid_cube(20);
  for (glm::dvec3& p : mesh.positions) p *= glm::dvec3(2.0, 2.0, 0.2);
  const std::vector<double> map = map_of(mesh);
  int checked = 0;
  for (uint32_t v = 0; v < mesh.num_vertices(); ++v) {
    const glm::dvec3& p = mesh.positions[v];
    if (std::abs(p.x) > 1.5 || std::abs(p.y) > 1.5 || std::abs(std::abs(p.z) - 0.2) > 1e-12) {
      continue;
    }
    EXPECT_NEAR(map[v], 0.4, 0.05 * 0.4) << "vertex " << v;
    ++checked;
  }
  EXPECT_GT(checked, 300);
}

TEST(Thickness, SphereIsItsDiameter) {
  const IndexedMesh mesh = test::sphere(4);
  const std::vector<double> map = map_of(mesh);
  for (uint32_t v = 0; v < mesh.num_vertices(); ++v) {
    EXPECT_NEAR(map[v], 2.0, 0.05 * 2.0) << "vertex " << v;
  }
}

TEST(Thickness, TorusIsItsTubesDiameter) {
  const IndexedMesh mesh = test::torus(96, 32, 1.0, 0.25);
  const std::vector<double> map = map_of(mesh);
  for (uint32_t v = 0; v < mesh.num_vertices(); ++v) {
    EXPECT_NEAR(map[v], 0.5, 0.05 * 0.5) << "vertex " << v;
  }
}

TEST(Thickness, OpenSheetHasNone) {
  const IndexedMesh sheet = test::make_square(0, 0, 1, 1, 0, 8);
  for (double t : map_of(sheet)) EXPECT_EQ(t, kNoThickness);
}

TEST(Thickness, AtAPointOfAFace) {
  const IndexedMesh mesh = test::sphere(4);
  Result<TriangleBvh> bvh = TriangleBvh::build(mesh);
  ASSERT_TRUE(bvh.is_ok());
  for (uint32_t f = 0; f < mesh.num_triangles(); f += 37) {
    const Triangle& t = mesh.triangles[f];
    const glm::dvec3 centroid =
        (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0;
    EXPECT_NEAR(thickness_at(*bvh, centroid, f), 2.0, 0.05 * 2.0) << "face " << f;
    // A point off the face is measured from its closest point on it; a corner works too.
    EXPECT_NEAR(thickness_at(*bvh, 1.01 * centroid, f), 2.0, 0.05 * 2.0) << "face " << f;
    EXPECT_NEAR(thickness_at(*bvh, mesh.positions[t[0]], f), 2.0, 0.05 * 2.0) << "face " << f;
  }
  EXPECT_EQ(thickness_at(*bvh, glm::dvec3(0.0), mesh.num_triangles()), kNoThickness);
}

TEST(Thickness, SameMapForAnyThreadCountAndAGivenBvh) {
  const IndexedMesh mesh = test::torus(64, 24, 1.0, 0.3);
  ThicknessOptions one, two;
  one.num_threads = 1;
  two.num_threads = 2;
  const std::vector<double> a = map_of(mesh, one);
  const std::vector<double> b = map_of(mesh, two);
  Result<TriangleBvh> bvh = TriangleBvh::build(mesh);
  ASSERT_TRUE(bvh.is_ok());
  Result<std::vector<double>> c = thickness_map(mesh, *bvh, one);
  ASSERT_TRUE(c.is_ok());
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(a.data(), c->data(), a.size() * sizeof(double)), 0);
}

TEST(Thickness, RejectsBadOptionsAndAForeignBvh) {
  const IndexedMesh mesh = test::sphere(2);
  ThicknessOptions bad;
  bad.rays = 0;
  EXPECT_EQ(thickness_map(mesh, bad).status().code(), StatusCode::kInvalidArgument);
  bad = {};
  bad.cone_degrees = 90;
  EXPECT_EQ(thickness_map(mesh, bad).status().code(), StatusCode::kInvalidArgument);
  Result<TriangleBvh> other = TriangleBvh::build(test::sphere(1));
  ASSERT_TRUE(other.is_ok());
  EXPECT_EQ(thickness_map(mesh, *other).status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(thickness_map(IndexedMesh{}).status().code(), StatusCode::kInvalidMesh);
}

}  // namespace
}  // namespace sww
