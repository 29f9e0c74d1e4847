// The viewer's state, buffers, input and 3D drawing (see viewer_app.h; the jobs are in
// viewer_jobs.cpp, the step-through in viewer_step_through.cpp, the panels in
// viewer_panels.cpp).
#include "viewer_app.h"

#include <imgui.h>
// After GLAD (viewer_app.h includes it): GLFW must not pull in a GL header of its own.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "palette.h"
#include "retiler_step_source.h"

namespace sww::viewer {
namespace {

// Overlay colours: gate, circle, candidates, sample, snap radius, tip, failure.
constexpr Rgba8 kGateColor{255, 230, 0, 255};
constexpr Rgba8 kCircleColor{255, 255, 255, 255};
constexpr Rgba8 kCandidateColor{255, 140, 0, 255};
constexpr Rgba8 kSampleColor{0, 255, 120, 255};
constexpr Rgba8 kSnapColor{0, 200, 255, 255};
constexpr Rgba8 kTipColor{255, 0, 200, 255};
constexpr Rgba8 kFailureColor{255, 30, 30, 255};
constexpr Rgba8 kPathColor{20, 20, 20, 255};
constexpr Rgba8 kHighlightColor{255, 255, 255, 255};
constexpr Rgba8 kOriginalColor{190, 175, 150, 255};

// The per-frame time the UI thread may spend stepping the retiler or decoding the stream.
constexpr double kFrameBudgetSeconds = 0.012;

glm::dvec3 position_or_zero(const std::vector<glm::dvec3>& positions, uint32_t v) {
  return v < positions.size() ? positions[v] : glm::dvec3(0.0);
}

}  // namespace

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

void ViewerApp::fly_to_failure(const RetileFailure& failure) {
  const float distance = std::max(camera_.scene_radius() * 0.6f, camera_.distance() * 0.35f);
  camera_.fly_to(glm::vec3(failure.point), distance, 0.8f);
}

// ---- Buffers -------------------------------------------------------------------------------

void ViewerApp::upload_original() {
  const std::vector<glm::vec3> normals =
      vertex_normals(model_->mesh.positions, model_->mesh.triangles);
  SoupColors colors;
  colors.uniform = kOriginalColor;
  const IndexedDrawData data =
      build_indexed(model_->mesh.positions, model_->mesh.triangles, normals, colors);
  original_buf_.upload_indexed(data.vertices, data.indices);
}

void ViewerApp::upload_error() {
  if (!model_) return;
  const bool retiled = retiled_ && retiled_->measured;
  const bool on_input = retiled && error_on_input_;
  const ShownCoding coding = shown();
  const IndexedMesh& mesh = on_input ? model_->mesh : retiled ? *coding.mesh : model_->decoded;
  const std::vector<double>& distances = on_input  ? *coding.input_distances
                                         : retiled ? *coding.vertex_distances
                                                   : model_->decoded_distances;
  if (!retiled) {
    error_source_ = "lossless-decoded M (12-bit) to M";
  } else {
    error_source_ = on_input ? "M to retiled M'" : "retiled M' to M";
    if (coding.sharpened) {
      error_source_ += ", sharpened";
    } else if (retiled_->stats.sharpen != 0) {
      error_source_ += ", unsharpened (flagged)";
    }
  }
  error_max_ = 0.0;
  if (retiled) {
    error_max_ = coding_error_max(*retiled_, on_input);
  } else {
    for (double d : distances) {
      if (std::isfinite(d)) error_max_ = std::max(error_max_, d);
    }
  }
  const std::vector<Rgba8> vertex_colors = error_vertex_colors(distances, error_max_);
  const std::vector<glm::vec3> normals = vertex_normals(mesh.positions, mesh.triangles);
  SoupColors colors;
  colors.per_vertex = &vertex_colors;
  const IndexedDrawData data = build_indexed(mesh.positions, mesh.triangles, normals, colors);
  error_buf_.upload_indexed(data.vertices, data.indices);
}

void ViewerApp::upload_lengths() {
  // M' as coded, each face by its vertices' mean L_g / L (flat: one colour per face); before a
  // coding, or after a failed one, nothing.
  lengths_buf_.clear();
  length_min_ = length_max_ = length_span_ = 1.0;
  if (!retiled_ || !retiled_->encoded) return;
  const std::vector<double>& ratios = retiled_->face_length_ratios;
  if (!ratios.empty()) {
    const auto [lo, hi] = std::minmax_element(ratios.begin(), ratios.end());
    length_min_ = *lo;
    length_max_ = *hi;
  }
  length_span_ = length_ratio_span(ratios);
  const std::vector<Rgba8> face_colors = length_ratio_colors(ratios, length_span_);
  SoupColors colors;
  colors.per_face = &face_colors;
  const IndexedMesh& mesh = retiled_->mesh;
  lengths_buf_.upload(
      build_soup(mesh.positions, mesh.triangles, 0, mesh.num_triangles(), nullptr, colors));
}

void ViewerApp::upload_retile_display() {
  // Partition of M, one colour per triangloid, the marked or offending one highlighted.
  std::vector<Rgba8> part_colors = triangloid_face_colors(display_.partition_ids);
  if (display_.highlight_triangloid >= 0) {
    for (size_t f = 0; f < part_colors.size(); ++f) {
      if (display_.partition_ids[f] == display_.highlight_triangloid) {
        part_colors[f] = display_.highlight_is_failure ? kFailureColor : kHighlightColor;
      }
    }
  }
  SoupColors colors;
  colors.per_face = &part_colors;
  const IndexedMesh& part = display_.partition;
  const std::vector<glm::vec3> part_normals = vertex_normals(part.positions, part.triangles);
  partition_buf_.upload(
      build_soup(part.positions, part.triangles, 0, part.num_triangles(), &part_normals, colors));
  std::vector<LineVertex> lines;
  for (const auto& path : display_.paths) append_polyline(path, false, kPathColor, &lines);
  paths_buf_.upload(lines);

  // M' coloured by label (sharpened: the decoder's labels, split parts apart); flat normals
  // (nullptr): its triangles are large.
  const bool sharpened = !display_.sharpened_labels.empty();
  const IndexedMesh& shown_mesh = sharpened ? display_.sharpened_mesh : display_.mesh;
  const std::vector<Rgba8> label_colors =
      sharpened ? face_label_colors(display_.sharpened_labels) : clers_face_colors(display_.labels);
  SoupColors clers;
  clers.per_face = &label_colors;
  clers_buf_.upload(build_soup(shown_mesh.positions, shown_mesh.triangles, 0,
                               shown_mesh.num_triangles(), nullptr, clers));
}

void ViewerApp::upload_step_overlay() {
  std::vector<LineVertex> lines;
  if (stepper_ && stepper_->last_step()) {
    const RetileStep& s = *stepper_->last_step();
    const std::vector<glm::dvec3>& pos = display_.mesh.positions;
    const glm::dvec3 a = position_or_zero(pos, s.gate_a), b = position_or_zero(pos, s.gate_b);
    const double mark = std::max(s.circle_radius * 0.12, 1e-9);
    // The gate, the sampling circle in the gate's bisecting plane, where it meets M.
    append_polyline({a, b}, false, kGateColor, &lines);
    append_circle(s.circle_center, s.circle_axis, s.circle_radius, 48, kCircleColor, &lines);
    for (const glm::dvec3& c : s.candidates) append_cross(c, mark, kCandidateColor, &lines);
    if (s.has_sample) {
      // The chosen sample and the snap radius around it (drawn in the circle's plane).
      append_cross(s.sample, mark * 1.6, kSampleColor, &lines);
      append_circle(s.sample, s.circle_axis, s.snap_radius, 32, kSnapColor, &lines);
    }
    // The tip: the new triangle's third vertex, joined to both gate ends.
    const glm::dvec3 tip = position_or_zero(pos, s.tip);
    append_polyline({a, tip, b}, false, kTipColor, &lines);
  }
  step_lines_buf_.upload(lines);
}

void ViewerApp::upload_failure_overlay(const RetileFailure& failure,
                                       const std::vector<glm::dvec3>& pos) {
  std::vector<LineVertex> lines;
  const double mark = camera_.scene_radius() * 0.04;
  append_cross(failure.point, mark, kFailureColor, &lines);
  if (failure.gate_a < pos.size() && failure.gate_b < pos.size()) {
    append_polyline({pos[failure.gate_a], pos[failure.gate_b]}, false, kFailureColor, &lines);
  }
  failure_lines_buf_.upload(lines);
}

void ViewerApp::reset_stream() {
  if (!model_) return;
  stream_.set_decode_options(sharpen_decode_options(sharpen_));
  if (retiled_ && retiled_->encoded) {
    stream_.reset(retiled_->swg);
    stream_label_ = "SwingWrapper .swg of M' (target " +
                    std::to_string(retiled_->settings.target_bytes) + " B)";
  } else {
    stream_.reset(model_->swg);
    stream_label_ = "lossless .swg of M (no retiling yet)";
  }
  stream_.set_bandwidth(stream_bandwidth_);
  stream_buf_.clear();
  stream_drawn_ = 0;
  stream_final_ = false;
}

void ViewerApp::advance_stream(float dt_seconds) {
  stream_.advance(dt_seconds);
  const StreamDecoder& decoder = stream_.decoder();
  const size_t have = decoder.triangles().size();
  if (have < stream_drawn_ || (stream_final_ && !decoder.done())) {  // rewound
    stream_buf_.clear();
    stream_drawn_ = 0;
    stream_final_ = false;
  }
  // Once done, the decoder's last steps may have moved vertices (the lift) and rewritten faces
  // in place (the sharpening): the finished mesh is drawn anew, once.
  if (decoder.done() && !stream_final_) {
    stream_buf_.clear();
    stream_drawn_ = 0;
    stream_final_ = true;
  }
  if (have == stream_drawn_ || !model_) return;
  // Colour by arrival order, so that the traversal's growth shows; the parts the sharpener
  // appended come last, in the split colour.
  const size_t expected = std::max<size_t>(decoder.expected_triangles(), 1);
  const std::vector<uint8_t>& labels = decoder.labels();
  std::vector<Rgba8> face_colors(have);
  for (size_t f = stream_drawn_; f < have; ++f) {
    face_colors[f] = f < labels.size() && labels[f] == kSplitFaceLabel
                         ? split_face_color()
                         : error_color(static_cast<double>(f) / static_cast<double>(expected));
  }
  SoupColors colors;
  colors.per_face = &face_colors;
  stream_buf_.append(
      build_soup(decoder.positions(), decoder.triangles(), stream_drawn_, have, nullptr, colors));
  stream_drawn_ = have;
}

// ---- Frame ---------------------------------------------------------------------------------

void ViewerApp::begin_frame(float dt_seconds, int fb_width, int fb_height) {
  poll_jobs();
  camera_.update(dt_seconds);
  if (stepper_) {
    if (stepper_->update(dt_seconds, kFrameBudgetSeconds) > 0 || !stepper_->status()) {
      refresh_step_display();
    }
  }
  advance_stream(dt_seconds);
  handle_input(fb_width, fb_height);
}

void ViewerApp::handle_input(int fb_width, int fb_height) {
  ImGuiIO& io = ImGui::GetIO();
  viewport_width_ = std::max(static_cast<float>(fb_width) - kPanelWidth, 1.0f);
  viewport_height_ = static_cast<float>(std::max(fb_height, 1));
  const int views = static_cast<int>(shown_views().size());
  const float view_width = viewport_width_ / static_cast<float>(views);
  if (!io.WantCaptureMouse && io.MousePos.x >= kPanelWidth) {
    const ImVec2 d = io.MouseDelta;
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f)) {
      camera_.orbit(d.x, d.y, view_width);
    } else if (ImGui::IsMouseDragging(ImGuiMouseButton_Right, 0.0f) ||
               ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 0.0f)) {
      camera_.pan(d.x, d.y, viewport_height_);
    }
    if (io.MouseWheel != 0.0f) camera_.zoom(io.MouseWheel);
  }
  // Dear ImGui 1.86 with the GLFW backend indexes io.KeysDown by GLFW key codes.
  if (!io.WantCaptureKeyboard) {
    if (ImGui::IsKeyPressed(GLFW_KEY_R, false) && model_) {
      camera_.reset(glm::vec3(model_->bounds.center()),
                    static_cast<float>(model_->bounds.diagonal() * 0.5));
    }
    if (ImGui::IsKeyPressed(GLFW_KEY_F12, false) && pending_screenshot_.empty()) {
      const std::string stem =
          model_ ? std::filesystem::path(model_->path).stem().string() : "empty";
      pending_screenshot_ = "swingwrapper-" + stem + "-" + view_name(view_) + "-" +
                            std::to_string(++screenshot_counter_) + ".png";
    }
  }
}

std::vector<ViewKind> ViewerApp::shown_views() const {
  if (side_by_side_ && second_view_ != view_) return {view_, second_view_};
  return {view_};
}

void ViewerApp::render(int fb_width, int fb_height) {
  glViewport(0, 0, fb_width, fb_height);
  glClearColor(0.1f, 0.1f, 0.11f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const std::vector<ViewKind> views = shown_views();
  const int x0 = static_cast<int>(kPanelWidth);
  const int width = std::max(fb_width - x0, 1) / static_cast<int>(views.size());
  for (size_t i = 0; i < views.size(); ++i) {
    render_view(views[i], {x0 + static_cast<int>(i) * width, 0, width, std::max(fb_height, 1)});
  }
}

void ViewerApp::render_view(ViewKind view, const ViewportRect& rect) {
  renderer_.begin_viewport(rect);
  if (!model_) return;
  const glm::mat4 v = camera_.view();
  const glm::mat4 p =
      camera_.projection(static_cast<float>(rect.width) / static_cast<float>(rect.height));
  switch (view) {
    case ViewKind::kOriginal:
      renderer_.draw_mesh(original_buf_, v, p, style_);
      break;
    case ViewKind::kPartition:
      renderer_.draw_mesh(partition_buf_, v, p, {style_.flat, false, style_.ambient});
      if (show_paths_) renderer_.draw_lines(paths_buf_, v, p, 2e-4f, false);
      break;
    case ViewKind::kClers:
      renderer_.draw_mesh(clers_buf_, v, p, {true, style_.wireframe, style_.ambient});
      break;
    case ViewKind::kError:
      renderer_.draw_mesh(error_buf_, v, p, style_);
      break;
    case ViewKind::kStream:
      renderer_.draw_mesh(stream_buf_, v, p, {true, style_.wireframe, style_.ambient});
      break;
    case ViewKind::kLengths:
      renderer_.draw_mesh(lengths_buf_, v, p, {true, style_.wireframe, style_.ambient});
      break;
  }
  if (view == ViewKind::kPartition || view == ViewKind::kClers) {
    if (stepper_ && show_step_overlay_) renderer_.draw_lines(step_lines_buf_, v, p, 0.0f, true);
    if (shown_failure_) renderer_.draw_lines(failure_lines_buf_, v, p, 0.0f, true);
  }
}

void ViewerApp::on_drop(const std::vector<std::string>& paths) {
  if (paths.empty()) return;
  if (paths.size() > 1) add_message(false, "several files dropped; opening the first");
  open_model(paths.front());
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
