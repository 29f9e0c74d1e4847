// Renderer: the two GL programs (lit meshes, coloured lines) and how views are drawn into a
// viewport with the shared camera.
#pragma once

#include <glm/mat4x4.hpp>

#include "gl_resources.h"

namespace sww::viewer {

struct ViewportRect {
  int x = 0, y = 0, width = 1, height = 1;  // GL convention: origin bottom left
};

struct MeshStyle {
  bool flat = false;
  bool wireframe = false;
  float ambient = 0.25f;
};

class Renderer {
 public:
  // Compiles the embedded shaders. Needs a current GL 3.3 core context.
  Status init();

  // Clears a viewport to the background and sets it up for drawing.
  void begin_viewport(const ViewportRect& rect) const;
  void draw_mesh(const GlBuffer& mesh, const glm::mat4& view, const glm::mat4& projection,
                 const MeshStyle& style) const;
  // depth_bias > 0 pulls the lines toward the eye; `on_top` draws them without depth test.
  void draw_lines(const GlBuffer& lines, const glm::mat4& view, const glm::mat4& projection,
                  float depth_bias, bool on_top) const;

 private:
  GlProgram mesh_program_;
  GlProgram line_program_;
};

}  // namespace sww::viewer
