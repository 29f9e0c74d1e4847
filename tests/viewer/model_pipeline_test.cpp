// The viewer's work: L from the target size, loading and coding a model, retiling it.
#include "model_pipeline.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/test_support.h"

namespace sww::viewer {
namespace {

TEST(ModelPipeline, EdgeLengthFollowsThePaperFormula) {
  // L = 4 sqrt(A / (S sqrt 3)), S in bits.
  EXPECT_NEAR(edge_length_for_size(10.0, 1000), 4.0 * std::sqrt(10.0 / (8000.0 * std::sqrt(3.0))),
              1e-15);
  // Four times the size halves L.
  EXPECT_NEAR(edge_length_for_size(3.0, 4000) * 2.0, edge_length_for_size(3.0, 1000), 1e-15);
  EXPECT_EQ(edge_length_for_size(0.0, 1000), 0.0);
  EXPECT_EQ(edge_length_for_size(1.0, 0), 0.0);
  // At that L, equilateral triangles of side L cover A with S / 4 triangles (4 bits each).
  const double area = 5.0, L = edge_length_for_size(area, 2000);
  EXPECT_NEAR(expected_retile_triangles(area, L), 16000.0 / 4.0, 1e-6);
}

TEST(ModelPipeline, EntropyOfCounts) {
  EXPECT_DOUBLE_EQ(entropy_bytes({}), 0.0);
  EXPECT_DOUBLE_EQ(entropy_bytes({8, 0, 0, 0, 0, 0}), 0.0);
  EXPECT_DOUBLE_EQ(entropy_bytes({8, 8, 0, 0, 0, 0}), 2.0);  // 16 symbols x 1 bit
}

TEST(ModelPipeline, LoadsEncodesAndMeasuresAnAsset) {
  JobProgress progress;
  Result<LoadedModel> model = load_model((test::assets_dir() / "torus_g1.obj").string(), progress);
  ASSERT_TRUE(model.is_ok()) << model.status().message();
  EXPECT_EQ(model->mesh.num_triangles(), 3072u);
  EXPECT_EQ(model->decoded.num_triangles(), 3072u);
  EXPECT_EQ(model->decoded_distances.size(), model->decoded.num_vertices());
  EXPECT_GT(model->swg->size(), 100u);
  EXPECT_EQ(model->lossless.total_bytes, model->swg->size());
  // 12-bit quantization: small but non-zero error.
  EXPECT_GT(model->decoded_distance.symmetric.max_pct, 0.0);
  EXPECT_LT(model->decoded_distance.symmetric.max_pct, 0.1);
  EXPECT_GT(model->area, 0.0);
  EXPECT_FLOAT_EQ(progress.fraction(), 1.0f);
}

TEST(ModelPipeline, BadFilesAreErrorsNotCrashes) {
  JobProgress progress;
  for (const char* name : {"broken/nonmanifold_edge.obj", "broken/truncated.ply",
                           "broken/nan_coord.obj", "does_not_exist.obj"}) {
    Result<LoadedModel> model = load_model((test::assets_dir() / name).string(), progress);
    ASSERT_FALSE(model.is_ok()) << name;
    EXPECT_NE(model.status().message().find(name), std::string::npos) << model.status().message();
  }
}

TEST(ModelPipeline, CancelStopsLoading) {
  JobProgress progress;
  progress.cancel();
  Result<LoadedModel> model = load_model((test::assets_dir() / "torus_g1.obj").string(), progress);
  ASSERT_FALSE(model.is_ok());
  EXPECT_EQ(model.status().code(), StatusCode::kCancelled);
}

TEST(ModelPipeline, RetilesAnAssetOrSaysWhyNot) {
  JobProgress progress;
  Result<LoadedModel> model = load_model((test::assets_dir() / "torus_g1.obj").string(), progress);
  ASSERT_TRUE(model.is_ok());
  RetileSettings settings;
  settings.target_bytes = 500;
  Result<RetiledModel> retiled = retile_model(*model, settings, progress);
  if (!have_retiler()) {
    ASSERT_FALSE(retiled.is_ok());
    EXPECT_EQ(retiled.status().code(), StatusCode::kUnsupported);
    return;
  }
  ASSERT_TRUE(retiled.is_ok()) << retiled.status().message();
  EXPECT_DOUBLE_EQ(retiled->edge_length, edge_length_for_size(model->area, 500));
  EXPECT_GT(retiled->mesh.num_triangles(), 0u);
  EXPECT_EQ(retiled->labels.size(), retiled->mesh.num_triangles());
  size_t total = 0;
  for (size_t c : retiled->histogram) total += c;
  EXPECT_EQ(total, retiled->labels.size());
  if (retiled->finished) {
    EXPECT_TRUE(retiled->measured);
    EXPECT_EQ(retiled->vertex_distances.size(), retiled->mesh.num_vertices());
    EXPECT_FALSE(retiled->failure.has_value());
  } else {
    ASSERT_TRUE(retiled->failure.has_value());
    EXPECT_FALSE(retiled->failure_message.empty());
  }
}

}  // namespace
}  // namespace sww::viewer
