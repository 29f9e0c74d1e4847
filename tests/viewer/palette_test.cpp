// View colours: distinct label colours, histogram, triangloid colours and the error scale.
#include "palette.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <tuple>

namespace sww::viewer {
namespace {

TEST(Palette, LabelColoursAreDistinctAndNotGrey) {
  std::set<std::tuple<int, int, int>> seen;
  for (const Rgba8& c : clers_palette()) {
    EXPECT_TRUE(seen.insert({c.r, c.g, c.b}).second);
    const int spread = std::max({c.r, c.g, c.b}) - std::min({c.r, c.g, c.b});
    EXPECT_GT(spread, 100) << "label colours must be far from grey";
  }
}

TEST(Palette, HistogramAndFaceColours) {
  const std::vector<Clers> labels = {Clers::kC, Clers::kC, Clers::kR, Clers::kE, Clers::kM};
  const auto counts = clers_histogram(labels);
  EXPECT_EQ(counts[0], 2u);
  EXPECT_EQ(counts[static_cast<size_t>(Clers::kR)], 1u);
  EXPECT_EQ(counts[static_cast<size_t>(Clers::kL)], 0u);
  EXPECT_EQ(counts[static_cast<size_t>(Clers::kM)], 1u);
  const std::vector<Rgba8> colors = clers_face_colors(labels);
  ASSERT_EQ(colors.size(), labels.size());
  EXPECT_EQ(colors[2], clers_color(Clers::kR));
}

TEST(Palette, DecoderLabelsFirstFacesAsCSplitPartsApart) {
  const std::vector<uint8_t> labels = {kFirstFaceLabel, 0, 3, kSplitFaceLabel, kSplitFaceLabel, 5};
  size_t split = 0;
  const auto counts = face_label_histogram(labels, &split);
  EXPECT_EQ(counts[static_cast<size_t>(Clers::kC)], 2u);
  EXPECT_EQ(counts[static_cast<size_t>(Clers::kR)], 1u);
  EXPECT_EQ(counts[static_cast<size_t>(Clers::kM)], 1u);
  EXPECT_EQ(split, 2u);
  const std::vector<Rgba8> colors = face_label_colors(labels);
  ASSERT_EQ(colors.size(), labels.size());
  EXPECT_EQ(colors[0], clers_color(Clers::kC));
  EXPECT_EQ(colors[2], clers_color(Clers::kR));
  EXPECT_EQ(colors[3], split_face_color());
  // The split colour is a label colour like the others: far from grey and from each of them.
  const Rgba8 s = split_face_color();
  EXPECT_GT(std::max({s.r, s.g, s.b}) - std::min({s.r, s.g, s.b}), 100);
  for (const Rgba8& c : clers_palette()) {
    EXPECT_GT(std::abs(c.r - s.r) + std::abs(c.g - s.g) + std::abs(c.b - s.b), 100);
  }
  EXPECT_EQ(face_label_color(200), (Rgba8{255, 0, 255, 255}));
}

TEST(Palette, NeighbouringTriangloidsDiffer) {
  for (int32_t id = 0; id < 200; ++id) {
    const Rgba8 a = triangloid_color(id), b = triangloid_color(id + 1);
    EXPECT_GT(std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b), 30) << id;
  }
  EXPECT_EQ(triangloid_color(-1), (Rgba8{200, 200, 200, 255}));
}

TEST(Palette, ErrorScaleEndsAndMissingValues) {
  EXPECT_LT(error_color(0.0).r, 60);
  EXPECT_GT(error_color(0.0).b, 120);
  EXPECT_GT(error_color(1.0).r, 200);
  EXPECT_EQ(error_color(2.0), error_color(1.0));
  EXPECT_EQ(error_color(std::nan("")), (Rgba8{255, 0, 255, 255}));
  const std::vector<Rgba8> colors = error_vertex_colors({0.0, 0.5, 1.0, std::nan("")}, 1.0);
  EXPECT_EQ(colors[0], error_color(0.0));
  EXPECT_EQ(colors[2], error_color(1.0));
  EXPECT_EQ(colors[3], error_color(-1.0));
}

// The thickness view's scale: reds below 1 (thinner than L), blues from 1 up, the two halves
// apart at 1, saturated at its ends; grey where there is no thickness.
TEST(Palette, ThicknessScaleStepsAtOne) {
  const auto reddish = [](Rgba8 c) { return c.r > c.g + 60 && c.r > c.b + 60; };
  const auto bluish = [](Rgba8 c) { return c.b > c.r + 30 && c.b > c.g + 10; };
  for (double ratio : {0.1, 0.25, 0.5, 0.9, 0.999}) {
    EXPECT_TRUE(reddish(thickness_ratio_color(ratio))) << ratio;
  }
  for (double ratio : {1.0, 1.001, 2.0, 4.0, 10.0}) {
    EXPECT_TRUE(bluish(thickness_ratio_color(ratio))) << ratio;
  }
  // Darker towards the ends, saturated beyond them.
  EXPECT_LT(thickness_ratio_color(0.3).g, thickness_ratio_color(0.9).g);
  EXPECT_LT(thickness_ratio_color(3.0).r, thickness_ratio_color(1.1).r);
  EXPECT_EQ(thickness_ratio_color(0.01), thickness_ratio_color(kThicknessRatioLow));
  EXPECT_EQ(thickness_ratio_color(100.0), thickness_ratio_color(kThicknessRatioHigh));
  // No thickness: neutral grey, neither half; a bad ratio magenta.
  const Rgba8 grey = no_thickness_color();
  EXPECT_EQ(grey.r, grey.g);
  EXPECT_EQ(grey.g, grey.b);
  EXPECT_EQ(thickness_ratio_color(kNoThickness), grey);
  EXPECT_EQ(thickness_ratio_color(std::nan("")), (Rgba8{255, 0, 255, 255}));
  // Per vertex at L = 0.1: the ratio is thickness / L.
  const std::vector<Rgba8> colors = thickness_colors({0.05, 0.2, kNoThickness}, 0.1);
  ASSERT_EQ(colors.size(), 3u);
  EXPECT_EQ(colors[0], thickness_ratio_color(0.5));
  EXPECT_EQ(colors[1], thickness_ratio_color(2.0));
  EXPECT_EQ(colors[2], grey);
  EXPECT_EQ(thickness_colors({0.05}, 0.0)[0], grey);
}

}  // namespace
}  // namespace sww::viewer
