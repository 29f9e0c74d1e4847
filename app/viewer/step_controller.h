// StepController: the retiling step-through. Step one triangle, step N, run to the end (the
// retiler stops at the first failure, so that is also "to the next failure"), step back
// (replayed from the start: the retiler only goes forward), play and pause at a chosen speed.
//
// The controller never blocks the UI: update() takes as many steps toward the target as fit in
// a time budget, and the rest happens in the next frames. It drives a StepSource, so tests can
// run it on a scripted source; the viewer gives it the real retiler (RetilerStepSource). What
// the views show comes from the source's snapshot(), whatever the source is.
#pragma once

#include <cstddef>
#include <limits>
#include <memory>
#include <optional>

#include "sww.h"

namespace sww::viewer {

class StepSource {
 public:
  virtual ~StepSource() = default;
  // Back to before the first step.
  virtual Status restart() = 0;
  // One triangle; kRetileFailure when it cannot go on.
  virtual Status step(RetileStep* info) = 0;
  virtual bool finished() const = 0;
  virtual size_t steps_taken() const = 0;
  // The retiling so far (M', labels, hole faces, partition, paths, failure), as a copy the
  // caller owns.
  virtual RetileSnapshot snapshot() const = 0;
};

class StepController {
 public:
  static constexpr size_t kToEnd = std::numeric_limits<size_t>::max();

  explicit StepController(std::unique_ptr<StepSource> source);

  void step_one() { step_n(1); }
  void step_n(size_t n);
  void run_to_end();
  // One step back: replays from the start to steps_taken() - 1.
  void step_back();
  void play(double steps_per_second);
  void pause();
  bool playing() const { return playing_; }
  void set_speed(double steps_per_second) { speed_ = steps_per_second; }

  // Advances the play clock by `dt_seconds`, then steps toward the target until it is reached,
  // `budget_seconds` of wall time have passed or `max_steps` steps were taken. Returns the
  // number of steps taken (a replay's restart counts as a change: then it returns at least 1).
  size_t update(double dt_seconds, double budget_seconds, size_t max_steps = kToEnd);

  // True while the target is ahead of the source (work left for the next frames).
  bool busy() const;
  size_t steps_taken() const { return source_->steps_taken(); }
  size_t target() const { return target_; }
  bool finished() const { return source_->finished(); }
  // The last failure (sticky until a step back replays past it).
  const Status& status() const { return status_; }
  // The most recent step's record, if any step was taken since the last restart.
  const std::optional<RetileStep>& last_step() const { return last_; }
  // The source's retiling so far (StepSource::snapshot()).
  RetileSnapshot snapshot() const { return source_->snapshot(); }

 private:
  std::unique_ptr<StepSource> source_;
  size_t target_ = 0;
  bool playing_ = false;
  bool needs_restart_ = false;
  double speed_ = 20.0;
  double play_credit_ = 0.0;
  Status status_;
  std::optional<RetileStep> last_;
};

}  // namespace sww::viewer
