// The retiler on real and generated meshes: topology of M', coverage of the partition, the
// clers string replaying to M', regularity and accuracy (the properties the issue judges).
#include "retile/retiler.h"

#include <cmath>
#include <glm/geometric.hpp>

#include "edgebreaker/clers_decoder.h"
#include "mesh/corner_table.h"
#include "mesh/mesh_io.h"
#include "mesh/mesh_measures.h"
#include "mesh/topology.h"
#include "metrics/surface_distance.h"
#include "support/synthetic_meshes.h"
#include "support/test_support.h"

namespace sww {
namespace {

IndexedMesh load(const std::filesystem::path& path) {
  MeshReport report;
  Result<IndexedMesh> mesh = load_mesh(path.string(), {}, &report);
  EXPECT_TRUE(mesh.is_ok()) << mesh.status().message();
  return mesh.is_ok() ? *mesh : IndexedMesh{};
}

TopologyInfo topology_of(const IndexedMesh& mesh) {
  Result<CornerTable> table =
      CornerTable::build(mesh.triangles, static_cast<uint32_t>(mesh.num_vertices()));
  EXPECT_TRUE(table.is_ok()) << table.status().message();
  if (!table.is_ok()) return {};
  EXPECT_TRUE(table->non_manifold_vertices().empty());
  return compute_topology(*table);
}

// Checks every structural property of a finished retiling of a mesh with about `triangles`
// triangles (L from the area, then corrected once by the count it gave).
RetileResult expect_valid_retiling(const IndexedMesh& mesh, double triangles,
                                   HoleMode holes = HoleMode::kAuto, bool close_corners = true) {
  RetileOptions options;
  options.holes = holes;
  options.close_corners = close_corners;
  options.edge_length = edge_length_for_triangles(mesh, triangles);
  Result<RetileResult> first = retile(mesh, options);
  if (first.is_ok()) {
    options.edge_length *=
        std::sqrt(static_cast<double>(without_holes(*first).num_triangles()) / triangles);
  }
  Result<RetileResult> result = retile(mesh, options);
  EXPECT_TRUE(result.is_ok()) << result.status().message();
  if (!result.is_ok()) return {};
  const RetileResult& r = *result;

  // M' is an oriented manifold with the input's genus, components and holes; the traversal's
  // mesh (hole faces included) is closed.
  const TopologyInfo in = topology_of(mesh);
  const TopologyInfo out = topology_of(without_holes(r));
  EXPECT_EQ(topology_of(r.mesh).num_boundary_loops, 0u);
  EXPECT_EQ(out.num_boundary_loops, in.num_boundary_loops);
  EXPECT_EQ(out.num_components, in.num_components);
  EXPECT_EQ(out.genus, in.genus);

  // The partition covers M exactly once: every piece belongs to one triangloid, areas add up.
  EXPECT_EQ(r.partition_ids.size(), r.partition.num_triangles());
  if (r.partition_ids.size() != r.partition.num_triangles()) return r;
  std::vector<double> triangloid_area(r.mesh.num_triangles(), 0.0);
  for (size_t f = 0; f < r.partition_ids.size(); ++f) {
    const int32_t id = r.partition_ids[f];
    EXPECT_GE(id, 0) << "piece " << f << " belongs to no triangloid";
    EXPECT_LT(id, static_cast<int32_t>(r.mesh.num_triangles()));
    if (id < 0 || id >= static_cast<int32_t>(r.mesh.num_triangles())) return r;
    const Triangle& t = r.partition.triangles[f];
    triangloid_area[static_cast<size_t>(id)] +=
        0.5 * glm::length(glm::cross(r.partition.positions[t[1]] - r.partition.positions[t[0]],
                                     r.partition.positions[t[2]] - r.partition.positions[t[0]]));
  }
  EXPECT_NEAR(surface_area(r.partition), surface_area(mesh), 1e-9 * surface_area(mesh));
  // Only triangles that close a hole of M may stand for no part of it.
  for (size_t id = 0; id < triangloid_area.size(); ++id) {
    const bool hole = id < r.hole_faces.size() && r.hole_faces[id] != 0;
    if (!hole) {
      EXPECT_GT(triangloid_area[id], 0) << "triangloid " << id << " is empty";
    }
  }

  // The clers string replays to exactly M' (growth order = traversal order).
  Result<DecodedConnectivity> replay = decode_clers(r.clers);
  EXPECT_TRUE(replay.is_ok()) << replay.status().message();
  if (replay.is_ok()) {
    EXPECT_EQ(replay->triangles, r.mesh.triangles);
  }
  // One angle per C vertex; the counting identities of Edgebreaker.
  size_t c = 0, s = 0, e = 0, m = 0;
  for (Clers label : r.clers.symbols) {
    c += label == Clers::kC;
    s += label == Clers::kS;
    e += label == Clers::kE;
    m += label == Clers::kM;
  }
  EXPECT_EQ(r.angle_codes.size() + r.clers.dummy_symbols.size(), c);
  // Dummy-vertex holes: one dummy per hole of M, one hole face per boundary edge of M'.
  if (!r.dummy_vertices.empty()) {
    size_t dummies = 0, hole_faces = 0;
    for (uint8_t d : r.dummy_vertices) dummies += d;
    for (uint8_t h : r.hole_faces) hole_faces += h;
    EXPECT_EQ(dummies, in.num_boundary_loops);
    EXPECT_EQ(r.clers.dummy_symbols.size(), dummies);
    Result<CornerTable> delivered = CornerTable::build(
        without_holes(r).triangles, static_cast<uint32_t>(without_holes(r).num_vertices()));
    EXPECT_TRUE(delivered.is_ok());
    size_t boundary_edges = 0;
    for (uint32_t k = 0; delivered.is_ok() && k < delivered->num_corners(); ++k)
      boundary_edges += delivered->is_boundary(k);
    EXPECT_EQ(hole_faces, boundary_edges);
    for (size_t f = 0; f < r.mesh.num_triangles(); ++f) {
      bool has_dummy = false;
      for (uint32_t v : r.mesh.triangles[f]) has_dummy = has_dummy || r.dummy_vertices[v] != 0;
      EXPECT_EQ(has_dummy, r.hole_faces[f] != 0) << "face " << f;
    }
  }
  EXPECT_EQ(r.mesh.num_vertices(), c + 3 * r.first_vertices.size());
  EXPECT_EQ(e, s + r.first_vertices.size() - m);  // each S opens a branch an E closes
  return r;
}

double valence6_fraction(const IndexedMesh& mesh) {
  std::vector<int> valence(mesh.num_vertices(), 0);
  for (const Triangle& t : mesh.triangles) {
    for (uint32_t v : t) ++valence[v];
  }
  size_t six = 0;
  for (int v : valence) six += v == 6;
  return static_cast<double>(six) / static_cast<double>(valence.size());
}

double cr_fraction(const RetileResult& r) {
  size_t cr = 0;
  for (Clers label : r.face_labels) cr += label == Clers::kC || label == Clers::kR;
  return static_cast<double>(cr) / static_cast<double>(r.face_labels.size());
}

TEST(Retiler, SphereGenus0) {
  expect_valid_retiling(test::sphere(4), 600);
}

TEST(Retiler, TorusGenus1) {
  expect_valid_retiling(test::torus(64, 24), 800);
}

TEST(Retiler, TwoComponents) {
  expect_valid_retiling(test::merged(test::sphere(4), test::torus(48, 18), {3, 0, 0}), 900);
}

// New triangles far smaller than the input's faces (L about a tenth of the input's edges): the
// paths then run across single large faces, as on CAD models.
TEST(Retiler, FinerThanTheInput) {
  const IndexedMesh coarse_sphere = test::sphere(1);  // 32 faces, edges about 0.77
  const RetileResult s = expect_valid_retiling(coarse_sphere, 3000);
  EXPECT_GT(s.mesh.num_triangles(), 2000u);
  const IndexedMesh coarse_torus = test::torus(12, 6);  // 144 faces
  const RetileResult t = expect_valid_retiling(coarse_torus, 4000);
  EXPECT_GT(t.mesh.num_triangles(), 3000u);
}

// A run whose M' passes RetileOptions::max_triangles stops there with a "ceiling" report, and
// retile() tries no other seed (one run's worth of steps).
TEST(Retiler, StopsAtTheTriangleCeiling) {
  const IndexedMesh sphere = test::sphere(3);
  RetileOptions options;
  options.edge_length = edge_length_for_triangles(sphere, 20000);
  options.max_triangles = 500;
  options.ceiling_bytes = 16;
  RetileFailure failure;
  const Result<RetileResult> r = retile(sphere, options, &failure);
  ASSERT_FALSE(r.is_ok());
  EXPECT_EQ(r.status().code(), StatusCode::kRetileFailure);
  EXPECT_EQ(failure.stage, "ceiling");
  EXPECT_EQ(failure.triangle_ceiling, 500u);
  EXPECT_EQ(failure.ceiling_bytes, 16u);
  EXPECT_EQ(failure.step, 501u);
  EXPECT_NE(failure.message().find("M' passed 500 triangles, more than the budget of 16 bytes"),
            std::string::npos);
  Result<std::unique_ptr<Retiler>> retiler = Retiler::create(sphere, options);
  ASSERT_TRUE(retiler.is_ok());
  EXPECT_FALSE((*retiler)->run().is_ok());
  EXPECT_EQ((*retiler)->steps_taken(), 501u);
}

TEST(Retiler, GeneratedGenus3) {
  const std::filesystem::path path = test::assets_dir() / "torus_g3.obj";
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  expect_valid_retiling(load(path), 3000);
}

TEST(Retiler, RockerArmGenus1) {
  SWW_REQUIRE_MODEL(path, "rocker-arm.obj");
  expect_valid_retiling(load(path), 4000);
}

TEST(Retiler, BunnyRegularityAndAccuracy) {
  SWW_REQUIRE_MODEL(path, "glmark2-bunny.obj");
  const IndexedMesh bunny = load(path);
  // About one tenth of the input's triangles.
  const RetileResult r =
      expect_valid_retiling(bunny, static_cast<double>(bunny.num_triangles()) / 10 / 1.12);
  ASSERT_GT(r.mesh.num_triangles(), 0u);
  EXPECT_NEAR(static_cast<double>(r.mesh.num_triangles()), bunny.num_triangles() / 10.0,
              0.15 * bunny.num_triangles() / 10.0);
  EXPECT_GE(cr_fraction(r), 0.90);
  Result<SurfaceDistance> d = measure_surface_distance(bunny, r.mesh);
  ASSERT_TRUE(d.is_ok());
  std::printf("bunny: %zu triangles, C+R %.1f%%, valence 6 %.1f%%, L2 %.4f%%, Hausdorff %.4f%%\n",
              r.mesh.num_triangles(), 100 * cr_fraction(r), 100 * valence6_fraction(r.mesh),
              d->symmetric.rms_pct, d->symmetric.max_pct);
  EXPECT_LE(d->symmetric.rms_pct, 0.11);
  EXPECT_GE(valence6_fraction(r.mesh), 0.75);  // closed: every vertex is interior
}

// The paper's regularity claim at about 5,000 triangles (it shows 96 % C or R, 82 % valence 6).
TEST(Retiler, RegularityAtFiveThousandTriangles) {
  for (const char* name : {"spot.obj", "glmark2-bunny.obj"}) {
    SWW_REQUIRE_MODEL(path, name);
    const RetileResult r = expect_valid_retiling(load(path), 5000);
    ASSERT_GT(r.mesh.num_triangles(), 0u);
    EXPECT_GE(cr_fraction(r), 0.90) << name;
    std::printf("%s: %zu triangles, C+R %.1f%%, valence 6 %.1f%%\n", name, r.mesh.num_triangles(),
                100 * cr_fraction(r), 100 * valence6_fraction(r.mesh));
    EXPECT_GE(valence6_fraction(r.mesh), 0.75) << name;  // closed: every vertex is interior
  }
}

// The paper's snap rule alone (no corner closing) still retiles, less regularly.
TEST(Retiler, PaperSnapRuleAlone) {
  SWW_REQUIRE_MODEL(path, "spot.obj");
  const IndexedMesh spot = load(path);
  const RetileResult closing = expect_valid_retiling(spot, 5000);
  const RetileResult paper = expect_valid_retiling(spot, 5000, HoleMode::kAuto, false);
  std::printf("spot valence 6: %.1f%% with corner closing, %.1f%% with the paper's rule alone\n",
              100 * valence6_fraction(closing.mesh), 100 * valence6_fraction(paper.mesh));
  EXPECT_GT(valence6_fraction(closing.mesh), valence6_fraction(paper.mesh) + 0.05);
  EXPECT_GE(cr_fraction(paper), 0.90);
}

TEST(Retiler, SphereWithThreeHoles) {
  const std::filesystem::path path = test::assets_dir() / "sphere_3holes.obj";
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  const IndexedMesh mesh = load(path);
  const RetileResult r = expect_valid_retiling(mesh, 2000, HoleMode::kDummyFans);
  EXPECT_FALSE(r.dummy_vertices.empty());
  Result<SurfaceDistance> d = measure_surface_distance(mesh, without_holes(r));
  ASSERT_TRUE(d.is_ok());
  // Boundaries are distorted more than the rest (the paper's section 3.5): report it.
  std::printf("sphere with 3 holes: %zu triangles, L2 %.4f%%, Hausdorff %.4f%%\n",
              without_holes(r).num_triangles(), d->symmetric.rms_pct, d->symmetric.max_pct);
  EXPECT_LT(d->symmetric.rms_pct, 0.5);
  // The patch mode still works, and costs more hole faces.
  const RetileResult patched = expect_valid_retiling(mesh, 2000, HoleMode::kPatches);
  EXPECT_TRUE(patched.dummy_vertices.empty());
  size_t fan_faces = 0, patch_faces = 0;
  for (uint8_t h : r.hole_faces) fan_faces += h;
  for (uint8_t h : patched.hole_faces) patch_faces += h;
  std::printf("hole faces: %zu as dummy-vertex fans, %zu as patches\n", fan_faces, patch_faces);
  EXPECT_LT(fan_faces, patch_faces);
}

// Fine retilings of open surfaces keep to the dummy-vertex holes: gates that run along a thin
// strip between the front and M's boundary (both stopped with "the circle misses M" before).
TEST(Retiler, HoleFansAtFineSizes) {
  const IndexedMesh sphere = load(test::assets_dir() / "sphere_3holes.obj");
  for (double triangles : {5000.0, 12000.0}) {
    const RetileResult r = expect_valid_retiling(sphere, triangles, HoleMode::kDummyFans);
    EXPECT_FALSE(r.dummy_vertices.empty()) << triangles;
  }
  SWW_REQUIRE_MODEL(path, "alligator.obj");
  const IndexedMesh alligator = load(path);  // 3,208 vertices: finer than the input
  const RetileResult r = expect_valid_retiling(alligator, 16000, HoleMode::kDummyFans);
  EXPECT_GT(without_holes(r).num_triangles(), 12000u);
}

// An open sheet with no thickness (one boundary loop): only the dummy-vertex holes can take it.
TEST(Retiler, AlligatorOpenSheet) {
  SWW_REQUIRE_MODEL(path, "alligator.obj");
  const IndexedMesh mesh = load(path);
  const RetileResult r = expect_valid_retiling(mesh, 2000, HoleMode::kDummyFans);
  Result<SurfaceDistance> d = measure_surface_distance(mesh, without_holes(r));
  ASSERT_TRUE(d.is_ok());
  std::printf("alligator: %zu triangles, L2 %.4f%%, Hausdorff %.4f%%, valence 6 %.1f%%\n",
              without_holes(r).num_triangles(), d->symmetric.rms_pct, d->symmetric.max_pct,
              100 * r.stats.valence6_fraction);
  EXPECT_LT(d->symmetric.rms_pct, 0.2);
}

TEST(Retiler, StanfordBunnyWithFiveHoles) {
  SWW_REQUIRE_MODEL(path, "stanford-bunny.obj");
  const IndexedMesh mesh = load(path);
  const RetileResult r = expect_valid_retiling(mesh, 6000, HoleMode::kDummyFans);
  Result<SurfaceDistance> d = measure_surface_distance(mesh, without_holes(r));
  ASSERT_TRUE(d.is_ok());
  std::printf("stanford bunny: %zu triangles, L2 %.4f%%, Hausdorff %.4f%%\n",
              without_holes(r).num_triangles(), d->symmetric.rms_pct, d->symmetric.max_pct);
  EXPECT_LT(d->symmetric.rms_pct, 0.5);
}

TEST(Retiler, StepByStepMatchesRun) {
  const IndexedMesh mesh = test::torus(48, 18);
  RetileOptions options;
  options.edge_length = edge_length_for_triangles(mesh, 400);
  Result<std::unique_ptr<Retiler>> stepped = Retiler::create(mesh, options);
  ASSERT_TRUE(stepped.is_ok());
  RetileStep step;
  size_t count = 0;
  while (!(*stepped)->finished()) {
    ASSERT_TRUE((*stepped)->step(&step).is_ok());
    if ((*stepped)->finished() && step.index + 1 < count) break;
    ++count;
  }
  Result<RetileResult> whole = retile(mesh, options);
  ASSERT_TRUE(whole.is_ok());
  EXPECT_EQ((*stepped)->triangles(), whole->mesh.triangles);
  EXPECT_EQ((*stepped)->positions(), whole->mesh.positions);
}

// The progress callback sees the triangles grow, every progress_steps of them, and changes
// nothing in the result.
TEST(Retiler, ProgressCallbackCountsTrianglesAndChangesNothing) {
  const IndexedMesh mesh = test::torus(48, 18);
  RetileOptions options;
  options.edge_length = edge_length_for_triangles(mesh, 400);
  Result<RetileResult> plain = retile(mesh, options);
  ASSERT_TRUE(plain.is_ok()) << plain.status().message();
  std::vector<size_t> told;
  options.on_progress = [&told](size_t triangles) {
    told.push_back(triangles);
    return true;
  };
  options.progress_steps = 50;
  Result<RetileResult> watched = retile(mesh, options);
  ASSERT_TRUE(watched.is_ok()) << watched.status().message();
  EXPECT_EQ(watched->mesh.triangles, plain->mesh.triangles);
  EXPECT_EQ(watched->mesh.positions, plain->mesh.positions);
  EXPECT_EQ(watched->angle_codes, plain->angle_codes);
  ASSERT_EQ(told.size(), plain->mesh.num_triangles() / 50);
  for (size_t i = 0; i < told.size(); ++i) EXPECT_EQ(told[i], 50 * (i + 1));
}

// A callback that returns false stops the run with kCancelled, and retile() tries no other seed.
TEST(Retiler, ProgressCallbackCanStopTheRun) {
  const IndexedMesh mesh = test::torus(48, 18);
  RetileOptions options;
  options.edge_length = edge_length_for_triangles(mesh, 400);
  options.progress_steps = 50;
  int calls = 0;
  options.on_progress = [&calls](size_t) {
    ++calls;
    return false;
  };
  Result<RetileResult> stopped = retile(mesh, options);
  ASSERT_FALSE(stopped.is_ok());
  EXPECT_EQ(stopped.status().code(), StatusCode::kCancelled);
  EXPECT_EQ(calls, 1);
}

TEST(Retiler, LargestLengthOnAThinHandle) {
  // A torus whose tube (radius 0.08) is far thinner than the start L: the search must come
  // down to an L the handle can take and report the smallest failing one above it.
  const IndexedMesh mesh = test::torus(96, 16, 1.0, 0.08);
  RetileOptions options;
  options.edge_length = 1.0;
  Result<LargestLength> largest = find_largest_length(mesh, options, 14);
  ASSERT_TRUE(largest.is_ok()) << largest.status().message();
  EXPECT_GT(largest->edge_length, 0.0);
  EXPECT_LT(largest->edge_length, 1.0);
  EXPECT_GT(largest->failed_length, largest->edge_length);
  EXPECT_FALSE(largest->failure.reason.empty());
  EXPECT_EQ(topology_of(largest->result.mesh).genus, 1);
  std::printf("thin torus: largest L %.4f, smallest failing L %.4f (%s: %s)\n",
              largest->edge_length, largest->failed_length, largest->failure.stage.c_str(),
              largest->failure.reason.c_str());
}

// Retiling at an L the shape cannot take stops with a report that names a stage, a reason and
// a place on M near the problem.
void expect_failure_report(const IndexedMesh& mesh, double edge_length) {
  RetileOptions options;
  options.edge_length = edge_length;
  options.attempts = 1;
  RetileFailure failure;
  Result<RetileResult> r = retile(mesh, options, &failure);
  ASSERT_FALSE(r.is_ok());
  EXPECT_EQ(r.status().code(), StatusCode::kRetileFailure);
  EXPECT_FALSE(failure.stage.empty());
  EXPECT_FALSE(failure.reason.empty());
  EXPECT_NE(r.status().message().find(failure.reason), std::string::npos);
  // The reported point lies on (or next to) M.
  double nearest = 1e300;
  for (const glm::dvec3& p : mesh.positions)
    nearest = std::min(nearest, glm::length(p - failure.point));
  EXPECT_LT(nearest, 2 * edge_length) << failure.message();
  std::printf("report: %s\n", failure.message().c_str());
}

TEST(Retiler, ReportsAHandleThinnerThanL) {
  expect_failure_report(test::torus(96, 16, 1.0, 0.08), 0.45);
}

// A lens 0.02 thick and 2 across at L = 0.6: from vertex 0, on its rim, the first triangles
// fold over the rim and the run fails; the seed moves off the rim's crease towards the middle of
// a side (move_seeds_off_creases), and one run closes the lens.
TEST(Retiler, ThinLensRetilesFromASeedOffItsRim) {
  const IndexedMesh lens = test::flattened_sphere(4, 0.01);
  RetileOptions options;
  options.edge_length = 0.6;
  options.attempts = 1;
  Result<std::unique_ptr<Retiler>> plain = Retiler::create(lens, options);
  ASSERT_TRUE(plain.is_ok());
  ASSERT_TRUE((*plain)->run().is_ok()) << (*plain)->failure()->message();
  Result<RetileResult> r = (*plain)->result();
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  const TopologyInfo topology = topology_of(r->mesh);
  EXPECT_EQ(topology.genus, 0);
  EXPECT_EQ(topology.num_boundary_loops, 0u);
  EXPECT_GE(r->mesh.num_triangles(), 8u);
  const glm::dvec3 first = r->first_vertices[0][0];
  EXPECT_LT(std::hypot(first.x, first.y), 1 - 1.5 * 0.6 + 1e-9) << "the seed stays on the rim";
}

TEST(Retiler, ReportsAHoleWiderThanTheMesh) {
  const std::filesystem::path path = test::assets_dir() / "sphere_3holes.obj";
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  expect_failure_report(load(path), 1.8);
}

TEST(Retiler, RejectsBadOptions) {
  const IndexedMesh mesh = test::sphere(2);
  RetileOptions options;
  EXPECT_EQ(Retiler::create(mesh, options).status().code(), StatusCode::kInvalidArgument);
  options.edge_length = 0.1;
  options.angle_bits = 40;
  EXPECT_EQ(Retiler::create(mesh, options).status().code(), StatusCode::kInvalidArgument);
  options.angle_bits = 8;
  options.seed_vertex = 100000;
  EXPECT_EQ(Retiler::create(mesh, options).status().code(), StatusCode::kInvalidArgument);
}

TEST(Retiler, TooLargeLengthIsReported) {
  const IndexedMesh mesh = test::sphere(3);
  RetileOptions options;
  options.edge_length = 5.0;  // the unit sphere fits inside the first sphere
  Result<std::unique_ptr<Retiler>> retiler = Retiler::create(mesh, options);
  ASSERT_TRUE(retiler.is_ok());
  const Status status = (*retiler)->run();
  EXPECT_EQ(status.code(), StatusCode::kRetileFailure);
  ASSERT_NE((*retiler)->failure(), nullptr);
  EXPECT_EQ((*retiler)->failure()->stage, "start");
  EXPECT_NE(status.message().find("L is too large"), std::string::npos) << status.message();
}

}  // namespace
}  // namespace sww
