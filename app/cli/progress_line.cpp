// Progress on stderr (see progress_line.h).
#include "progress_line.h"

#include <unistd.h>

#include <cstdio>

namespace sww::cli {

std::string with_thousands(size_t value) {
  std::string digits = std::to_string(value);
  for (size_t i = digits.size(); i > 3; i -= 3) digits.insert(i - 3, ",");
  return digits;
}

ProgressLine::ProgressLine(bool wanted) : enabled_(wanted && isatty(fileno(stderr)) != 0) {}

ProgressLine::~ProgressLine() {
  clear();
}

void ProgressLine::growing(size_t run, size_t triangles) {
  if (!enabled_) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  growing_[run] = triangles;
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  draw_locked();
}

void ProgressLine::finished(size_t run, const std::string& text) {
  if (!enabled_) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  growing_.erase(run);
  clear_locked();
  std::fprintf(stderr, "%s\n", text.c_str());
  if (!growing_.empty()) draw_locked();
}

void ProgressLine::clear() {
  if (!enabled_) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  growing_.clear();
  clear_locked();
}

void ProgressLine::draw_locked() {
  std::string line = "  retiling";
  for (const auto& [run, triangles] : growing_) {
    line += " | trial " + std::to_string(run) + ": " + with_thousands(triangles) + " triangles";
  }
  // Carriage return and erase to the end of the line: the status is rewritten in place.
  std::fprintf(stderr, "\r\033[K%s", line.c_str());
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressLine::clear_locked() {
  if (!drawn_) return;
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
  drawn_ = false;
}

}  // namespace sww::cli
