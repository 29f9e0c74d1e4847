// GL object owners (see gl_resources.h).
#include "gl_resources.h"

#include <cstdint>

namespace sww::viewer {
namespace {

// Compiles one stage; on failure returns 0 and the log in `log`.
GLuint compile_stage(GLenum stage, const char* source, std::string* log) {
  const GLuint shader = glCreateShader(stage);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == GL_TRUE) return shader;
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  log->assign(static_cast<size_t>(length > 1 ? length : 1), '\0');
  glGetShaderInfoLog(shader, length, nullptr, log->data());
  glDeleteShader(shader);
  return 0;
}

const void* byte_offset(size_t bytes) {
  return reinterpret_cast<const void*>(static_cast<uintptr_t>(bytes));
}

}  // namespace

GlProgram::~GlProgram() {
  if (program_ != 0) glDeleteProgram(program_);
}

Status GlProgram::build(const std::string& name, const char* vertex_source,
                        const char* fragment_source) {
  std::string log;
  const GLuint vs = compile_stage(GL_VERTEX_SHADER, vertex_source, &log);
  if (vs == 0) return Status(StatusCode::kInternal, name + ".vert: " + log);
  const GLuint fs = compile_stage(GL_FRAGMENT_SHADER, fragment_source, &log);
  if (fs == 0) {
    glDeleteShader(vs);
    return Status(StatusCode::kInternal, name + ".frag: " + log);
  }
  program_ = glCreateProgram();
  glAttachShader(program_, vs);
  glAttachShader(program_, fs);
  glLinkProgram(program_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (ok == GL_TRUE) return Status::ok();
  GLint length = 0;
  glGetProgramiv(program_, GL_INFO_LOG_LENGTH, &length);
  log.assign(static_cast<size_t>(length > 1 ? length : 1), '\0');
  glGetProgramInfoLog(program_, length, nullptr, log.data());
  return Status(StatusCode::kInternal, name + ": link: " + log);
}

GlBuffer::~GlBuffer() {
  if (ebo_ != 0) glDeleteBuffers(1, &ebo_);
  if (vbo_ != 0) glDeleteBuffers(1, &vbo_);
  if (vao_ != 0) glDeleteVertexArrays(1, &vao_);
}

size_t GlBuffer::stride() const {
  return kind_ == Kind::kMesh ? sizeof(DrawVertex) : sizeof(LineVertex);
}

void GlBuffer::ensure_objects() {
  if (vao_ != 0) return;
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
}

// Binds the attribute layout of the kind to the current VBO (inside the bound VAO).
void GlBuffer::upload_bytes(const void* data, size_t bytes, size_t count) {
  ensure_objects();
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), data, GL_STATIC_DRAW);
  const GLsizei s = static_cast<GLsizei>(stride());
  if (kind_ == Kind::kMesh) {
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, s, byte_offset(offsetof(DrawVertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, s, byte_offset(offsetof(DrawVertex, normal)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, s,
                          byte_offset(offsetof(DrawVertex, color)));
  } else {
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, s, byte_offset(offsetof(LineVertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, s,
                          byte_offset(offsetof(LineVertex, color)));
  }
  glBindVertexArray(0);
  count_ = count;
  capacity_ = count;
  index_count_ = 0;
}

void GlBuffer::upload(const std::vector<DrawVertex>& vertices) {
  upload_bytes(vertices.data(), vertices.size() * sizeof(DrawVertex), vertices.size());
}

void GlBuffer::upload(const std::vector<LineVertex>& vertices) {
  upload_bytes(vertices.data(), vertices.size() * sizeof(LineVertex), vertices.size());
}

void GlBuffer::upload_indexed(const std::vector<DrawVertex>& vertices,
                              const std::vector<uint32_t>& indices) {
  upload(vertices);
  if (ebo_ == 0) glGenBuffers(1, &ebo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);  // recorded in the VAO
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(uint32_t)),
               indices.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  index_count_ = indices.size();
}

void GlBuffer::append(const std::vector<DrawVertex>& vertices) {
  if (vertices.empty()) return;
  const size_t needed = count_ + vertices.size();
  if (vao_ == 0 || needed > capacity_) {
    // Grow on the GPU: a new buffer twice as large, the old contents copied over.
    size_t capacity = capacity_ == 0 ? 3 * 1024 : capacity_;
    while (capacity < needed) capacity *= 2;
    const size_t old_count = count_;
    const GLuint old_vbo = vbo_;
    vbo_ = 0;
    if (vao_ == 0)
      ensure_objects();
    else
      glGenBuffers(1, &vbo_);
    upload_bytes(nullptr, capacity * sizeof(DrawVertex), old_count);
    capacity_ = capacity;
    if (old_vbo != 0 && old_count > 0) {
      glBindBuffer(GL_COPY_READ_BUFFER, old_vbo);
      glBindBuffer(GL_COPY_WRITE_BUFFER, vbo_);
      glCopyBufferSubData(GL_COPY_READ_BUFFER, GL_COPY_WRITE_BUFFER, 0, 0,
                          static_cast<GLsizeiptr>(old_count * sizeof(DrawVertex)));
    }
    if (old_vbo != 0) glDeleteBuffers(1, &old_vbo);
  }
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(count_ * sizeof(DrawVertex)),
                  static_cast<GLsizeiptr>(vertices.size() * sizeof(DrawVertex)), vertices.data());
  count_ = needed;
}

void GlBuffer::draw() const {
  if (vao_ == 0 || count_ == 0) return;
  glBindVertexArray(vao_);
  if (index_count_ > 0) {
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(index_count_), GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
    return;
  }
  glDrawArrays(kind_ == Kind::kMesh ? GL_TRIANGLES : GL_LINES, 0, static_cast<GLsizei>(count_));
  glBindVertexArray(0);
}

}  // namespace sww::viewer
