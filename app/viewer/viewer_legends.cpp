// The views' legends: a small ImGui window in each view's top right corner with the view's
// name, its colours (the clers labels' counts, the error, L_g and thickness scales), the stream's
// progress
// and, over the partition and clers views, the sampling failure they mark (see viewer_app.h).
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "palette.h"
#include "viewer_app.h"

namespace sww::viewer {
namespace {

ImU32 to_imgui(Rgba8 c) {
  return IM_COL32(c.r, c.g, c.b, c.a);
}

void color_swatch(Rgba8 c) {
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float h = ImGui::GetTextLineHeight();
  ImGui::GetWindowDrawList()->AddRectFilled(p, ImVec2(p.x + h * 1.6f, p.y + h), to_imgui(c));
  ImGui::Dummy(ImVec2(h * 1.6f, h));
  ImGui::SameLine();
}

// A colour scale of 32 boxes, box i in color_at((i + 0.5) / 32).
template <typename ColorAt>
void color_bar(ColorAt color_at) {
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float w = 220.0f, h = 14.0f;
  constexpr int kSteps = 32;
  for (int i = 0; i < kSteps; ++i) {
    const float x0 = p.x + w * static_cast<float>(i) / kSteps;
    const float x1 = p.x + w * static_cast<float>(i + 1) / kSteps;
    ImGui::GetWindowDrawList()->AddRectFilled(
        ImVec2(x0, p.y), ImVec2(x1, p.y + h),
        to_imgui(color_at((static_cast<double>(i) + 0.5) / kSteps)));
  }
  ImGui::Dummy(ImVec2(w, h));
}

// The clers view's legend: each label's colour, count and share, and the faces the sharpener
// split off when the view shows the sharpened M'.
void clers_view_legend(const RetileDisplay& display) {
  size_t total = 0;
  for (size_t c : display.histogram) total += c;
  for (int i = 0; i < kNumClersSymbols; ++i) {
    const size_t count = display.histogram[static_cast<size_t>(i)];
    color_swatch(clers_color(static_cast<Clers>(i)));
    ImGui::Text("%-22s %7zu  %5.1f %%", clers_legend(static_cast<Clers>(i)), count,
                total > 0 ? 100.0 * static_cast<double>(count) / static_cast<double>(total) : 0.0);
  }
  if (!display.sharpened_labels.empty()) {
    color_swatch(split_face_color());
    ImGui::Text("%-22s %7zu", "split by the sharpener", display.split_faces);
  }
}

// The error view's legend: which distance it shows, and its colour scale from 0 to the largest
// distance, in % of the diagonal.
void error_view_legend(const std::string& source, double error_max, double diagonal) {
  ImGui::TextDisabled("%s", source.c_str());
  color_bar([](double t) { return error_color(t); });
  const double diag = std::max(diagonal, 1e-300);
  ImGui::Text("0 %%%*s%.4f %% diag", 18, "", 100.0 * error_max / diag);
}

// The L_g view's legend: L, the colour scale of L_g / L from 1 / span to span, and the range.
void lengths_view_legend(const RetiledModel* retiled, double length_min, double length_max,
                         double length_span) {
  if (!retiled || !retiled->encoded) {
    ImGui::TextDisabled("no coding yet");
    return;
  }
  ImGui::TextDisabled("L_g / L per triangle, L = %.4g%s", retiled->stats.edge_length,
                      retiled->sizing.enabled() ? "" : " (uniform)");
  // From 1 / span through 1 to span on the log scale.
  color_bar([length_span](double t) {
    return length_ratio_color(std::pow(length_span, t * 2.0 - 1.0), length_span);
  });
  ImGui::Text("%.2f%*s1%*s%.2f", 1.0 / length_span, 12, "", 12, "", length_span);
  ImGui::Text("min %.3f  max %.3f", length_min, length_max);
}

// The thickness view's legend: L and where it comes from, the colour scale of thickness / L
// with its step at 1, the share of M thinner than L, the grey of vertices without a thickness,
// and the predicted largest L.
void thickness_view_legend(const ThicknessView* view, double length, const char* source,
                           const ThicknessShares& shares, size_t vertices) {
  if (view == nullptr || !(length > 0)) {
    ImGui::TextDisabled("%s", view == nullptr ? "measuring M's thickness..." : "no L yet");
    return;
  }
  ImGui::TextDisabled("M's thickness / L, L = %.4g (%s)", length, source);
  const double span = kThicknessRatioHigh / kThicknessRatioLow;
  color_bar(
      [span](double t) { return thickness_ratio_color(kThicknessRatioLow * std::pow(span, t)); });
  // The bar's ends and its step at 1 (the middle of the log scale), each label under its place.
  const float x0 = ImGui::GetCursorPosX();
  ImGui::Text("%.2g L", kThicknessRatioLow);
  ImGui::SameLine(x0 + 110.0f - ImGui::CalcTextSize("1").x * 0.5f);
  ImGui::TextUnformatted("1");
  char high[16];
  std::snprintf(high, sizeof high, "%.2g L", kThicknessRatioHigh);
  ImGui::SameLine(x0 + 220.0f - ImGui::CalcTextSize(high).x);
  ImGui::TextUnformatted(high);
  ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "red: thinner than L, %.1f %% of the area",
                     100.0 * shares.thinner);
  color_swatch(no_thickness_color());
  ImGui::Text("no thickness (open sheet, rim): %zu of %zu vertices", view->vertices_without,
              vertices);
  if (view->predicted) {
    ImGui::Text("predicted largest L %.4g (%.2f L)", view->prediction.edge_length,
                view->prediction.edge_length / length);
  }
}

// The stream view's legend: the file playing, how much of it arrived, and its end.
void stream_view_legend(const StreamDemo& stream, const std::string& label) {
  ImGui::TextDisabled("%s", label.c_str());
  ImGui::Text("%zu / %zu bytes, %zu triangles", stream.bytes_received(), stream.total_bytes(),
              stream.decoder().triangles().size());
  ImGui::TextDisabled("at the end: %s", stream.decode_options().sharpen == SharpenMode::kOff
                                            ? "no sharpening (toggle off)"
                                            : "sharpened when flagged");
}

// Which candidate a one-part coding delivers: "(delivered)" after the chosen one's line.
const char* delivered_tag(const RetiledModel* retiled, EncodeMode mode) {
  if (!retiled || retiled->parts.size() != 1) return "";
  return retiled->parts.front().chosen == mode ? "  (delivered)" : "";
}

// The coding's line over the error view: the retiling's bytes and L2.
void retiled_line(const RetiledModel* retiled) {
  if (!retiled || !retiled->measured) return;
  ImGui::Text("retiled: %zu B, %zu triangles", retiled->stats.total_bytes,
              retiled->mesh.num_triangles());
  ImGui::Text("L2 %.4f %%%s", retiled->distance.symmetric.rms_pct,
              delivered_tag(retiled, EncodeMode::kRetile));
}

// The simplified view's legend: the candidate's file, its error on the error view's scale.
void simplified_view_legend(const RetiledModel* retiled, double error_max, double diagonal) {
  if (!retiled || !retiled->simplified) {
    ImGui::TextDisabled("%s", retiled && !retiled->simplify_failure.empty()
                                  ? retiled->simplify_failure.c_str()
                                  : "no simplification yet");
    return;
  }
  const CodingView& v = *retiled->simplified;
  ImGui::Text("simplified: %zu B, %zu triangles, q = %d", v.swg->size(), v.triangles,
              v.quantization_bits);
  ImGui::Text("L2 %.4f %%%s", v.distance.symmetric.rms_pct,
              delivered_tag(retiled, EncodeMode::kSimplify));
  error_view_legend("on the error view's scale", error_max, diagonal);
}

// Where sampling failed, and why.
void failure_note(const RetileFailure& failure) {
  ImGui::TextColored(ImVec4(1, 0.3f, 0.3f, 1), "sampling failed at step %zu", failure.step);
  ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + 320.0f);
  ImGui::TextWrapped("%s", failure.message().c_str());
  ImGui::PopTextWrapPos();
}

}  // namespace

void ViewerApp::draw_view_overlay(ViewKind view, float x, float y, float width, float height) {
  (void)height;
  // An auto-sized window in the view's top right corner, one per view and place.
  char id[32];
  std::snprintf(id, sizeof id, "##legend%d%d", static_cast<int>(view), static_cast<int>(x));
  ImGui::SetNextWindowPos(ImVec2(x + width - 10.0f, y + 10.0f), ImGuiCond_Always, ImVec2(1, 0));
  ImGui::SetNextWindowBgAlpha(0.75f);
  ImGui::Begin(id, nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                   ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoMove);
  ImGui::Text("%s", view_name(view));
  // The view's own legend.
  const bool retile_view = view == ViewKind::kPartition || view == ViewKind::kClers;
  if (view == ViewKind::kClers) {
    clers_view_legend(display_);
  } else if (view == ViewKind::kPartition) {
    ImGui::Text("%zu triangloids", display_.mesh.num_triangles());
  } else if (view == ViewKind::kError && model_) {
    retiled_line(retiled_ ? &*retiled_ : nullptr);
    error_view_legend(error_source_, error_max_, model_->bounds.diagonal());
  } else if (view == ViewKind::kSimplified && model_) {
    simplified_view_legend(retiled_ ? &*retiled_ : nullptr, simplified_error_max_,
                           model_->bounds.diagonal());
  } else if (view == ViewKind::kLengths) {
    lengths_view_legend(retiled_ ? &*retiled_ : nullptr, length_min_, length_max_, length_span_);
  } else if (view == ViewKind::kStream) {
    stream_view_legend(stream_, stream_label_);
  } else if (view == ViewKind::kThickness && model_) {
    const char* source = "";
    const double length = thickness_scale_length(&source);
    const bool ready = thickness_ && thickness_of_ == model_;
    thickness_view_legend(ready ? thickness_.get() : nullptr, length, source, thickness_shares_,
                          model_->mesh.num_vertices());
  }
  // failure_note: the sampling failure the partition and clers views mark.
  if (retile_view && shown_failure_) failure_note(*shown_failure_);
  ImGui::End();
}

}  // namespace sww::viewer
