// The viewer's state: its settings and the file browser's folder from the command line, and the
// message panel's list (see viewer_app.h, which says which file holds each of its parts).
#include "viewer_app.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace sww::viewer {

ViewerApp::ViewerApp(const ViewerOptions& options) : options_(options) {
  view_ = options.view;
  target_bytes_ = static_cast<int>(std::min<uint64_t>(options.target_size_bytes, 1u << 30));
  snap_threshold_ = static_cast<float>(options.snap_threshold_rel);
  close_corners_ = options.close_corners;
  auto_angle_bits_ = options.auto_angle_bits;
  angle_bits_ = options.angle_bits;
  adapt_strength_ = static_cast<float>(options.adapt_strength);
  adapt_signal_ = static_cast<int>(options.adapt_signal);
  adapt_matched_angles_ = options.adapt_matched_angles;
  auto_lift_ = options.auto_lift;
  mode_ = static_cast<int>(options.mode);
  length_mode_ = options.edge_length > 0;
  edge_length_ = options.edge_length;
  // Scripted captures show the plot only when its budgets were given.
  const bool scripted = !options.screenshot_path.empty() || options.benchmark_frames > 0;
  show_rd_plot_ = !scripted || options.rd_rates_given;
  if (options.beside) {
    side_by_side_ = true;
    second_view_ = *options.beside;
  }
  sharpen_ = options.sharpen;
  error_on_input_ = options.error_on_input;
  std::error_code ec;
  browser_dir_ = std::filesystem::current_path(ec).string();
  std::snprintf(save_dir_.data(), save_dir_.size(), "%s", browser_dir_.c_str());
}

ViewerApp::~ViewerApp() = default;

Status ViewerApp::init_gl() {
  return renderer_.init();
}

void ViewerApp::add_message(bool error, const std::string& text) {
  messages_.push_back({error, text});
  if (messages_.size() > 200) messages_.erase(messages_.begin());
}

}  // namespace sww::viewer
