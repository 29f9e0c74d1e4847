// The viewer's input: the mouse over the views (orbit, pan, zoom), the keys (R resets the
// camera, F12 takes a screenshot), files dropped on the window, and the camera's flight to a
// sampling failure (see viewer_app.h).
#include <imgui.h>

#include "viewer_app.h"
// After GLAD (viewer_app.h includes it): GLFW must not pull in a GL header of its own.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>

namespace sww::viewer {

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
    if (ImGui::IsKeyPressed(GLFW_KEY_F12, false)) request_screenshot();
  }
}

void ViewerApp::on_drop(const std::vector<std::string>& paths) {
  if (paths.empty()) return;
  if (paths.size() > 1) add_message(false, "several files dropped; opening the first");
  open_model(paths.front());
}

void ViewerApp::fly_to_failure(const RetileFailure& failure) {
  const float distance = std::max(camera_.scene_radius() * 0.6f, camera_.distance() * 0.35f);
  camera_.fly_to(glm::vec3(failure.point), distance, 0.8f);
}

}  // namespace sww::viewer
