// Framebuffer to PNG (see screenshot.h).
#include "screenshot.h"

#include <glad/gl.h>
#include <stb/stb_image_write.h>

#include <cstdint>
#include <cstring>
#include <vector>

namespace sww::viewer {

Status write_framebuffer_png(const std::string& path, int width, int height) {
  if (width <= 0 || height <= 0) {
    return Status(StatusCode::kInvalidArgument, path + ": empty framebuffer");
  }
  const size_t row = static_cast<size_t>(width) * 3;
  std::vector<uint8_t> pixels(row * static_cast<size_t>(height));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, pixels.data());
  // GL's first row is the bottom one; PNG's is the top.
  std::vector<uint8_t> flipped(pixels.size());
  for (int y = 0; y < height; ++y) {
    std::memcpy(flipped.data() + static_cast<size_t>(y) * row,
                pixels.data() + static_cast<size_t>(height - 1 - y) * row, row);
  }
  if (stbi_write_png(path.c_str(), width, height, 3, flipped.data(), static_cast<int>(row)) == 0) {
    return Status(StatusCode::kIoError, path + ": cannot write PNG");
  }
  return Status::ok();
}

}  // namespace sww::viewer
