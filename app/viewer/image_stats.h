// Screenshot analysis for the GUI smoke tests and for checking captures by hand: how many
// pixels differ from the background, how many distinct colours there are, and how many pixels
// look like each clers label colour. Classification uses chromaticity (r, g, b) / (r + g + b),
// which the mesh shader's scalar lighting leaves unchanged (see palette.h).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "sww.h"

namespace sww::viewer {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  // rows top to bottom, 3 bytes per pixel
};

// Reads a PNG (or any format stb_image reads) as RGB. kIoError names the file.
Result<RgbImage> read_image(const std::string& path);

struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // [x0, x1) x [y0, y1), pixels, origin top left
};

struct ImageStats {
  size_t pixels = 0;           // in the region
  size_t non_background = 0;   // farther than a small tolerance from `background`
  size_t distinct_colors = 0;  // exact RGB triples
  std::array<size_t, kNumClersSymbols> label_pixels{};  // nearest label chromaticity, if close
};

// Measures `region` of `image`, minus the `excluded` rectangles (legends, panels).
ImageStats measure_image(const RgbImage& image, const PixelRect& region,
                         const std::vector<PixelRect>& excluded, const uint8_t background[3]);

}  // namespace sww::viewer
