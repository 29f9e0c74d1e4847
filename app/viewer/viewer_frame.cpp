// The viewer's frame: what begin_frame() advances before the UI (jobs, camera, step-through,
// stream, input) and the 3D views drawn into their viewports, one or two side by side, with the
// step-through's and the failure's overlays (see viewer_app.h; the legends ImGui draws on top
// are in viewer_legends.cpp).
#include <algorithm>

#include "viewer_app.h"

namespace sww::viewer {
namespace {

// The per-frame time the UI thread may spend stepping the retiler or decoding the stream.
constexpr double kFrameBudgetSeconds = 0.012;

}  // namespace

void ViewerApp::begin_frame(float dt_seconds, int fb_width, int fb_height) {
  poll_jobs();
  update_thickness_colours();
  camera_.update(dt_seconds);
  if (stepper_) {
    if (stepper_->update(dt_seconds, kFrameBudgetSeconds) > 0 || !stepper_->status()) {
      refresh_step_display();
    }
  }
  advance_stream(dt_seconds);
  handle_input(fb_width, fb_height);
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
    case ViewKind::kSimplified:
      renderer_.draw_mesh(simplified_buf_, v, p, style_);
      break;
    case ViewKind::kThickness:
      renderer_.draw_mesh(thickness_buf_, v, p, style_);
      break;
  }
  if (view == ViewKind::kPartition || view == ViewKind::kClers) {
    if (stepper_ && show_step_overlay_) renderer_.draw_lines(step_lines_buf_, v, p, 0.0f, true);
    if (shown_failure_) renderer_.draw_lines(failure_lines_buf_, v, p, 0.0f, true);
  }
}

}  // namespace sww::viewer
