// The viewer's step-through: the retiler's options for it (the current coding's, a failed
// length-mode coding's run, or the paper's first guess), the job that prepares it, and the
// partition and clers views following its steps and its failure (see viewer_app.h; the stepping
// itself is StepController's).
#include <memory>
#include <optional>

#include "palette.h"
#include "retiler_step_source.h"
#include "viewer_app.h"

namespace sww::viewer {

RetileOptions ViewerApp::step_through_options() const {
  RetileOptions options;
  options.snap_threshold_rel = snap_threshold_;
  options.close_corners = close_corners_;
  if (retiled_ && retiled_->encoded) {
    options.edge_length = retiled_->requested_length;
    options.angle_bits = retiled_->stats.angle_bits;
    // The run that retiled it: its seed and its repairs' choices.
    options.seed_vertex = retiled_->seed_vertex;
    options.avoid = retiled_->avoided;
    // The coding's field, centred where the coding centred it.
    if (retiled_->sizing.enabled() && retiled_->reference_curvature > 0) {
      options.adapt.strength = retiled_->settings.adapt_strength;
      options.adapt.signal = retiled_->settings.adapt_signal;
      options.adapt.match_angle_step = retiled_->settings.adapt_matched_angles;
      options.adapt.reference_curvature = retiled_->reference_curvature;
    }
    return options;
  }
  // A length-mode coding that failed: the run that failed, at its L and k.
  if (retiled_ && retiled_->settings.length_mode() && !retiled_->trials.empty()) {
    return trial_retile_options(retiled_->settings, retiled_->trials.front());
  }
  options.edge_length = paper_edge_length(model_->area, current_settings().target_bytes);
  options.angle_bits = auto_angle_bits_
                           ? auto_angle_bits(options.edge_length, model_->bounds.diagonal())
                           : angle_bits_;
  return options;
}

void ViewerApp::start_step_through() {
  if (!model_) return;
  start_failure_step_through(step_through_options());
  step_to_failure_ = false;
}

void ViewerApp::start_failure_step_through(const RetileOptions& options) {
  if (!model_) return;
  step_to_failure_ = true;
  open_step_panel_ = true;
  std::shared_ptr<const IndexedMesh> mesh = model_mesh_;
  stepper_.reset();
  step_create_job_.start([mesh,
                          options](JobProgress& progress) -> Result<std::unique_ptr<StepSource>> {
    progress.set(0.5f, "preparing the retiler");
    Result<std::unique_ptr<RetilerStepSource>> source = RetilerStepSource::create(mesh, options);
    if (!source) return source.status();
    return std::unique_ptr<StepSource>(std::move(*source));
  });
}

void ViewerApp::stop_step_through() {
  step_create_job_.stop();
  stepper_.reset();
  step_lines_buf_.clear();
  step_displayed_ = static_cast<size_t>(-1);
}

void ViewerApp::refresh_step_display() {
  if (!stepper_) return;
  if (stepper_->steps_taken() == step_displayed_ && stepper_->status().is_ok()) return;
  step_displayed_ = stepper_->steps_taken();
  RetileSnapshot snapshot = stepper_->snapshot();
  display_ = RetileDisplay();
  display_.mesh = std::move(snapshot.mesh);
  display_.labels = std::move(snapshot.labels);
  drop_hole_faces(snapshot.hole_faces, &display_.mesh, &display_.labels);
  display_.partition = std::move(snapshot.partition);
  display_.partition_ids = std::move(snapshot.partition_ids);
  display_.paths = std::move(snapshot.paths);
  display_.histogram = clers_histogram(display_.labels);
  if (const auto& step = stepper_->last_step()) display_.highlight_triangloid = step->triangloid;
  const std::optional<RetileFailure>& failure = snapshot.failure;
  if (failure && (!shown_failure_ || shown_failure_->step != failure->step)) {
    shown_failure_ = *failure;
    // A Retiler run alone leaves the thickness unknown: measured here, once per failure.
    measure_thickness_of(&*shown_failure_);
    add_message(true, "step-through: " + shown_failure_->message());
    fly_to_failure(*failure);
  } else if (!failure) {
    shown_failure_.reset();
    failure_lines_buf_.clear();
  }
  if (shown_failure_) {
    display_.highlight_triangloid = shown_failure_->triangloid;
    display_.highlight_is_failure = true;
    upload_failure_overlay(*shown_failure_, display_.mesh.positions);
  }
  upload_retile_display();
  upload_step_overlay();
}

}  // namespace sww::viewer
