// Validation and repair of triangle soups built in code: every refusal names its element,
// every repair is counted in the report.
#include "mesh/mesh_validate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mesh/corner_table.h"
#include "mesh_test_util.h"

namespace sww {
namespace {

Result<IndexedMesh> validate(const IndexedMesh& mesh, bool repair, MeshReport* report = nullptr) {
  ValidateOptions options;
  options.repair = repair;
  return validate_mesh(mesh, options, report);
}

// Three triangles on edge (0, 1): a fin.
IndexedMesh fin() {
  IndexedMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}, {0.5, 0, 1}};
  mesh.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  return mesh;
}

// Two triangles touching at vertex 0 only.
IndexedMesh bow_tie() {
  IndexedMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}};
  mesh.triangles = {{0, 1, 2}, {0, 3, 4}};
  return mesh;
}

// A Möbius strip: a ring of 5 quads (10 triangles) glued with a half twist.
IndexedMesh moebius() {
  IndexedMesh mesh;
  const int n = 5;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * i / n;
    const double t = 0.5 * a;
    for (int s = -1; s <= 1; s += 2) {
      const double r = 2.0 + 0.5 * s * std::cos(t);
      mesh.positions.push_back({r * std::cos(a), r * std::sin(a), 0.5 * s * std::sin(t)});
    }
  }
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t a = 2 * i, b = 2 * i + 1;
    uint32_t c = 2 * ((i + 1) % n), d = c + 1;
    if (i + 1 == n) std::swap(c, d);  // the half twist
    mesh.triangles.push_back({a, b, d});
    mesh.triangles.push_back({a, d, c});
  }
  return mesh;
}

TEST(MeshValidate, AcceptsTetrahedron) {
  MeshReport report;
  Result<IndexedMesh> mesh = validate(test::tetrahedron(), false, &report);
  ASSERT_TRUE(mesh) << mesh.status().message();
  EXPECT_EQ(mesh->num_triangles(), 4u);
  EXPECT_TRUE(report.warnings.empty());
  EXPECT_EQ(report.topology.genus, 0);
  EXPECT_EQ(report.topology.num_components, 1u);
}

TEST(MeshValidate, NamesNaNVertex) {
  IndexedMesh mesh = test::tetrahedron();
  mesh.positions[2].y = std::numeric_limits<double>::quiet_NaN();
  Result<IndexedMesh> result = validate(mesh, true);
  ASSERT_FALSE(result);
  EXPECT_EQ(result.status().code(), StatusCode::kInvalidMesh);
  EXPECT_HAS_SUBSTR(result.status().message(), "vertex 2 has a NaN y coordinate");
}

TEST(MeshValidate, NamesInfiniteVertex) {
  IndexedMesh mesh = test::tetrahedron();
  mesh.positions[3].z = -std::numeric_limits<double>::infinity();
  Result<IndexedMesh> result = validate(mesh, true);
  ASSERT_FALSE(result);
  EXPECT_HAS_SUBSTR(result.status().message(), "vertex 3 has an infinite z coordinate");
}

TEST(MeshValidate, NamesOutOfRangeIndex) {
  IndexedMesh mesh = test::tetrahedron();
  mesh.triangles[2][1] = 9000;
  Result<IndexedMesh> result = validate(mesh, true);
  ASSERT_FALSE(result);
  EXPECT_HAS_SUBSTR(result.status().message(), "face 2 references vertex 9000 of 4");
}

TEST(MeshValidate, NamesRepeatedIndex) {
  IndexedMesh mesh = test::tetrahedron();
  mesh.triangles[1] = {1, 3, 1};
  Result<IndexedMesh> result = validate(mesh, true);
  ASSERT_FALSE(result);
  EXPECT_HAS_SUBSTR(result.status().message(), "face 1 repeats vertex 1");
}

TEST(MeshValidate, RefusesNoFaces) {
  IndexedMesh mesh = test::tetrahedron();
  mesh.triangles.clear();
  Result<IndexedMesh> result = validate(mesh, true);
  ASSERT_FALSE(result);
  EXPECT_HAS_SUBSTR(result.status().message(), "no faces");
}

TEST(MeshValidate, RemovesIsolatedVertices) {
  IndexedMesh mesh = test::tetrahedron();
  mesh.positions.insert(mesh.positions.begin(), {7, 7, 7});
  for (Triangle& t : mesh.triangles) {
    for (uint32_t& v : t) ++v;
  }
  mesh.positions.push_back({8, 8, 8});
  MeshReport report;
  Result<IndexedMesh> result = validate(mesh, false, &report);
  ASSERT_TRUE(result) << result.status().message();
  EXPECT_EQ(report.unreferenced_vertices_removed, 2u);
  EXPECT_EQ(result->positions, test::tetrahedron().positions);
  EXPECT_EQ(result->triangles, test::tetrahedron().triangles);
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_HAS_SUBSTR(report.warnings[0], "removed 2 unreferenced vertices");
}

TEST(MeshValidate, RemovesDegenerateFaces) {
  IndexedMesh mesh = test::tetrahedron();
  mesh.positions.push_back({0.75, 0.0, 0.0});  // on edge (0, 1)
  mesh.triangles.push_back({0, 1, 4});
  MeshReport report;
  Result<IndexedMesh> result = validate(mesh, false, &report);
  ASSERT_TRUE(result) << result.status().message();
  EXPECT_EQ(report.degenerate_faces_removed, 1u);
  EXPECT_EQ(result->num_triangles(), 4u);
  EXPECT_HAS_SUBSTR(report.warnings[0], "1 degenerate (zero-area) face, e.g. face 4");
}

TEST(MeshValidate, CountsDuplicateVerticesAndKeepsThem) {
  IndexedMesh mesh = test::tetrahedron();
  mesh.positions.push_back(mesh.positions[1]);
  mesh.triangles[2][0] = 4;  // face (1, 2, 3) now uses the copy of vertex 1
  MeshReport report;
  Result<IndexedMesh> result = validate(mesh, false, &report);
  ASSERT_TRUE(result) << result.status().message();
  EXPECT_EQ(report.duplicate_vertices, 1u);
  EXPECT_EQ(result->num_vertices(), 5u);
  EXPECT_HAS_SUBSTR(report.warnings[0], "1 vertex shares the position");
}

TEST(MeshValidate, DuplicateFacesRefusedOrDropped) {
  IndexedMesh mesh = test::tetrahedron();
  mesh.triangles.push_back({2, 1, 0});  // face 0 again, rotated
  Result<IndexedMesh> refused = validate(mesh, false);
  ASSERT_FALSE(refused);
  EXPECT_HAS_SUBSTR(refused.status().message(),
                    "1 duplicate face, e.g. face 4 repeats face 0 (vertices 0, 1, 2)");
  EXPECT_HAS_SUBSTR(refused.status().message(), "--repair");
  MeshReport report;
  Result<IndexedMesh> repaired = validate(mesh, true, &report);
  ASSERT_TRUE(repaired) << repaired.status().message();
  EXPECT_EQ(report.duplicate_faces, 1u);
  EXPECT_EQ(report.faces_dropped, 1u);
  EXPECT_EQ(repaired->triangles, test::tetrahedron().triangles);
}

TEST(MeshValidate, NonManifoldEdgeRefusedOrRepaired) {
  Result<IndexedMesh> refused = validate(fin(), false);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.status().code(), StatusCode::kInvalidMesh);
  EXPECT_HAS_SUBSTR(refused.status().message(),
                    "1 non-manifold edge, e.g. edge (0, 1) shared by 3 faces; rerun with "
                    "--repair");
  MeshReport report;
  Result<IndexedMesh> repaired = validate(fin(), true, &report);
  ASSERT_TRUE(repaired) << repaired.status().message();
  EXPECT_EQ(report.non_manifold_edges, 1u);
  EXPECT_EQ(report.faces_dropped, 1u);
  EXPECT_EQ(repaired->num_triangles(), 2u);
  EXPECT_EQ(report.unreferenced_vertices_removed, 1u);
  EXPECT_TRUE(
      CornerTable::build(repaired->triangles, static_cast<uint32_t>(repaired->num_vertices())));
}

TEST(MeshValidate, BowTieRefusedOrSplit) {
  Result<IndexedMesh> refused = validate(bow_tie(), false);
  ASSERT_FALSE(refused);
  EXPECT_HAS_SUBSTR(refused.status().message(),
                    "1 non-manifold vertex, e.g. vertex 0 (2 fans); rerun with --repair");
  MeshReport report;
  Result<IndexedMesh> repaired = validate(bow_tie(), true, &report);
  ASSERT_TRUE(repaired) << repaired.status().message();
  EXPECT_EQ(report.non_manifold_vertices, 1u);
  EXPECT_EQ(report.vertices_split, 1u);
  EXPECT_EQ(repaired->num_vertices(), 6u);
  EXPECT_EQ(repaired->positions[5], repaired->positions[0]);
  EXPECT_EQ(report.topology.num_components, 2u);
  EXPECT_EQ(report.topology.num_boundary_loops, 2u);
}

TEST(MeshValidate, MoebiusStripIsNotOrientable) {
  for (bool repair : {false, true}) {
    Result<IndexedMesh> result = validate(moebius(), repair);
    ASSERT_FALSE(result);
    EXPECT_EQ(result.status().code(), StatusCode::kInvalidMesh);
    EXPECT_HAS_SUBSTR(result.status().message(), "component 0");
    EXPECT_HAS_SUBSTR(result.status().message(), "is not orientable");
  }
}

TEST(MeshValidate, FlippedFaceIsFixed) {
  IndexedMesh mesh = test::tetrahedron();
  std::swap(mesh.triangles[2][1], mesh.triangles[2][2]);
  MeshReport report;
  Result<IndexedMesh> result = validate(mesh, false, &report);
  ASSERT_TRUE(result) << result.status().message();
  EXPECT_EQ(report.faces_flipped, 1u);
  EXPECT_EQ(result->triangles[2], (Triangle{1, 2, 3}));
  EXPECT_HAS_SUBSTR(report.warnings[0], "flipped 1 face");
  EXPECT_TRUE(CornerTable::build(result->triangles, 4));
}

TEST(MeshValidate, FlipsTheMinorityOfAComponent) {
  IndexedMesh mesh = test::tetrahedron();
  for (size_t f = 0; f < 3; ++f) std::swap(mesh.triangles[f][1], mesh.triangles[f][2]);
  MeshReport report;
  Result<IndexedMesh> result = validate(mesh, false, &report);
  ASSERT_TRUE(result) << result.status().message();
  EXPECT_EQ(report.faces_flipped, 1u);
  EXPECT_EQ(result->triangles[3], (Triangle{0, 2, 3}));
}

}  // namespace
}  // namespace sww
