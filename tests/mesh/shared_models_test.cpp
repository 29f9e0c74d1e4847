// The shared test models: every one loads (suzanne and teapot only with repair) with the
// topology its README states.
#include <gtest/gtest.h>

#include <chrono>

#include "mesh/corner_table.h"
#include "mesh/mesh_io.h"
#include "mesh_test_util.h"
#include "support/test_support.h"

namespace sww {
namespace {

struct Loaded {
  Result<IndexedMesh> mesh;
  MeshReport report;
};

Loaded load_model(const std::filesystem::path& path, bool repair, bool weld = true) {
  LoadOptions options;
  options.repair = repair;
  options.weld = weld;
  MeshReport report;
  Result<IndexedMesh> mesh = load_mesh(path.string(), options, &report);
  return {std::move(mesh), std::move(report)};
}

std::string summary(const MeshReport& r) {
  std::string text = "components " + std::to_string(r.topology.num_components) + ", loops " +
                     std::to_string(r.topology.num_boundary_loops) + ", genus " +
                     std::to_string(r.topology.genus) + ", chi " +
                     std::to_string(r.topology.euler_characteristic);
  for (const std::string& w : r.warnings) text += "\n  " + w;
  return text;
}

void expect_builds_corner_table(const IndexedMesh& mesh) {
  Result<CornerTable> table =
      CornerTable::build(mesh.triangles, static_cast<uint32_t>(mesh.num_vertices()));
  ASSERT_TRUE(table) << table.status().message();
  EXPECT_TRUE(table->non_manifold_vertices().empty());
}

TEST(MeshModels, Glmark2BunnyIsClosedGenus0) {
  SWW_REQUIRE_MODEL(path, "glmark2-bunny.obj");
  const auto start = std::chrono::steady_clock::now();
  Loaded loaded = load_model(path, false);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(loaded.mesh) << loaded.mesh.status().message();
  RecordProperty("load_ms", std::to_string(ms));
  std::printf("glmark2-bunny.obj: %zu triangles loaded and validated in %.1f ms\n",
              loaded.mesh->num_triangles(), ms);
  EXPECT_EQ(loaded.mesh->num_triangles(), 69666u);
  EXPECT_EQ(loaded.report.topology.num_components, 1u) << summary(loaded.report);
  EXPECT_EQ(loaded.report.topology.num_boundary_loops, 0u);
  EXPECT_EQ(loaded.report.topology.genus, 0);
  EXPECT_EQ(loaded.report.topology.euler_characteristic, 2);
  expect_builds_corner_table(*loaded.mesh);
}

TEST(MeshModels, StanfordBunnyHasFiveHolesAndUnreferencedVertices) {
  SWW_REQUIRE_MODEL(path, "stanford-bunny.obj");
  Loaded loaded = load_model(path, false);
  ASSERT_TRUE(loaded.mesh) << loaded.mesh.status().message();
  EXPECT_EQ(loaded.report.unreferenced_vertices_removed, 1113u);
  EXPECT_EQ(loaded.report.topology.num_boundary_loops, 5u) << summary(loaded.report);
  EXPECT_EQ(loaded.report.topology.num_components, 1u);
  EXPECT_EQ(loaded.report.topology.genus, 0);
  EXPECT_EQ(loaded.mesh->num_vertices(), 35947u - 1113u);
}

TEST(MeshModels, RockerArmHasGenus1) {
  SWW_REQUIRE_MODEL(path, "rocker-arm.obj");
  Loaded loaded = load_model(path, false);
  ASSERT_TRUE(loaded.mesh) << loaded.mesh.status().message();
  EXPECT_EQ(loaded.report.topology.genus, 1) << summary(loaded.report);
  EXPECT_EQ(loaded.report.topology.num_boundary_loops, 0u);
  EXPECT_EQ(loaded.report.topology.euler_characteristic, 0);
}

TEST(MeshModels, AlligatorHasOneBoundaryLoop) {
  SWW_REQUIRE_MODEL(path, "alligator.obj");
  Loaded loaded = load_model(path, false);
  ASSERT_TRUE(loaded.mesh) << loaded.mesh.status().message();
  EXPECT_EQ(loaded.report.topology.num_boundary_loops, 1u) << summary(loaded.report);
}

TEST(MeshModels, BeetleAltHasElevenBoundaryLoops) {
  SWW_REQUIRE_MODEL(path, "beetle-alt.obj");
  Loaded loaded = load_model(path, false);
  ASSERT_TRUE(loaded.mesh) << loaded.mesh.status().message();
  EXPECT_EQ(loaded.report.topology.num_boundary_loops, 11u) << summary(loaded.report);
}

TEST(MeshModels, FandiskAndSpotAreClosedGenus0) {
  for (const char* name : {"fandisk.obj", "spot.obj"}) {
    SWW_REQUIRE_MODEL(path, name);
    Loaded loaded = load_model(path, false);
    ASSERT_TRUE(loaded.mesh) << name << ": " << loaded.mesh.status().message();
    EXPECT_EQ(loaded.report.topology.genus, 0) << name << ": " << summary(loaded.report);
    EXPECT_EQ(loaded.report.topology.num_boundary_loops, 0u) << name;
    EXPECT_EQ(loaded.report.topology.num_components, 1u) << name;
  }
}

TEST(MeshModels, SuzanneNeedsRepair) {
  SWW_REQUIRE_MODEL(path, "suzanne.obj");
  Loaded refused = load_model(path, false);
  ASSERT_FALSE(refused.mesh);
  EXPECT_EQ(refused.mesh.status().code(), StatusCode::kInvalidMesh);
  EXPECT_HAS_SUBSTR(refused.mesh.status().message(),
                    "1 duplicate face, e.g. face 270 repeats face 269 (vertices 70, 137, 138); "
                    "1 non-manifold edge, e.g. edge (70, 138) shared by 3 faces; rerun with "
                    "--repair");
  EXPECT_HAS_SUBSTR(refused.mesh.status().message(), "rerun with --repair");
  Loaded loaded = load_model(path, true);
  ASSERT_TRUE(loaded.mesh) << loaded.mesh.status().message();
  std::printf("suzanne.obj with repair: %s\n", summary(loaded.report).c_str());
  EXPECT_EQ(loaded.report.non_manifold_edges, 1u);
  EXPECT_EQ(loaded.report.polygons_triangulated, 468u);
  EXPECT_EQ(loaded.report.duplicate_vertices, 2u);
  EXPECT_EQ(loaded.report.topology.num_components, 3u);
  expect_builds_corner_table(*loaded.mesh);
}

TEST(MeshModels, TeapotNeedsRepairWithItsOwnVertices) {
  SWW_REQUIRE_MODEL(path, "teapot.obj");
  Loaded refused = load_model(path, false, false);
  ASSERT_FALSE(refused.mesh);
  EXPECT_EQ(refused.mesh.status().code(), StatusCode::kInvalidMesh);
  EXPECT_HAS_SUBSTR(refused.mesh.status().message(), "38 non-manifold vertices, e.g. vertex ");
  Loaded loaded = load_model(path, true, false);
  ASSERT_TRUE(loaded.mesh) << loaded.mesh.status().message();
  std::printf("teapot.obj with repair: %s\n", summary(loaded.report).c_str());
  EXPECT_EQ(loaded.report.non_manifold_vertices, 38u);
  EXPECT_EQ(loaded.report.duplicate_vertices, 403u);
  // The README's 4 components and 10 boundary loops describe the file before the split: its
  // parts hang together only at the 38 pinch vertices, where boundary loops touch too. Split,
  // they fall into 19 edge-connected components with 25 boundary loops, all of genus 0.
  EXPECT_EQ(loaded.report.vertices_split, 47u);
  EXPECT_EQ(loaded.report.topology.num_components, 19u);
  EXPECT_EQ(loaded.report.topology.num_boundary_loops, 25u);
  EXPECT_EQ(loaded.report.topology.genus, 0);
  expect_builds_corner_table(*loaded.mesh);
}

// Welded (the default), the teapot's 403 seam vertices join its patches, and the pinches that
// made 38 non-manifold vertices were seams: it loads without repair.
TEST(MeshModels, TeapotWeldsWithoutRepair) {
  SWW_REQUIRE_MODEL(path, "teapot.obj");
  Loaded loaded = load_model(path, false);
  ASSERT_TRUE(loaded.mesh) << loaded.mesh.status().message();
  std::printf("teapot.obj welded: %s\n", summary(loaded.report).c_str());
  EXPECT_EQ(loaded.report.vertices_welded, 403u);
  EXPECT_EQ(loaded.report.non_manifold_vertices, 0u);
  EXPECT_EQ(loaded.mesh->num_triangles(), 6320u);
  expect_builds_corner_table(*loaded.mesh);
}

}  // namespace
}  // namespace sww
