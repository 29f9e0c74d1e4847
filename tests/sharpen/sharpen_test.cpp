// The plan driver: the passes a code names, in order, with the guards' minimum shape of its
// format version; codes without a threshold or a plan change nothing.
#include "sharpen/sharpen.h"

#include <gtest/gtest.h>

#include "sharpen/crease_pass.h"
#include "sharpen/face_split_pass.h"
#include "sharpen/guards.h"
#include "sharpen/sharpen_test_meshes.h"

namespace sww {
namespace {

bool same_stats(const SharpenStats& a, const SharpenStats& b) {
  return a.chamfer_faces == b.chamfer_faces && a.split_faces == b.split_faces &&
         a.flipped_edges == b.flipped_edges && a.snapped_vertices == b.snapped_vertices;
}

TEST(SharpenPlans, CodesWithoutThresholdOrPlanChangeNothing) {
  const IndexedMesh cube = test::chamfered_cube(6);
  for (uint8_t code : {uint8_t{0}, uint8_t{3}, uint8_t{64 + 5}, uint8_t{64 + 7}}) {
    IndexedMesh m = cube;
    SharpenStats stats;
    stats.split_faces = 99;
    sharpen_mesh(m.positions, m.triangles, code, &stats);
    EXPECT_EQ(m.positions, cube.positions) << int{code};
    EXPECT_EQ(m.triangles, cube.triangles) << int{code};
    EXPECT_TRUE(same_stats(stats, SharpenStats{})) << "stats start from zero";
  }
  IndexedMesh m = cube;
  sharpen_face_splits(m.positions, m.triangles, 0);
  EXPECT_EQ(m.positions, cube.positions);
}

TEST(SharpenPlans, EachPlanRunsItsPassesInOrder) {
  const IndexedMesh cube = test::chamfered_cube(6);
  const double cos_t = sharpen_cos_threshold(64);
  for (uint8_t plan = 0; plan < kNumSharpenPlans; ++plan) {
    const uint8_t code = sharpen_code(64, static_cast<SharpenPlan>(plan));
    IndexedMesh expected = cube;
    SharpenStats expected_stats;
    for (const SharpenPass pass : sharpen_passes(static_cast<SharpenPlan>(plan))) {
      if (pass == SharpenPass::kCreases) {
        sharpening::crease_pass(expected.positions, expected.triangles, cos_t, expected_stats);
      } else {
        sharpening::face_split_pass(expected.positions, expected.triangles, cos_t,
                                    sharpening::kMinPartShape, expected_stats);
      }
    }
    IndexedMesh m = cube;
    SharpenStats stats;
    sharpen_mesh(m.positions, m.triangles, code, &stats);
    EXPECT_EQ(m.positions, expected.positions) << sharpen_plan_name(static_cast<SharpenPlan>(plan));
    EXPECT_EQ(m.triangles, expected.triangles);
    EXPECT_TRUE(same_stats(stats, expected_stats));
    EXPECT_GT(stats.split_faces, 0u);
  }
}

TEST(SharpenPlans, VersionTwoRunsTwoFaceSplitPassesWithoutAMinimumShape) {
  const IndexedMesh cube = test::chamfered_cube(6);
  IndexedMesh expected = cube;
  SharpenStats expected_stats;
  for (int pass = 0; pass < 2; ++pass) {
    sharpening::face_split_pass(expected.positions, expected.triangles,
                                sharpen_cos_threshold(kDefaultFaceSplitCode), 0.0, expected_stats);
  }
  IndexedMesh m = cube;
  SharpenStats stats;
  sharpen_face_splits(m.positions, m.triangles, kDefaultFaceSplitCode, &stats);
  EXPECT_EQ(m.positions, expected.positions);
  EXPECT_EQ(m.triangles, expected.triangles);
  EXPECT_TRUE(same_stats(stats, expected_stats));
}

}  // namespace
}  // namespace sww
