// simplify_quadric and SimplificationSequence: the output is a valid manifold with the input's
// topology per component (Euler characteristic, boundary loops), the triangle count asked for,
// no face turned over, the same bits on every run, replays that match, and at equal triangle
// count no more error than OpenMesh's decimater (compare/compare.h) on the bunny and fandisk.
#include "simplify/simplify_quadric.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <string>
#include <tuple>
#include <vector>

#include "codec/lossless_codec.h"
#include "codec/stream_decoder.h"
#include "compare/compare.h"
#include "mesh/corner_table.h"
#include "mesh/mesh_io.h"
#include "mesh/mesh_validate.h"
#include "mesh/topology.h"
#include "metrics/surface_distance.h"
#include "support/synthetic_meshes.h"
#include "support/test_support.h"

namespace sww {
namespace {

// (Euler characteristic, boundary loops) of each component, sorted: the output's faces come in
// input order but a component's first face may be gone, so the components' order may change.
std::vector<std::tuple<int64_t, uint32_t>> component_signature(const IndexedMesh& mesh) {
  Result<CornerTable> table =
      CornerTable::build(mesh.triangles, static_cast<uint32_t>(mesh.num_vertices()));
  EXPECT_TRUE(table) << table.status().message();
  if (!table) return {};
  const TopologyInfo info = compute_topology(*table);
  std::vector<std::tuple<int64_t, uint32_t>> signature;
  for (const ComponentTopology& c : info.components) {
    signature.emplace_back(c.euler_characteristic, c.num_boundary_loops);
  }
  std::sort(signature.begin(), signature.end());
  return signature;
}

// The project's validator takes the output as it is: nothing removed, flipped or repaired.
void expect_valid(const IndexedMesh& mesh) {
  MeshReport report;
  Result<IndexedMesh> valid = validate_mesh(mesh, {}, &report);
  ASSERT_TRUE(valid) << valid.status().message();
  EXPECT_EQ(report.degenerate_faces_removed, 0u);
  EXPECT_EQ(report.unreferenced_vertices_removed, 0u);
  EXPECT_EQ(report.duplicate_faces, 0u);
  EXPECT_EQ(report.faces_flipped, 0u);
  EXPECT_EQ(valid->num_triangles(), mesh.num_triangles());
}

// Simplifies `mesh` to `target` and checks validity, topology and the count reached (target or
// one fewer, unless `may_stop_early`).
IndexedMesh simplify_and_check(const IndexedMesh& mesh, size_t target,
                               bool may_stop_early = false) {
  SimplifyOptions options;
  options.target_triangles = target;
  Result<IndexedMesh> out = simplify_quadric(mesh, options);
  EXPECT_TRUE(out) << out.status().message();
  if (!out) return {};
  EXPECT_LE(out->num_triangles(), std::max(target, size_t{4}) + (may_stop_early ? 1000000 : 0));
  if (!may_stop_early) {
    EXPECT_GE(out->num_triangles() + 1, target);
  }
  expect_valid(*out);
  EXPECT_EQ(component_signature(*out), component_signature(mesh));
  return std::move(*out);
}

glm::dvec3 face_normal(const IndexedMesh& m, const Triangle& t) {
  const glm::dvec3 a = m.positions[t[0]], b = m.positions[t[1]], c = m.positions[t[2]];
  const glm::dvec3 u = b - a, v = c - a;
  return {u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
}

IndexedMesh load_asset(const std::filesystem::path& path) {
  Result<IndexedMesh> mesh = load_mesh(path.string(), {}, nullptr);
  EXPECT_TRUE(mesh) << mesh.status().message();
  return mesh ? std::move(*mesh) : IndexedMesh{};
}

TEST(SimplifyQuadric, SphereKeepsGenus0AndFacesOutward) {
  const IndexedMesh sphere = test::sphere(4);  // 2048 triangles
  for (size_t target : {1000, 256, 64, 8}) {
    SCOPED_TRACE(target);
    const IndexedMesh out = simplify_and_check(sphere, target);
    // Convex around the origin: every face must still face away from it.
    for (const Triangle& t : out.triangles) {
      const glm::dvec3 centroid =
          (out.positions[t[0]] + out.positions[t[1]] + out.positions[t[2]]) / 3.0;
      const glm::dvec3 n = face_normal(out, t);
      EXPECT_GT(n.x * centroid.x + n.y * centroid.y + n.z * centroid.z, 0);
    }
  }
}

TEST(SimplifyQuadric, ClosedComponentStopsAtATetrahedron) {
  const IndexedMesh out = simplify_and_check(test::sphere(3), 0, true);
  EXPECT_EQ(out.num_triangles(), 4u);
  EXPECT_EQ(out.num_vertices(), 4u);
  // A tetrahedron itself cannot shrink.
  const IndexedMesh tetra = simplify_and_check(test::tetrahedron(), 0, true);
  EXPECT_EQ(tetra.num_triangles(), 4u);
}

TEST(SimplifyQuadric, TorusKeepsItsHandleAndFacesOutward) {
  const IndexedMesh torus = test::torus(48, 24);  // 2304 triangles, R = 1, r = 0.35
  for (size_t target : {1000, 200, 60}) {
    SCOPED_TRACE(target);
    const IndexedMesh out = simplify_and_check(torus, target);
    // Each face against the torus's outward normal at the nearest point of its centroid.
    for (const Triangle& t : out.triangles) {
      const glm::dvec3 c = (out.positions[t[0]] + out.positions[t[1]] + out.positions[t[2]]) / 3.0;
      const double r = std::sqrt(c.x * c.x + c.y * c.y);
      const glm::dvec3 axis_point(c.x / r, c.y / r, 0.0);
      const glm::dvec3 outward = c - axis_point;
      const glm::dvec3 n = face_normal(out, t);
      EXPECT_GT(n.x * outward.x + n.y * outward.y + n.z * outward.z, 0);
    }
  }
  // Simplified as far as it goes, it is still a torus.
  const IndexedMesh smallest = simplify_and_check(torus, 0, true);
  EXPECT_GE(smallest.num_triangles(), 14u);  // the smallest torus has 7 vertices, 14 faces
}

TEST(SimplifyQuadric, OpenSquareKeepsItsBoundaryLoop) {
  const IndexedMesh square = test::make_square(0, 0, 1, 1, 0, 20);  // 800 triangles
  for (size_t target : {401, 100, 9}) {
    SCOPED_TRACE(target);
    const IndexedMesh out = simplify_and_check(square, target);
    // Flat: every face keeps facing +z, and the corners stay where they are.
    for (const Triangle& t : out.triangles) EXPECT_GT(face_normal(out, t).z, 0);
    for (const glm::dvec3& corner :
         {glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(1, 1, 0)}) {
      EXPECT_TRUE(std::find(out.positions.begin(), out.positions.end(), corner) !=
                  out.positions.end());
    }
  }
  // A disk goes down to a single triangle, never to nothing.
  const IndexedMesh smallest = simplify_and_check(square, 0, true);
  EXPECT_GE(smallest.num_triangles(), 1u);
}

TEST(SimplifyQuadric, SeveralComponentsEachKeepTheirTopology) {
  IndexedMesh mesh = test::merged(test::sphere(3), test::torus(32, 16), {3, 0, 0});
  mesh = test::merged(std::move(mesh), test::make_square(0, 0, 1, 1, 0, 12), {0, 3, 0});
  simplify_and_check(mesh, mesh.num_triangles() / 4);
  simplify_and_check(mesh, mesh.num_triangles() / 16);
  const IndexedMesh smallest = simplify_and_check(mesh, 0, true);
  EXPECT_EQ(component_signature(smallest).size(), 3u);
}

TEST(SimplifyQuadric, GeneratedAssetsKeepGenusAndBoundaries) {
  for (const char* name :
       {"torus_g1.obj", "torus_g2.obj", "torus_g3.obj", "sphere_3holes.obj", "two_spheres.obj"}) {
    SCOPED_TRACE(name);
    const IndexedMesh mesh = load_asset(test::assets_dir() / name);
    simplify_and_check(mesh, mesh.num_triangles() / 8);
    simplify_and_check(mesh, 0, true);
  }
}

TEST(SimplifyQuadric, CadPartsKeepGenusAndBoundaries) {
  size_t parts = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::assets_dir() / "cad")) {
    if (entry.path().extension() != ".obj") continue;
    SCOPED_TRACE(entry.path().filename().string());
    ++parts;
    const IndexedMesh mesh = load_asset(entry.path());
    // A quarter is reachable on every part; a sixteenth and the minimum may stop early (the
    // handles and the fold-over rule bound how far a coarse part goes).
    simplify_and_check(mesh, mesh.num_triangles() / 4);
    simplify_and_check(mesh, mesh.num_triangles() / 16, true);
    simplify_and_check(mesh, 0, true);
  }
  EXPECT_GE(parts, 10u);
}

TEST(SimplifyQuadric, SharedModelsKeepGenusAndBoundaries) {
  for (const char* name : {"fandisk.obj", "rocker-arm.obj", "stanford-bunny.obj", "beetle-alt.obj",
                           "alligator.obj", "spot.obj"}) {
    SCOPED_TRACE(name);
    SWW_REQUIRE_MODEL(path, name);
    const IndexedMesh mesh = load_asset(path);
    simplify_and_check(mesh, mesh.num_triangles() / 8);
    simplify_and_check(mesh, mesh.num_triangles() / 64);
  }
}

TEST(SimplifyQuadric, SameOutputEveryRun) {
  const IndexedMesh mesh = load_asset(test::assets_dir() / "cad" / "plate_g22.obj");
  SimplifyOptions options;
  options.target_triangles = 500;
  Result<IndexedMesh> a = simplify_quadric(mesh, options);
  Result<IndexedMesh> b = simplify_quadric(mesh, options);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->triangles, b->triangles);
  ASSERT_EQ(a->positions.size(), b->positions.size());
  for (size_t v = 0; v < a->positions.size(); ++v) {
    // Bit for bit, not within a tolerance.
    EXPECT_EQ(std::memcmp(&a->positions[v], &b->positions[v], sizeof(glm::dvec3)), 0) << v;
  }
}

TEST(SimplificationSequence, ReplaysEveryCount) {
  const IndexedMesh mesh = test::torus(40, 20);  // 1600 triangles
  SimplifyOptions options;
  options.target_triangles = 100;
  Result<SimplificationSequence> seq = SimplificationSequence::build(mesh, options);
  ASSERT_TRUE(seq) << seq.status().message();
  ASSERT_GT(seq->num_collapses(), 0u);
  EXPECT_EQ(seq->triangles_after(0), mesh.num_triangles());
  EXPECT_LE(seq->min_triangles(), 100u);
  // The last mesh is simplify_quadric's.
  Result<IndexedMesh> direct = simplify_quadric(mesh, options);
  ASSERT_TRUE(direct);
  const IndexedMesh last = seq->mesh_after(seq->num_collapses());
  EXPECT_EQ(last.triangles, direct->triangles);
  EXPECT_EQ(last.positions, direct->positions);
  // Every prefix is a valid torus with the count recorded.
  size_t previous = mesh.num_triangles();
  for (size_t k = 0; k <= seq->num_collapses(); k += 37) {
    SCOPED_TRACE(k);
    const IndexedMesh m = seq->mesh_after(k);
    EXPECT_EQ(m.num_triangles(), seq->triangles_after(k));
    EXPECT_LE(m.num_triangles(), previous);
    previous = m.num_triangles();
    expect_valid(m);
    EXPECT_EQ(component_signature(m), component_signature(mesh));
  }
  // mesh_at: the most triangles at or under the count asked for.
  for (size_t t : {1600, 1599, 1598, 1001, 777, 100, 3}) {
    SCOPED_TRACE(t);
    const size_t k = seq->collapses_for(t);
    const size_t got = seq->mesh_at(t).num_triangles();
    if (t >= seq->min_triangles()) {
      EXPECT_LE(got, t);
      if (k > 0) {
        EXPECT_GT(seq->triangles_after(k - 1), t);
      }
    } else {
      EXPECT_EQ(k, seq->num_collapses());
    }
  }
  // The input, from 0 collapses, is the input.
  const IndexedMesh first = seq->mesh_after(0);
  EXPECT_EQ(first.triangles, mesh.triangles);
  EXPECT_EQ(first.positions, mesh.positions);
}

// Whether every coordinate of `mesh` is a point of `grid` as the decoder computes it.
bool all_on_grid(const IndexedMesh& mesh, const LosslessGrid& grid) {
  for (const glm::dvec3& p : mesh.positions) {
    for (int k = 0; k < 3; ++k) {
      const double t = std::round((p[k] - grid.min[k]) / grid.step);
      if (grid.min[k] + t * grid.step != p[k]) return false;
    }
  }
  return true;
}

// mesh_on_grid(k, bits, compact) and the lossless file of it: the grid the coder fits to the
// placed mesh is the one of the plain mesh, the decoded positions are the placed ones (bit for
// bit when `exact`, else within `tolerance` steps), and, with `measure`, closer to the input's
// surface than the coder's own rounding. Returns the file.
std::vector<uint8_t> expect_on_coders_grid(const SimplificationSequence& seq, size_t k, int bits,
                                           bool compact, bool exact, double tolerance = 0,
                                           bool measure = true) {
  const IndexedMesh plain = seq.mesh_after(k);
  const IndexedMesh on_grid = seq.mesh_on_grid(k, bits, compact);
  EXPECT_EQ(on_grid.triangles, plain.triangles);
  EXPECT_EQ(on_grid.num_vertices(), plain.num_vertices());
  const LosslessGrid grid = fit_lossless_grid(on_grid.positions, bits, compact);
  EXPECT_EQ(grid, fit_lossless_grid(plain.positions, bits, compact));
  EXPECT_EQ(all_on_grid(on_grid, grid), exact);
  LosslessEncodeOptions options;
  options.quantization_bits = bits;
  options.compact_grid = compact;
  std::vector<uint32_t> order;
  Result<std::vector<uint8_t>> file = encode_lossless(on_grid, options, nullptr, &order);
  EXPECT_TRUE(file) << file.status().message();
  if (!file) return {};
  EXPECT_EQ((*file)[4], grid.compact ? 4 : 3);
  Result<IndexedMesh> decoded = decode_swg(*file);
  EXPECT_TRUE(decoded) << decoded.status().message();
  if (!decoded) return {};
  EXPECT_EQ(order.size(), decoded->num_vertices());
  for (size_t v = 0; v < order.size(); ++v) {
    const glm::dvec3 d = decoded->positions[v] - on_grid.positions[order[v]];
    EXPECT_LE(std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)}), tolerance * grid.step) << v;
  }
  if (!measure) return *file;
  Result<std::vector<uint8_t>> rounded = encode_lossless(plain, options);
  EXPECT_TRUE(rounded);
  Result<SurfaceDistance> d_grid = measure_surface_distance(seq.input(), *decoded);
  Result<SurfaceDistance> d_round = measure_surface_distance(seq.input(), *decode_swg(*rounded));
  EXPECT_TRUE(d_grid && d_round);
  if (d_grid && d_round) {
    EXPECT_LT(d_grid->symmetric.rms_pct, d_round->symmetric.rms_pct);
  }
  return *file;
}

// The vertices of mesh_on_grid sit on the lossless coder's compact grid, exactly: encoding
// keeps them where they are, and they are closer to the input's surface than the coder's own
// rounding. On the double grid too, within rounding.
TEST(SimplificationSequence, MeshOnGridIsOnTheCodersGrid) {
  const IndexedMesh mesh = test::torus(64, 32);
  Result<SimplificationSequence> seq = SimplificationSequence::build(mesh, {});
  ASSERT_TRUE(seq) << seq.status().message();
  const size_t k = seq->collapses_for(1000);
  for (int bits : {6, 9, 12}) {
    SCOPED_TRACE(bits);
    const std::vector<uint8_t> compact = expect_on_coders_grid(*seq, k, bits, true, true);
    const std::vector<uint8_t> wide = expect_on_coders_grid(*seq, k, bits, false, true, 1e-9);
  }
}

TEST(SimplificationSequence, MeshOnGridAwayFromTheOrigin) {
  IndexedMesh mesh = test::torus(48, 24);
  for (glm::dvec3& p : mesh.positions) p += glm::dvec3(0.1, -0.3, 7.7);
  Result<SimplificationSequence> seq = SimplificationSequence::build(mesh, {});
  ASSERT_TRUE(seq) << seq.status().message();
  for (int bits : {6, 9, 12, 16}) {
    SCOPED_TRACE(bits);
    expect_on_coders_grid(*seq, seq->collapses_for(600), bits, true, true);
  }
}

// Far from the origin the coder falls back to the double grid, and the placement with it.
TEST(SimplificationSequence, MeshOnGridFarFromTheOrigin) {
  IndexedMesh mesh = test::torus(48, 24);
  for (glm::dvec3& p : mesh.positions) p += glm::dvec3(2.5e6, 0, 0);
  Result<SimplificationSequence> seq = SimplificationSequence::build(mesh, {});
  ASSERT_TRUE(seq) << seq.status().message();
  const std::vector<uint8_t> file =
      expect_on_coders_grid(*seq, seq->collapses_for(600), 12, true, true, 1e-6, false);
  ASSERT_FALSE(file.empty());
  EXPECT_EQ(file[4], 3);
}

// Where the placed box would span another grid (mostly from 17 bits, where the float step's
// rounding adds up to about a step over the box), the box's own coordinates stay and the grid
// with them: the coder keeps every other coordinate bit for bit, and rounds the box's (a
// float's rounding of the minimum away) by at most half a step.
TEST(SimplificationSequence, MeshOnGridKeepsTheGridAtEveryQuantization) {
  const IndexedMesh base = test::torus(24, 12);
  size_t kept_box = 0;
  for (double offset : {1e-10, 1e-3, 0.37, 3.3, 123.456, 1e4 + 0.3}) {
    IndexedMesh mesh = base;
    for (glm::dvec3& p : mesh.positions) p = p * 0.77 + glm::dvec3(offset, -offset / 2, 2 * offset);
    Result<SimplificationSequence> seq = SimplificationSequence::build(mesh, {});
    ASSERT_TRUE(seq) << seq.status().message();
    for (bool compact : {true, false}) {
      for (int bits = 4; bits <= kMaxQuantizationBits; ++bits) {
        SCOPED_TRACE(testing::Message() << "offset " << offset << ", " << bits << " bits"
                                        << (compact ? ", compact" : ""));
        const size_t k = seq->collapses_for(200);
        const IndexedMesh placed = seq->mesh_on_grid(k, bits, compact);
        const bool exact = all_on_grid(placed, fit_lossless_grid(placed.positions, bits, compact));
        kept_box += exact ? 0 : 1;
        const std::vector<uint8_t> file =
            expect_on_coders_grid(*seq, k, bits, compact, exact, exact ? 0 : 0.5, false);
        if (exact || file.empty()) continue;
        // Only the box's own coordinates move.
        glm::dvec3 lo = placed.positions[0], hi = placed.positions[0];
        for (const glm::dvec3& p : placed.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
        std::vector<uint32_t> order;
        LosslessEncodeOptions options;
        options.quantization_bits = bits;
        options.compact_grid = compact;
        Result<std::vector<uint8_t>> again = encode_lossless(placed, options, nullptr, &order);
        ASSERT_TRUE(again);
        EXPECT_EQ(*again, file);
        Result<IndexedMesh> decoded = decode_swg(*again);
        ASSERT_TRUE(decoded);
        for (size_t v = 0; v < order.size(); ++v) {
          for (int a = 0; a < 3; ++a) {
            const double x = placed.positions[order[v]][a];
            if (x != lo[a] && x != hi[a]) {
              ASSERT_EQ(decoded->positions[v][a], x) << v;
            }
          }
        }
      }
    }
  }
  EXPECT_GT(kept_box, 0u);
}

TEST(SimplifyQuadric, RefusesBadInputAndOptions) {
  SimplifyOptions options;
  IndexedMesh empty;
  EXPECT_EQ(simplify_quadric(empty, options).status().code(), StatusCode::kInvalidMesh);
  IndexedMesh nan = test::tetrahedron();
  nan.positions[2].y = std::nan("");
  EXPECT_EQ(simplify_quadric(nan, options).status().code(), StatusCode::kInvalidMesh);
  IndexedMesh out_of_range = test::tetrahedron();
  out_of_range.triangles[1][2] = 9;
  EXPECT_EQ(simplify_quadric(out_of_range, options).status().code(), StatusCode::kInvalidMesh);
  // A fin: an edge with three faces.
  IndexedMesh fin = test::tetrahedron();
  fin.positions.push_back({1, 1, 1});
  fin.triangles.push_back({0, 1, 4});
  EXPECT_EQ(simplify_quadric(fin, options).status().code(), StatusCode::kInvalidMesh);
  // Two tetrahedra sharing one vertex.
  IndexedMesh bowtie = test::merged(test::tetrahedron(), test::tetrahedron(), {2, 0, 0});
  for (Triangle& t : bowtie.triangles) {
    for (uint32_t& v : t) v = v == 4 ? 0 : v;
  }
  EXPECT_EQ(simplify_quadric(bowtie, options).status().code(), StatusCode::kInvalidMesh);

  const IndexedMesh sphere = test::sphere(2);
  SimplifyOptions bad = options;
  bad.boundary_weight = -1;
  EXPECT_EQ(simplify_quadric(sphere, bad).status().code(), StatusCode::kInvalidArgument);
  bad = options;
  bad.max_normal_turn_deg = 0;
  EXPECT_EQ(simplify_quadric(sphere, bad).status().code(), StatusCode::kInvalidArgument);
  bad = options;
  bad.min_triangle_quality = 2;
  EXPECT_EQ(simplify_quadric(sphere, bad).status().code(), StatusCode::kInvalidArgument);
  bad = options;
  bad.crease_angle_deg = std::nan("");
  EXPECT_EQ(simplify_quadric(sphere, bad).status().code(), StatusCode::kInvalidArgument);
}

// At the triangle count decimate_quadric reaches for 1/4, 1/16 and 1/64 of the vertices, the
// symmetric L2 of simplify_quadric is no larger.
void expect_no_worse_than_decimation(const IndexedMesh& mesh) {
  for (size_t divisor : {4, 16, 64}) {
    SCOPED_TRACE(divisor);
    Result<IndexedMesh> reference = decimate_quadric(mesh, mesh.num_vertices() / divisor);
    ASSERT_TRUE(reference) << reference.status().message();
    SimplifyOptions options;
    options.target_triangles = reference->num_triangles();
    Result<IndexedMesh> ours = simplify_quadric(mesh, options);
    ASSERT_TRUE(ours) << ours.status().message();
    EXPECT_LE(ours->num_triangles(), reference->num_triangles());
    Result<SurfaceDistance> d_ref = measure_surface_distance(mesh, *reference);
    Result<SurfaceDistance> d_ours = measure_surface_distance(mesh, *ours);
    ASSERT_TRUE(d_ref && d_ours);
    std::printf("1/%zu: %zu triangles, L2 %.5f %% (decimation %.5f %%)\n", divisor,
                ours->num_triangles(), d_ours->symmetric.rms_pct, d_ref->symmetric.rms_pct);
    EXPECT_LE(d_ours->symmetric.rms_pct, d_ref->symmetric.rms_pct);
  }
}

TEST(SimplifyQuadric, NoWorseThanDecimationOnTheBunny) {
  const std::filesystem::path path = "/usr/share/glmark2/models/bunny.obj";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not found (glmark2-data)";
  expect_no_worse_than_decimation(load_asset(path));
}

TEST(SimplifyQuadric, NoWorseThanDecimationOnFandisk) {
  SWW_REQUIRE_MODEL(path, "fandisk.obj");
  expect_no_worse_than_decimation(load_asset(path));
}

}  // namespace
}  // namespace sww
