// The viewer's captures: the scripted path of --screenshot and --benchmark-frames (load, code,
// retile and step on this thread, then set up the view), the screenshot F12 asks for and its
// result, and what a scripted run prints (see viewer_app.h; main.cpp writes the PNG).
#include <filesystem>
#include <memory>
#include <sstream>

#include "retiler_step_source.h"
#include "viewer_app.h"

namespace sww::viewer {
namespace {

// "trials 10 (6 failed): 1 L=0.0812 k=6 1712 B, 2 L=0.1 k=6 failed at step 57 (path), ...".
std::string trials_summary(const std::vector<SwingWrapperTrial>& trials) {
  std::ostringstream out;
  size_t failed = 0;
  for (const SwingWrapperTrial& t : trials) failed += t.ok ? 0 : 1;
  out << "trials " << trials.size() << " (" << failed << " failed):";
  for (size_t i = 0; i < trials.size(); ++i) {
    const SwingWrapperTrial& t = trials[i];
    out << (i > 0 ? "," : "") << " " << i + 1 << " L=" << t.requested_length
        << " k=" << t.angle_bits;
    if (t.ok) {
      out << " " << t.bytes << " B";
    } else if (t.retile_failure) {
      out << " failed at step " << t.retile_failure->step << " (" << t.retile_failure->stage << ")";
    } else {
      out << " failed";
    }
  }
  return out.str();
}

// Whether a capture shows the thickness view, alone or beside another.
bool thickness_view_requested(const ViewerOptions& options) {
  return options.view == ViewKind::kThickness ||
         (options.beside && *options.beside == ViewKind::kThickness);
}

// "; predicted largest L 0.0429722 (panel 0.04297), by thickness; map 0.01 s; thickness view at L
// 0.08 (length mode): 61.2 % of M's area thinner than L, 0 % without a thickness".
std::string thickness_summary(const ThicknessView& view, double length, const char* source,
                              const ThicknessShares& shares, bool shown) {
  char text[320];
  if (view.predicted) {
    const LengthPrediction& p = view.prediction;
    std::snprintf(text, sizeof text, "; predicted largest L %.9g (panel %s), by %s; map %.2f s",
                  p.edge_length, panel_length_text(p.edge_length).c_str(),
                  p.edge_length == p.thickness_limit ? "thickness" : "size", view.seconds);
  } else {
    std::snprintf(text, sizeof text, "; no predicted L (%s)", view.prediction_error.c_str());
  }
  std::string out = text;
  if (shown) {
    std::snprintf(text, sizeof text,
                  "; thickness view at L %.6g (%s): %.1f %% of M's area thinner than L, %.1f %% "
                  "without a thickness",
                  length, source, 100.0 * shares.thinner, 100.0 * shares.without);
    out += text;
  }
  return out;
}

}  // namespace

Status ViewerApp::prepare_synchronously(bool retile) {
  const std::string path = options_.model_path;
  Result<LoadedModel> model = BackgroundJob<LoadedModel>::run_here(
      [&path](JobProgress& progress) { return load_model(path, progress); });
  if (!model) return model.status();
  on_model_loaded(std::move(*model));
  retile_job_.stop();  // on_model_loaded started one; retile here instead
  // The thickness map, for the thickness view and the retile panel's prediction (other
  // captures go without: 0.75 s on the bunny).
  if (thickness_view_requested(options_)) measure_thickness_synchronously();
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
  // The rate-distortion plot, when its budgets were given: every point before the frame.
  if (options_.rd_rates_given && retile) {
    const RetileSettings settings = current_settings();
    for (size_t budget : rd_pending_) {
      Result<RdSample> sample =
          BackgroundJob<RdSample>::run_here([this, budget, &settings](JobProgress& progress) {
            return measure_rd_sample(*model_, budget, settings, progress);
          });
      if (sample) {
        rd_plot_.add(*sample);
      } else {
        add_message(true, "rate-distortion plot: " + sample.status().message());
      }
    }
  }
  rd_pending_.clear();
  if (options_.show_trial > 0 && retile) {
    show_trial_synchronously(options_.show_trial - 1);
  } else if (options_.steps > 0) {
    prepare_step_through_synchronously(options_.steps);
  }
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
  shown_failure_.reset();  // the step-through's own failure, once it gets there
  stepper_->step_n(steps);
  while (stepper_->busy()) stepper_->update(0.0, 1.0);
  refresh_step_display();
  // Frame the current gate: a step is a few L across, far smaller than the model. At a failure,
  // refresh_step_display() started the flight to it: the capture shows where it ends.
  if (const auto& step = stepper_->last_step(); step && !shown_failure_) {
    camera_.fly_to(glm::vec3(step->circle_center), static_cast<float>(options.edge_length * 12.0),
                   1e-3f);
  }
  camera_.update(1.0f);
}

void ViewerApp::show_trial_synchronously(size_t index) {
  if (index >= search_trials_.size()) {
    add_message(true, "--show-trial " + std::to_string(index + 1) + ": the size search made " +
                          std::to_string(search_trials_.size()) + " trials");
    return;
  }
  const SwingWrapperTrial trial = search_trials_[index];
  set_length_mode(trial);
  shown_trial_ = static_cast<int>(index);
  const RetileSettings settings = current_settings();
  Result<RetiledModel> retiled =
      BackgroundJob<RetiledModel>::run_here([this, &settings](JobProgress& progress) {
        return retile_model(*model_, settings, progress);
      });
  if (!retiled) {
    add_message(true, "retile: " + retiled.status().message());
    return;
  }
  on_retiled(std::move(*retiled));
  if (retiled_->encoded) return;
  // The failure: the step-through stopped at it, the panel scrolled to its report.
  scroll_to_failure_frames_ = 2;
  open_step_panel_ = true;
  prepare_step_through_synchronously(StepController::kToEnd);
}

void ViewerApp::request_screenshot() {
  if (!pending_screenshot_.empty()) return;
  const std::string stem = model_ ? std::filesystem::path(model_->path).stem().string() : "empty";
  pending_screenshot_ = "swingwrapper-" + stem + "-" + view_name(view_) + "-" +
                        std::to_string(++screenshot_counter_) + ".png";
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
    case ViewKind::kSimplified:
      return simplified_buf_.count() / 3;
    case ViewKind::kThickness:
      return thickness_buf_.count() / 3;
  }
  return 0;
}

std::string ViewerApp::summary() const {
  std::ostringstream out;
  if (!model_) return "no model";
  out << "model " << model_->mesh.num_triangles() << " triangles";
  if (retiled_ && retiled_->settings.length_mode()) {
    out << "; length mode at L " << retiled_->settings.edge_length;
  }
  if (!search_trials_.empty()) out << "; " << trials_summary(search_trials_);
  if (thickness_ && thickness_of_ == model_) {
    const char* source = "";
    thickness_scale_length(&source);
    // The view's numbers are those of its last colouring.
    out << thickness_summary(*thickness_, thickness_buf_length_, source, thickness_shares_,
                             thickness_buf_length_ > 0);
  }
  if (stepper_) {
    out << "; step-through at step " << stepper_->steps_taken()
        << (stepper_->status() ? "" : " (failed)");
    if (shown_failure_) out << ", failure at step " << shown_failure_->step;
  } else if (retiled_) {
    out << "; retiled " << retiled_->mesh.num_triangles() << " triangles";
    if (retiled_->encoded) {
      out << ", L " << retiled_->stats.edge_length << ", " << retiled_->stats.total_bytes
          << " bytes";
      if (!retiled_->settings.length_mode()) {
        out << " (target " << retiled_->settings.target_bytes << ")";
      }
      if (retiled_->measured) out << ", L2 " << retiled_->distance.symmetric.rms_pct << " %";
      out << "; sharpen flag " << static_cast<int>(retiled_->stats.sharpen) << ", denoise code "
          << static_cast<int>(retiled_->stats.denoise);
      if (retiled_->sharpened) {
        out << ", sharpened " << retiled_->sharpened->mesh.num_triangles() << " triangles, L2 "
            << retiled_->sharpened->distance.symmetric.rms_pct << " %";
      }
      out << ", shown " << (shown().sharpened ? "sharpened" : "unsharpened");
    } else if (!retiled_->retile_skipped.empty()) {
      out << " (not retiled: " << retiled_->retile_skipped << ")";
    } else if (retiled_->failure) {
      out << " (failed at step " << retiled_->failure->step << ")";
    } else {
      out << " (failed)";
    }
    if (!retiled_->parts.empty()) {
      out << "; coded " << (retiled_->delivered ? retiled_->delivered->size() : 0)
          << " bytes, parts";
      for (const PartReport& part : retiled_->parts) {
        out << " " << (part.chosen == EncodeMode::kRetile ? "retiled" : "simplified");
      }
    }
    if (retiled_->simplified) {
      out << "; simplified " << retiled_->simplified->triangles << " triangles, "
          << retiled_->simplified->swg->size() << " bytes, L2 "
          << retiled_->simplified->distance.symmetric.rms_pct << " %";
    }
  }
  if (!rd_plot_.samples().empty()) {
    out << "; rate-distortion points";
    for (const RdSample& sample : rd_plot_.samples()) {
      out << " " << sample.budget << ":";
      for (const RdValue& v : sample.values) out << (v.ok ? "+" : "-");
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
