// Drawing views with the embedded programs (see renderer.h).
#include "renderer.h"

#include <glm/gtc/type_ptr.hpp>

#include "embedded_shaders.h"

namespace sww::viewer {

Status Renderer::init() {
  SWW_RETURN_IF_ERROR(mesh_program_.build("mesh", kShader_mesh_vert, kShader_mesh_frag));
  SWW_RETURN_IF_ERROR(line_program_.build("line", kShader_line_vert, kShader_line_frag));
  return Status::ok();
}

void Renderer::begin_viewport(const ViewportRect& rect) const {
  glViewport(rect.x, rect.y, rect.width, rect.height);
  glScissor(rect.x, rect.y, rect.width, rect.height);
  glEnable(GL_SCISSOR_TEST);
  glClearColor(0.16f, 0.16f, 0.17f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
}

void Renderer::draw_mesh(const GlBuffer& mesh, const glm::mat4& view, const glm::mat4& projection,
                         const MeshStyle& style) const {
  if (mesh.count() == 0) return;
  glUseProgram(mesh_program_.id());
  glUniformMatrix4fv(mesh_program_.uniform("u_view"), 1, GL_FALSE, glm::value_ptr(view));
  glUniformMatrix4fv(mesh_program_.uniform("u_projection"), 1, GL_FALSE,
                     glm::value_ptr(projection));
  glUniform1i(mesh_program_.uniform("u_flat"), style.flat ? 1 : 0);
  glUniform1f(mesh_program_.uniform("u_ambient"), style.ambient);
  glUniform4f(mesh_program_.uniform("u_override"), 0.0f, 0.0f, 0.0f, 0.0f);
  // With a wireframe, the filled pass is pushed back a little so that the lines win the depth
  // test.
  if (style.wireframe) {
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
  }
  mesh.draw();
  glDisable(GL_POLYGON_OFFSET_FILL);
  if (style.wireframe) {
    glUniform4f(mesh_program_.uniform("u_override"), 0.05f, 0.05f, 0.05f, 1.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    mesh.draw();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  }
  glUseProgram(0);
}

void Renderer::draw_lines(const GlBuffer& lines, const glm::mat4& view, const glm::mat4& projection,
                          float depth_bias, bool on_top) const {
  if (lines.count() == 0) return;
  glUseProgram(line_program_.id());
  glUniformMatrix4fv(line_program_.uniform("u_view"), 1, GL_FALSE, glm::value_ptr(view));
  glUniformMatrix4fv(line_program_.uniform("u_projection"), 1, GL_FALSE,
                     glm::value_ptr(projection));
  glUniform1f(line_program_.uniform("u_depth_bias"), depth_bias);
  if (on_top) glDisable(GL_DEPTH_TEST);
  lines.draw();
  if (on_top) glEnable(GL_DEPTH_TEST);
  glUseProgram(0);
}

}  // namespace sww::viewer
