// Reading the framebuffer back and writing it as a PNG (stb_image_write, whose implementation
// the imgui package's stb library already contains).
#pragma once

#include <string>

#include "sww.h"

namespace sww::viewer {

// Reads the current read buffer (the back buffer, before swapping) of `width` x `height` and
// writes it to `path`, flipped so that the first row is the top. kIoError when writing fails.
Status write_framebuffer_png(const std::string& path, int width, int height);

}  // namespace sww::viewer
