// The failure debugger's panels (see viewer_app.h): the length mode's L beside the target bytes
// (the retiling and its encoding at exactly that L, so that a failing L can be reproduced), the
// failure report of the coding shown with the step-through to it, and the last size search's
// trials, each with its L, its bytes or where it failed, its time and "Show this trial".
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>

#include "sww.h"
#include "viewer_app.h"

namespace sww::viewer {
namespace {

const ImVec4 kFailureRed(1.0f, 0.3f, 0.3f, 1.0f);

// The failure report: its step and stage, then RetileFailure::message() (why, the gate, the
// face of M and the point). Measures of the failure's place go below it, one line each.
void failure_report(const RetileFailure& failure) {
  ImGui::TextColored(kFailureRed, "retiling failed at step %zu (%s)", failure.step,
                     failure.stage.c_str());
  ImGui::TextWrapped("%s", failure.message().c_str());
}

// A failed trial's cell: its step and stage, and below it the face of M where it failed; the
// whole report in a tooltip.
void failure_cell(const SwingWrapperTrial& trial) {
  ImGui::BeginGroup();
  if (!trial.retile_failure) {
    ImGui::TextColored(kFailureRed, "failed");
  } else {
    const RetileFailure& f = *trial.retile_failure;
    ImGui::TextColored(kFailureRed, "step %zu (%s)", f.step, f.stage.c_str());
    ImGui::TextDisabled("near face %u", f.original_face);
  }
  ImGui::EndGroup();
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("%s", trial.retile_failure ? trial.retile_failure->message().c_str()
                                                 : trial.failure.c_str());
  }
}

}  // namespace

bool ViewerApp::panel_length() {
  bool changed = ImGui::Checkbox("at L##lengthmode", &length_mode_);
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip(
        "length mode: retile and encode at exactly this L (swingwrapper encode --length), "
        "instead of searching L for the target bytes; a failing L fails here as in its trial");
  }
  // The first time on: the L of the coding shown, or the paper's first guess.
  if (changed && length_mode_ && !(edge_length_ > 0) && model_) {
    edge_length_ = retiled_ && retiled_->encoded
                       ? retiled_->requested_length
                       : paper_edge_length(model_->area, current_settings().target_bytes);
  }
  ImGui::SameLine();
  ImGui::BeginDisabled(!length_mode_);
  ImGui::SetNextItemWidth(150.0f);
  const double lo = model_ ? model_->bounds.diagonal() * 1e-4 : 1e-6;
  const double hi = model_ ? model_->bounds.diagonal() : 1.0;
  const float speed = static_cast<float>(std::max(edge_length_, lo) * 0.002);
  ImGui::DragScalar("L, exactly", ImGuiDataType_Double, &edge_length_, speed, &lo, &hi, "%.5g",
                    ImGuiSliderFlags_AlwaysClamp);
  changed |= ImGui::IsItemDeactivatedAfterEdit();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("drag, or double-click to type");
  ImGui::EndDisabled();
  if (changed) shown_trial_ = -1;
  return changed;
}

void ViewerApp::panel_failure() {
  if (!retiled_ || retiled_->encoded || !retiled_->failure) return;
  if (scroll_to_failure_frames_ > 0) {
    ImGui::SetScrollHereY(0.0f);
    --scroll_to_failure_frames_;
  }
  const RetileFailure& failure = *retiled_->failure;
  failure_report(failure);
  if (ImGui::Button("Step through to the failure")) {
    start_failure_step_through(step_through_options());
  }
  ImGui::SameLine();
  if (ImGui::Button("Fly to it")) fly_to_failure(failure);
}

void ViewerApp::set_length_mode(const SwingWrapperTrial& trial) {
  length_mode_ = true;
  edge_length_ = trial.requested_length;
  if (trial.angle_bits > 0) {
    auto_angle_bits_ = false;
    angle_bits_ = trial.angle_bits;
  }
}

void ViewerApp::show_trial(size_t index) {
  if (index >= search_trials_.size()) return;
  const SwingWrapperTrial trial = search_trials_[index];
  set_length_mode(trial);
  shown_trial_ = static_cast<int>(index);
  start_retile();
  // A failed trial: its first run stepped to the failure, beside the coding at its L; a trial
  // that retiled: its coding in the views, in place of any step-through.
  if (trial.ok) {
    stop_step_through();
  } else {
    start_failure_step_through(trial_retile_options(current_settings(), trial));
  }
}

void ViewerApp::panel_trials() {
  if (search_trials_.empty()) return;
  size_t failed = 0;
  for (const SwingWrapperTrial& t : search_trials_) failed += t.ok ? 0 : 1;
  // k is the same for every trial of a search (rate_control.h): the first's.
  if (!ImGui::TreeNodeEx("trials", ImGuiTreeNodeFlags_DefaultOpen,
                         "size search, %zu B, k = %d: %zu trials, %zu failed",
                         static_cast<size_t>(search_target_bytes_),
                         search_trials_.front().angle_bits, search_trials_.size(), failed)) {
    return;
  }
  const ImGuiTableFlags flags =
      ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit;
  std::optional<size_t> clicked;
  if (ImGui::BeginTable("trials", 5, flags)) {
    ImGui::TableSetupColumn("#");
    ImGui::TableSetupColumn("L");
    ImGui::TableSetupColumn("bytes, or failure", ImGuiTableColumnFlags_WidthStretch);
    ImGui::TableSetupColumn("s");
    ImGui::TableSetupColumn("");
    ImGui::TableHeadersRow();
    for (size_t i = 0; i < search_trials_.size(); ++i) {
      const SwingWrapperTrial& t = search_trials_[i];
      ImGui::TableNextRow();
      if (static_cast<int>(i) == shown_trial_) {
        ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg1, IM_COL32(70, 90, 140, 200));
      }
      ImGui::TableNextColumn();
      ImGui::Text("%zu", i + 1);
      ImGui::TableNextColumn();
      ImGui::Text("%.5g", t.requested_length);
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("L = %.9g, k = %d", t.requested_length, t.angle_bits);
      ImGui::TableNextColumn();
      if (t.ok) {
        ImGui::Text("%zu B", t.bytes);
      } else {
        failure_cell(t);
      }
      ImGui::TableNextColumn();
      ImGui::Text("%.2f", t.seconds);
      ImGui::TableNextColumn();
      ImGui::PushID(static_cast<int>(i));
      if (ImGui::SmallButton("show")) clicked = i;
      if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip(t.ok ? "show this trial: retile at its L and k (length mode)"
                               : "show this trial: retile at its L and k (length mode) and "
                                 "step through to its failure");
      }
      ImGui::PopID();
    }
    ImGui::EndTable();
  }
  ImGui::TreePop();
  if (clicked) show_trial(*clicked);
}

}  // namespace sww::viewer
