// Screenshot analysis (see image_stats.h).
#include "image_stats.h"

#include <stb/stb_image.h>

#include <algorithm>
#include <cstdlib>
#include <unordered_set>

#include "palette.h"

namespace sww::viewer {
namespace {

// Pixels darker than this (sum of channels) carry too little colour to classify.
constexpr int kMinBrightness = 90;
// Largest chromaticity distance (sum of absolute differences) to count as a label colour.
constexpr float kMaxChromaDistance = 0.06f;

bool inside(const PixelRect& r, int x, int y) {
  return x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1;
}

std::array<float, 3> chroma(int r, int g, int b) {
  const float sum = static_cast<float>(r + g + b);
  return {static_cast<float>(r) / sum, static_cast<float>(g) / sum, static_cast<float>(b) / sum};
}

// The label whose colour has the nearest chromaticity, or -1 when none is close.
int classify(int r, int g, int b) {
  if (r + g + b < kMinBrightness) return -1;
  const std::array<float, 3> c = chroma(r, g, b);
  int best = -1;
  float best_distance = kMaxChromaDistance;
  for (int i = 0; i < kNumClersSymbols; ++i) {
    const Rgba8 p = clers_palette()[static_cast<size_t>(i)];
    const std::array<float, 3> q = chroma(p.r, p.g, p.b);
    const float d = std::abs(c[0] - q[0]) + std::abs(c[1] - q[1]) + std::abs(c[2] - q[2]);
    if (d < best_distance) {
      best_distance = d;
      best = i;
    }
  }
  return best;
}

}  // namespace

Result<RgbImage> read_image(const std::string& path) {
  int w = 0, h = 0, channels = 0;
  stbi_uc* data = stbi_load(path.c_str(), &w, &h, &channels, 3);
  if (data == nullptr) {
    return Status(StatusCode::kIoError, path + ": cannot read image: " + stbi_failure_reason());
  }
  RgbImage image;
  image.width = w;
  image.height = h;
  image.rgb.assign(data, data + static_cast<size_t>(w) * static_cast<size_t>(h) * 3);
  stbi_image_free(data);
  return image;
}

ImageStats measure_image(const RgbImage& image, const PixelRect& region,
                         const std::vector<PixelRect>& excluded, const uint8_t background[3]) {
  ImageStats stats;
  std::unordered_set<uint32_t> colors;
  const int x1 = std::min(region.x1, image.width), y1 = std::min(region.y1, image.height);
  for (int y = std::max(region.y0, 0); y < y1; ++y) {
    for (int x = std::max(region.x0, 0); x < x1; ++x) {
      if (std::any_of(excluded.begin(), excluded.end(),
                      [x, y](const PixelRect& r) { return inside(r, x, y); })) {
        continue;
      }
      const uint8_t* p = &image.rgb[(static_cast<size_t>(y) * image.width + x) * 3];
      ++stats.pixels;
      colors.insert(static_cast<uint32_t>(p[0]) << 16 | static_cast<uint32_t>(p[1]) << 8 | p[2]);
      const int diff = std::abs(p[0] - background[0]) + std::abs(p[1] - background[1]) +
                       std::abs(p[2] - background[2]);
      if (diff > 6) ++stats.non_background;
      const int label = classify(p[0], p[1], p[2]);
      if (label >= 0) ++stats.label_pixels[static_cast<size_t>(label)];
    }
  }
  stats.distinct_colors = colors.size();
  return stats;
}

}  // namespace sww::viewer
