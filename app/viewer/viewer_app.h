// ViewerApp: the viewer's state and frame logic. It owns the GL buffers (one per view), the
// worker jobs (load + lossless coding + measuring; SwingWrapper coding + measuring), the
// step-through and the stream demo, and draws the ImGui panels (viewer_panels.cpp) and the 3D
// views.
//
// Frame order (main.cpp): begin_frame(dt) polls the jobs and advances the step-through and the
// stream within a time budget; build_ui() runs inside the ImGui frame; render() draws the views
// into their viewports before ImGui draws on top.
//
// Its member functions are defined by concern:
//   viewer_app.cpp           construction from the options, the message list
//   viewer_jobs.cpp          the background jobs and their results, the finished coding's display
//   viewer_step_through.cpp  the step-through's options, its job and its display
//   viewer_buffers.cpp       the GPU buffers and the stream demo's growing mesh
//   viewer_frame.cpp         begin_frame() and render(): the views' layout and drawing
//   viewer_input.cpp         mouse, keys, dropped files, the flight to a failure
//   viewer_capture.cpp       the scripted captures, screenshots, summary()
//   viewer_panels.cpp        build_ui(): the panels and the file browser
//   viewer_trials.cpp        the length mode's L, the last size search's trials, the failure
//                            report and the step-through of a failure
//   viewer_legends.cpp       the legend over each view
//   viewer_thickness.cpp     M's thickness map (its job, the thickness view's colours at the
//                            current L) and the predicted largest L in the retile panel
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "background_job.h"
#include "file_browser.h"
#include "gl_resources.h"
#include "model_pipeline.h"
#include "orbit_camera.h"
#include "rate_distortion.h"
#include "renderer.h"
#include "step_controller.h"
#include "stream_demo.h"
#include "thickness_view.h"
#include "viewer_options.h"

namespace sww::viewer {

struct Message {
  bool error = false;
  std::string text;
};

// What the partition and clers views show: the finished retile or the step-through's state.
struct RetileDisplay {
  IndexedMesh mesh;
  std::vector<Clers> labels;
  IndexedMesh partition;
  std::vector<int32_t> partition_ids;
  std::vector<std::vector<glm::dvec3>> paths;
  std::array<size_t, kNumClersSymbols> histogram{};
  // The clers view's M' when it shows the sharpened mesh, with the decoder's labels
  // (face_label_colors()); empty otherwise, and the view shows `mesh` and `labels`.
  IndexedMesh sharpened_mesh;
  std::vector<uint8_t> sharpened_labels;
  size_t split_faces = 0;
  int32_t highlight_triangloid = -1;  // drawn in kHighlight colour (marked or offending)
  bool highlight_is_failure = false;
};

class ViewerApp {
 public:
  static constexpr float kPanelWidth = 380.0f;

  explicit ViewerApp(const ViewerOptions& options);
  ~ViewerApp();

  // Builds the GL programs; needs the context current.
  Status init_gl();

  // Starts loading `path` on the worker (the previous model stays until it is ready).
  void open_model(const std::string& path);
  // Scripted capture: loads, codes and retiles on this thread, then sets up the requested view.
  // Retiles only when `retile` (the partition, clers, error and stream views need it). Returns the
  // load error; a retile failure is only reported (the views show it).
  Status prepare_synchronously(bool retile);

  void begin_frame(float dt_seconds, int fb_width, int fb_height);
  void build_ui();
  void render(int fb_width, int fb_height);

  void on_drop(const std::vector<std::string>& paths);
  // Set by F12 or the menu; main.cpp writes the PNG after the frame and calls screenshot_done().
  const std::string& pending_screenshot() const { return pending_screenshot_; }
  void screenshot_done(const Status& status);

  void add_message(bool error, const std::string& text);
  const std::vector<Message>& messages() const { return messages_; }
  // One line for scripted runs: triangle counts, the file the stream plays and the label
  // histogram of the clers view.
  std::string summary() const;
  size_t displayed_triangles() const;

 private:
  // Jobs and their results (viewer_jobs.cpp).
  void poll_jobs();
  void on_model_loaded(LoadedModel model);
  void on_retiled(RetiledModel retiled);
  // The rate-distortion plot's points, a budget at a time on the worker, after the coding's job
  // (a finished point of another model is dropped; its job is never joined on the UI thread).
  void poll_rd_job();
  void start_rd_sample();
  // The finished coding's display (unless a step-through shows its own), as the sharpen
  // toggle says.
  void show_retiled();
  // The sharpen toggle changed: the clers and error views and the stream follow it.
  void on_sharpen_toggled();
  // The coding as the clers and error views show it (shown_coding()).
  ShownCoding shown() const;
  void start_retile();
  RetileSettings current_settings() const;

  // Step-through (viewer_step_through.cpp).
  // The retiler options of a step-through: the current coding's L and k when there is one,
  // otherwise the paper's first guess for the target size.
  RetileOptions step_through_options() const;
  void start_step_through();
  // A step-through with `options`, run to its end or failure once it is ready, its panel open.
  void start_failure_step_through(const RetileOptions& options);
  void stop_step_through();
  void refresh_step_display();

  // Captures (viewer_capture.cpp).
  // A --steps capture: the step-through run on this thread up to `steps`, its gate framed (or
  // the failure it stopped at).
  void prepare_step_through_synchronously(size_t steps);
  // A --show-trial capture: the search's trial `index` (from 0) retiled in length mode on this
  // thread, and when it fails the step-through run to the failure.
  void show_trial_synchronously(size_t index);
  // F12: names the next screenshot after the model, the view and a counter, unless one is
  // pending.
  void request_screenshot();

  // GPU buffers, rebuilt only when their data changes; the stream demo's grows with the
  // decoder (viewer_buffers.cpp).
  void upload_original();
  void upload_error();
  // The simplified candidate coloured by its error, on upload_error()'s scale.
  void upload_simplified();
  void upload_lengths();
  void upload_retile_display();
  void upload_step_overlay();
  void upload_failure_overlay(const RetileFailure& failure, const std::vector<glm::dvec3>& pos);
  void advance_stream(float dt_seconds);
  // Plays the SwingWrapper file of the current coding, or the lossless one before any.
  void reset_stream();

  // Input (viewer_input.cpp).
  void handle_input(int fb_width, int fb_height);
  void fly_to_failure(const RetileFailure& failure);

  // The views' layout and drawing (viewer_frame.cpp); their legends are panels.
  std::vector<ViewKind> shown_views() const;
  void render_view(ViewKind view, const ViewportRect& rect);

  // Panels (viewer_panels.cpp).
  void panel_file();
  void panel_view();
  void panel_retile();
  // The mode asked for the delivered file, and what each part chose and why.
  bool panel_mode();
  void panel_parts();
  // The retile panel's settings, and its adaptive edge length L_g's (strength, signal, matched
  // angle step): true when one changed (a slider on release).
  bool panel_retile_settings();
  bool panel_retile_adaptivity();
  void panel_step();
  // The length mode (viewer_trials.cpp): its L beside the target bytes (true when it changed,
  // on release), the failure report of the coding shown, the last size search's trials, and
  // "Show this trial": length mode at the trial's L and k, a failed trial's step-through run
  // to its failure.
  bool panel_length();
  void panel_failure();
  void panel_trials();
  void show_trial(size_t index);
  // Length mode at `trial`'s L and k, as the panel's controls show it.
  void set_length_mode(const SwingWrapperTrial& trial);
  void panel_stream();
  void panel_stats();
  void panel_messages();
  void window_file_browser();
  void save_outputs(int what);
  // The plot of the retiling, the simplification and the reference against bytes, over the
  // views.
  void window_rate_distortion();

  // The legend over one view (viewer_legends.cpp).
  void draw_view_overlay(ViewKind view, float x, float y, float width, float height);

  // M's thickness map (viewer_thickness.cpp): measured once per model on the worker (a map of
  // a previous model is dropped when its job ends), or on this thread for a capture.
  void poll_thickness_job();
  void measure_thickness_synchronously();
  // The L the thickness view's scale is relative to: length mode's L (as the control moves),
  // the coding's, the failed run's, or the paper's first guess for the target bytes; `source`
  // says which.
  double thickness_scale_length(const char** source = nullptr) const;
  // Recolours the thickness view when its map or L changed, while a thickness view is shown.
  void update_thickness_colours();
  // The retile panel's lines: the size search's largest L retiled and smallest failed, and the
  // L predicted from the thickness map, with what it means in a tooltip.
  void panel_prediction();
  // Fills the thickness of a failure from a Retiler snapshot (measure_failure_thickness()).
  void measure_thickness_of(RetileFailure* failure) const;

  ViewerOptions options_;
  Renderer renderer_;
  OrbitCamera camera_;
  std::vector<Message> messages_;

  // The model and the retile result.
  std::shared_ptr<const LoadedModel> model_;
  std::shared_ptr<const IndexedMesh> model_mesh_;  // shared with the step source
  std::optional<RetiledModel> retiled_;
  RdPlot rd_plot_;
  BackgroundJob<RdSample> rd_job_;
  std::shared_ptr<const LoadedModel> rd_model_;  // the model rd_job_ measures
  std::vector<size_t> rd_pending_;               // budgets still to measure, smallest first
  BackgroundJob<LoadedModel> load_job_;
  BackgroundJob<RetiledModel> retile_job_;
  std::string loading_path_;

  // Settings (sliders).
  int target_bytes_ = 4000;
  float snap_threshold_ = 0.5f;
  bool close_corners_ = true;
  bool auto_angle_bits_ = true;
  int angle_bits_ = 8;
  float adapt_strength_ = 0.0f;  // 0: uniform L
  int adapt_signal_ = 0;         // SizingSignal: 0 derived, 1 codes, 3 steps
  bool adapt_matched_angles_ = false;
  bool auto_lift_ = true;
  int mode_ = 0;  // EncodeMode: 0 auto, 1 retile, 2 simplify
  // Length mode: code at exactly edge_length_ instead of searching L for the target bytes.
  bool length_mode_ = false;
  double edge_length_ = 0;
  // Show M' sharpened as the file says (the decoder's default); false: unsharpened. A view
  // setting: it changes how the file is decoded, not the file.
  bool sharpen_ = true;
  bool error_on_input_ = false;  // the error view colours M by its distance to M'

  // View state.
  ViewKind view_ = ViewKind::kOriginal;
  bool side_by_side_ = false;
  ViewKind second_view_ = ViewKind::kClers;
  MeshStyle style_;
  bool show_paths_ = true;
  bool show_rd_plot_ = true;
  bool show_step_overlay_ = true;

  // The last size search's trials (not replaced by a length-mode coding), its target, and the
  // trial shown in length mode (-1: none).
  std::vector<SwingWrapperTrial> search_trials_;
  uint64_t search_target_bytes_ = 0;
  int shown_trial_ = -1;
  // Frames left in which the panel scrolls to the failure report (captures of a failure: the
  // first frame lays the panel out, the next one can scroll that far).
  int scroll_to_failure_frames_ = 0;

  // Step-through.
  std::unique_ptr<StepController> stepper_;
  bool step_to_failure_ = false;  // run the next step-through to its end once it is ready
  bool open_step_panel_ = false;  // open the step-through's header once
  BackgroundJob<std::unique_ptr<StepSource>> step_create_job_;
  int step_count_ = 10;
  float step_speed_ = 20.0f;
  size_t step_displayed_ = static_cast<size_t>(-1);

  // Display of the retile (final or stepping) and its buffers.
  RetileDisplay display_;
  std::optional<RetileFailure> shown_failure_;
  GlBuffer original_buf_{GlBuffer::Kind::kMesh};
  GlBuffer partition_buf_{GlBuffer::Kind::kMesh};
  GlBuffer paths_buf_{GlBuffer::Kind::kLines};
  GlBuffer clers_buf_{GlBuffer::Kind::kMesh};
  GlBuffer error_buf_{GlBuffer::Kind::kMesh};
  GlBuffer simplified_buf_{GlBuffer::Kind::kMesh};
  GlBuffer lengths_buf_{GlBuffer::Kind::kMesh};
  GlBuffer stream_buf_{GlBuffer::Kind::kMesh};
  GlBuffer step_lines_buf_{GlBuffer::Kind::kLines};
  GlBuffer failure_lines_buf_{GlBuffer::Kind::kLines};
  double error_max_ = 0;  // scale of the error map, mesh units
  // The simplified view's scale, coding_error_max(): the error view's, spanning both candidates.
  double simplified_error_max_ = 0;
  std::string error_source_;
  // The L_g view's scale: the smallest and largest face ratio L_g / L, and the colour span.
  double length_min_ = 1, length_max_ = 1, length_span_ = 1;

  // Thickness map: the map of thickness_of_ (null until measured), the job and the model it
  // measures, and the view's buffer with the L it is coloured for (0: stale) and M's shares.
  std::shared_ptr<const ThicknessView> thickness_;
  std::shared_ptr<const LoadedModel> thickness_of_;
  BackgroundJob<ThicknessView> thickness_job_;
  std::shared_ptr<const LoadedModel> thickness_job_model_;
  GlBuffer thickness_buf_{GlBuffer::Kind::kMesh};
  double thickness_buf_length_ = 0;
  ThicknessShares thickness_shares_;

  // Stream demo.
  StreamDemo stream_;
  std::string stream_label_;   // which file is playing
  size_t stream_drawn_ = 0;    // triangles already in stream_buf_
  bool stream_final_ = false;  // stream_buf_ holds the decoder's finished mesh
  float stream_bandwidth_ = 20000.0f;

  // File browser and saving.
  bool browser_open_ = false;
  std::string browser_dir_;
  bool browser_show_all_ = false;
  std::vector<BrowserEntry> browser_entries_;
  std::string browser_error_;
  std::array<char, 512> save_dir_{};

  std::string pending_screenshot_;
  int screenshot_counter_ = 0;
  float viewport_width_ = 1, viewport_height_ = 1;
};

}  // namespace sww::viewer
