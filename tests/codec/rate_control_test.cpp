// Rate control (codec/rate_control.h): encode_to_size() meets the size on the shared models, and
// its file does not depend on how many threads run the trials.
#include "codec/rate_control.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>
#include <set>

#include "mesh/mesh_io.h"
#include "mesh/mesh_measures.h"
#include "retile/retiler.h"
#include "support/synthetic_meshes.h"
#include "support/test_support.h"

namespace sww {
namespace {

struct SizeCase {
  const char* model;
  size_t bytes;
};

void PrintTo(const SizeCase& c, std::ostream* os) {
  *os << c.model << " at " << c.bytes << " bytes";
}

class TargetSize : public ::testing::TestWithParam<SizeCase> {};

// One thread runs a round's trials in turn and stops at the first within tolerance; two run them
// at once and drop the rest: the trials kept and the file must be the same.
TEST_P(TargetSize, MeetsTheSizeWithTheSameFileOnOneOrTwoThreads) {
  SWW_REQUIRE_MODEL(path, GetParam().model);
  Result<IndexedMesh> mesh = load_mesh(path.string(), {}, nullptr);
  ASSERT_TRUE(mesh.is_ok()) << mesh.status().message();
  TargetSizeOptions options;
  options.target_bytes = GetParam().bytes;
  options.threads = 1;
  Result<TargetSizeResult> one = encode_to_size(*mesh, {}, options);
  options.threads = 2;
  Result<TargetSizeResult> two = encode_to_size(*mesh, {}, options);
  ASSERT_TRUE(one.is_ok()) << one.status().message();
  ASSERT_TRUE(two.is_ok()) << two.status().message();
  const auto target = static_cast<double>(options.target_bytes);
  EXPECT_TRUE(one->within_tolerance) << one->note;
  EXPECT_NEAR(static_cast<double>(one->best.file.size()), target, options.tolerance * target);
  EXPECT_TRUE(one->best.file == two->best.file);
  ASSERT_EQ(one->trials.size(), two->trials.size());
  for (size_t i = 0; i < one->trials.size(); ++i) {
    EXPECT_EQ(one->trials[i].requested_length, two->trials[i].requested_length) << "trial " << i;
    EXPECT_EQ(one->trials[i].bytes, two->trials[i].bytes) << "trial " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(
    SharedModels, TargetSize,
    ::testing::Values(SizeCase{"spot.obj", 1500}, SizeCase{"glmark2-bunny.obj", 4000},
                      SizeCase{"beetle-alt.obj", 3000}, SizeCase{"rocker-arm.obj", 2000},
                      SizeCase{"fandisk.obj", 2000}, SizeCase{"stanford-bunny.obj", 3000},
                      SizeCase{"alligator.obj", 1500}));

// The callbacks: every kept trial reaches `progress` in order, and on_growth names trials by
// the same numbers (a dropped trial of the last round may also have grown).
TEST(TargetSizeCallbacks, GrowthIsToldPerTrialNumber) {
  const IndexedMesh mesh = test::torus(96, 36);
  SwingWrapperEncodeSettings settings;
  settings.retile.progress_steps = 50;
  TargetSizeOptions options;
  options.target_bytes = 600;
  options.threads = 2;
  std::mutex mutex;
  std::set<size_t> growing;
  options.on_growth = [&](size_t trial, size_t triangles) {
    const std::lock_guard<std::mutex> lock(mutex);
    EXPECT_GT(triangles, 0u);
    growing.insert(trial);
  };
  size_t seen = 0;
  Result<TargetSizeResult> r = encode_to_size(mesh, settings, options, [&](const auto& trial) {
    EXPECT_LT(seen, options.max_trials);
    EXPECT_GT(trial.requested_length, 0);
    ++seen;
  });
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  EXPECT_EQ(seen, r->trials.size());
  ASSERT_FALSE(growing.empty());
  EXPECT_EQ(*growing.begin(), 1u);
  EXPECT_LE(*growing.rbegin(), r->trials.size() + 1);
  for (size_t n = 1; n <= r->trials.size(); ++n) {
    if (r->trials[n - 1].ok) {
      EXPECT_EQ(growing.count(n), 1u) << "trial " << n;
    }
  }
}

// `cancelled` is also asked within a trial: the search stops there with kCancelled.
TEST(TargetSizeCallbacks, CancelStopsWithinATrial) {
  const IndexedMesh mesh = test::torus(96, 36);
  SwingWrapperEncodeSettings settings;
  settings.retile.progress_steps = 50;
  TargetSizeOptions options;
  options.target_bytes = 600;
  options.threads = 2;
  std::atomic<bool> grown{false};
  options.on_growth = [&grown](size_t, size_t) { grown = true; };
  size_t trials = 0;
  Result<TargetSizeResult> r = encode_to_size(
      mesh, settings, options, [&trials](const auto&) { ++trials; },
      [&grown] { return grown.load(); });
  ASSERT_FALSE(r.is_ok());
  EXPECT_EQ(r.status().code(), StatusCode::kCancelled);
  EXPECT_EQ(trials, 0u);
}

// The first L is the paper's at first_bits_per_triangle() instead of 4 bits per triangle.
// A trial whose retiling fails carries the retiler's report, not only its text: a Retiler made
// at the trial's L and k (retile()'s first run: the default seed, no repairs) stops at the
// report's step, in the same stage, at the same gate and face. On the thin plate at 1,000 bytes
// the search's first, coarse trials fail (L exceeds its bars, 0.1 wide and 0.04 thick) and the
// bisection towards finer L retiles (four trials: three failures, then 4,696 bytes).
TEST(TargetSizeTrials, FailedTrialsCarryTheirRetileFailure) {
  Result<IndexedMesh> mesh =
      load_mesh((test::assets_dir() / "cad" / "thin_plate_g12.obj").string(), {}, nullptr);
  ASSERT_TRUE(mesh.is_ok()) << mesh.status().message();
  TargetSizeOptions options;
  options.target_bytes = 1000;
  options.max_trials = 4;
  std::vector<SwingWrapperTrial> seen;
  const SwingWrapperEncodeSettings settings;
  Result<TargetSizeResult> r = encode_to_size(
      *mesh, settings, options, [&seen](const SwingWrapperTrial& t) { seen.push_back(t); });
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  ASSERT_EQ(seen.size(), r->trials.size());
  size_t failed = 0, retiled = 0;
  for (size_t i = 0; i < seen.size(); ++i) {
    SCOPED_TRACE("trial " + std::to_string(i + 1));
    const SwingWrapperTrial& t = r->trials[i];
    EXPECT_EQ(seen[i].ok, t.ok);
    EXPECT_EQ(t.angle_bits, r->trials.front().angle_bits);  // k stays the first trial's
    if (t.ok) {
      EXPECT_FALSE(t.retile_failure.has_value());
      ++retiled;
      continue;
    }
    ++failed;
    ASSERT_TRUE(t.retile_failure.has_value()) << t.failure;
    ASSERT_TRUE(seen[i].retile_failure.has_value());
    EXPECT_EQ(seen[i].retile_failure->step, t.retile_failure->step);
    EXPECT_FALSE(t.retile_failure->stage.empty());
    EXPECT_NE(t.failure.find(t.retile_failure->stage), std::string::npos) << t.failure;
    if (failed > 2) continue;  // two replays are enough
    RetileOptions replay = settings.retile;
    replay.edge_length = t.requested_length;
    replay.angle_bits = t.angle_bits;
    Result<std::unique_ptr<Retiler>> retiler = Retiler::create(*mesh, replay);
    ASSERT_TRUE(retiler.is_ok()) << retiler.status().message();
    EXPECT_EQ((*retiler)->run().code(), StatusCode::kRetileFailure);
    const RetileFailure* again = (*retiler)->failure();
    ASSERT_NE(again, nullptr);
    EXPECT_EQ(again->step, t.retile_failure->step);
    EXPECT_EQ(again->stage, t.retile_failure->stage);
    EXPECT_EQ(again->gate_a, t.retile_failure->gate_a);
    EXPECT_EQ(again->gate_b, t.retile_failure->gate_b);
    EXPECT_EQ(again->original_face, t.retile_failure->original_face);
  }
  EXPECT_GT(failed, 0u);
  EXPECT_GT(retiled, 0u);
}

TEST(TargetSizeFirstLength, IsThePapersAtFewerBitsPerTriangle) {
  const double area = 2.5;
  const size_t bytes = 4000;
  const double ratio = first_edge_length(area, bytes) / paper_edge_length(area, bytes);
  EXPECT_NEAR(ratio * ratio * 4, first_bits_per_triangle(), 1e-12);
  EXPECT_LT(first_bits_per_triangle(), 4);
}

}  // namespace
}  // namespace sww
