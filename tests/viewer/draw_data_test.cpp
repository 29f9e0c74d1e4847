// CPU vertex arrays: soups, normals, lines, bounds and area.
#include "draw_data.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "support/synthetic_meshes.h"

namespace sww::viewer {
namespace {

TEST(DrawData, SoupHasThreeVerticesPerFaceWithFaceColours) {
  const IndexedMesh mesh = test::tetrahedron();
  std::vector<Rgba8> face_colors(mesh.num_triangles());
  for (size_t f = 0; f < face_colors.size(); ++f) face_colors[f] = clers_palette()[f];
  SoupColors colors;
  colors.per_face = &face_colors;
  const std::vector<DrawVertex> soup =
      build_soup(mesh.positions, mesh.triangles, 0, mesh.num_triangles(), nullptr, colors);
  ASSERT_EQ(soup.size(), 3 * mesh.num_triangles());
  for (size_t i = 0; i < soup.size(); ++i) EXPECT_EQ(soup[i].color, face_colors[i / 3]);
  // A range builds only its faces.
  EXPECT_EQ(build_soup(mesh.positions, mesh.triangles, 1, 3, nullptr, colors).size(), 6u);
  EXPECT_TRUE(build_soup(mesh.positions, mesh.triangles, 3, 3, nullptr, colors).empty());
}

TEST(DrawData, NormalsPointOutwardOnASphere) {
  const IndexedMesh mesh = test::sphere(2);
  const std::vector<glm::vec3> normals = vertex_normals(mesh.positions, mesh.triangles);
  for (size_t v = 0; v < mesh.num_vertices(); ++v) {
    EXPECT_GT(glm::dot(normals[v], glm::normalize(glm::vec3(mesh.positions[v]))), 0.95f);
  }
}

TEST(DrawData, SkipsOutOfRangeFaces) {
  IndexedMesh mesh = test::tetrahedron();
  mesh.triangles.push_back({0, 1, 99});
  EXPECT_EQ(build_soup(mesh.positions, mesh.triangles, 0, 99, nullptr, {}).size(), 12u);
}

TEST(DrawData, LinesCirclesAndCrosses) {
  std::vector<LineVertex> lines;
  append_polyline({glm::dvec3(0), glm::dvec3(1, 0, 0), glm::dvec3(1, 1, 0)}, false, {}, &lines);
  EXPECT_EQ(lines.size(), 4u);
  append_circle(glm::dvec3(0), glm::dvec3(0, 0, 1), 2.0, 16, {}, &lines);
  EXPECT_EQ(lines.size(), 4u + 32u);
  EXPECT_NEAR(std::hypot(lines[4].position[0], lines[4].position[1]), 2.0, 1e-6);
  EXPECT_FLOAT_EQ(lines[4].position[2], 0.0f);
  append_circle(glm::dvec3(0), glm::dvec3(0), 1.0, 16, {}, &lines);  // no axis: nothing
  append_cross(glm::dvec3(0), 0.1, {}, &lines);
  EXPECT_EQ(lines.size(), 4u + 32u + 6u);
}

TEST(DrawData, BoundsAndArea) {
  const IndexedMesh mesh = test::torus(32, 16, 1.0, 0.25);
  const MeshBounds b = mesh_bounds(mesh);
  EXPECT_NEAR(b.max.x, 1.25, 1e-9);
  EXPECT_NEAR(b.min.x, -1.25, 1e-2);
  const double pi = 3.14159265358979323846;
  const double exact = 4.0 * pi * pi * 1.0 * 0.25;
  EXPECT_NEAR(mesh_area(mesh), exact, exact * 0.02);
}

}  // namespace
}  // namespace sww::viewer
