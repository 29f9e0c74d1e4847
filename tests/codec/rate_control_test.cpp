// Rate control (codec/rate_control.h): encode_to_size() meets the size on the shared models, and
// its file does not depend on how many threads run the trials.
#include "codec/rate_control.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <set>

#include "mesh/mesh_io.h"
#include "mesh/mesh_measures.h"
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
TEST(TargetSizeFirstLength, IsThePapersAtFewerBitsPerTriangle) {
  const double area = 2.5;
  const size_t bytes = 4000;
  const double ratio = first_edge_length(area, bytes) / paper_edge_length(area, bytes);
  EXPECT_NEAR(ratio * ratio * 4, first_bits_per_triangle(), 1e-12);
  EXPECT_LT(first_bits_per_triangle(), 4);
}

}  // namespace
}  // namespace sww
