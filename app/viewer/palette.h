// Colours of the views: one per clers label, one per triangloid, the error-map scale, the
// diverging L_g / L scale and the thickness / L scale.
//
// Label colours have clearly different hues and none is grey, so that a screenshot can be
// classified by chromaticity (r, g, b) / (r + g + b), which diffuse shading leaves unchanged:
// the shader multiplies each colour by a scalar light factor.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "sww.h"

namespace sww::viewer {

struct Rgba8 {
  uint8_t r = 0, g = 0, b = 0, a = 255;
  friend bool operator==(const Rgba8& x, const Rgba8& y) {
    return x.r == y.r && x.g == y.g && x.b == y.b && x.a == y.a;
  }
};

// C, L, E, R, S and M (handle merge), in Clers order.
const std::array<Rgba8, kNumClersSymbols>& clers_palette();
Rgba8 clers_color(Clers label);
// "C", "L", ... and a short description for the legend ("C: new vertex").
const char* clers_legend(Clers label);

// Per-face colours of M' from its labels.
std::vector<Rgba8> clers_face_colors(const std::vector<Clers>& labels);

// The decoder's face labels (StreamDecoder::labels()): a component's first face kFirstFaceLabel
// takes C's colour (the retiler labels it C too); a part the sharpener split off and appended
// (kSplitFaceLabel) has its own colour, since the labels do not say which face it came from
// (the face it was split from keeps its place and label). Other values are magenta.
Rgba8 split_face_color();
Rgba8 face_label_color(uint8_t label);
std::vector<Rgba8> face_label_colors(const std::vector<uint8_t>& labels);
// The number of faces with each Clers label (first faces counted as C, split parts not), and
// the split parts in `split_faces` when given.
std::array<size_t, kNumClersSymbols> face_label_histogram(const std::vector<uint8_t>& labels,
                                                          size_t* split_faces = nullptr);
// The number of faces with each label.
std::array<size_t, kNumClersSymbols> clers_histogram(const std::vector<Clers>& labels);

// A well-spread colour for triangloid `id` (golden-angle hue steps, alternating lightness, so
// that neighbours differ); id < 0 (not yet covered) is light grey.
Rgba8 triangloid_color(int32_t id);
std::vector<Rgba8> triangloid_face_colors(const std::vector<int32_t>& ids);

// The error-map scale: t in [0, 1] from dark blue through cyan, green and yellow to red; NaN or
// negative values map to magenta (no distance). Perceptually ordered, no grey.
Rgba8 error_color(double t);
// Per-vertex colours for `distances` scaled to [0, max_distance].
std::vector<Rgba8> error_vertex_colors(const std::vector<double>& distances, double max_distance);

// The L_g view's diverging scale on log(ratio), ratio = L_g / L: blue for shorter, white at 1,
// red for longer, saturated at 1 / span and span (span >= 1; span 1 makes everything white).
// Non-finite or non-positive ratios map to magenta.
Rgba8 length_ratio_color(double ratio, double span);
// The span that shows `ratios` in full: max(largest, 1 / smallest), at least 1.
double length_ratio_span(const std::vector<double>& ratios);
std::vector<Rgba8> length_ratio_colors(const std::vector<double>& ratios, double span);

// The thickness view's scale on log(ratio), ratio = thickness / L, from kThicknessRatioLow to
// kThicknessRatioHigh (saturated beyond): below 1, where the part is thinner than L, reds from
// light (just below 1) to dark (at the low end); from 1 up, blues from pale to deep. The step
// at 1 is the point of the view: the two halves never meet in one colour. A vertex without a
// thickness (kNoThickness: an open sheet, a rim) and a non-positive L are neutral grey,
// no_thickness_color(); non-positive or NaN ratios are magenta.
constexpr double kThicknessRatioLow = 0.25;
constexpr double kThicknessRatioHigh = 4.0;
Rgba8 thickness_ratio_color(double ratio);
Rgba8 no_thickness_color();
// Per vertex: thickness_ratio_color(thickness[v] / edge_length), or no_thickness_color().
std::vector<Rgba8> thickness_colors(const std::vector<double>& thickness, double edge_length);

}  // namespace sww::viewer
