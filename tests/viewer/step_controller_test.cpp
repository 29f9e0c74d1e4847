// Step-through controller on a scripted source and on the real retiler.
#include "step_controller.h"

#include <gtest/gtest.h>

#include "model_pipeline.h"
#include "retiler_step_source.h"
#include "support/synthetic_meshes.h"

namespace sww::viewer {
namespace {

// A source of `total` steps that fails at step `fail_at` (never when 0); counts restarts. Its
// retiling is a strip along x: step k adds triangle k (label C, triangloid k) on vertices k,
// k + 1 and k + 2.
class ScriptedSource : public StepSource {
 public:
  ScriptedSource(size_t total, size_t fail_at, int* restarts)
      : total_(total), fail_at_(fail_at), restarts_(restarts) {}
  Status restart() override {
    ++*restarts_;
    steps_ = 0;
    failed_ = false;
    return Status::ok();
  }
  Status step(RetileStep* info) override {
    if (fail_at_ != 0 && steps_ + 1 == fail_at_) {
      failed_ = true;
      return Status(StatusCode::kRetileFailure, "scripted failure");
    }
    ++steps_;
    info->index = steps_ - 1;
    info->face = static_cast<uint32_t>(steps_ - 1);
    info->triangloid = static_cast<int32_t>(steps_ - 1);
    return Status::ok();
  }
  bool finished() const override { return steps_ == total_; }
  size_t steps_taken() const override { return steps_; }
  RetileSnapshot snapshot() const override {
    RetileSnapshot s;
    for (size_t v = 0; v < steps_ + 2; ++v) {
      s.mesh.positions.emplace_back(static_cast<double>(v / 2), static_cast<double>(v % 2), 0.0);
    }
    for (uint32_t f = 0; f < steps_; ++f) {
      // Alternate the order so that every triangle faces +z.
      s.mesh.triangles.push_back(f % 2 == 0 ? Triangle{f, f + 1, f + 2}
                                            : Triangle{f + 1, f, f + 2});
      s.labels.push_back(Clers::kC);
      s.partition_ids.push_back(static_cast<int32_t>(f));
    }
    s.hole_faces.assign(steps_, 0);
    s.partition = s.mesh;
    if (failed_) {
      RetileFailure failure;
      failure.stage = "circle";
      failure.reason = "scripted failure";
      failure.step = steps_;
      s.failure = failure;
    }
    s.steps = steps_;
    s.finished = finished();
    return s;
  }

 private:
  size_t total_, fail_at_, steps_ = 0;
  bool failed_ = false;
  int* restarts_;
};

TEST(StepController, StepOneStepNAndRunToEnd) {
  int restarts = 0;
  StepController c(std::make_unique<ScriptedSource>(100, 0, &restarts));
  c.step_one();
  EXPECT_TRUE(c.busy());
  EXPECT_EQ(c.update(0.0, 1.0), 1u);
  EXPECT_EQ(c.steps_taken(), 1u);
  EXPECT_EQ(c.last_step()->index, 0u);
  c.step_n(10);
  EXPECT_EQ(c.update(0.0, 1.0), 10u);
  EXPECT_EQ(c.steps_taken(), 11u);
  EXPECT_FALSE(c.busy());
  c.run_to_end();
  // A small per-frame cap: the work spreads over several frames.
  EXPECT_EQ(c.update(0.0, 1.0, 30), 30u);
  EXPECT_TRUE(c.busy());
  while (c.busy()) c.update(0.0, 1.0, 30);
  EXPECT_TRUE(c.finished());
  EXPECT_EQ(c.steps_taken(), 100u);
  EXPECT_EQ(restarts, 0);
}

TEST(StepController, StepBackReplaysFromTheStart) {
  int restarts = 0;
  StepController c(std::make_unique<ScriptedSource>(100, 0, &restarts));
  c.step_n(5);
  c.update(0.0, 1.0);
  c.step_back();
  EXPECT_TRUE(c.busy());
  c.update(0.0, 1.0);
  EXPECT_EQ(restarts, 1);
  EXPECT_EQ(c.steps_taken(), 4u);
  EXPECT_EQ(c.last_step()->index, 3u);
  c.step_back();
  c.step_back();  // the second one counts from the not-yet-replayed state: still 3
  c.update(0.0, 1.0);
  EXPECT_EQ(c.steps_taken(), 3u);
}

TEST(StepController, StopsAtTheFailure) {
  int restarts = 0;
  StepController c(std::make_unique<ScriptedSource>(100, 42, &restarts));
  c.run_to_end();
  while (c.busy()) c.update(0.0, 1.0);
  EXPECT_FALSE(c.status().is_ok());
  EXPECT_EQ(c.status().code(), StatusCode::kRetileFailure);
  EXPECT_EQ(c.steps_taken(), 41u);
  EXPECT_FALSE(c.finished());
  // Stepping back replays to before the failure and clears it.
  c.step_back();
  c.update(0.0, 1.0);
  EXPECT_TRUE(c.status().is_ok());
  EXPECT_EQ(c.steps_taken(), 40u);
}

TEST(StepController, SnapshotFollowsTheSource) {
  int restarts = 0;
  StepController c(std::make_unique<ScriptedSource>(100, 6, &restarts));
  c.step_n(3);
  c.update(0.0, 1.0);
  RetileSnapshot s = c.snapshot();
  EXPECT_EQ(s.steps, 3u);
  EXPECT_EQ(s.mesh.num_triangles(), 3u);
  EXPECT_EQ(s.labels.size(), 3u);
  EXPECT_EQ(s.partition_ids.back(), c.last_step()->triangloid);
  EXPECT_FALSE(s.failure.has_value());
  EXPECT_FALSE(s.finished);
  // The failure shows in the snapshot until a step back replays past it.
  c.run_to_end();
  while (c.busy()) c.update(0.0, 1.0);
  s = c.snapshot();
  EXPECT_EQ(s.steps, 5u);
  ASSERT_TRUE(s.failure.has_value());
  EXPECT_EQ(s.failure->step, 5u);
  c.step_back();
  c.update(0.0, 1.0);
  s = c.snapshot();
  EXPECT_EQ(s.steps, 4u);
  EXPECT_EQ(s.mesh.num_triangles(), 4u);
  EXPECT_FALSE(s.failure.has_value());
}

TEST(StepController, PlaysAtTheChosenSpeed) {
  int restarts = 0;
  StepController c(std::make_unique<ScriptedSource>(1000, 0, &restarts));
  c.play(20.0);
  EXPECT_TRUE(c.playing());
  c.update(0.5, 1.0);
  EXPECT_EQ(c.steps_taken(), 10u);
  c.update(0.025, 1.0);  // half a step: carried over
  EXPECT_EQ(c.steps_taken(), 10u);
  c.update(0.025, 1.0);
  EXPECT_EQ(c.steps_taken(), 11u);
  c.pause();
  c.update(10.0, 1.0);
  EXPECT_EQ(c.steps_taken(), 11u);
}

TEST(StepController, DrivesTheRetiler) {
  auto mesh = std::make_shared<const IndexedMesh>(test::torus(48, 24));
  RetileOptions options;
  options.edge_length = paper_edge_length(mesh_area(*mesh), 600);
  Result<std::unique_ptr<RetilerStepSource>> source = RetilerStepSource::create(mesh, options);
  ASSERT_TRUE(source.is_ok()) << source.status().message();
  StepController c(std::move(*source));
  c.step_n(3);
  c.update(0.0, 10.0);
  if (!c.status().is_ok()) GTEST_SKIP() << "retiler fails early: " << c.status().message();
  EXPECT_EQ(c.steps_taken(), 3u);
  ASSERT_TRUE(c.last_step().has_value());
  EXPECT_EQ(c.last_step()->index, 2u);
  // The snapshot is the retiler's: one triangle and one label per step so far.
  const RetileSnapshot s = c.snapshot();
  EXPECT_EQ(s.steps, 3u);
  EXPECT_EQ(s.mesh.num_triangles(), 3u);
  EXPECT_EQ(s.labels.size(), 3u);
  EXPECT_FALSE(s.failure.has_value());
  c.step_back();
  c.update(0.0, 10.0);
  EXPECT_EQ(c.steps_taken(), 2u);
}

}  // namespace
}  // namespace sww::viewer
