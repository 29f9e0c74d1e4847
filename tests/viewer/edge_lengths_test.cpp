// L_g per vertex and per face of a retiling, and the L_g view's colour scale.
#include "edge_lengths.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "palette.h"
#include "support/test_support.h"

namespace sww::viewer {
namespace {

// Two components' first faces (vertices 0-2 and 5-7), C vertices 3, 4 and 8, and a hole's dummy
// vertex 9 with its hole face.
RetileResult hand_made_result() {
  RetileResult r;
  r.edge_length = 2.0;
  r.mesh.positions.assign(10, glm::dvec3(0.0));
  r.mesh.triangles = {{0, 1, 2}, {0, 2, 3}, {3, 2, 4}, {5, 6, 7}, {5, 7, 8}, {8, 7, 9}};
  r.starts_component = {1, 0, 0, 1, 0, 0};
  r.hole_faces = {0, 0, 0, 0, 0, 1};
  r.dummy_vertices.assign(10, 0);
  r.dummy_vertices[9] = 1;
  r.c_lengths = {1.0, 3.0, 4.0};
  return r;
}

TEST(EdgeLengths, CVerticesTakeTheirLengthsInOrderOthersTakeL) {
  const Result<std::vector<double>> lengths = vertex_edge_lengths(hand_made_result());
  ASSERT_TRUE(lengths.is_ok()) << lengths.status().message();
  const std::vector<double> expected = {2, 2, 2, 1, 3, 2, 2, 2, 4, 2};
  EXPECT_EQ(*lengths, expected);
}

TEST(EdgeLengths, FaceRatiosSkipHoleFaces) {
  const RetileResult r = hand_made_result();
  const std::vector<double> ratios = face_length_ratios(r, *vertex_edge_lengths(r));
  ASSERT_EQ(ratios.size(), 5u);  // the hole face is not delivered
  EXPECT_DOUBLE_EQ(ratios[0], 1.0);
  EXPECT_DOUBLE_EQ(ratios[1], (2 + 2 + 1) / 3.0 / 2.0);
  EXPECT_DOUBLE_EQ(ratios[2], (1 + 2 + 3) / 3.0 / 2.0);
  EXPECT_DOUBLE_EQ(ratios[4], (2 + 2 + 4) / 3.0 / 2.0);
}

TEST(EdgeLengths, CountMismatchIsAnError) {
  RetileResult r = hand_made_result();
  r.c_lengths.pop_back();
  const Result<std::vector<double>> lengths = vertex_edge_lengths(r);
  ASSERT_FALSE(lengths.is_ok());
  EXPECT_EQ(lengths.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(lengths.status().message().find("3 C vertices and 2 lengths"), std::string::npos)
      << lengths.status().message();
}

// On a real adaptive retiling each C face's tip (its newest vertex) stands L_g·√3/2 from the
// gate's midpoint, with L_g the length the mapping gives that vertex: the order is right.
void expect_tip_heights_match(const std::string& asset) {
  SCOPED_TRACE(asset);
  Result<IndexedMesh> mesh =
      load_mesh((test::assets_dir() / asset).string(), LoadOptions{}, nullptr);
  ASSERT_TRUE(mesh.is_ok()) << mesh.status().message();
  RetileOptions options;
  options.edge_length = edge_length_for_triangles(*mesh, 600);
  options.angle_bits = 12;
  options.adapt.strength = 0.8;
  Result<RetileResult> r = retile(*mesh, options);
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  ASSERT_TRUE(r->sizing.enabled());
  const Result<std::vector<double>> lengths = vertex_edge_lengths(*r);
  ASSERT_TRUE(lengths.is_ok()) << lengths.status().message();
  const auto [lo, hi] = std::minmax_element(r->c_lengths.begin(), r->c_lengths.end());
  EXPECT_GT(*hi / *lo, 1.2) << "the field should vary at strength 0.8";
  size_t checked = 0, c_vertex = 0;
  for (size_t f = 0; f < r->mesh.num_triangles(); ++f) {
    const Triangle& t = r->mesh.triangles[f];
    const uint32_t tip = std::max({t[0], t[1], t[2]});
    const bool is_c = r->face_labels[f] == Clers::kC && !r->starts_component[f] &&
                      (r->dummy_vertices.empty() || !r->dummy_vertices[tip]);
    if (!is_c) continue;
    const bool on_boundary = !r->height_codes.empty() && r->height_codes[c_vertex] != 0;
    ++c_vertex;
    if (on_boundary) continue;
    const int i = tip == t[0] ? 0 : (tip == t[1] ? 1 : 2);
    const glm::dvec3 mid =
        0.5 * (r->mesh.positions[t[(i + 1) % 3]] + r->mesh.positions[t[(i + 2) % 3]]);
    const double height = glm::length(r->mesh.positions[tip] - mid);
    EXPECT_NEAR(height, (*lengths)[tip] * std::sqrt(3.0) / 2.0, 1e-6 * r->edge_length) << f;
    ++checked;
  }
  EXPECT_EQ(c_vertex, r->c_lengths.size());
  EXPECT_GT(checked, 100u);
  const std::vector<double> ratios = face_length_ratios(*r, *lengths);
  EXPECT_EQ(ratios.size(), without_holes(*r).num_triangles());
}

TEST(EdgeLengths, MatchesTheTipHeightsOfARealRetiling) {
  expect_tip_heights_match("torus_g2.obj");
  expect_tip_heights_match("sphere_3holes.obj");
}

TEST(LengthRatioColour, DivergesFromWhiteAtL) {
  const Rgba8 equal = length_ratio_color(1.0, 2.0);
  EXPECT_GT(std::min({equal.r, equal.g, equal.b}), 240);
  const Rgba8 shorter = length_ratio_color(0.5, 2.0), longer = length_ratio_color(2.0, 2.0);
  EXPECT_GT(shorter.b, shorter.r + 80);
  EXPECT_GT(longer.r, longer.b + 80);
  // Symmetric on the log scale, saturated beyond the span, white when the span is 1.
  const Rgba8 a = length_ratio_color(0.8, 2.0), b = length_ratio_color(1.25, 2.0);
  EXPECT_NEAR(255 - a.r, 255 - b.b, 40);
  EXPECT_EQ(length_ratio_color(8.0, 2.0), longer);
  EXPECT_EQ(length_ratio_color(1.7, 1.0), equal);
  EXPECT_EQ(length_ratio_color(std::nan(""), 2.0), (Rgba8{255, 0, 255, 255}));
  EXPECT_EQ(length_ratio_color(0.0, 2.0), (Rgba8{255, 0, 255, 255}));
}

TEST(LengthRatioColour, SpanCoversBothEnds) {
  EXPECT_DOUBLE_EQ(length_ratio_span({}), 1.0);
  EXPECT_DOUBLE_EQ(length_ratio_span({1.0, 1.5, 0.8}), 1.5);
  EXPECT_DOUBLE_EQ(length_ratio_span({1.0, 1.2, 0.5}), 2.0);
  const std::vector<Rgba8> colors = length_ratio_colors({0.5, 1.0, 2.0}, 2.0);
  ASSERT_EQ(colors.size(), 3u);
  EXPECT_EQ(colors[1], length_ratio_color(1.0, 2.0));
}

}  // namespace
}  // namespace sww::viewer
