// Tests of closest_point_on_triangle (every Voronoi region, degenerate and sliver triangles)
// and of TriangleBvh against brute force over all triangles.
#include "metrics/triangle_bvh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <limits>
#include <random>
#include <vector>

#include "metrics/test_meshes.h"

namespace sww {
namespace {

glm::dvec3 on_segment(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double len_sq = glm::dot(ab, ab);
  if (len_sq == 0.0) return a;
  return a + std::clamp(glm::dot(p - a, ab) / len_sq, 0.0, 1.0) * ab;
}

// Brute force by another route: the plane projection when it lies inside (signs of the three
// edge cross products), otherwise the nearest of the three segments.
double brute_distance(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                      const glm::dvec3& c) {
  double best =
      std::min({glm::distance(p, on_segment(p, a, b)), glm::distance(p, on_segment(p, b, c)),
                glm::distance(p, on_segment(p, c, a))});
  const glm::dvec3 n = glm::cross(b - a, c - a);
  const double nn = glm::dot(n, n);
  if (nn > 0.0) {
    const glm::dvec3 q = p - glm::dot(p - a, n) / nn * n;
    const bool inside = glm::dot(glm::cross(b - a, q - a), n) >= 0.0 &&
                        glm::dot(glm::cross(c - b, q - b), n) >= 0.0 &&
                        glm::dot(glm::cross(a - c, q - c), n) >= 0.0;
    if (inside) best = std::min(best, glm::distance(p, q));
  }
  return best;
}

// The distance to the nearest point of a dense barycentric grid: an upper bound.
double grid_distance(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                     const glm::dvec3& c, int n) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; i + j <= n; ++j) {
      const double u = static_cast<double>(i) / n;
      const double v = static_cast<double>(j) / n;
      best = std::min(best, glm::distance(p, a + u * (b - a) + v * (c - a)));
    }
  }
  return best;
}

void expect_point(const glm::dvec3& got, const glm::dvec3& want) {
  EXPECT_NEAR(got.x, want.x, 1e-12);
  EXPECT_NEAR(got.y, want.y, 1e-12);
  EXPECT_NEAR(got.z, want.z, 1e-12);
}

TEST(ClosestPointOnTriangle, EveryRegionOfTheUnitTriangle) {
  const glm::dvec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  // Vertex regions.
  expect_point(closest_point_on_triangle({-1, -1, 2}, a, b, c), a);
  expect_point(closest_point_on_triangle({2, -0.5, -1}, a, b, c), b);
  expect_point(closest_point_on_triangle({-0.5, 2, 0.3}, a, b, c), c);
  // Edge regions.
  expect_point(closest_point_on_triangle({0.3, -2, 1}, a, b, c), {0.3, 0, 0});
  expect_point(closest_point_on_triangle({-3, 0.6, -1}, a, b, c), {0, 0.6, 0});
  expect_point(closest_point_on_triangle({1, 1, 5}, a, b, c), {0.5, 0.5, 0});
  // Face region, above and below.
  expect_point(closest_point_on_triangle({0.2, 0.3, 4}, a, b, c), {0.2, 0.3, 0});
  expect_point(closest_point_on_triangle({0.2, 0.3, -4}, a, b, c), {0.2, 0.3, 0});
  // On the triangle itself.
  expect_point(closest_point_on_triangle({0.25, 0.25, 0}, a, b, c), {0.25, 0.25, 0});
  expect_point(closest_point_on_triangle(b, a, b, c), b);
}

TEST(ClosestPointOnTriangle, RandomTrianglesMatchBruteForce) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coord(-1.0, 1.0);
  auto random_point = [&]() { return glm::dvec3(coord(rng), coord(rng), coord(rng)); };
  for (int trial = 0; trial < 20000; ++trial) {
    const glm::dvec3 a = random_point(), b = random_point(), c = random_point();
    const glm::dvec3 p = 2.0 * random_point();
    const glm::dvec3 q = closest_point_on_triangle(p, a, b, c);
    EXPECT_NEAR(glm::distance(p, q), brute_distance(p, a, b, c), 1e-12) << "trial " << trial;
  }
}

TEST(ClosestPointOnTriangle, NeverFartherThanADenseGrid) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> coord(-1.0, 1.0);
  auto random_point = [&]() { return glm::dvec3(coord(rng), coord(rng), coord(rng)); };
  for (int trial = 0; trial < 200; ++trial) {
    const glm::dvec3 a = random_point(), b = random_point(), c = random_point();
    const glm::dvec3 p = random_point();
    const double d = glm::distance(p, closest_point_on_triangle(p, a, b, c));
    EXPECT_LE(d, grid_distance(p, a, b, c, 200) + 1e-12);
    EXPECT_GE(d, grid_distance(p, a, b, c, 200) - 0.02);  // grid spacing bounds the gap
  }
}

TEST(ClosestPointOnTriangle, DegenerateTriangles) {
  const glm::dvec3 a(0, 0, 0), b(1, 0, 0), mid(0.5, 0, 0), far_end(2, 0, 0);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> coord(-3.0, 3.0);
  const std::vector<std::array<glm::dvec3, 3>> triangles = {
      {a, b, mid},      // collinear, third corner between
      {a, b, far_end},  // collinear, third corner beyond
      {a, a, b},        // two corners coincide
      {b, a, a},
      {a, a, a},                            // a point
      {a, b, glm::dvec3(0.5, 1e-12, 0)},    // sliver below the degenerate threshold
      {a, b, glm::dvec3(0.5, 1e-6, 1e-7)},  // sliver above it
      {a, b, glm::dvec3(0.5, 1e-8, 0)},     // near the threshold
      {a, b, glm::dvec3(1e9, 1e-3, 0)},     // needle
  };
  for (const auto& t : triangles) {
    for (int trial = 0; trial < 2000; ++trial) {
      const glm::dvec3 p(coord(rng), coord(rng), coord(rng));
      const glm::dvec3 q = closest_point_on_triangle(p, t[0], t[1], t[2]);
      ASSERT_TRUE(std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z));
      const double want = brute_distance(p, t[0], t[1], t[2]);
      EXPECT_NEAR(glm::distance(p, q), want, 1e-9 * std::max(1.0, want));
    }
  }
  expect_point(closest_point_on_triangle({3, 1, 0}, a, a, a), a);
  expect_point(closest_point_on_triangle({0.25, 2, 0}, a, b, mid), {0.25, 0, 0});
}

// Random triangles spread over a box, plus a sphere: a mesh with overlaps and slivers.
IndexedMesh make_soup(uint32_t num_triangles, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> coord(-1.0, 1.0);
  std::uniform_real_distribution<double> small(-0.05, 0.05);
  IndexedMesh mesh = assets::make_icosphere(3, 0.7, test::kOrigin);
  for (uint32_t i = 0; i < num_triangles; ++i) {
    const glm::dvec3 center(coord(rng), coord(rng), coord(rng));
    const auto base = static_cast<uint32_t>(mesh.positions.size());
    for (int k = 0; k < 3; ++k) {
      mesh.positions.push_back(center + glm::dvec3(small(rng), small(rng), small(rng)));
    }
    mesh.triangles.push_back({base, base + 1, base + 2});
  }
  return mesh;
}

TEST(TriangleBvh, MatchesBruteForceOnRandomPoints) {
  const IndexedMesh mesh = make_soup(3000, 5);
  Result<TriangleBvh> bvh = TriangleBvh::build(mesh);
  ASSERT_TRUE(bvh.is_ok()) << bvh.status().message();
  EXPECT_EQ(bvh->num_triangles(), mesh.num_triangles());
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> coord(-1.5, 1.5);
  uint32_t hint = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const glm::dvec3 p(coord(rng), coord(rng), coord(rng));
    double want = std::numeric_limits<double>::infinity();
    for (const Triangle& t : mesh.triangles) {
      const glm::dvec3 q = closest_point_on_triangle(p, mesh.positions[t[0]], mesh.positions[t[1]],
                                                     mesh.positions[t[2]]);
      want = std::min(want, glm::distance(p, q));
    }
    const ClosestPoint got = bvh->closest_point(p);
    EXPECT_EQ(got.distance, want) << "trial " << trial;
    ASSERT_LT(got.face, mesh.num_triangles());
    const Triangle& t = mesh.triangles[got.face];
    const glm::dvec3 q = closest_point_on_triangle(p, mesh.positions[t[0]], mesh.positions[t[1]],
                                                   mesh.positions[t[2]]);
    EXPECT_EQ(glm::distance(p, q), got.distance);
    EXPECT_NEAR(glm::distance(p, got.point), got.distance, 1e-15);
    // A hint, good or bad, changes nothing but the speed.
    EXPECT_EQ(bvh->closest_point(p, hint).distance, want);
    hint = (hint * 7919 + 13) % mesh.num_triangles();
  }
}

TEST(TriangleBvh, SingleTriangleAndIdenticalCentroids) {
  IndexedMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  for (int i = 0; i < 40; ++i) mesh.triangles.push_back({0, 1, 2});  // all centroids equal
  Result<TriangleBvh> bvh = TriangleBvh::build(mesh);
  ASSERT_TRUE(bvh.is_ok());
  const ClosestPoint cp = bvh->closest_point({0.2, 0.2, 3});
  EXPECT_DOUBLE_EQ(cp.distance, 3.0);
  expect_point(cp.point, {0.2, 0.2, 0});
  mesh.triangles.resize(1);
  Result<TriangleBvh> one = TriangleBvh::build(mesh);
  ASSERT_TRUE(one.is_ok());
  EXPECT_EQ(one->num_nodes(), 1u);
  EXPECT_DOUBLE_EQ(one->closest_point({2, 0, 0}).distance, 1.0);
}

TEST(TriangleBvh, NanQueryGivesNan) {
  Result<TriangleBvh> bvh = TriangleBvh::build(assets::make_icosphere(1, 1.0, test::kOrigin));
  ASSERT_TRUE(bvh.is_ok());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const ClosestPoint cp = bvh->closest_point({nan, 0, 0});
  EXPECT_TRUE(std::isnan(cp.distance));
  EXPECT_EQ(cp.face, kInvalidIndex);
}

TEST(TriangleBvh, RejectsBadMeshes) {
  IndexedMesh empty;
  EXPECT_EQ(TriangleBvh::build(empty).status().code(), StatusCode::kInvalidMesh);
  IndexedMesh out_of_range;
  out_of_range.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  out_of_range.triangles = {{0, 1, 3}};
  Result<TriangleBvh> r = TriangleBvh::build(out_of_range);
  ASSERT_FALSE(r.is_ok());
  EXPECT_NE(r.status().message().find("face 0 references vertex 3 of 3"), std::string::npos);
  IndexedMesh nan_mesh = out_of_range;
  nan_mesh.triangles = {{0, 1, 2}};
  nan_mesh.positions[2].y = std::numeric_limits<double>::quiet_NaN();
  r = TriangleBvh::build(nan_mesh);
  ASSERT_FALSE(r.is_ok());
  EXPECT_NE(r.status().message().find("vertex 2"), std::string::npos);
}

// Ray against triangle by another route: the plane's t, then the point's side of each edge.
double brute_ray_t(const Ray& ray, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                   RayFacing facing) {
  const glm::dvec3 n = glm::cross(b - a, c - a);
  const double along = glm::dot(n, ray.direction);
  if (along == 0.0 || (facing == RayFacing::kAway && along < 0.0)) {
    return std::numeric_limits<double>::infinity();
  }
  const double t = glm::dot(a - ray.origin, n) / along;
  const glm::dvec3 q = ray.origin + t * ray.direction;
  const bool inside = glm::dot(glm::cross(b - a, q - a), n) >= 0.0 &&
                      glm::dot(glm::cross(c - b, q - b), n) >= 0.0 &&
                      glm::dot(glm::cross(a - c, q - c), n) >= 0.0;
  if (!inside || !(t > ray.t_min) || !(t <= ray.t_max))
    return std::numeric_limits<double>::infinity();
  return t;
}

RayHit brute_ray(const IndexedMesh& mesh, const Ray& ray, RayFacing facing) {
  RayHit best;
  for (uint32_t f = 0; f < mesh.triangles.size(); ++f) {
    if (f == ray.skip_face) continue;
    const Triangle& t = mesh.triangles[f];
    const double d =
        brute_ray_t(ray, mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]], facing);
    if (d < best.t) {
      best.t = d;
      best.face = f;
    }
  }
  return best;
}

glm::dvec3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  const glm::dvec3 d(g(rng), g(rng), g(rng));
  return d / glm::length(d);
}

TEST(TriangleBvhRay, MatchesBruteForceOnRandomRays) {
  const IndexedMesh mesh = assets::make_torus(1.0, 0.3, 48, 24);
  Result<TriangleBvh> bvh = TriangleBvh::build(mesh);
  ASSERT_TRUE(bvh.is_ok());
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.6, 1.6);
  int hits = 0;
  for (int i = 0; i < 3000; ++i) {
    Ray ray;
    ray.origin = {u(rng), u(rng), 0.5 * u(rng)};
    ray.direction = random_unit(rng);
    if (i % 3 == 1) ray.t_max = 0.8;
    const RayFacing facing = i % 2 == 0 ? RayFacing::kAny : RayFacing::kAway;
    const RayHit got = bvh->intersect(ray, facing);
    const RayHit want = brute_ray(mesh, ray, facing);
    ASSERT_EQ(got.hit(), want.hit()) << "ray " << i;
    if (!want.hit()) continue;
    ++hits;
    EXPECT_NEAR(got.t, want.t, 1e-9) << "ray " << i;
    EXPECT_EQ(got.face, want.face) << "ray " << i;
    EXPECT_NEAR(glm::distance(got.point, ray.origin + want.t * ray.direction), 0.0, 1e-9);
  }
  EXPECT_GT(hits, 500);  // 724 of the 3000 rays hit
}

TEST(TriangleBvhRay, SkipFaceFacingAndRange) {
  // Two parallel unit squares at z = 0 and z = 1, both with normal +z.
  IndexedMesh mesh = test::make_square(0, 0, 1, 1, 0.0, 1);
  const IndexedMesh top = test::make_square(0, 0, 1, 1, 1.0, 1);
  const auto base = static_cast<uint32_t>(mesh.positions.size());
  for (const glm::dvec3& p : top.positions) mesh.positions.push_back(p);
  for (Triangle t : top.triangles) {
    for (uint32_t& v : t) v += base;
    mesh.triangles.push_back(t);
  }
  Result<TriangleBvh> bvh = TriangleBvh::build(mesh);
  ASSERT_TRUE(bvh.is_ok());
  Ray up;
  up.origin = {0.3, 0.6, -1.0};
  RayHit hit = bvh->intersect(up);
  ASSERT_TRUE(hit.hit());
  EXPECT_DOUBLE_EQ(hit.t, 1.0);
  EXPECT_LT(hit.face, 2u);
  EXPECT_DOUBLE_EQ(hit.point.z, 0.0);
  // Skipping the face it starts on: the next square.
  Ray from_face = up;
  from_face.origin.z = 0.0;
  from_face.skip_face = hit.face;
  hit = bvh->intersect(from_face, RayFacing::kAway);
  ASSERT_TRUE(hit.hit());
  EXPECT_DOUBLE_EQ(hit.t, 1.0);
  EXPECT_GE(hit.face, 2u);
  // Downwards the squares face the ray: kAway sees neither, kAny the lower one.
  Ray down;
  down.origin = {0.3, 0.6, 2.0};
  down.direction = {0, 0, -1};
  EXPECT_FALSE(bvh->intersect(down, RayFacing::kAway).hit());
  EXPECT_DOUBLE_EQ(bvh->intersect(down).t, 1.0);
  down.t_max = 0.5;
  EXPECT_FALSE(bvh->intersect(down).hit());
  down.t_max = 3.0;
  down.t_min = 1.5;
  EXPECT_DOUBLE_EQ(bvh->intersect(down).t, 2.0);
  // A ray along the squares' plane misses; one with a NaN misses.
  Ray along;
  along.origin = {-1, 0.5, 0};
  along.direction = {1, 0, 0};
  EXPECT_FALSE(bvh->intersect(along).hit());
  along.origin.y = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(bvh->intersect(along).hit());
}

TEST(TriangleBvhRay, EdgesAndVerticesDoNotLeak) {
  // Rays through the shared edges and vertices of a closed sphere always hit it, on one of the
  // triangles that share the edge or vertex.
  const IndexedMesh mesh = assets::make_icosphere(2, 1.0, test::kOrigin);
  Result<TriangleBvh> bvh = TriangleBvh::build(mesh);
  ASSERT_TRUE(bvh.is_ok());
  for (uint32_t f = 0; f < mesh.triangles.size(); ++f) {
    const Triangle& t = mesh.triangles[f];
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 edge_mid = 0.5 * (mesh.positions[t[k]] + mesh.positions[t[(k + 1) % 3]]);
      for (const glm::dvec3& target : {edge_mid, mesh.positions[t[k]]}) {
        Ray ray;
        ray.direction = glm::normalize(target);
        const RayHit hit = bvh->intersect(ray);
        ASSERT_TRUE(hit.hit()) << "face " << f;
        EXPECT_NEAR(hit.t, glm::length(target), 1e-9);
        const Triangle& h = mesh.triangles[hit.face];
        EXPECT_NE(std::find(h.begin(), h.end(), t[k]), h.end()) << "face " << f;
      }
    }
  }
}

TEST(TriangleBvhRay, TriangleReturnsTheFacesCorners) {
  const IndexedMesh mesh = assets::make_icosphere(1, 1.0, test::kOrigin);
  Result<TriangleBvh> bvh = TriangleBvh::build(mesh);
  ASSERT_TRUE(bvh.is_ok());
  for (uint32_t f = 0; f < mesh.triangles.size(); ++f) {
    const std::array<glm::dvec3, 3> c = bvh->triangle(f);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(c[k], mesh.positions[mesh.triangles[f][k]]);
  }
}

}  // namespace
}  // namespace sww
