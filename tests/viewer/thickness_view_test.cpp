// The thickness view's data: the map and the prediction the viewer measures once per model are
// those of metrics/thickness.h and retile/length_prediction.h, the shares follow L, and the size
// search's bracket of L comes from its trials.
#include "thickness_view.h"

#include <gtest/gtest.h>

#include <cmath>

#include "model_pipeline.h"
#include "support/test_support.h"

namespace sww::viewer {
namespace {

// The thin CAD plate (bars 0.1 wide, 0.04 thick, genus 12), loaded as the viewer loads it.
LoadedModel thin_plate() {
  JobProgress progress;
  Result<LoadedModel> model =
      load_model((test::assets_dir() / "cad" / "thin_plate_g12.obj").string(), progress);
  EXPECT_TRUE(model.is_ok()) << model.status().message();
  return model.is_ok() ? std::move(*model) : LoadedModel{};
}

TEST(ThicknessView, IsTheMapAndThePredictionOfM) {
  const LoadedModel model = thin_plate();
  ASSERT_GT(model.mesh.num_triangles(), 0u);
  JobProgress progress;
  Result<ThicknessView> view = measure_thickness_view(model.mesh, progress);
  ASSERT_TRUE(view.is_ok()) << view.status().message();
  Result<std::vector<double>> map = thickness_map(model.mesh);
  ASSERT_TRUE(map.is_ok());
  EXPECT_EQ(view->thickness, *map);
  Result<LengthPrediction> prediction = predict_largest_length(model.mesh);
  ASSERT_TRUE(prediction.is_ok());
  ASSERT_TRUE(view->predicted) << view->prediction_error;
  EXPECT_EQ(view->prediction.edge_length, prediction->edge_length);
  EXPECT_EQ(view->prediction.thickness, prediction->thickness);
  // A closed plate: every vertex has a thickness, the prediction is set by it (genus 12).
  EXPECT_EQ(view->vertices_without, 0u);
  EXPECT_EQ(view->prediction.edge_length, view->prediction.thickness_limit);
  EXPECT_EQ(view->prediction.genus, 12);
  EXPECT_NEAR(view->prediction.thickness, 0.041, 0.004);
  EXPECT_EQ(panel_length_text(view->prediction.edge_length), "0.04297");
}

TEST(ThicknessView, SharesFollowL) {
  const LoadedModel model = thin_plate();
  ASSERT_GT(model.mesh.num_triangles(), 0u);
  JobProgress progress;
  Result<ThicknessView> view = measure_thickness_view(model.mesh, progress);
  ASSERT_TRUE(view.is_ok());
  // The plate is 0.04 thick: all of it thicker than L = 0.01, nearly all thinner than 0.08.
  const ThicknessShares fine = thickness_shares(model.mesh, view->thickness, 0.01);
  const ThicknessShares mid = thickness_shares(model.mesh, view->thickness, 0.045);
  const ThicknessShares coarse = thickness_shares(model.mesh, view->thickness, 0.08);
  EXPECT_EQ(fine.thinner, 0.0);
  EXPECT_GT(coarse.thinner, 0.9);
  EXPECT_LE(fine.thinner, mid.thinner);
  EXPECT_LE(mid.thinner, coarse.thinner);
  for (const ThicknessShares& s : {fine, mid, coarse}) {
    EXPECT_NEAR(s.thinner + s.without + s.thicker, 1.0, 1e-12);
    EXPECT_EQ(s.without, 0.0);
  }
  // Vertices without a thickness count apart.
  std::vector<double> none(view->thickness.size(), kNoThickness);
  EXPECT_NEAR(thickness_shares(model.mesh, none, 0.05).without, 1.0, 1e-12);
}

TEST(ThicknessView, SearchBracketOfL) {
  std::vector<SwingWrapperTrial> trials(4);
  trials[0].requested_length = 0.08;  // failed
  trials[1].requested_length = 0.04;
  trials[1].ok = true;
  trials[2].requested_length = 0.06;  // failed
  trials[3].requested_length = 0.05;
  trials[3].ok = true;
  const LengthBracket bracket = search_length_bracket(trials);
  EXPECT_EQ(bracket.largest_retiled, 0.05);
  EXPECT_EQ(bracket.smallest_failed, 0.06);
  const LengthBracket none = search_length_bracket({});
  EXPECT_EQ(none.largest_retiled, 0.0);
  EXPECT_EQ(none.smallest_failed, 0.0);
}

}  // namespace
}  // namespace sww::viewer
