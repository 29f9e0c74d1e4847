// View colours (see palette.h).
#include "palette.h"

#include <algorithm>
#include <cmath>

namespace sww::viewer {
namespace {

Rgba8 from_float(float r, float g, float b) {
  const auto to8 = [](float v) {
    return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
  };
  return Rgba8{to8(r), to8(g), to8(b), 255};
}

// HSV to RGB, h in [0, 1).
Rgba8 hsv(float h, float s, float v) {
  const float h6 = (h - std::floor(h)) * 6.0f;
  const int sector = static_cast<int>(h6) % 6;
  const float f = h6 - std::floor(h6);
  const float p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  switch (sector) {
    case 0:
      return from_float(v, t, p);
    case 1:
      return from_float(q, v, p);
    case 2:
      return from_float(p, v, t);
    case 3:
      return from_float(p, q, v);
    case 4:
      return from_float(t, p, v);
    default:
      return from_float(v, p, q);
  }
}

}  // namespace

const std::array<Rgba8, kNumClersSymbols>& clers_palette() {
  static const std::array<Rgba8, kNumClersSymbols> palette = {
      Rgba8{220, 60, 50, 255},   // C: red
      Rgba8{60, 180, 75, 255},   // L: green
      Rgba8{245, 200, 30, 255},  // E: yellow
      Rgba8{50, 110, 230, 255},  // R: blue
      Rgba8{180, 70, 220, 255},  // S: purple
      Rgba8{20, 220, 220, 255},  // M: cyan
  };
  return palette;
}

Rgba8 clers_color(Clers label) {
  return clers_palette()[static_cast<size_t>(label)];
}

const char* clers_legend(Clers label) {
  switch (label) {
    case Clers::kC:
      return "C  new vertex";
    case Clers::kL:
      return "L  snapped left";
    case Clers::kE:
      return "E  closes a loop";
    case Clers::kR:
      return "R  snapped right";
    case Clers::kS:
      return "S  splits the border";
    case Clers::kM:
      return "M  handle merge";
  }
  return "?";
}

std::vector<Rgba8> clers_face_colors(const std::vector<Clers>& labels) {
  std::vector<Rgba8> colors(labels.size());
  std::transform(labels.begin(), labels.end(), colors.begin(), clers_color);
  return colors;
}

Rgba8 split_face_color() {
  return Rgba8{255, 130, 180, 255};  // pink: between C's red and S's purple, lighter than both
}

Rgba8 face_label_color(uint8_t label) {
  if (label < kNumClersSymbols) return clers_color(static_cast<Clers>(label));
  if (label == kFirstFaceLabel) return clers_color(Clers::kC);
  if (label == kSplitFaceLabel) return split_face_color();
  return Rgba8{255, 0, 255, 255};
}

std::vector<Rgba8> face_label_colors(const std::vector<uint8_t>& labels) {
  std::vector<Rgba8> colors(labels.size());
  std::transform(labels.begin(), labels.end(), colors.begin(), face_label_color);
  return colors;
}

std::array<size_t, kNumClersSymbols> face_label_histogram(const std::vector<uint8_t>& labels,
                                                          size_t* split_faces) {
  std::array<size_t, kNumClersSymbols> histogram{};
  size_t split = 0;
  for (uint8_t label : labels) {
    if (label < kNumClersSymbols) {
      ++histogram[label];
    } else if (label == kFirstFaceLabel) {
      ++histogram[static_cast<size_t>(Clers::kC)];
    } else if (label == kSplitFaceLabel) {
      ++split;
    }
  }
  if (split_faces != nullptr) *split_faces = split;
  return histogram;
}

std::array<size_t, kNumClersSymbols> clers_histogram(const std::vector<Clers>& labels) {
  std::array<size_t, kNumClersSymbols> counts{};
  for (Clers label : labels) ++counts[static_cast<size_t>(label)];
  return counts;
}

Rgba8 triangloid_color(int32_t id) {
  if (id < 0) return Rgba8{200, 200, 200, 255};
  constexpr float kGoldenRatioConjugate = 0.618033988749895f;
  const float hue = std::fmod(static_cast<float>(id) * kGoldenRatioConjugate, 1.0f);
  const float saturation = (id % 3 == 0) ? 0.55f : (id % 3 == 1 ? 0.75f : 0.40f);
  const float value = (id % 2 == 0) ? 0.95f : 0.75f;
  return hsv(hue, saturation, value);
}

std::vector<Rgba8> triangloid_face_colors(const std::vector<int32_t>& ids) {
  std::vector<Rgba8> colors(ids.size());
  std::transform(ids.begin(), ids.end(), colors.begin(), triangloid_color);
  return colors;
}

Rgba8 error_color(double t) {
  if (!(t >= 0.0)) return Rgba8{255, 0, 255, 255};
  // Control points of the scale, evenly spaced in t.
  static constexpr float kStops[5][3] = {
      {0.10f, 0.15f, 0.60f}, {0.05f, 0.65f, 0.85f}, {0.20f, 0.80f, 0.25f},
      {0.98f, 0.85f, 0.10f}, {0.90f, 0.10f, 0.08f},
  };
  const float x = static_cast<float>(std::min(t, 1.0)) * 4.0f;
  const int i = std::min(static_cast<int>(x), 3);
  const float f = x - static_cast<float>(i);
  return from_float(kStops[i][0] + (kStops[i + 1][0] - kStops[i][0]) * f,
                    kStops[i][1] + (kStops[i + 1][1] - kStops[i][1]) * f,
                    kStops[i][2] + (kStops[i + 1][2] - kStops[i][2]) * f);
}

std::vector<Rgba8> error_vertex_colors(const std::vector<double>& distances, double max_distance) {
  std::vector<Rgba8> colors(distances.size());
  const double scale = max_distance > 0.0 ? 1.0 / max_distance : 0.0;
  for (size_t i = 0; i < distances.size(); ++i) {
    const double d = distances[i];
    colors[i] = std::isnan(d) ? error_color(-1.0) : error_color(d * scale);
  }
  return colors;
}

Rgba8 length_ratio_color(double ratio, double span) {
  if (!(ratio > 0.0) || !std::isfinite(ratio)) return Rgba8{255, 0, 255, 255};
  const double log_span = span > 1.0 ? std::log(span) : 0.0;
  const double t = log_span > 0.0 ? std::clamp(std::log(ratio) / log_span, -1.0, 1.0) : 0.0;
  // Blue, white and red ends (after Moreland's cool-warm map), linear on each half.
  static constexpr float kShort[3] = {0.23f, 0.30f, 0.75f};
  static constexpr float kEqual[3] = {0.97f, 0.97f, 0.97f};
  static constexpr float kLong[3] = {0.71f, 0.02f, 0.15f};
  const float* end = t < 0.0 ? kShort : kLong;
  const auto f = static_cast<float>(std::abs(t));
  return from_float(kEqual[0] + (end[0] - kEqual[0]) * f, kEqual[1] + (end[1] - kEqual[1]) * f,
                    kEqual[2] + (end[2] - kEqual[2]) * f);
}

double length_ratio_span(const std::vector<double>& ratios) {
  double span = 1.0;
  for (double r : ratios) {
    if (!(r > 0.0) || !std::isfinite(r)) continue;
    span = std::max({span, r, 1.0 / r});
  }
  return span;
}

std::vector<Rgba8> length_ratio_colors(const std::vector<double>& ratios, double span) {
  std::vector<Rgba8> colors(ratios.size());
  for (size_t i = 0; i < ratios.size(); ++i) colors[i] = length_ratio_color(ratios[i], span);
  return colors;
}

Rgba8 thickness_ratio_color(double ratio) {
  if (!(ratio > 0.0)) return Rgba8{255, 0, 255, 255};
  if (std::isinf(ratio)) return no_thickness_color();
  // t in [-1, 1]: -1 at the low end, 0 at 1, 1 at the high end, on the log scale.
  const double t = ratio < 1.0 ? -std::log(ratio) / std::log(kThicknessRatioLow)
                               : std::log(ratio) / std::log(kThicknessRatioHigh);
  const auto f = static_cast<float>(std::min(std::abs(t), 1.0));
  // Thinner: salmon to dark red; thicker: pale blue to deep blue.
  static constexpr float kThinNear[3] = {0.96f, 0.50f, 0.40f};
  static constexpr float kThinFar[3] = {0.62f, 0.02f, 0.06f};
  static constexpr float kThickNear[3] = {0.70f, 0.80f, 0.96f};
  static constexpr float kThickFar[3] = {0.12f, 0.24f, 0.66f};
  const float* near = ratio < 1.0 ? kThinNear : kThickNear;
  const float* far = ratio < 1.0 ? kThinFar : kThickFar;
  return from_float(near[0] + (far[0] - near[0]) * f, near[1] + (far[1] - near[1]) * f,
                    near[2] + (far[2] - near[2]) * f);
}

Rgba8 no_thickness_color() {
  return Rgba8{150, 150, 150, 255};
}

std::vector<Rgba8> thickness_colors(const std::vector<double>& thickness, double edge_length) {
  std::vector<Rgba8> colors(thickness.size(), no_thickness_color());
  if (!(edge_length > 0.0)) return colors;
  for (size_t v = 0; v < thickness.size(); ++v) {
    if (std::isfinite(thickness[v])) colors[v] = thickness_ratio_color(thickness[v] / edge_length);
  }
  return colors;
}

}  // namespace sww::viewer
