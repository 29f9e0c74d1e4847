// The viewer's state and scripted captures (see viewer_app.h; the jobs are in viewer_jobs.cpp,
// the step-through in viewer_step_through.cpp, the GPU buffers in viewer_buffers.cpp, the input
// in viewer_input.cpp, the frame in viewer_frame.cpp, the panels in viewer_panels.cpp).
#include "viewer_app.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "palette.h"
#include "retiler_step_source.h"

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

Status ViewerApp::prepare_synchronously(bool retile) {
  const std::string path = options_.model_path;
  Result<LoadedModel> model = BackgroundJob<LoadedModel>::run_here(
      [&path](JobProgress& progress) { return load_model(path, progress); });
  if (!model) return model.status();
  on_model_loaded(std::move(*model));
  retile_job_.stop();  // on_model_loaded started one; retile here instead
  if (retile) {
    const RetileSettings settings = current_settings();
    Result<RetiledModel> retiled =
        BackgroundJob<RetiledModel>::run_here([this, &settings](JobProgress& progress) {
          return retile_model(*model_, settings, progress);
        });
    if (retiled) {
      on_retiled(std::move(*retiled));
    } else {
      add_message(true, "retile: " + retiled.status().message());
    }
  }
  if (options_.steps > 0) prepare_step_through_synchronously(options_.steps);
  stream_.seek_fraction(options_.stream_fraction);
  advance_stream(0.0f);
  return Status::ok();
}

void ViewerApp::prepare_step_through_synchronously(size_t steps) {
  const RetileOptions options = step_through_options();
  Result<std::unique_ptr<RetilerStepSource>> source =
      RetilerStepSource::create(model_mesh_, options);
  if (!source) {
    add_message(true, "step-through: " + source.status().message());
    return;
  }
  stepper_ = std::make_unique<StepController>(std::move(*source));
  stepper_->step_n(steps);
  while (stepper_->busy()) stepper_->update(0.0, 1.0);
  refresh_step_display();
  // Frame the current gate: a step is a few L across, far smaller than the model.
  if (const auto& step = stepper_->last_step(); step && !shown_failure_) {
    camera_.fly_to(glm::vec3(step->circle_center), static_cast<float>(options.edge_length * 12.0),
                   1e-3f);
    camera_.update(1.0f);
  }
}

void ViewerApp::screenshot_done(const Status& status) {
  if (status) {
    add_message(false, "screenshot written: " + pending_screenshot_);
  } else {
    add_message(true, status.message());
  }
  pending_screenshot_.clear();
}

size_t ViewerApp::displayed_triangles() const {
  switch (view_) {
    case ViewKind::kOriginal:
      return original_buf_.count() / 3;
    case ViewKind::kPartition:
      return partition_buf_.count() / 3;
    case ViewKind::kClers:
      return clers_buf_.count() / 3;
    case ViewKind::kError:
      return error_buf_.count() / 3;
    case ViewKind::kStream:
      return stream_buf_.count() / 3;
    case ViewKind::kLengths:
      return lengths_buf_.count() / 3;
  }
  return 0;
}

std::string ViewerApp::summary() const {
  std::ostringstream out;
  if (!model_) return "no model";
  out << "model " << model_->mesh.num_triangles() << " triangles";
  if (stepper_) {
    out << "; step-through at step " << stepper_->steps_taken()
        << (stepper_->status() ? "" : " (failed)");
  } else if (retiled_) {
    out << "; retiled " << retiled_->mesh.num_triangles() << " triangles";
    if (retiled_->encoded) {
      out << ", L " << retiled_->stats.edge_length << ", " << retiled_->stats.total_bytes
          << " bytes (target " << retiled_->settings.target_bytes << ")";
      if (retiled_->measured) out << ", L2 " << retiled_->distance.symmetric.rms_pct << " %";
      out << "; sharpen flag " << static_cast<int>(retiled_->stats.sharpen) << ", denoise code "
          << static_cast<int>(retiled_->stats.denoise);
      if (retiled_->sharpened) {
        out << ", sharpened " << retiled_->sharpened->mesh.num_triangles() << " triangles, L2 "
            << retiled_->sharpened->distance.symmetric.rms_pct << " %";
      }
      out << ", shown " << (shown().sharpened ? "sharpened" : "unsharpened");
    } else {
      out << " (failed)";
    }
  }
  out << "; stream plays the " << stream_label_;
  if (stepper_ || retiled_) {
    out << "; labels";
    for (int i = 0; i < kNumClersSymbols; ++i) {
      out << " " << clers_char(static_cast<Clers>(i)) << "=" << display_.histogram[i];
    }
    if (!display_.sharpened_labels.empty()) out << " split=" << display_.split_faces;
  }
  return out.str();
}

}  // namespace sww::viewer
