// The viewer's background jobs and what their results change: loading M (with its lossless
// coding and measuring), the SwingWrapper coding to the target size, and the display of a
// finished coding as the sharpen toggle says (see viewer_app.h).
#include <algorithm>
#include <filesystem>
#include <sstream>

#include "palette.h"
#include "viewer_app.h"

namespace sww::viewer {

RetileSettings ViewerApp::current_settings() const {
  RetileSettings s;
  s.target_bytes = static_cast<uint64_t>(std::max(target_bytes_, 1));
  s.snap_threshold_rel = snap_threshold_;
  s.close_corners = close_corners_;
  s.auto_angle_bits = auto_angle_bits_;
  s.angle_bits = angle_bits_;
  s.adapt_strength = adapt_strength_;
  s.adapt_signal = static_cast<SizingSignal>(adapt_signal_);
  s.adapt_matched_angles = adapt_matched_angles_;
  s.auto_lift = auto_lift_;
  s.mode = static_cast<EncodeMode>(mode_);
  s.edge_length = length_mode_ && edge_length_ > 0 ? edge_length_ : 0;
  return s;
}

void ViewerApp::open_model(const std::string& path) {
  loading_path_ = path;
  add_message(false, "opening " + path);
  load_job_.start([path](JobProgress& progress) { return load_model(path, progress); });
}

void ViewerApp::poll_jobs() {
  if (load_job_.done()) {
    Result<LoadedModel> model = load_job_.take();
    if (model) {
      on_model_loaded(std::move(*model));
    } else {
      add_message(true, model.status().message());
    }
  }
  if (retile_job_.done()) {
    Result<RetiledModel> retiled = retile_job_.take();
    if (retiled) {
      on_retiled(std::move(*retiled));
    } else if (retiled.status().code() == StatusCode::kCancelled) {
      add_message(false, "retile cancelled");
    } else {
      add_message(true, "retile: " + retiled.status().message());
    }
  }
  poll_rd_job();
  poll_thickness_job();
  if (step_create_job_.done()) {
    Result<std::unique_ptr<StepSource>> source = step_create_job_.take();
    if (source) {
      stepper_ = std::make_unique<StepController>(std::move(*source));
      step_displayed_ = static_cast<size_t>(-1);
      shown_failure_.reset();
      add_message(false, "step-through ready");
      if (step_to_failure_) stepper_->run_to_end();
      step_to_failure_ = false;
    } else {
      add_message(true, "step-through: " + source.status().message());
    }
  }
}

void ViewerApp::on_model_loaded(LoadedModel model) {
  stop_step_through();
  model_ = std::make_shared<const LoadedModel>(std::move(model));
  model_mesh_ = std::shared_ptr<const IndexedMesh>(model_, &model_->mesh);
  retiled_.reset();
  display_ = RetileDisplay();
  shown_failure_.reset();
  search_trials_.clear();
  search_target_bytes_ = 0;
  shown_trial_ = -1;
  rd_plot_.clear();
  rd_pending_ = rd_budgets(model_->mesh.num_triangles(), options_.rd_rates);
  rd_job_.cancel();  // its point, of the previous model, is dropped when it ends
  const MeshBounds& b = model_->bounds;
  camera_.reset(glm::vec3(b.center()), static_cast<float>(b.diagonal() * 0.5));
  upload_original();
  upload_error();
  upload_lengths();
  upload_retile_display();
  // The thickness map of this model comes from its own job (poll_thickness_job()).
  thickness_.reset();
  thickness_of_.reset();
  thickness_buf_.clear();
  thickness_buf_length_ = 0;
  failure_lines_buf_.clear();
  step_lines_buf_.clear();
  reset_stream();
  const std::string name = std::filesystem::path(model_->path).filename().string();
  std::ostringstream text;
  text << name << ": " << model_->mesh.num_vertices() << " vertices, "
       << model_->mesh.num_triangles() << " triangles, genus " << model_->report.topology.genus;
  add_message(false, text.str());
  for (const std::string& warning : model_->report.warnings) add_message(false, warning);
  start_retile();
}

void ViewerApp::start_retile() {
  if (!model_) return;
  std::shared_ptr<const LoadedModel> model = model_;
  const RetileSettings settings = current_settings();
  retile_job_.start([model, settings](JobProgress& progress) {
    return retile_model(*model, settings, progress);
  });
}

void ViewerApp::on_retiled(RetiledModel retiled) {
  retiled_ = std::move(retiled);
  // A size search's trials stay listed while length mode shows one of them.
  if (!retiled_->settings.length_mode()) {
    search_trials_ = retiled_->trials;
    search_target_bytes_ = retiled_->settings.target_bytes;
    shown_trial_ = -1;
  }
  for (size_t i = 0; i < retiled_->parts.size(); ++i) {
    const PartReport& part = retiled_->parts[i];
    add_message(false, (retiled_->parts.size() > 1 ? "part " + std::to_string(i + 1) + ": " : "") +
                           part.reason);
  }
  if (!retiled_->retile_skipped.empty()) {
    add_message(false, "retiling: " + retiled_->retile_skipped);
  } else if (!retiled_->encoded) {
    add_message(true, "retile failed: " + retiled_->failure_message);
    shown_failure_ = retiled_->failure;
    // Scripted captures keep the whole model in frame (the marker and the reason still show);
    // interactive sessions fly to the failure.
    if (shown_failure_ && options_.screenshot_path.empty() && options_.benchmark_frames == 0) {
      fly_to_failure(*shown_failure_);
    }
  } else {
    shown_failure_.reset();
    std::ostringstream text;
    text << "coded: " << retiled_->stats.total_bytes << " bytes ";
    if (retiled_->settings.length_mode()) {
      text << "at L = " << retiled_->requested_length << " (length mode), ";
    } else {
      text << "(target " << retiled_->settings.target_bytes << ") in " << retiled_->trials.size()
           << " trials, ";
    }
    text << retiled_->mesh.num_triangles() << " triangles at L = " << retiled_->stats.edge_length;
    add_message(false, text.str());
    if (!retiled_->within_tolerance) add_message(false, "size missed: " + retiled_->note);
  }
  if (!retiled_->simplify_failure.empty()) {
    add_message(false, "simplification: " + retiled_->simplify_failure);
  }
  reset_stream();
  show_retiled();
  upload_error();
  upload_lengths();
}

void ViewerApp::poll_rd_job() {
  if (rd_job_.done()) {
    const bool current = rd_model_ == model_;
    Result<RdSample> sample = rd_job_.take();
    rd_model_.reset();
    if (sample && current) {
      rd_plot_.add(*sample);
    } else if (!sample && sample.status().code() != StatusCode::kCancelled) {
      add_message(true, "rate-distortion plot: " + sample.status().message());
    }
  }
  // The coding the user waits for goes first: a point starts once no coding runs.
  if (!rd_job_.active() && !retile_job_.active() && !load_job_.active()) start_rd_sample();
}

void ViewerApp::start_rd_sample() {
  if (!model_ || rd_pending_.empty()) return;
  const size_t budget = rd_pending_.front();
  rd_pending_.erase(rd_pending_.begin());
  rd_model_ = model_;
  std::shared_ptr<const LoadedModel> model = model_;
  const RetileSettings settings = current_settings();
  rd_job_.start([model, budget, settings](JobProgress& progress) {
    return measure_rd_sample(*model, budget, settings, progress);
  });
}

ShownCoding ViewerApp::shown() const {
  return retiled_ ? shown_coding(*retiled_, sharpen_) : ShownCoding{};
}

void ViewerApp::show_retiled() {
  if (stepper_ || !retiled_) return;
  display_ = RetileDisplay();
  display_.mesh = retiled_->mesh;
  display_.labels = retiled_->labels;
  display_.partition = retiled_->partition;
  display_.partition_ids = retiled_->partition_ids;
  display_.paths = retiled_->paths;
  display_.histogram = retiled_->histogram;
  if (shown().sharpened) {
    const SharpenedView& sharp = *retiled_->sharpened;
    display_.sharpened_mesh = sharp.mesh;
    display_.sharpened_labels = sharp.labels;
    display_.histogram = face_label_histogram(sharp.labels, &display_.split_faces);
  }
  if (shown_failure_) {
    display_.highlight_triangloid = shown_failure_->triangloid;
    display_.highlight_is_failure = true;
  }
  upload_retile_display();
  if (shown_failure_) upload_failure_overlay(*shown_failure_, display_.mesh.positions);
}

void ViewerApp::on_sharpen_toggled() {
  const bool was_finished = stream_.finished();
  show_retiled();
  upload_error();
  reset_stream();
  // A finished stream shows its end again, decoded the new way.
  if (was_finished) {
    stream_.seek_fraction(1.0);
    advance_stream(0.0f);
  }
}

}  // namespace sww::viewer
