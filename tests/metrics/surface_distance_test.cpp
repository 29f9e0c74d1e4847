// Tests of measure_surface_distance against analytic cases (offset squares, nested squares,
// concentric spheres, identical meshes), of its determinism and of its errors.
#include "metrics/surface_distance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "metrics/test_meshes.h"
#include "metrics/triangle_bvh.h"

namespace sww {
namespace {

void expect_same(const DistanceStats& a, const DistanceStats& b) {
  EXPECT_EQ(a.mean, b.mean);
  EXPECT_EQ(a.rms, b.rms);
  EXPECT_EQ(a.max, b.max);
  EXPECT_EQ(a.mean_pct, b.mean_pct);
  EXPECT_EQ(a.rms_pct, b.rms_pct);
  EXPECT_EQ(a.max_pct, b.max_pct);
  EXPECT_EQ(a.samples, b.samples);
}

void expect_all(const DistanceStats& s, double value, double tolerance) {
  EXPECT_NEAR(s.mean, value, tolerance);
  EXPECT_NEAR(s.rms, value, tolerance);
  EXPECT_NEAR(s.max, value, tolerance);
}

TEST(SurfaceDistance, ParallelSquaresAreTheirOffsetApart) {
  const double d = 0.125;
  const IndexedMesh a = test::make_square(0, 0, 1, 1, 0.0, 8);
  const IndexedMesh b = test::make_square(0, 0, 1, 1, d, 5);  // another tessellation
  MeasureOptions options;
  options.samples_per_direction = 50'000;
  Result<SurfaceDistance> r = measure_surface_distance(a, b, options);
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  expect_all(r->forward, d, 1e-15);
  expect_all(r->backward, d, 1e-15);
  expect_all(r->symmetric, d, 1e-15);
  EXPECT_DOUBLE_EQ(r->diagonal, std::sqrt(2.0));
  EXPECT_NEAR(r->forward.rms_pct, 100.0 * d / std::sqrt(2.0), 1e-12);
  EXPECT_EQ(r->forward.samples, 50'000u + 81u);
  EXPECT_EQ(r->backward.samples, 50'000u + 36u);
  EXPECT_EQ(r->symmetric.samples, r->forward.samples + r->backward.samples);
}

// REF = [0,1]^2, TEST = [a,1-a]^2 in the same plane. Forward: the frame of width a around TEST
// is at its distance; backward: TEST lies on REF.
TEST(SurfaceDistance, NestedSquaresMatchTheAnalyticIntegrals) {
  const double a = 0.2;
  const IndexedMesh big = test::make_square(0, 0, 1, 1, 0.0, 7);
  const IndexedMesh small = test::make_square(a, a, 1 - a, 1 - a, 0.0, 3);
  Result<SurfaceDistance> r = measure_surface_distance(big, small);
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  // Four strips a x (1-2a) where the distance grows linearly, four a x a corners where it is
  // the distance to TEST's corner. The integral of |x| over the unit square is
  // (sqrt(2) + ln(1 + sqrt(2))) / 3.
  const double corner_mean = (std::sqrt(2.0) + std::log(1.0 + std::sqrt(2.0))) / 3.0;
  const double mean = 4 * (1 - 2 * a) * a * a / 2 + 4 * a * a * a * corner_mean;
  const double mean_sq = 4 * (1 - 2 * a) * a * a * a / 3 + 4 * 2 * a * a * a * a / 3;
  EXPECT_NEAR(r->forward.mean, mean, 1e-4 * mean);
  EXPECT_NEAR(r->forward.rms, std::sqrt(mean_sq), 1e-4 * std::sqrt(mean_sq));
  EXPECT_DOUBLE_EQ(r->forward.max, std::sqrt(2.0) * a);  // REF's corner vertex
  expect_all(r->backward, 0.0, 1e-15);
  EXPECT_EQ(r->symmetric.mean, r->forward.mean);
  EXPECT_EQ(r->forward.samples, kMinAutoSamples + 64u);
}

// A sphere mesh against the same mesh scaled by 1 + d: every face is parallel to its copy, at
// d times its distance from the centre (1 minus the sagitta).
TEST(SurfaceDistance, ConcentricSpheresAreTheRadiusGapApart) {
  const double d = 0.01;
  const IndexedMesh inner = assets::make_icosphere(5, 1.0, test::kOrigin);
  const IndexedMesh outer = test::scaled(inner, 1.0 + d);
  Result<SurfaceDistance> r = measure_surface_distance(inner, outer);
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  for (const DistanceStats* s : {&r->forward, &r->backward, &r->symmetric}) {
    EXPECT_NEAR(s->mean, d, 5e-4 * d);  // faces are 1 - sagitta from the centre
    EXPECT_NEAR(s->rms, d, 5e-4 * d);
    EXPECT_NEAR(s->max, d, 1e-3 * d);
  }
  EXPECT_LE(r->forward.max, d * (1 + 1e-12));
  EXPECT_NEAR(r->diagonal, 2.0 * std::sqrt(3.0), 0.1);
}

// Against a finer tessellation of the exact sphere the answer is d up to the mesh's sagitta.
TEST(SurfaceDistance, SpheresOfDifferentTessellation) {
  const double d = 0.05;
  Result<SurfaceDistance> r =
      measure_surface_distance(assets::make_icosphere(5, 1.0, test::kOrigin),
                               assets::make_icosphere(4, 1.0 + d, test::kOrigin));
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  EXPECT_NEAR(r->forward.mean, d, 0.02 * d);
  EXPECT_NEAR(r->backward.rms, d, 0.02 * d);
}

TEST(SurfaceDistance, IdenticalMeshesAreZeroApart) {
  const IndexedMesh sphere = assets::make_icosphere(4, 2.0, test::kOrigin);
  Result<SurfaceDistance> r = measure_surface_distance(sphere, sphere);
  ASSERT_TRUE(r.is_ok());
  expect_all(r->symmetric, 0.0, 1e-14);
}

TEST(SurfaceDistance, DeterministicAcrossRunsAndThreads) {
  const IndexedMesh a = assets::make_icosphere(4, 1.0, test::kOrigin);
  const IndexedMesh b = assets::make_icosphere(3, 1.02, test::kOrigin);
  MeasureOptions options;
  options.samples_per_direction = 100'000;
  options.num_threads = 1;
  Result<SurfaceDistance> one = measure_surface_distance(a, b, options);
  Result<SurfaceDistance> again = measure_surface_distance(a, b, options);
  options.num_threads = 2;
  Result<SurfaceDistance> two = measure_surface_distance(a, b, options);
  options.num_threads = 5;
  Result<SurfaceDistance> five = measure_surface_distance(a, b, options);
  ASSERT_TRUE(one.is_ok() && again.is_ok() && two.is_ok() && five.is_ok());
  for (const Result<SurfaceDistance>* other : {&again, &two, &five}) {
    expect_same((*other)->forward, one->forward);
    expect_same((*other)->backward, one->backward);
    expect_same((*other)->symmetric, one->symmetric);
    EXPECT_EQ((*other)->diagonal, one->diagonal);
  }
  // Another seed moves the estimates by far less than their third digit.
  options.seed = 12345;
  Result<SurfaceDistance> other_seed = measure_surface_distance(a, b, options);
  ASSERT_TRUE(other_seed.is_ok());
  EXPECT_NE(other_seed->forward.mean, one->forward.mean);
  EXPECT_NEAR(other_seed->forward.mean, one->forward.mean, 1e-4 * one->forward.mean);
  EXPECT_NEAR(other_seed->backward.rms, one->backward.rms, 1e-4 * one->backward.rms);
}

TEST(SurfaceDistance, VerticesCountOnlyForTheMax) {
  // Without vertices, no sample hits REF's corner exactly, so the max is a little smaller.
  const IndexedMesh big = test::make_square(0, 0, 1, 1, 0.0, 2);
  const IndexedMesh small = test::make_square(0.25, 0.25, 0.75, 0.75, 0.0, 2);
  MeasureOptions options;
  options.samples_per_direction = 20'000;
  Result<SurfaceDistance> with = measure_surface_distance(big, small, options);
  options.include_vertices = false;
  Result<SurfaceDistance> without = measure_surface_distance(big, small, options);
  ASSERT_TRUE(with.is_ok() && without.is_ok());
  EXPECT_EQ(with->forward.mean, without->forward.mean);
  EXPECT_EQ(with->forward.rms, without->forward.rms);
  EXPECT_DOUBLE_EQ(with->forward.max, 0.25 * std::sqrt(2.0));
  EXPECT_LT(without->forward.max, with->forward.max);
  EXPECT_EQ(without->forward.samples, 20'000u);
}

TEST(SurfaceDistance, UnusedVerticesAreIgnored) {
  IndexedMesh a = test::make_square(0, 0, 1, 1, 0.0, 2);
  const IndexedMesh b = test::make_square(0, 0, 1, 1, 0.5, 2);
  a.positions.push_back({100, 100, 100});
  a.positions.push_back({std::numeric_limits<double>::quiet_NaN(), 0, 0});
  Result<SurfaceDistance> r = measure_surface_distance(a, b);
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  EXPECT_DOUBLE_EQ(r->forward.max, 0.5);
  EXPECT_DOUBLE_EQ(r->diagonal, std::sqrt(2.0));
}

void expect_error(const Result<SurfaceDistance>& r, StatusCode code, const std::string& text) {
  ASSERT_FALSE(r.is_ok());
  EXPECT_EQ(r.status().code(), code);
  EXPECT_NE(r.status().message().find(text), std::string::npos) << r.status().message();
}

TEST(SurfaceDistance, RejectsBadInput) {
  const IndexedMesh good = test::make_square(0, 0, 1, 1, 0.0, 2);
  expect_error(measure_surface_distance(IndexedMesh{}, good), StatusCode::kInvalidMesh,
               "reference mesh: mesh has no triangles");
  expect_error(measure_surface_distance(good, IndexedMesh{}), StatusCode::kInvalidMesh,
               "test mesh: mesh has no triangles");
  IndexedMesh nan_mesh = good;
  nan_mesh.positions[4].z = std::numeric_limits<double>::quiet_NaN();
  expect_error(measure_surface_distance(good, nan_mesh), StatusCode::kInvalidMesh,
               "test mesh: vertex 4 has a non-finite coordinate");
  IndexedMesh inf_mesh = good;
  inf_mesh.positions[0].x = std::numeric_limits<double>::infinity();
  expect_error(measure_surface_distance(inf_mesh, good), StatusCode::kInvalidMesh,
               "reference mesh: vertex 0");
  IndexedMesh bad_index = good;
  bad_index.triangles[3][1] = 99;
  expect_error(measure_surface_distance(bad_index, good), StatusCode::kInvalidMesh,
               "face 3 references vertex 99 of 9");
  IndexedMesh flat = good;
  for (glm::dvec3& p : flat.positions) p = glm::dvec3(p.x, 0.0, 0.0);
  expect_error(measure_surface_distance(flat, good), StatusCode::kInvalidMesh, "surface area");
  MeasureOptions options;
  options.samples_per_direction = kMaxSamples + 1;
  expect_error(measure_surface_distance(good, good, options), StatusCode::kInvalidArgument,
               "samples");
}

TEST(VertexDistances, OnePerPosition) {
  const IndexedMesh a = test::make_square(0, 0, 1, 1, 0.0, 4);
  IndexedMesh b = test::make_square(0, 0, 1, 1, 0.25, 3);
  Result<TriangleBvh> bvh = TriangleBvh::build(b);
  ASSERT_TRUE(bvh.is_ok());
  IndexedMesh from = a;
  from.positions.push_back({std::numeric_limits<double>::quiet_NaN(), 0, 0});
  const std::vector<double> d = vertex_distances(from, *bvh);
  ASSERT_EQ(d.size(), from.positions.size());
  for (size_t v = 0; v + 1 < d.size(); ++v) EXPECT_DOUBLE_EQ(d[v], 0.25);
  EXPECT_TRUE(std::isnan(d.back()));
}

TEST(VertexDistances, SurfaceIndexMeasuresAsItsHierarchy) {
  const IndexedMesh a = test::make_square(0, 0, 1, 1, 0.0, 4);
  const IndexedMesh b = test::make_square(0, 0, 1, 1, 0.25, 3);
  Result<SurfaceIndex> index = SurfaceIndex::build(b);
  ASSERT_TRUE(index.is_ok()) << index.status().message();
  Result<TriangleBvh> bvh = TriangleBvh::build(b);
  ASSERT_TRUE(bvh.is_ok());
  EXPECT_EQ(vertex_distances(a, *index), vertex_distances(a, *bvh));
  EXPECT_EQ(SurfaceIndex::build(IndexedMesh{}).status().code(), StatusCode::kInvalidMesh);
}

}  // namespace
}  // namespace sww
