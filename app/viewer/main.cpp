// swingwrapper-viewer: GLFW window, GLAD loader, Dear ImGui (GLFW + OpenGL3 backends), and the
// frame loop around ViewerApp. Interactive by default; --screenshot renders one frame at
// 1280x800 after the work is done and writes a PNG; --benchmark-frames N prints the mean frame
// time.
#include <glad/gl.h>
// After GLAD: GLFW must not include a GL header of its own.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "screenshot.h"
#include "viewer_app.h"
#include "viewer_options.h"

namespace {

using sww::Status;
using sww::viewer::ViewerApp;
using sww::viewer::ViewerOptions;
using sww::viewer::ViewKind;

constexpr int kWindowWidth = 1280;
constexpr int kWindowHeight = 800;

std::string g_glfw_error;

void on_glfw_error(int code, const char* description) {
  g_glfw_error = std::to_string(code) + ": " + (description ? description : "unknown");
}

void on_drop(GLFWwindow* window, int count, const char** paths) {
  auto* app = static_cast<ViewerApp*>(glfwGetWindowUserPointer(window));
  std::vector<std::string> list(paths, paths + count);
  app->on_drop(list);
}

int fail(const std::string& message) {
  std::fprintf(stderr, "swingwrapper-viewer: error: %s\n", message.c_str());
  return 1;
}

// One whole frame: jobs, UI, 3D views, ImGui on top. Does not swap.
void draw_frame(ViewerApp& app, GLFWwindow* window, float dt) {
  int fb_width = 0, fb_height = 0;
  glfwGetFramebufferSize(window, &fb_width, &fb_height);
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  app.begin_frame(dt, fb_width, fb_height);
  app.build_ui();
  ImGui::Render();
  app.render(fb_width, fb_height);
  glViewport(0, 0, fb_width, fb_height);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

// Scripted capture: a first frame lays out ImGui's auto-sized windows, the second is written.
int run_screenshot(ViewerApp& app, GLFWwindow* window, const ViewerOptions& options) {
  draw_frame(app, window, 0.0f);
  glfwSwapBuffers(window);
  draw_frame(app, window, 0.0f);
  int fb_width = 0, fb_height = 0;
  glfwGetFramebufferSize(window, &fb_width, &fb_height);
  const Status status =
      sww::viewer::write_framebuffer_png(options.screenshot_path, fb_width, fb_height);
  glfwSwapBuffers(window);
  if (!status) return fail(status.message());
  std::printf("%s\nwrote %s (%dx%d, view %s)\n", app.summary().c_str(),
              options.screenshot_path.c_str(), fb_width, fb_height,
              sww::viewer::view_name(options.view));
  return 0;
}

// Whether a capture codes the model before its frame: every view but the original needs the
// coding (the one beside it too), and so does a trial of its size search. A step-through
// capture shows the stepping state instead, unless it is a trial's (it follows its coding).
bool capture_codes_first(const ViewerOptions& options) {
  const bool coded_view = options.view != ViewKind::kOriginal ||
                          (options.beside && *options.beside != ViewKind::kOriginal) ||
                          options.show_trial > 0;
  return coded_view && (options.steps == 0 || options.show_trial > 0);
}

int run_benchmark(ViewerApp& app, GLFWwindow* window, const ViewerOptions& options) {
  using Clock = std::chrono::steady_clock;
  glfwSwapInterval(0);
  for (int i = 0; i < 3; ++i) {  // warm-up: buffers, shaders, font atlas
    draw_frame(app, window, 0.0f);
    glfwSwapBuffers(window);
  }
  glFinish();
  const Clock::time_point start = Clock::now();
  for (int i = 0; i < options.benchmark_frames; ++i) {
    glfwPollEvents();
    draw_frame(app, window, 1.0f / 60.0f);
    glfwSwapBuffers(window);
  }
  glFinish();
  const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count() /
                    options.benchmark_frames;
  int fb_width = 0, fb_height = 0;
  glfwGetFramebufferSize(window, &fb_width, &fb_height);
  std::printf(
      "benchmark: %d frames at %dx%d, view %s, %zu triangles drawn, renderer %s: "
      "mean frame %.2f ms (%.1f fps)\n",
      options.benchmark_frames, fb_width, fb_height, sww::viewer::view_name(options.view),
      app.displayed_triangles(), reinterpret_cast<const char*>(glGetString(GL_RENDERER)), ms,
      1000.0 / ms);
  return 0;
}

int run_interactive(ViewerApp& app, GLFWwindow* window) {
  using Clock = std::chrono::steady_clock;
  Clock::time_point last = Clock::now();
  while (!glfwWindowShouldClose(window)) {
    glfwPollEvents();
    const Clock::time_point now = Clock::now();
    const float dt = std::chrono::duration<float>(now - last).count();
    last = now;
    draw_frame(app, window, dt);
    if (!app.pending_screenshot().empty()) {
      int fb_width = 0, fb_height = 0;
      glfwGetFramebufferSize(window, &fb_width, &fb_height);
      app.screenshot_done(
          sww::viewer::write_framebuffer_png(app.pending_screenshot(), fb_width, fb_height));
    }
    glfwSwapBuffers(window);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // parse_viewer_options: the model and the scripted-capture flags.
  sww::Result<ViewerOptions> parsed =
      sww::viewer::parse_viewer_options(std::vector<std::string>(argv + 1, argv + argc));
  if (!parsed) return fail(parsed.status().message() + "\n" + sww::viewer::viewer_usage());
  const ViewerOptions options = *parsed;
  if (options.show_help) {
    std::printf("%s", sww::viewer::viewer_usage().c_str());
    return 0;
  }
  const bool scripted = !options.screenshot_path.empty() || options.benchmark_frames > 0;

  // glfwInit and the window: a 3.3 core context, 1280x800.
  glfwSetErrorCallback(on_glfw_error);
  if (glfwInit() != GLFW_TRUE) return fail("cannot start GLFW: " + g_glfw_error);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_RESIZABLE, scripted ? GLFW_FALSE : GLFW_TRUE);
  GLFWwindow* window =
      glfwCreateWindow(kWindowWidth, kWindowHeight, "SwingWrapper viewer", nullptr, nullptr);
  if (window == nullptr) {
    glfwTerminate();
    return fail("cannot open a window with OpenGL 3.3 core: " + g_glfw_error);
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  if (gladLoadGL(glfwGetProcAddress) == 0) {
    glfwDestroyWindow(window);
    glfwTerminate();
    return fail("cannot load OpenGL functions");
  }

  // Dear ImGui with its GLFW and OpenGL3 backends; no imgui.ini.
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");

  int rc = 0;
  {
    ViewerApp app(options);
    glfwSetWindowUserPointer(window, &app);
    glfwSetDropCallback(window, on_drop);
    const Status gl_status = app.init_gl();
    if (!gl_status) {
      rc = fail(gl_status.message());
    } else if (scripted) {
      const Status status = app.prepare_synchronously(capture_codes_first(options));
      if (!status) {
        rc = fail(status.message());
      } else {
        for (const auto& m : app.messages()) {
          if (m.error) std::fprintf(stderr, "swingwrapper-viewer: %s\n", m.text.c_str());
        }
        rc = options.benchmark_frames > 0 ? run_benchmark(app, window, options)
                                          : run_screenshot(app, window, options);
      }
    } else {
      app.open_model(options.model_path);
      rc = run_interactive(app, window);
    }
    glfwSetWindowUserPointer(window, nullptr);
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return rc;
}
