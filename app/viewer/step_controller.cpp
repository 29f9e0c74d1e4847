// Budgeted step-through of the retiler (see step_controller.h).
#include "step_controller.h"

#include <chrono>
#include <cmath>

namespace sww::viewer {

StepController::StepController(std::unique_ptr<StepSource> source) : source_(std::move(source)) {}

void StepController::step_n(size_t n) {
  playing_ = false;
  const size_t base = std::max(target_, source_->steps_taken());
  target_ = n > kToEnd - base ? kToEnd : base + n;
}

void StepController::run_to_end() {
  playing_ = false;
  target_ = kToEnd;
}

void StepController::step_back() {
  playing_ = false;
  const size_t now = source_->steps_taken();
  if (now == 0) return;
  target_ = now - 1;
  needs_restart_ = true;
}

void StepController::play(double steps_per_second) {
  speed_ = steps_per_second;
  playing_ = true;
  play_credit_ = 0.0;
  target_ = source_->steps_taken();
}

void StepController::pause() {
  playing_ = false;
  target_ = source_->steps_taken();
}

bool StepController::busy() const {
  if (needs_restart_) return true;
  if (!status_ || source_->finished()) return false;
  return target_ > source_->steps_taken();
}

size_t StepController::update(double dt_seconds, double budget_seconds, size_t max_steps) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  size_t changes = 0;
  if (needs_restart_) {
    needs_restart_ = false;
    status_ = source_->restart();
    last_.reset();
    ++changes;
  }
  if (playing_ && dt_seconds > 0.0) {
    play_credit_ += dt_seconds * speed_;
    const double whole = std::floor(play_credit_);
    play_credit_ -= whole;
    target_ = source_->steps_taken() + static_cast<size_t>(whole);
  }
  size_t taken = 0;
  while (status_ && !source_->finished() && source_->steps_taken() < target_ && taken < max_steps) {
    RetileStep info;
    status_ = source_->step(&info);
    ++taken;
    last_ = info;  // a failed step still says which gate and circle it tried
    const double spent = std::chrono::duration<double>(Clock::now() - start).count();
    if (spent >= budget_seconds) break;
  }
  if (!status_ || source_->finished()) playing_ = false;
  return changes + taken;
}

}  // namespace sww::viewer
