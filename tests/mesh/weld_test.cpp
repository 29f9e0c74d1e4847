// Welding by exact position (mesh/weld.h) through validate_mesh(): seams of per-face and
// per-UV vertices close, what welding would make non-manifold is kept apart or split per fan,
// and the counts and notes say so.
#include "mesh/weld.h"

#include <gtest/gtest.h>

#include "mesh/mesh_io.h"
#include "mesh/mesh_validate.h"
#include "mesh_test_util.h"

namespace sww {
namespace {

Result<IndexedMesh> welded(const IndexedMesh& mesh, MeshReport& report, bool repair = false) {
  ValidateOptions options;
  options.weld = true;
  options.repair = repair;
  return validate_mesh(mesh, options, &report);
}

std::string notes(const MeshReport& report) {
  std::string text;
  for (const std::string& w : report.warnings) text += w + "\n";
  return text;
}

TEST(Weld, SeamedCubeBecomesOneClosedSurface) {
  MeshReport report;
  Result<IndexedMesh> mesh = welded(test::seamed_cube(), report);
  ASSERT_TRUE(mesh) << mesh.status().message();
  EXPECT_EQ(mesh->num_vertices(), 8u);
  EXPECT_EQ(mesh->num_triangles(), 12u);
  EXPECT_EQ(report.vertices_welded, 16u);
  EXPECT_EQ(report.unreferenced_vertices_removed, 0u);
  EXPECT_EQ(report.topology.num_components, 1u);
  EXPECT_EQ(report.topology.num_boundary_loops, 0u);
  EXPECT_EQ(report.topology.genus, 0);
  EXPECT_HAS_SUBSTR(notes(report), "welded 16 seam vertices");
}

TEST(Weld, SeamedUvSphereBecomesOneClosedSurface) {
  MeshReport report;
  const IndexedMesh sphere = test::seamed_uv_sphere(24, 48);
  Result<IndexedMesh> mesh = welded(sphere, report);
  ASSERT_TRUE(mesh) << mesh.status().message();
  EXPECT_EQ(mesh->num_vertices(), 23u * 48u + 2u);
  EXPECT_EQ(mesh->num_triangles(), 2u * 48u * 23u);
  // The seam's 23 copies and 47 pole copies at each end; the 49th pole copy of each pole has
  // no face, as exporters leave it.
  EXPECT_EQ(report.vertices_welded, 23u + 2u * 47u);
  EXPECT_EQ(report.unreferenced_vertices_removed, 2u);
  EXPECT_EQ(report.topology.num_components, 1u);
  EXPECT_EQ(report.topology.num_boundary_loops, 0u);
  EXPECT_EQ(report.topology.euler_characteristic, 2);
  EXPECT_HAS_SUBSTR(notes(report), "welded 117 seam vertices");
  MeshReport many;
  ASSERT_TRUE(welded(test::seamed_uv_sphere(2, 600), many));
  EXPECT_HAS_SUBSTR(notes(many), "welded 1,199 seam vertices");
  // Without welding: one open sheet, every pole a fan of separate vertices.
  MeshReport kept;
  Result<IndexedMesh> sheet = validate_mesh(sphere, {}, &kept);
  ASSERT_TRUE(sheet) << sheet.status().message();
  EXPECT_EQ(kept.topology.num_boundary_loops, 1u);
  EXPECT_HAS_SUBSTR(notes(kept), "kept as separate vertices");
}

TEST(Weld, BackToBackSheetsAreKeptApart) {
  // A quad and its reverse with their own vertices: welding would make each face twice.
  IndexedMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                    {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}, {4, 6, 5}, {4, 7, 6}};
  MeshReport report;
  Result<IndexedMesh> result = welded(mesh, report);
  ASSERT_TRUE(result) << result.status().message();
  EXPECT_EQ(result->num_vertices(), 8u);
  EXPECT_EQ(report.vertices_welded, 0u);
  EXPECT_EQ(report.weld_kept_apart, 4u);
  EXPECT_EQ(report.topology.num_components, 2u);
  EXPECT_HAS_SUBSTR(notes(report), "kept 4 vertices at the position of another apart");
}

TEST(Weld, ThreeSheetsOnOneEdgeKeepTheirVerticesThere) {
  // Three triangles on the segment (0,0,0)-(1,0,0), each with its own copies: welding would
  // give that edge three faces.
  IndexedMesh mesh;
  const glm::dvec3 tips[3] = {{0.5, 1, 0}, {0.5, -1, 0.2}, {0.5, 0, 1}};
  for (uint32_t k = 0; k < 3; ++k) {
    mesh.positions.push_back({0, 0, 0});
    mesh.positions.push_back({1, 0, 0});
    mesh.positions.push_back(tips[k]);
    mesh.triangles.push_back({3 * k, 3 * k + 1, 3 * k + 2});
  }
  MeshReport report;
  Result<IndexedMesh> result = welded(mesh, report);
  ASSERT_TRUE(result) << result.status().message();
  EXPECT_EQ(report.vertices_welded, 0u);
  EXPECT_EQ(report.weld_kept_apart, 4u);
  EXPECT_EQ(report.non_manifold_edges, 0u);
  EXPECT_EQ(report.topology.num_components, 3u);
}

TEST(Weld, BowTieMadeByWeldingIsSplitPerFan) {
  // Two cubes touching at one corner, each with its own vertices: welding joins the corner,
  // whose faces then form two fans; the per-fan split undoes it there without --repair, and the
  // seams inside each cube stay welded.
  IndexedMesh mesh = test::seamed_cube();
  const IndexedMesh second = test::seamed_cube();
  const auto base = static_cast<uint32_t>(mesh.positions.size());
  for (const glm::dvec3& p : second.positions) mesh.positions.push_back(p + glm::dvec3(1.0));
  for (const Triangle& t : second.triangles) {
    mesh.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
  MeshReport report;
  Result<IndexedMesh> result = welded(mesh, report);
  ASSERT_TRUE(result) << result.status().message();
  EXPECT_EQ(result->num_vertices(), 16u);
  EXPECT_EQ(report.non_manifold_vertices, 0u);
  EXPECT_EQ(report.welded_vertices_split, 1u);
  EXPECT_EQ(report.topology.num_components, 2u);
  EXPECT_EQ(report.topology.genus, 0);
  EXPECT_HAS_SUBSTR(notes(report), "split 1 welded vertex whose faces meet in several fans");
}

TEST(Weld, LoadMeshWeldsUnlessAskedNotTo) {
  const test::TempDir dir;
  std::string obj;
  const IndexedMesh cube = test::seamed_cube();
  for (const glm::dvec3& p : cube.positions) {
    obj +=
        "v " + std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + "\n";
  }
  for (const Triangle& t : cube.triangles) {
    obj += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " +
           std::to_string(t[2] + 1) + "\n";
  }
  const std::string path = dir.write("cube.obj", obj);
  MeshReport report;
  Result<IndexedMesh> mesh = load_mesh(path, {}, &report);
  ASSERT_TRUE(mesh) << mesh.status().message();
  EXPECT_EQ(mesh->num_vertices(), 8u);
  LoadOptions keep;
  keep.weld = false;
  Result<IndexedMesh> sheets = load_mesh(path, keep, &report);
  ASSERT_TRUE(sheets) << sheets.status().message();
  EXPECT_EQ(sheets->num_vertices(), 24u);
  EXPECT_EQ(report.topology.num_components, 6u);
}

}  // namespace
}  // namespace sww
