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

}  // namespace
}  // namespace sww::viewer
