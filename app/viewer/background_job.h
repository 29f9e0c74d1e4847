// BackgroundJob<T>: one piece of work on a worker thread, with a progress fraction, a stage name
// and cooperative cancellation, polled by the UI once per frame so that it never blocks.
//
// The work function receives a JobProgress to report into and to poll for cancel(); it returns
// Result<T>, which take() hands over once done() is true. Starting a new job cancels and joins
// the previous one first (that wait is short: work functions poll is_cancelled() often).
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>

#include "sww.h"

namespace sww::viewer {

class JobProgress {
 public:
  void set(float fraction, const std::string& stage) {
    fraction_.store(fraction, std::memory_order_relaxed);
    std::lock_guard<std::mutex> lock(mutex_);
    stage_ = stage;
  }
  void set_fraction(float fraction) { fraction_.store(fraction, std::memory_order_relaxed); }
  float fraction() const { return fraction_.load(std::memory_order_relaxed); }
  std::string stage() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return stage_;
  }
  void cancel() { cancelled_.store(true, std::memory_order_relaxed); }
  bool is_cancelled() const { return cancelled_.load(std::memory_order_relaxed); }

 private:
  std::atomic<float> fraction_{0.0f};
  std::atomic<bool> cancelled_{false};
  mutable std::mutex mutex_;
  std::string stage_;
};

template <typename T>
class BackgroundJob {
 public:
  using Work = std::function<Result<T>(JobProgress&)>;

  BackgroundJob() = default;
  ~BackgroundJob() { stop(); }
  BackgroundJob(const BackgroundJob&) = delete;
  BackgroundJob& operator=(const BackgroundJob&) = delete;

  void start(Work work) {
    stop();
    state_ = std::make_shared<State>();
    std::shared_ptr<State> state = state_;
    thread_ = std::thread([state, work = std::move(work)]() {
      Result<T> result = work(state->progress);
      std::lock_guard<std::mutex> lock(state->mutex);
      state->result.emplace(std::move(result));
      state->done.store(true, std::memory_order_release);
    });
  }

  // Runs `work` on the calling thread (scripted capture) and returns its result.
  static Result<T> run_here(const Work& work) {
    JobProgress progress;
    return work(progress);
  }

  bool active() const { return state_ != nullptr; }
  bool done() const { return state_ != nullptr && state_->done.load(std::memory_order_acquire); }
  float fraction() const { return state_ ? state_->progress.fraction() : 0.0f; }
  std::string stage() const { return state_ ? state_->progress.stage() : std::string(); }
  void cancel() {
    if (state_) state_->progress.cancel();
  }
  bool cancelling() const { return state_ != nullptr && state_->progress.is_cancelled(); }

  // The result once done(); the job is then inactive.
  Result<T> take() {
    if (thread_.joinable()) thread_.join();
    std::optional<Result<T>> result;
    {
      std::lock_guard<std::mutex> lock(state_->mutex);
      result.swap(state_->result);
    }
    state_.reset();
    return std::move(*result);
  }

  // Cancels a running job and waits for it; its result is dropped.
  void stop() {
    if (state_) state_->progress.cancel();
    if (thread_.joinable()) thread_.join();
    state_.reset();
  }

 private:
  struct State {
    JobProgress progress;
    std::atomic<bool> done{false};
    std::mutex mutex;
    std::optional<Result<T>> result;
  };
  std::shared_ptr<State> state_;
  std::thread thread_;
};

}  // namespace sww::viewer
