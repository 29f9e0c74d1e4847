// The denoiser (geometry/denoise.h): its codes, a noisy plane made flat again, a cube's creases
// kept (and lost when σ lets normals across them mix), and code 0 leaving the mesh alone.
#include "geometry/denoise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>

#include "support/synthetic_meshes.h"

namespace sww {
namespace {

// Deterministic noise in [-1, 1].
double noise(uint32_t i) {
  uint32_t x = i * 2654435761u + 12345u;
  x ^= x >> 13;
  x *= 0x5bd1e995u;
  x ^= x >> 15;
  return static_cast<double>(x % 20001u) / 10000.0 - 1.0;
}

double rms_z(const IndexedMesh& m) {
  double sum = 0;
  for (const glm::dvec3& p : m.positions) sum += p.z * p.z;
  return std::sqrt(sum / static_cast<double>(m.positions.size()));
}

// The largest distance of a vertex from the cube [-1, 1]^3's surface.
double off_cube(const IndexedMesh& m) {
  double off = 0;
  for (const glm::dvec3& p : m.positions) {
    off = std::max(off, std::abs(std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}) - 1));
  }
  return off;
}

TEST(Denoise, CodesPackSigmaAndPasses) {
  const DenoiseParams p = denoise_params(denoise_code(5, 3, 2));
  EXPECT_DOUBLE_EQ(p.sigma, 0.5);
  EXPECT_EQ(p.normal_iterations, 3);
  EXPECT_EQ(p.vertex_iterations, 10);
  const DenoiseParams q = denoise_params(denoise_code(15, 4, 3));
  EXPECT_DOUBLE_EQ(q.sigma, 1.5);
  EXPECT_EQ(q.normal_iterations, 4);
  EXPECT_EQ(q.vertex_iterations, 20);
  EXPECT_FALSE(valid_denoise_code(0));
  EXPECT_FALSE(valid_denoise_code(0x30)) << "passes but no σ";
  EXPECT_TRUE(valid_denoise_code(1));
}

TEST(Denoise, NoisyPlaneComesBackFlat) {
  IndexedMesh m = test::make_square(0, 0, 1, 1, 0, 24);
  const double step = 1.0 / 24;
  for (uint32_t v = 0; v < m.positions.size(); ++v) m.positions[v].z = 0.05 * step * noise(v);
  const double before = rms_z(m);
  denoise_mesh(m.positions, m.triangles, denoise_code(5, 1, 0));
  EXPECT_LT(rms_z(m), 0.5 * before);
  IndexedMesh strong = m;
  denoise_mesh(strong.positions, strong.triangles, denoise_code(5, 3, 2));
  EXPECT_LT(rms_z(strong), rms_z(m)) << "stronger codes flatten more";
}

TEST(Denoise, CubeCreasesAreKept) {
  IndexedMesh cube = test::grid_cube(8);
  const double edge = 2.0 / 8;
  for (uint32_t v = 0; v < cube.positions.size(); ++v) {
    glm::dvec3& p = cube.positions[v];
    // Noise along the face normal only, so the noisy vertices stay on their face's line.
    const int axis = std::abs(p.x) == 1 ? 0 : std::abs(p.y) == 1 ? 1 : 2;
    if (std::abs(p[(axis + 1) % 3]) == 1 || std::abs(p[(axis + 2) % 3]) == 1) continue;
    p[axis] += 0.03 * edge * noise(v) * (p[axis] > 0 ? 1 : -1);
  }
  const double before = off_cube(cube);
  ASSERT_GT(before, 0.01 * edge);
  IndexedMesh kept = cube;
  denoise_mesh(kept.positions, kept.triangles, denoise_code(5, 2, 1));
  EXPECT_LT(off_cube(kept), 0.5 * before) << "flat faces flatter, creases where they were";
  // The crease vertices (on the cube's edges and corners, not noisy) stay where they were.
  double moved = 0;
  for (uint32_t v = 0; v < cube.positions.size(); ++v) {
    const glm::dvec3& p = cube.positions[v];
    const int on = (std::abs(p.x) == 1) + (std::abs(p.y) == 1) + (std::abs(p.z) == 1);
    if (on >= 2) moved = std::max(moved, glm::length(kept.positions[v] - p));
  }
  EXPECT_LT(moved, 0.02 * edge);
}

TEST(Denoise, CodeZeroLeavesTheMeshAlone) {
  IndexedMesh m = test::sphere(2);
  const std::vector<glm::dvec3> before = m.positions;
  denoise_mesh(m.positions, m.triangles, 0);
  denoise_mesh(m.positions, m.triangles, 0x30);
  EXPECT_EQ(std::memcmp(before.data(), m.positions.data(), before.size() * sizeof(glm::dvec3)), 0);
  // An index out of range leaves it alone too, rather than reading past the positions.
  std::vector<Triangle> bad = m.triangles;
  bad[0][0] = static_cast<uint32_t>(m.positions.size());
  denoise_mesh(m.positions, bad, denoise_code(5, 1, 0));
  EXPECT_EQ(std::memcmp(before.data(), m.positions.data(), before.size() * sizeof(glm::dvec3)), 0);
}

}  // namespace
}  // namespace sww
