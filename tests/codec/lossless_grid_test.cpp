// fit_lossless_grid: the double grid of the bounding box, and the compact grid (the minimum and
// the step rounded outwards to floats) where it holds every position within half a step, the
// double grid where it does not (far from the origin, out of the floats' range).
#include "codec/lossless_grid.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <glm/geometric.hpp>

#include "codec/lossless_codec.h"
#include "codec/stream_decoder.h"
#include "support/synthetic_meshes.h"

namespace sww {
namespace {

bool is_float(double x) {
  return static_cast<double>(static_cast<float>(x)) == x;
}

std::vector<glm::dvec3> moved(std::vector<glm::dvec3> positions, const glm::dvec3& by) {
  for (glm::dvec3& p : positions) p += by;
  return positions;
}

TEST(LosslessGrid, DoubleGridSpansTheBox) {
  const std::vector<glm::dvec3> points = {{-1, 2, 0.5}, {3, 2.5, 0.25}, {0, 4, 1}};
  const LosslessGrid grid = fit_lossless_grid(points, 10);
  EXPECT_EQ(grid.min, glm::dvec3(-1, 2, 0.25));
  EXPECT_EQ(grid.step, 4.0 / 1023);
  EXPECT_EQ(grid.max_index, 1023u);
  EXPECT_FALSE(grid.compact);
  EXPECT_EQ(fit_lossless_grid(points, 40).max_index, (1u << kMaxQuantizationBits) - 1);
  EXPECT_EQ(fit_lossless_grid({{1, 1, 1}}, 8).step, 1.0);  // a point
}

// The compact grid's values are the floats next to the double grid's, on the outer side.
TEST(LosslessGrid, CompactGridRoundsOutwardsToFloats) {
  const std::vector<glm::dvec3> points = moved(test::sphere(3).positions, {0.1, -0.3, 7.7});
  for (int bits : {6, 12, 16, 20}) {
    SCOPED_TRACE(bits);
    const LosslessGrid wide = fit_lossless_grid(points, bits);
    const LosslessGrid grid = fit_lossless_grid(points, bits, true);
    ASSERT_TRUE(grid.compact);
    EXPECT_EQ(grid.max_index, wide.max_index);
    ASSERT_TRUE(is_float(grid.step));
    EXPECT_GE(grid.step, wide.step);
    EXPECT_LT(std::nextafter(static_cast<float>(grid.step), 0.0f), wide.step);
    for (int k = 0; k < 3; ++k) {
      ASSERT_TRUE(is_float(grid.min[k]));
      EXPECT_LE(grid.min[k], wide.min[k]);
      EXPECT_GT(std::nextafter(static_cast<float>(grid.min[k]), FLT_MAX), wide.min[k]);
    }
    // Every coordinate within half a step of a grid point in range.
    for (const glm::dvec3& p : points) {
      for (int k = 0; k < 3; ++k) {
        const double t = std::round((p[k] - grid.min[k]) / grid.step);
        ASSERT_GE(t, 0);
        ASSERT_LE(t, grid.max_index);
        ASSERT_LE(std::abs(grid.min[k] + t * grid.step - p[k]), grid.step / 2);
      }
    }
  }
}

// Where the box's minimum and step are floats already, the two grids are the same grid.
TEST(LosslessGrid, FloatBoxGivesTheSameGrid) {
  const std::vector<glm::dvec3> points = {{-0.5, 0, 0}, {-0.5 + 4095.0 / 4096, 0.25, 0.5}};
  LosslessGrid grid = fit_lossless_grid(points, 12, true);
  EXPECT_TRUE(grid.compact);
  EXPECT_EQ(grid.step, 1.0 / 4096);
  grid.compact = false;
  EXPECT_EQ(grid, fit_lossless_grid(points, 12));
}

// A coordinate in the middle of a cell (the centre of a symmetric part, with 2^bits - 1 steps
// across the box) lies half a step off either way, give or take the rounding: compact.
TEST(LosslessGrid, CentreOfASymmetricPartIsWithinHalfAStep) {
  const double centre = 1 - 1.1102230246251565e-16;  // a cosine's rounding, just below 1
  const std::vector<glm::dvec3> points = {{1 - 1.0395, 0, 0}, {1 + 1.0395, 0, 0}, {centre, 0, 0}};
  const LosslessGrid grid = fit_lossless_grid(points, 5, true);
  ASSERT_TRUE(grid.compact);
  const double t = std::round((centre - grid.min.x) / grid.step);
  EXPECT_NEAR(std::abs(grid.min.x + t * grid.step - centre), grid.step / 2, 1e-15);
}

// Far from the origin the float below the minimum lies more than half a step off, or the float
// grid misses the far side: the double grid.
TEST(LosslessGrid, FarFromTheOriginFallsBackToDoubles) {
  const std::vector<glm::dvec3> sphere = test::sphere(2).positions;
  for (const glm::dvec3& offset :
       {glm::dvec3(1e6 + 0.1, 0, 0), glm::dvec3(0, -3e5 - 0.3, 0), glm::dvec3(0, 0, 1e9)}) {
    SCOPED_TRACE(offset.x + offset.y + offset.z);
    const std::vector<glm::dvec3> points = moved(sphere, offset);
    EXPECT_EQ(fit_lossless_grid(points, 16, true), fit_lossless_grid(points, 16));
  }
  // At fewer bits the step is coarse enough for the floats there (0.0375 below the minimum, a
  // step of 2/15).
  EXPECT_TRUE(fit_lossless_grid(moved(sphere, {1e6 + 0.1, 0, 0}), 4, true).compact);
  EXPECT_FALSE(fit_lossless_grid(moved(sphere, {1e6 + 0.1, 0, 0}), 6, true).compact);
}

// Values the floats do not hold: the double grid.
TEST(LosslessGrid, OutsideTheFloatsFallsBackToDoubles) {
  // A minimum or a step beyond FLT_MAX (coordinates beyond it are fine on a float grid).
  EXPECT_FALSE(fit_lossless_grid({{1e39, 0, 0}, {1e39, 1, 1}}, 12, true).compact);
  EXPECT_FALSE(fit_lossless_grid({{0, 0, 0}, {1e300, 1, 1}}, 12, true).compact);
  EXPECT_TRUE(fit_lossless_grid({{0, 0, 0}, {1e39, 1, 1}}, 12, true).compact);
  const std::vector<glm::dvec3> tiny = {{0, 0, 0}, {1e-36, 0, 0}};  // a subnormal float step
  EXPECT_FALSE(fit_lossless_grid(tiny, 12, true).compact);
  EXPECT_TRUE(fit_lossless_grid({{0, 0, 0}, {1e-30, 0, 0}}, 12, true).compact);
  EXPECT_FALSE(fit_lossless_grid({}, 12, true).compact);
}

// The grid is cubic: a needle 1 wide and 100,000 long goes flat at 12 bits (a step of 24) and
// keeps its faces from 16 (a step of 1.53); the coder refuses the bits that flatten it.
TEST(LosslessGrid, NeedleNeedsSixteenBits) {
  IndexedMesh needle;
  needle.positions = {{0, 0, 0}, {1, 0, 0}, {1, 100000, 0}, {0, 100000, 0}};
  needle.triangles = {{0, 1, 2}, {0, 2, 3}};
  EXPECT_EQ(first_collapsed_face(needle.positions, needle.triangles,
                                 fit_lossless_grid(needle.positions, 12)),
            0u);
  EXPECT_EQ(bits_keeping_faces(needle.positions, needle.triangles, 12), 16);
  EXPECT_EQ(bits_keeping_faces(test::sphere(2).positions, test::sphere(2).triangles, 12), 12);
  LosslessEncodeOptions options;
  const Result<std::vector<uint8_t>> refused = encode_lossless(needle, options);
  ASSERT_FALSE(refused.is_ok());
  EXPECT_NE(refused.status().message().find("16 bits keep every face"), std::string::npos);
  options.quantization_bits = 16;
  const Result<std::vector<uint8_t>> file = encode_lossless(needle, options);
  ASSERT_TRUE(file.is_ok()) << file.status().message();
  const Result<IndexedMesh> decoded = decode_swg(*file);
  ASSERT_TRUE(decoded.is_ok()) << decoded.status().message();
  ASSERT_EQ(decoded->num_triangles(), 2u);
  for (const Triangle& t : decoded->triangles) {
    const glm::dvec3 n = glm::cross(decoded->positions[t[1]] - decoded->positions[t[0]],
                                    decoded->positions[t[2]] - decoded->positions[t[0]]);
    EXPECT_GT(glm::length(n), 100000.0);  // twice the area: 1.53 x 100,000 each
  }
}

}  // namespace
}  // namespace sww
