// Thin owners of GL objects: a linked program, and vertex buffers for triangle soups and line
// segments. One GlBuffer per view; data is uploaded only when it changes (upload / append).
// Include <glad/gl.h> before this header's users include GLFW.
#pragma once

#include <glad/gl.h>

#include <cstddef>
#include <string>
#include <vector>

#include "draw_data.h"
#include "sww.h"

namespace sww::viewer {

class GlProgram {
 public:
  GlProgram() = default;
  ~GlProgram();
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;

  // Compiles and links; the message has the driver's log and the program's name.
  Status build(const std::string& name, const char* vertex_source, const char* fragment_source);
  GLuint id() const { return program_; }
  GLint uniform(const char* name) const { return glGetUniformLocation(program_, name); }

 private:
  GLuint program_ = 0;
};

// A VAO plus one VBO of DrawVertex (kind kMesh) or LineVertex (kind kLines).
class GlBuffer {
 public:
  enum class Kind { kMesh, kLines };

  explicit GlBuffer(Kind kind) : kind_(kind) {}
  ~GlBuffer();
  GlBuffer(const GlBuffer&) = delete;
  GlBuffer& operator=(const GlBuffer&) = delete;

  // Replaces the contents.
  void upload(const std::vector<DrawVertex>& vertices);
  // Replaces the contents with shared vertices and an index triple per triangle (meshes with
  // per-vertex attributes: each vertex is shaded once, not six times as in a soup).
  void upload_indexed(const std::vector<DrawVertex>& vertices,
                      const std::vector<uint32_t>& indices);
  void upload(const std::vector<LineVertex>& vertices);
  // Appends after the current contents, growing the buffer (doubling, on the GPU) as needed;
  // the stream view adds each frame's new triangles this way.
  void append(const std::vector<DrawVertex>& vertices);
  void clear() {
    count_ = 0;
    index_count_ = 0;
  }

  // Vertices drawn (indices when indexed).
  size_t count() const { return index_count_ > 0 ? index_count_ : count_; }
  // Draws GL_TRIANGLES (mesh) or GL_LINES (lines); the caller binds the program.
  void draw() const;

 private:
  void ensure_objects();
  void upload_bytes(const void* data, size_t bytes, size_t count);
  size_t stride() const;

  Kind kind_;
  GLuint vao_ = 0, vbo_ = 0, ebo_ = 0;
  size_t index_count_ = 0;
  size_t count_ = 0;
  size_t capacity_ = 0;  // in vertices
};

}  // namespace sww::viewer
