// Worker jobs: results, progress, cancellation, replacement.
#include "background_job.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace sww::viewer {
namespace {

void wait_done(const BackgroundJob<int>& job) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!job.done() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

TEST(BackgroundJob, DeliversTheResult) {
  BackgroundJob<int> job;
  EXPECT_FALSE(job.active());
  job.start([](JobProgress& p) -> Result<int> {
    p.set(0.5f, "half");
    return 42;
  });
  EXPECT_TRUE(job.active());
  wait_done(job);
  ASSERT_TRUE(job.done());
  EXPECT_EQ(job.fraction(), 0.5f);
  Result<int> r = job.take();
  ASSERT_TRUE(r.is_ok());
  EXPECT_EQ(*r, 42);
  EXPECT_FALSE(job.active());
}

TEST(BackgroundJob, CancelIsSeenByTheWork) {
  BackgroundJob<int> job;
  job.start([](JobProgress& p) -> Result<int> {
    while (!p.is_cancelled()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return Status(StatusCode::kCancelled, "cancelled");
  });
  job.cancel();
  EXPECT_TRUE(job.cancelling());
  wait_done(job);
  Result<int> r = job.take();
  EXPECT_EQ(r.status().code(), StatusCode::kCancelled);
}

TEST(BackgroundJob, StartingAgainReplacesTheRunningJob) {
  BackgroundJob<int> job;
  job.start([](JobProgress& p) -> Result<int> {
    while (!p.is_cancelled()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return 1;
  });
  job.start([](JobProgress&) -> Result<int> { return 2; });
  wait_done(job);
  EXPECT_EQ(*job.take(), 2);
  EXPECT_EQ(*BackgroundJob<int>::run_here([](JobProgress&) -> Result<int> { return 3; }), 3);
}

}  // namespace
}  // namespace sww::viewer
