// Progress of long runs on stderr, for a person watching a terminal: finished trials as lines,
// and the retilings under way as one status line that is rewritten in place. Silent when stderr
// is not a terminal (logs, pipes, tests) or when the command prints --json.
#pragma once

#include <chrono>
#include <cstddef>
#include <map>
#include <mutex>
#include <string>

namespace sww::cli {

// 12345 -> "12,345".
std::string with_thousands(size_t value);

class ProgressLine {
 public:
  // Shown only when `wanted` and stderr is a terminal.
  explicit ProgressLine(bool wanted);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  bool enabled() const { return enabled_; }
  // Run `run` (numbered from 1) has grown `triangles` so far. Any thread; the line is redrawn
  // at most ten times a second.
  void growing(size_t run, size_t triangles);
  // A finished run: its status goes, `text` is printed as a line of its own.
  void finished(size_t run, const std::string& text);
  // Clears the status line (before the command's own output).
  void clear();

 private:
  void draw_locked();
  void clear_locked();

  bool enabled_ = false;
  std::mutex mutex_;
  std::map<size_t, size_t> growing_;  // run -> triangles
  bool drawn_ = false;
  std::chrono::steady_clock::time_point last_draw_{};
};

}  // namespace sww::cli
