// M's thickness in the viewer (see viewer_app.h): the map's job, once per model; the thickness
// view coloured by thickness / L at the current L, recoloured as L moves (never measured
// again); the predicted largest L in the retile panel beside the size search's; and the
// thickness of a failure the step-through or a failed coding's rerun reports.
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>

#include "palette.h"
#include "viewer_app.h"

namespace sww::viewer {
namespace {

// A tooltip of wrapped text over the last item.
void wrapped_tooltip(const char* text) {
  if (!ImGui::IsItemHovered()) return;
  ImGui::BeginTooltip();
  ImGui::PushTextWrapPos(ImGui::GetFontSize() * 32.0f);
  ImGui::TextUnformatted(text);
  ImGui::PopTextWrapPos();
  ImGui::EndTooltip();
}

// What the prediction means, with the numbers of the component that sets it.
std::string prediction_tooltip(const LengthPrediction& p) {
  char numbers[256];
  if (p.genus > 0) {
    std::snprintf(numbers, sizeof numbers,
                  " Here component %u (genus %lld): a tenth of its area is thinner than %.4g, "
                  "so L <= %.4g by thickness; %.4g by size.",
                  p.component + 1, static_cast<long long>(p.genus), p.thickness, p.thickness_limit,
                  p.size_limit);
  } else {
    std::snprintf(numbers, sizeof numbers,
                  " Here component %u is of genus 0: its thin parts do not limit L; %.4g by size.",
                  p.component + 1, p.size_limit);
  }
  return std::string(
             "The largest L the retiler should work at, predicted from M's thickness map and "
             "its size without retiling (predict_largest_length): per component, at most the "
             "edge of 10 equilateral triangles of its area and, on a component with handles, "
             "pi/3 times the thickness below which a tenth of its area lies (three edges "
             "around a bar). Within about 25 % of the largest L a search finds on most parts; "
             "it does not see sharp creases, thin parts without handles or open tubes.") +
         numbers;
}

}  // namespace

void ViewerApp::poll_thickness_job() {
  if (thickness_job_.done()) {
    Result<ThicknessView> view = thickness_job_.take();
    const bool current = thickness_job_model_ == model_;
    if (view && current) {
      thickness_ = std::make_shared<const ThicknessView>(std::move(*view));
      thickness_of_ = model_;
      thickness_buf_length_ = 0;
    } else if (!view && current && view.status().code() != StatusCode::kCancelled) {
      add_message(true, "thickness map: " + view.status().message());
    }
    // A failed map is not measured again for the same model.
    if (current && !view) thickness_of_ = model_;
    thickness_job_model_.reset();
  }
  // A map of a previous model ends before the next starts: its job is never joined here.
  // Captures measure it on their own thread, only for the thickness view (0.75 s on the bunny).
  const bool scripted = !options_.screenshot_path.empty() || options_.benchmark_frames > 0;
  if (scripted || !model_ || thickness_of_ == model_ || thickness_job_.active()) return;
  thickness_job_model_ = model_;
  std::shared_ptr<const LoadedModel> model = model_;
  thickness_job_.start(
      [model](JobProgress& progress) { return measure_thickness_view(model->mesh, progress); });
}

void ViewerApp::measure_thickness_synchronously() {
  if (!model_) return;
  Result<ThicknessView> view = BackgroundJob<ThicknessView>::run_here(
      [this](JobProgress& progress) { return measure_thickness_view(model_->mesh, progress); });
  thickness_of_ = model_;
  thickness_buf_length_ = 0;
  thickness_.reset();
  if (view) {
    thickness_ = std::make_shared<const ThicknessView>(std::move(*view));
  } else {
    add_message(true, "thickness map: " + view.status().message());
  }
}

double ViewerApp::thickness_scale_length(const char** source) const {
  const char* from = "";
  double length = 0;
  if (length_mode_ && edge_length_ > 0) {
    from = "length mode";
    length = edge_length_;
  } else if (retiled_ && retiled_->encoded) {
    from = "the coding's";
    length = retiled_->requested_length;
  } else if (retiled_ && retiled_->failure && retiled_->failure->edge_length > 0) {
    from = "the failed run's";
    length = retiled_->failure->edge_length;
  } else if (model_) {
    from = "the paper's guess";
    length = paper_edge_length(model_->area, current_settings().target_bytes);
  }
  if (source != nullptr) *source = from;
  return length;
}

void ViewerApp::update_thickness_colours() {
  const std::vector<ViewKind> views = shown_views();
  const bool shown = std::find(views.begin(), views.end(), ViewKind::kThickness) != views.end();
  if (!shown || !model_ || !thickness_ || thickness_of_ != model_) return;
  const double length = thickness_scale_length();
  if (length == thickness_buf_length_) return;
  thickness_buf_length_ = length;
  const IndexedMesh& mesh = model_->mesh;
  thickness_shares_ = thickness_shares(mesh, thickness_->thickness, length);
  const std::vector<Rgba8> vertex_colors = thickness_colors(thickness_->thickness, length);
  const std::vector<glm::vec3> normals = vertex_normals(mesh.positions, mesh.triangles);
  SoupColors colors;
  colors.per_vertex = &vertex_colors;
  const IndexedDrawData data = build_indexed(mesh.positions, mesh.triangles, normals, colors);
  thickness_buf_.upload_indexed(data.vertices, data.indices);
}

void ViewerApp::panel_prediction() {
  if (!model_) return;
  // The size search's bracket: the largest L it retiled at, the smallest it failed at.
  const LengthBracket bracket = search_length_bracket(search_trials_);
  if (bracket.largest_retiled > 0 || bracket.smallest_failed > 0) {
    const std::string retiled =
        bracket.largest_retiled > 0
            ? "retiled at L <= " + panel_length_text(bracket.largest_retiled)
            : std::string("retiled at no L");
    const std::string failed = bracket.smallest_failed > 0
                                   ? "failed at " + panel_length_text(bracket.smallest_failed)
                                   : std::string("none failed");
    ImGui::Text("size search: %s, %s", retiled.c_str(), failed.c_str());
    if (ImGui::IsItemHovered()) {
      ImGui::SetTooltip(
          "the largest L of the last size search's trials that retiled, and the "
          "smallest that failed (the trials below)");
    }
  }
  // The prediction from the map, once measured.
  if (!thickness_ || thickness_of_ != model_) {
    ImGui::TextDisabled("predicted largest L: %s",
                        thickness_job_.active()   ? "measuring M's thickness..."
                        : thickness_of_ == model_ ? "no thickness map (see the messages)"
                                                  : "not measured (a capture without the view)");
    return;
  }
  if (!thickness_->predicted) {
    ImGui::TextDisabled("predicted largest L: none (%s)", thickness_->prediction_error.c_str());
    return;
  }
  const LengthPrediction& p = thickness_->prediction;
  const bool by_thickness = p.edge_length == p.thickness_limit;
  ImGui::BeginGroup();
  ImGui::Text("predicted largest L: %s", panel_length_text(p.edge_length).c_str());
  ImGui::SameLine();
  ImGui::TextDisabled("(by %s, ?)", by_thickness ? "thickness" : "size");
  ImGui::EndGroup();
  wrapped_tooltip(prediction_tooltip(p).c_str());
}

void ViewerApp::measure_thickness_of(RetileFailure* failure) const {
  if (model_ && failure != nullptr) measure_failure_thickness(model_->mesh, failure);
}

}  // namespace sww::viewer
