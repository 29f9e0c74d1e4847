// The viewer's ImGui panels: file, views, retile settings, step-through, stream demo, stats,
// messages and the file browser (see viewer_app.h; the views' legends are in
// viewer_legends.cpp).
#include <imgui.h>

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "palette.h"
#include "sww.h"
#include "viewer_app.h"

namespace sww::viewer {
namespace {

// A progress bar with its stage and a cancel button, for one job.
template <typename T>
void job_row(const char* id, BackgroundJob<T>& job) {
  if (!job.active()) return;
  ImGui::PushID(id);
  const std::string stage = job.cancelling() ? "cancelling..." : job.stage();
  ImGui::ProgressBar(job.fraction(), ImVec2(-70.0f, 0.0f), stage.c_str());
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) job.cancel();
  ImGui::PopID();
}

void stat_row(const char* name, const char* format, double original, double retiled,
              bool have_retiled) {
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  ImGui::TextUnformatted(name);
  ImGui::TableNextColumn();
  if (std::isfinite(original)) ImGui::Text(format, original);
  ImGui::TableNextColumn();
  if (have_retiled && std::isfinite(retiled)) ImGui::Text(format, retiled);
}

constexpr double kNone = NAN;

// The rate-distortion plot's colours: retiled blue, simplified orange, the reference grey.
Rgba8 rd_series_color(RdSeries series) {
  switch (series) {
    case RdSeries::kRetiled:
      return {110, 170, 255, 255};
    case RdSeries::kSimplified:
      return {255, 160, 60, 255};
    case RdSeries::kReference:
      return {170, 170, 170, 255};
  }
  return {255, 255, 255, 255};
}

// What the codec chose for a coding: the sharpen and denoise flags with the encoder's L2
// estimates, L and k, and the range of L_g.
void coding_choices(const RetiledModel& retiled, double diagonal, double length_min,
                    double length_max) {
  const SwingWrapperEncodeStats& s = retiled.stats;
  const double diag = std::max(diagonal, 1e-300);
  // The encoder's own L2 estimates before and after a last step, when it decided it.
  const auto show_estimate = [diag](const LastStepFit& fit) {
    if (!(fit.rms_before > 0)) return;
    ImGui::TextDisabled("encoder's L2 estimate: %.4f %% -> %.4f %% diag",
                        100.0 * fit.rms_before / diag, 100.0 * fit.rms_after / diag);
  };
  if (s.sharpen != 0) {
    const double degrees =
        std::acos(sharpen_cos_threshold(sharpen_threshold_code(s.sharpen))) * 57.29577951308232;
    ImGui::Text("sharpen flagged by the encoder, at %.1f deg", degrees);
    ImGui::TextDisabled("passes: %s", sharpen_plan_name(sharpen_plan(s.sharpen)));
  } else {
    ImGui::TextDisabled("sharpen flag not set by the encoder");
  }
  show_estimate(retiled.sharpen_fit);
  // The denoiser follows the file whatever the toggle: both meshes shown have it.
  if (s.denoise != 0) {
    const DenoiseParams p = denoise_params(s.denoise);
    ImGui::Text("denoised (sigma %.1f, %d + %d passes)", p.sigma, p.normal_iterations,
                p.vertex_iterations);
  } else {
    ImGui::TextDisabled("denoise flag not set by the encoder");
  }
  show_estimate(retiled.denoise_fit);
  ImGui::Text("L = %.5g  (%.3g %% of the diagonal), k = %d", s.edge_length,
              100.0 * s.edge_length / diag, s.angle_bits);
  if (retiled.sizing.enabled()) {
    ImGui::Text("L_g from %.2f L to %.2f L (%s)", length_min, length_max,
                retiled.sizing.signal_name());
  }
  if (retiled.settings.length_mode()) {
    ImGui::TextDisabled("L as decoded; %.5g asked (length mode)", retiled.requested_length);
  } else {
    ImGui::TextDisabled("L as decoded; chosen by the codec in %zu trials", retiled.trials.size());
  }
}

}  // namespace

void ViewerApp::build_ui() {
  ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(kPanelWidth, io.DisplaySize.y));
  ImGui::Begin("SwingWrapper", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  panel_file();
  panel_view();
  panel_retile();
  panel_step();
  panel_stream();
  panel_stats();
  panel_messages();
  ImGui::End();
  if (browser_open_) window_file_browser();
  if (show_rd_plot_) window_rate_distortion();
  const std::vector<ViewKind> views = shown_views();
  const float width = viewport_width_ / static_cast<float>(views.size());
  for (size_t i = 0; i < views.size(); ++i) {
    draw_view_overlay(views[i], kPanelWidth + width * static_cast<float>(i), 0.0f, width,
                      viewport_height_);
  }
}

void ViewerApp::panel_file() {
  if (!ImGui::CollapsingHeader("Model", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::TextWrapped("%s", model_ ? model_->path.c_str() : "(no model)");
  if (ImGui::Button("Open...")) {
    browser_open_ = true;
    browser_entries_.clear();
  }
  ImGui::SameLine();
  ImGui::TextDisabled("or drop a file on the window");
  job_row("load", load_job_);
  ImGui::InputText("save to", save_dir_.data(), save_dir_.size());
  if (ImGui::Button("Save .swg")) save_outputs(0);
  ImGui::SameLine();
  if (ImGui::Button("Save decoded")) save_outputs(1);
  ImGui::SameLine();
  if (ImGui::Button("Save M'")) save_outputs(2);
  ImGui::SameLine();
  if (ImGui::Button("Save M' .swg")) save_outputs(3);
}

void ViewerApp::save_outputs(int what) {
  if (!model_) return;
  const std::filesystem::path dir(save_dir_.data());
  const std::string stem = std::filesystem::path(model_->path).stem().string();
  Status status;
  std::string path;
  if (what == 0) {
    path = (dir / (stem + ".swg")).string();
    status = write_file_atomic(path, *model_->swg);
  } else if (what == 1) {
    path = (dir / (stem + "-decoded.ply")).string();
    status = save_mesh(path, model_->decoded);
  } else if (what == 3) {
    if (!retiled_ || !retiled_->encoded) {
      add_message(true, "save: no SwingWrapper file yet");
      return;
    }
    path = (dir / (stem + "-swingwrapper.swg")).string();
    status = write_file_atomic(path, *retiled_->swg);
  } else {
    if (!retiled_ || retiled_->mesh.triangles.empty()) {
      add_message(true, "save: no retiled mesh yet");
      return;
    }
    path = (dir / (stem + "-retiled.ply")).string();
    SaveOptions save_options;
    save_options.face_colors.reserve(retiled_->labels.size());
    for (Clers label : retiled_->labels) {
      const Rgba8 c = clers_color(label);
      save_options.face_colors.push_back({c.r, c.g, c.b});
    }
    status = save_mesh(path, retiled_->mesh, save_options);
  }
  if (status) {
    add_message(false, "saved " + path);
  } else {
    add_message(true, "save: " + status.message());
  }
}

void ViewerApp::panel_view() {
  if (!ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) return;
  int view = static_cast<int>(view_);
  for (int i = 0; i < kNumViewKinds; ++i) {
    if (i % 3 != 0) ImGui::SameLine();
    ImGui::RadioButton(view_name(static_cast<ViewKind>(i)), &view, i);
  }
  view_ = static_cast<ViewKind>(view);
  ImGui::Checkbox("side by side with", &side_by_side_);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(110.0f);
  int second = static_cast<int>(second_view_);
  const char* names[kNumViewKinds];
  for (int i = 0; i < kNumViewKinds; ++i) names[i] = view_name(static_cast<ViewKind>(i));
  ImGui::Combo("##second", &second, names, kNumViewKinds);
  second_view_ = static_cast<ViewKind>(second);
  ImGui::Checkbox("flat shading", &style_.flat);
  ImGui::SameLine();
  ImGui::Checkbox("wireframe", &style_.wireframe);
  ImGui::SameLine();
  ImGui::Checkbox("paths", &show_paths_);
  ImGui::Checkbox("rate-distortion plot", &show_rd_plot_);
  if (ImGui::Checkbox("error on M (its distance to M')", &error_on_input_)) upload_error();
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip(
        "the error view colours M by how far each of its vertices lies from M': where M' "
        "cuts corners off M, e.g. a rounded crease; off: M' by its vertices' distance to M");
  }
  if (ImGui::Button("Reset view (R)") && model_) {
    camera_.reset(glm::vec3(model_->bounds.center()),
                  static_cast<float>(model_->bounds.diagonal() * 0.5));
  }
  ImGui::SameLine();
  ImGui::TextDisabled("F12: screenshot");
}

void ViewerApp::panel_retile() {
  if (!ImGui::CollapsingHeader("Retile", ImGuiTreeNodeFlags_DefaultOpen)) return;
  // panel_mode, panel_retile_settings: a choice made, a slider released or a box ticked
  // re-codes.
  bool changed = panel_mode();
  changed |= panel_retile_settings();
  // The sharpen toggle: a view setting, it changes how the file is decoded, not the file.
  if (ImGui::Checkbox("sharpen (as the encoder decided)", &sharpen_)) on_sharpen_toggled();
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip(
        "the decoder's last step when the file is flagged: chamfer faces split along sharp "
        "features, vertices moved onto plane intersections; the clers, error and stream views "
        "show it; off: M' unsharpened (a view setting, the file stays the same)");
  }
  // coding_choices: what the codec chose for the current coding.
  if (model_ && retiled_ && retiled_->encoded) {
    coding_choices(*retiled_, model_->bounds.diagonal(), length_min_, length_max_);
  } else if (model_ && !length_mode_) {
    ImGui::TextDisabled("L and k: chosen by the codec for the target size");
  }
  // panel_prediction (viewer_thickness.cpp), panel_failure, panel_trials: the failure
  // debugger (viewer_trials.cpp).
  panel_prediction();
  panel_failure();
  panel_parts();
  panel_trials();
  // Retile on a change or on request; the job's progress with its cancel button.
  if (changed) start_retile();
  if (!retile_job_.active() && ImGui::Button("Retile now")) start_retile();
  job_row("retile", retile_job_);
}

bool ViewerApp::panel_mode() {
  static const char* const kModes[] = {"auto (per part, the better)", "retile", "simplify"};
  const bool changed = ImGui::Combo("mode", &mode_, kModes, IM_ARRAYSIZE(kModes));
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip(
        "the delivered file's representation: auto encodes each part both ways at its share of "
        "the bytes and keeps the lower L2; retile: SwingWrapper alone; simplify: quadric "
        "simplification, coded losslessly");
  }
  return changed;
}

void ViewerApp::panel_parts() {
  if (!retiled_ || retiled_->parts.empty()) return;
  const RetiledModel& r = *retiled_;
  const size_t bytes = r.delivered ? r.delivered->size() : 0;
  ImGui::Text("coded: %zu B in %zu part%s", bytes, r.parts.size(), r.parts.size() > 1 ? "s" : "");
  const ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_SizingStretchProp;
  if (!ImGui::BeginTable("parts", 4, flags)) return;
  ImGui::TableSetupColumn("part, budget");
  ImGui::TableSetupColumn("mode");
  ImGui::TableSetupColumn("retiled L2 %");
  ImGui::TableSetupColumn("simplified L2 %");
  ImGui::TableHeadersRow();
  // A candidate's cell: its L2 (the chosen one in green), its file in the tooltip, or "-" with
  // the reason.
  auto candidate = [](const ModeCandidate& c, bool chosen) {
    ImGui::TableNextColumn();
    if (c.ok && c.l2_pct > 0) {
      const ImVec4 color = chosen ? ImVec4(0.5f, 1.0f, 0.5f, 1.0f) : ImVec4(1, 1, 1, 1);
      ImGui::TextColored(color, "%.4f", c.l2_pct);
    } else {
      ImGui::TextDisabled("%s", c.ok ? "(not measured)" : "-");
    }
    if (ImGui::IsItemHovered()) {
      ImGui::SetTooltip("%zu B, %zu triangles, %.1f s%s%s", c.bytes, c.triangles, c.seconds,
                        c.failure.empty() ? "" : "\n", c.failure.c_str());
    }
  };
  for (size_t i = 0; i < r.parts.size(); ++i) {
    const PartReport& p = r.parts[i];
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::Text("%zu: %zu B", i + 1, p.budget_bytes);
    if (ImGui::IsItemHovered()) {
      ImGui::SetTooltip("%zu components, %zu triangles", p.components, p.input_triangles);
    }
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(p.chosen == EncodeMode::kRetile ? "retiled" : "simplified");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", p.reason.c_str());
    candidate(p.retile, p.chosen == EncodeMode::kRetile);
    candidate(p.simplify, p.chosen == EncodeMode::kSimplify);
  }
  ImGui::EndTable();
  if (r.parts.size() == 1) ImGui::TextWrapped("%s", r.parts.front().reason.c_str());
  if (r.mixed) {
    ImGui::Text("the parts file: L2 %.4f %% diag", r.mixed->distance.symmetric.rms_pct);
  }
  if (!r.retile_skipped.empty() && r.parts.size() > 1) {
    ImGui::TextWrapped("retiling views: %s", r.retile_skipped.c_str());
  }
}

bool ViewerApp::panel_retile_settings() {
  bool changed = false;
  ImGui::BeginDisabled(length_mode_);
  ImGui::SliderInt("target bytes", &target_bytes_, 200, 200000, "%d",
                   ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
  changed |= ImGui::IsItemDeactivatedAfterEdit();
  ImGui::EndDisabled();
  changed |= panel_length();
  ImGui::SliderFloat("snap (x L)", &snap_threshold_, 0.0f, 1.0f, "%.2f",
                     ImGuiSliderFlags_AlwaysClamp);
  changed |= ImGui::IsItemDeactivatedAfterEdit();
  changed |= ImGui::Checkbox("close corners for valence 6", &close_corners_);
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip(
        "before the paper's snap, close a border vertex's corner when that gives it "
        "6 triangles; off: the paper's rule alone");
  }
  ImGui::BeginDisabled(auto_angle_bits_);
  ImGui::SliderInt("angle bits", &angle_bits_, kMinAngleBits, kMaxAngleBits, "%d",
                   ImGuiSliderFlags_AlwaysClamp);
  changed |= ImGui::IsItemDeactivatedAfterEdit();
  ImGui::EndDisabled();
  changed |= ImGui::Checkbox("auto angle bits (k matched to L)", &auto_angle_bits_);
  changed |= panel_retile_adaptivity();
  changed |= ImGui::Checkbox("lift (fit its strength)", &auto_lift_);
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip(
        "the decoder moves the vertices off M along their normals by a strength "
        "the encoder fits; off: M' as retiled");
  }
  return changed;
}

bool ViewerApp::panel_retile_adaptivity() {
  bool changed = false;
  ImGui::SliderFloat("adaptivity", &adapt_strength_, 0.0f, 1.0f, "%.2f",
                     ImGuiSliderFlags_AlwaysClamp);
  changed |= ImGui::IsItemDeactivatedAfterEdit();
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip(
        "strength of the adaptive edge length L_g: shorter edges where M is more "
        "curved; 0: uniform L (the paper's)");
  }
  ImGui::BeginDisabled(adapt_strength_ <= 0.0f);
  static const char* const kSignals[] = {"derived (no side info)", "codes (one per C vertex)",
                                         "steps (derived, whole steps)"};
  static const SizingSignal kSignalValues[] = {SizingSignal::kDerived, SizingSignal::kCodes,
                                               SizingSignal::kDerivedSteps};
  int signal = adapt_signal_ == static_cast<int>(SizingSignal::kDerivedSteps) ? 2 : adapt_signal_;
  if (ImGui::Combo("L_g signal", &signal, kSignals, IM_ARRAYSIZE(kSignals))) {
    adapt_signal_ = static_cast<int>(kSignalValues[signal]);
    changed = true;
  }
  changed |= ImGui::Checkbox("angle step matched to L_g", &adapt_matched_angles_);
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("one angle bit more where L_g >= 1.19 L, one fewer where L_g <= 0.84 L");
  }
  ImGui::EndDisabled();
  return changed;
}

void ViewerApp::panel_step() {
  if (open_step_panel_) ImGui::SetNextItemOpen(true);
  open_step_panel_ = false;
  if (!ImGui::CollapsingHeader("Step-through")) return;
  if (!stepper_) {
    if (!step_create_job_.active() && ImGui::Button("Start step-through")) start_step_through();
    job_row("stepcreate", step_create_job_);
    return;
  }
  ImGui::Text("step %zu%s", stepper_->steps_taken(),
              stepper_->finished() ? " (finished)" : (stepper_->busy() ? " (working...)" : ""));
  if (ImGui::Button("Step")) stepper_->step_one();
  ImGui::SameLine();
  if (ImGui::Button("Step N")) stepper_->step_n(static_cast<size_t>(std::max(step_count_, 1)));
  ImGui::SameLine();
  ImGui::SetNextItemWidth(70.0f);
  ImGui::InputInt("##n", &step_count_, 0);
  ImGui::SameLine();
  if (ImGui::Button("Back")) stepper_->step_back();
  if (ImGui::Button("Run to end / failure")) stepper_->run_to_end();
  ImGui::SameLine();
  if (stepper_->playing()) {
    if (ImGui::Button("Pause")) stepper_->pause();
  } else if (ImGui::Button("Play")) {
    stepper_->play(step_speed_);
  }
  if (ImGui::SliderFloat("steps/s", &step_speed_, 1.0f, 2000.0f, "%.0f",
                         ImGuiSliderFlags_Logarithmic)) {
    stepper_->set_speed(step_speed_);
  }
  ImGui::Checkbox("show gate, circle, candidates", &show_step_overlay_);
  if (ImGui::Button("End step-through")) {
    stop_step_through();
    if (retiled_) on_retiled(std::move(*retiled_));
    return;
  }
  if (const auto& s = stepper_->last_step()) {
    ImGui::Text("last: %c  face %u  gate %u-%u  tip %u", clers_char(s->label), s->face, s->gate_a,
                s->gate_b, s->tip);
    ImGui::Text("circle r %.4g, %zu candidates, snap r %.4g%s", s->circle_radius,
                s->candidates.size(), s->snap_radius,
                s->closed_corner     ? ", corner closed"
                : s->snapped_to >= 0 ? ", snapped"
                : s->has_sample      ? ", new vertex"
                                     : "");
  }
  if (!stepper_->status()) {
    ImGui::TextColored(ImVec4(1, 0.3f, 0.3f, 1), "failed:");
    ImGui::TextWrapped("%s", shown_failure_ ? shown_failure_->message().c_str()
                                            : stepper_->status().message().c_str());
    if (shown_failure_ && ImGui::Button("Fly to failure")) fly_to_failure(*shown_failure_);
  }
}

void ViewerApp::panel_stream() {
  if (!ImGui::CollapsingHeader("Streaming demo")) return;
  ImGui::TextWrapped("playing: %s", stream_label_.c_str());
  if (ImGui::SliderFloat("bytes/s", &stream_bandwidth_, 100.0f, 2e6f, "%.0f",
                         ImGuiSliderFlags_Logarithmic)) {
    stream_.set_bandwidth(stream_bandwidth_);
  }
  if (stream_.playing()) {
    if (ImGui::Button("Pause##stream")) stream_.pause();
  } else if (ImGui::Button("Play##stream")) {
    if (stream_.finished()) stream_.rewind();
    view_ = ViewKind::kStream;
    stream_.play();
  }
  ImGui::SameLine();
  if (ImGui::Button("Rewind")) stream_.rewind();
  const double total = static_cast<double>(std::max<size_t>(stream_.total_bytes(), 1));
  char overlay[96];
  std::snprintf(overlay, sizeof overlay, "%zu / %zu bytes", stream_.bytes_received(),
                stream_.total_bytes());
  ImGui::ProgressBar(static_cast<float>(stream_.bytes_received() / total), ImVec2(-1, 0), overlay);
  ImGui::Text("t = %.2f s of %.2f s, %zu triangles", stream_.elapsed_seconds(),
              stream_.duration_seconds(), stream_.decoder().triangles().size());
  if (!stream_.status()) {
    ImGui::TextColored(ImVec4(1, 0.3f, 0.3f, 1), "%s", stream_.status().message().c_str());
  }
}

void ViewerApp::panel_stats() {
  if (!ImGui::CollapsingHeader("Stats", ImGuiTreeNodeFlags_DefaultOpen) || !model_) return;
  const bool have = retiled_.has_value();
  const RetiledModel* r = have ? &*retiled_ : nullptr;
  if (ImGui::BeginTable("stats", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
    ImGui::TableSetupColumn("");
    ImGui::TableSetupColumn("original");
    ImGui::TableSetupColumn("retiled");
    ImGui::TableHeadersRow();
    const LosslessEncodeStats& l = model_->lossless;
    stat_row("vertices", "%.0f", static_cast<double>(model_->mesh.num_vertices()),
             have ? static_cast<double>(r->mesh.num_vertices()) : kNone, have);
    stat_row("triangles", "%.0f", static_cast<double>(model_->mesh.num_triangles()),
             have ? static_cast<double>(r->mesh.num_triangles()) : kNone, have);
    const bool coded = have && r->encoded;
    const SwingWrapperEncodeStats* sw = coded ? &r->stats : nullptr;
    stat_row("file B", "%.0f", static_cast<double>(l.total_bytes),
             coded ? static_cast<double>(sw->total_bytes) : kNone, coded);
    stat_row("connectivity B", "%.0f", static_cast<double>(l.connectivity_bytes),
             coded ? static_cast<double>(sw->connectivity_bytes) : kNone, coded);
    stat_row("geometry B", "%.0f", static_cast<double>(l.geometry_bytes),
             coded ? static_cast<double>(sw->geometry_bytes) : kNone, coded);
    const double tri = static_cast<double>(std::max<size_t>(l.triangles, 1));
    const double rtri =
        have ? static_cast<double>(std::max<size_t>(r->mesh.num_triangles(), 1)) : 1;
    stat_row("bits / triangle", "%.2f", 8.0 * static_cast<double>(l.total_bytes) / tri,
             coded ? 8.0 * static_cast<double>(sw->total_bytes) / rtri : kNone, coded);
    // The body's split per triangle: the lossless file's geometry is positions, M''s angles.
    stat_row("  connectivity", "%.2f", 8.0 * static_cast<double>(l.connectivity_bytes) / tri,
             coded ? 8.0 * static_cast<double>(sw->connectivity_bytes) / rtri : kNone, coded);
    stat_row("  geometry / angles", "%.2f", 8.0 * static_cast<double>(l.geometry_bytes) / tri,
             coded ? 8.0 * static_cast<double>(sw->geometry_bytes) / rtri : kNone, coded);
    stat_row("  sizing codes", "%.2f", kNone,
             coded ? 8.0 * static_cast<double>(sw->sizing_bytes) / rtri : kNone, coded);
    stat_row("lift strength", "%.3f", kNone, coded ? lift_strength(sw->lift) : kNone, coded);
    stat_row("L2 % diag", "%.4f", model_->decoded_distance.symmetric.rms_pct,
             have && r->measured ? r->distance.symmetric.rms_pct : kNone, have);
    stat_row("Hausdorff % diag", "%.4f", model_->decoded_distance.symmetric.max_pct,
             have && r->measured ? r->distance.symmetric.max_pct : kNone, have);
    // The sharpened M' of a flagged file next to M' unsharpened (the rows above), whichever
    // the toggle shows.
    const SharpenedView* sharp = have && r->sharpened ? &*r->sharpened : nullptr;
    stat_row("  sharpened L2", "%.4f", kNone, sharp ? sharp->distance.symmetric.rms_pct : kNone,
             sharp != nullptr);
    stat_row("  sharpened Hausdorff", "%.4f", kNone,
             sharp ? sharp->distance.symmetric.max_pct : kNone, sharp != nullptr);
    stat_row("  sharpened triangles", "%.0f", kNone,
             sharp ? static_cast<double>(sharp->mesh.num_triangles()) : kNone, sharp != nullptr);
    stat_row("encode ms", "%.1f", model_->encode_ms, have ? r->encode_ms : kNone, have);
    stat_row("decode ms", "%.1f", model_->decode_ms, coded ? r->decode_ms : kNone, coded);
    stat_row("valence-6 share", "%.3f", kNone, coded ? r->retile_stats.valence6_fraction : kNone,
             coded);
    ImGui::EndTable();
  }
  ImGui::TextDisabled("original: lossless .swg, 12-bit positions");
  if (have && r->encoded) {
    const double off = 100.0 * (static_cast<double>(r->stats.total_bytes) /
                                    static_cast<double>(r->settings.target_bytes) -
                                1.0);
    if (r->settings.length_mode()) {
      ImGui::TextDisabled("SwingWrapper: %zu B at L = %.5g (length mode)", r->stats.total_bytes,
                          r->requested_length);
    } else {
      ImGui::TextDisabled("SwingWrapper: %zu B for %" PRIu64 " B asked (%+.1f %%)",
                          r->stats.total_bytes, r->settings.target_bytes, off);
      ImGui::TextDisabled("encode ms = %zu trials of retiling + coding", r->trials.size());
    }
    if (!r->within_tolerance) {
      ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.6f, 0.3f, 1));
      ImGui::TextWrapped("target missed: %s", r->note.c_str());
      ImGui::PopStyleColor();
    }
  }
}

void ViewerApp::window_rate_distortion() {
  if (!model_ || options_.rd_rates.empty()) return;
  // A window at the bottom right of the views, over them.
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - 10.0f, io.DisplaySize.y - 10.0f),
                          ImGuiCond_FirstUseEver, ImVec2(1, 1));
  ImGui::SetNextWindowSize(ImVec2(430.0f, 0.0f), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.85f);
  if (!ImGui::Begin("Rate-distortion", &show_rd_plot_, ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::End();
    return;
  }
  // The current coding's files, marked: the retiling and the simplification at the target.
  std::vector<RdValue> marks;
  if (retiled_ && retiled_->measured) {
    marks.push_back({true, retiled_->stats.total_bytes, retiled_->distance.symmetric.rms_pct});
  }
  if (retiled_ && retiled_->simplified) {
    marks.push_back({true, retiled_->simplified->swg->size(),
                     retiled_->simplified->distance.symmetric.rms_pct});
  }
  const uint64_t target = retiled_ ? retiled_->settings.target_bytes
                                   : static_cast<uint64_t>(std::max(target_bytes_, 1));
  const RdLayout layout = rd_plot_.layout(static_cast<size_t>(target), marks);
  const size_t total = rd_plot_.samples().size() + rd_pending_.size() + (rd_job_.active() ? 1 : 0);
  ImGui::Text("L2 %% diag vs bytes, log-log (%zu of %zu budgets)", rd_plot_.samples().size(),
              total);
  if (rd_job_.active()) {
    ImGui::SameLine();
    ImGui::TextDisabled("%s", rd_job_.stage().c_str());
  }
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const ImVec2 size(ImGui::GetContentRegionAvail().x, 110.0f);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddRectFilled(p, ImVec2(p.x + size.x, p.y + size.y), IM_COL32(30, 40, 60, 255));
  auto at = [&](const RdPlotPoint& q) {
    return ImVec2(p.x + 8.0f + q.x * (size.x - 16.0f),
                  p.y + size.y - 8.0f - q.y * (size.y - 16.0f));
  };
  if (layout.target_x >= 0) {
    const float x = at({layout.target_x, 0}).x;
    draw->AddLine(ImVec2(x, p.y + 2), ImVec2(x, p.y + size.y - 2), IM_COL32(255, 255, 255, 110),
                  1.0f);
  }
  for (int i = 0; i < kNumRdSeries; ++i) {
    const std::vector<RdPlotPoint>& curve = layout.curves[static_cast<size_t>(i)];
    const Rgba8 c = rd_series_color(static_cast<RdSeries>(i));
    const ImU32 color = IM_COL32(c.r, c.g, c.b, 255);
    for (size_t j = 0; j < curve.size(); ++j) {
      if (j > 0) draw->AddLine(at(curve[j - 1]), at(curve[j]), color, 1.5f);
      draw->AddCircleFilled(at(curve[j]), 2.5f, color);
    }
  }
  for (const RdPlotPoint& m : layout.marks) {
    draw->AddCircle(at(m), 5.0f, IM_COL32(255, 255, 255, 255), 0, 1.5f);
  }
  ImGui::Dummy(size);
  if (layout.bytes_hi > 0) {
    ImGui::TextDisabled("%.0f - %.0f B, L2 %.3g - %.3g %%", layout.bytes_lo, layout.bytes_hi,
                        layout.l2_lo, layout.l2_hi);
  }
  for (int i = 0; i < kNumRdSeries; ++i) {
    if (i > 0) ImGui::SameLine();
    const Rgba8 c = rd_series_color(static_cast<RdSeries>(i));
    ImGui::TextColored(ImVec4(c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, 1.0f), "%s",
                       rd_series_name(static_cast<RdSeries>(i)));
  }
  ImGui::TextDisabled("white line: the target; rings: the current coding's two files");
  ImGui::End();
}

void ViewerApp::panel_messages() {
  if (!ImGui::CollapsingHeader("Messages", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::BeginChild("messages", ImVec2(0, 0), true);
  for (const Message& m : messages_) {
    if (m.error) {
      ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.4f, 0.35f, 1.0f));
      ImGui::TextWrapped("%s", m.text.c_str());
      ImGui::PopStyleColor();
    } else {
      ImGui::TextWrapped("%s", m.text.c_str());
    }
  }
  if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY()) ImGui::SetScrollHereY(1.0f);
  ImGui::EndChild();
}

void ViewerApp::window_file_browser() {
  if (browser_entries_.empty() && browser_error_.empty()) {
    Result<std::vector<BrowserEntry>> entries = list_directory(browser_dir_, browser_show_all_);
    if (entries) {
      browser_entries_ = std::move(*entries);
    } else {
      browser_error_ = entries.status().message();
    }
  }
  ImGui::SetNextWindowSize(ImVec2(520, 480), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowPos(ImVec2(kPanelWidth + 40, 40), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Open mesh", &browser_open_)) {
    ImGui::End();
    return;
  }
  ImGui::TextWrapped("%s", browser_dir_.c_str());
  if (ImGui::Checkbox("show all files", &browser_show_all_)) browser_entries_.clear();
  if (!browser_error_.empty())
    ImGui::TextColored(ImVec4(1, 0.4f, 0.35f, 1), "%s", browser_error_.c_str());
  ImGui::BeginChild("entries");
  std::string go_to, open;
  for (const BrowserEntry& e : browser_entries_) {
    char label[600];
    if (e.is_directory) {
      std::snprintf(label, sizeof label, "[%s]", e.name.c_str());
    } else {
      std::snprintf(label, sizeof label, "%s  (%ju KB)", e.name.c_str(), e.size_bytes / 1024);
    }
    if (ImGui::Selectable(label)) (e.is_directory ? go_to : open) = e.name;
  }
  ImGui::EndChild();
  ImGui::End();
  namespace fs = std::filesystem;
  if (!go_to.empty()) {
    fs::path next =
        go_to == ".." ? fs::path(browser_dir_).parent_path() : fs::path(browser_dir_) / go_to;
    browser_dir_ = next.empty() ? "/" : next.string();
    browser_entries_.clear();
    browser_error_.clear();
  }
  if (!open.empty()) {
    browser_open_ = false;
    open_model((fs::path(browser_dir_) / open).string());
  }
}

}  // namespace sww::viewer
