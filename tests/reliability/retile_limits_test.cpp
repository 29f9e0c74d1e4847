// The retiler on shapes it cannot take at the requested L: a handle thinner than L, a plate
// thinner than L, a component smaller than L. Each run ends within a bounded number of steps,
// and either fails with its report (stage, reason, where) or produces a well-formed mesh; it
// never loops or hands out an invalid mesh.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "reliability_util.h"

namespace sww {
namespace {

// A closed box of nx x ny x nz cells' faces (two triangles per cell face), outward oriented.
IndexedMesh box(glm::dvec3 size, int n) {
  IndexedMesh m;
  auto add_face = [&](glm::dvec3 origin, glm::dvec3 du, glm::dvec3 dv) {
    const auto base = static_cast<uint32_t>(m.positions.size());
    for (int j = 0; j <= n; ++j) {
      for (int i = 0; i <= n; ++i)
        m.positions.push_back(origin + du * (i / double(n)) + dv * (j / double(n)));
    }
    const auto row = static_cast<uint32_t>(n + 1);
    for (uint32_t j = 0; j < static_cast<uint32_t>(n); ++j) {
      for (uint32_t i = 0; i < static_cast<uint32_t>(n); ++i) {
        const uint32_t a = base + j * row + i;
        m.triangles.push_back({a, a + 1, a + row + 1});
        m.triangles.push_back({a, a + row + 1, a + row});
      }
    }
  };
  const glm::dvec3 x{size.x, 0, 0}, y{0, size.y, 0}, z{0, 0, size.z};
  add_face({0, 0, 0}, y, x);  // bottom, normal -z
  add_face(z, x, y);          // top, +z
  add_face({0, 0, 0}, x, z);  // front, -y
  add_face(y, z, x);          // back, +y
  add_face({0, 0, 0}, z, y);  // left, -x
  add_face(x, y, z);          // right, +x
  // Weld the shared border vertices so that the box is one closed surface.
  std::vector<uint32_t> remap(m.positions.size());
  std::vector<glm::dvec3> unique;
  for (size_t v = 0; v < m.positions.size(); ++v) {
    size_t u = 0;
    while (u < unique.size() && glm::dvec3(unique[u] - m.positions[v]) != glm::dvec3(0.0)) ++u;
    if (u == unique.size()) unique.push_back(m.positions[v]);
    remap[v] = static_cast<uint32_t>(u);
  }
  for (Triangle& t : m.triangles) {
    for (uint32_t& v : t) v = remap[v];
  }
  m.positions = unique;
  return m;
}

IndexedMesh scaled(IndexedMesh m, double s) {
  for (glm::dvec3& p : m.positions) p *= s;
  return m;
}

// Runs the retiler step by step with a generous cap, and checks whichever way it ends.
void expect_bounded_outcome(const IndexedMesh& mesh, double edge_length, const std::string& what) {
  ASSERT_TRUE(test::well_formed(mesh)) << what;
  RetileOptions options;
  options.edge_length = edge_length;
  Result<std::unique_ptr<Retiler>> created = Retiler::create(mesh, options);
  ASSERT_TRUE(created.is_ok()) << what << ": " << created.status().message();
  Retiler& retiler = **created;
  const size_t cap = 20 * mesh.num_triangles() + 10000;
  Status status;
  size_t steps = 0;
  while (status.is_ok() && !retiler.finished() && steps < cap) {
    status = retiler.step();
    ++steps;
  }
  ASSERT_LT(steps, cap) << what << ": the retiler did not stop";
  std::printf("%s: %zu steps, %s\n", what.c_str(), steps,
              status.is_ok() ? "finished" : status.message().c_str());
  if (!status.is_ok()) {
    EXPECT_EQ(status.code(), StatusCode::kRetileFailure) << what << ": " << status.message();
    const RetileFailure* failure = retiler.failure();
    ASSERT_NE(failure, nullptr) << what;
    EXPECT_FALSE(failure->stage.empty()) << what;
    EXPECT_FALSE(failure->reason.empty()) << what;
    EXPECT_FALSE(failure->message().empty()) << what;
    EXPECT_LE(failure->step, steps) << what;
    EXPECT_TRUE(std::isfinite(failure->point.x) && std::isfinite(failure->point.y) &&
                std::isfinite(failure->point.z))
        << what;
    EXPECT_NE(status.message().find(failure->stage), std::string::npos) << status.message();
    return;
  }
  Result<RetileResult> result = retiler.result();
  ASSERT_TRUE(result.is_ok()) << what << ": " << result.status().message();
  EXPECT_TRUE(test::well_formed(result->mesh)) << what;
}

TEST(RetileLimits, HandleThinnerThanL) {
  // Tube radius 0.02 against L = 0.3: the circle around a gate cannot follow the tube.
  expect_bounded_outcome(test::torus(48, 8, 1.0, 0.02), 0.3, "thin handle");
  // Tube diameter 0.2, L = 0.25: the start fits, the tube's curvature does not.
  expect_bounded_outcome(test::torus(96, 16, 1.0, 0.1), 0.25, "handle about L thick");
}

TEST(RetileLimits, PlateThinnerThanL) {
  expect_bounded_outcome(box({1.0, 1.0, 0.01}, 6), 0.2, "thin plate");
}

TEST(RetileLimits, ComponentSmallerThanL) {
  const IndexedMesh tiny = scaled(test::sphere(2), 0.01);
  expect_bounded_outcome(test::merged(test::sphere(3), tiny, {3, 0, 0}), 0.3, "tiny component");
}

TEST(RetileLimits, LMuchLargerThanTheMesh) {
  expect_bounded_outcome(test::sphere(3), 50.0, "L = 50 on a unit sphere");
}

}  // namespace
}  // namespace sww
