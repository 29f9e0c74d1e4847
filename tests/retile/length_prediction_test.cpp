// Tests of the predicted largest L (retile/length_prediction.h) against find_largest_length()
// on generated tori and plates with holes, and of the thickness a retiling failure reports.
#include "retile/length_prediction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "mesh/mesh_io.h"
#include "metrics/thickness.h"
#include "retile/retiler.h"
#include "support/synthetic_meshes.h"
#include "support/test_support.h"

namespace sww {
namespace {

IndexedMesh load_asset(const std::string& name) {
  Result<IndexedMesh> mesh = load_mesh((test::assets_dir() / name).string(), {}, nullptr);
  EXPECT_TRUE(mesh.is_ok()) << mesh.status().message();
  return mesh.is_ok() ? *mesh : IndexedMesh{};
}

// The largest L find_largest_length() finds from the L of 1,000 triangles, as
// sww_thickness_bench's table does.
double found_length(const IndexedMesh& mesh) {
  RetileOptions options;
  options.edge_length = edge_length_for_triangles(mesh, 1000);
  Result<LargestLength> found = find_largest_length(mesh, options);
  EXPECT_TRUE(found.is_ok()) << found.status().message();
  return found.is_ok() ? found->edge_length : 0;
}

class PredictionOnAssets : public ::testing::TestWithParam<const char*> {};

TEST_P(PredictionOnAssets, WithinAQuarterOfTheFoundLength) {
  const IndexedMesh mesh = load_asset(GetParam());
  Result<LengthPrediction> predicted = predict_largest_length(mesh);
  ASSERT_TRUE(predicted.is_ok()) << predicted.status().message();
  EXPECT_GT(predicted->genus, 0);
  EXPECT_LT(predicted->thickness_limit, predicted->size_limit);  // the handles limit L here
  const double found = found_length(mesh);
  ASSERT_GT(found, 0);
  EXPECT_NEAR(predicted->edge_length / found, 1.0, 0.25)
      << "predicted " << predicted->edge_length << ", found " << found;
}

INSTANTIATE_TEST_SUITE_P(ToriAndPlates, PredictionOnAssets,
                         ::testing::Values("torus_g1.obj", "torus_g2.obj", "cad/bracket_g4.obj",
                                           "cad/plate_g20.obj"),
                         [](const ::testing::TestParamInfo<const char*>& param) {
                           std::string name = param.param;
                           name = name.substr(name.rfind('/') + 1);
                           return name.substr(0, name.find('.'));
                         });

// Two shared models of genus 0, where the size decides (the bunny: 0.98 of the found L; spot:
// 1.24).
TEST(LengthPrediction, SharedModelsWithinAQuarter) {
  for (const char* name : {"spot.obj", "glmark2-bunny.obj"}) {
    SWW_REQUIRE_MODEL(path, name);
    Result<IndexedMesh> mesh = load_mesh(path.string(), {}, nullptr);
    ASSERT_TRUE(mesh.is_ok()) << mesh.status().message();
    Result<LengthPrediction> predicted = predict_largest_length(*mesh);
    ASSERT_TRUE(predicted.is_ok()) << predicted.status().message();
    EXPECT_EQ(predicted->genus, 0) << name;
    EXPECT_DOUBLE_EQ(predicted->edge_length, predicted->size_limit) << name;
    const double found = found_length(*mesh);
    ASSERT_GT(found, 0) << name;
    EXPECT_NEAR(predicted->edge_length / found, 1.0, 0.25)
        << name << ": predicted " << predicted->edge_length << ", found " << found;
  }
}

TEST(LengthPrediction, GenusZeroIsLimitedBySizeAlone) {
  const IndexedMesh sphere = test::sphere(4);
  Result<LengthPrediction> p = predict_largest_length(sphere);
  ASSERT_TRUE(p.is_ok());
  EXPECT_EQ(p->genus, 0);
  EXPECT_EQ(p->thickness_limit, kNoThickness);
  EXPECT_NEAR(p->thickness, 2.0, 0.1);
  EXPECT_DOUBLE_EQ(p->edge_length, p->size_limit);
  EXPECT_NEAR(p->measured_fraction, 1.0, 1e-12);
}

TEST(LengthPrediction, SmallestComponentAndThinTorusSetIt) {
  // A unit sphere beside a torus whose tube is 0.1 across: the torus's L, pi / 3 * 0.1.
  const IndexedMesh mesh =
      test::merged(test::sphere(3), test::torus(96, 16, 1.0, 0.05), glm::dvec3(4, 0, 0));
  Result<LengthPrediction> p = predict_largest_length(mesh);
  ASSERT_TRUE(p.is_ok());
  EXPECT_EQ(p->component, 1u);
  EXPECT_EQ(p->genus, 1);
  EXPECT_NEAR(p->thickness, 0.1, 0.005);
  EXPECT_NEAR(p->edge_length, kThicknessToLength * p->thickness, 1e-12);
}

TEST(LengthPrediction, OpenSheetAndBadMaps) {
  const IndexedMesh sheet = test::make_square(0, 0, 1, 1, 0, 8);
  Result<LengthPrediction> p = predict_largest_length(sheet);
  ASSERT_TRUE(p.is_ok());
  EXPECT_EQ(p->thickness, kNoThickness);
  EXPECT_EQ(p->measured_fraction, 0.0);
  EXPECT_DOUBLE_EQ(p->edge_length, std::sqrt(4 / (std::sqrt(3.0) * kFewestTriangles)));
  EXPECT_EQ(predict_largest_length(sheet, {1.0}).status().code(), StatusCode::kInvalidArgument);
}

TEST(RetileFailureThickness, TheMessageSaysHowThickThePartIs) {
  // A torus whose tube is 0.1 across, retiled at L = 0.5: the circle crosses the tube.
  const IndexedMesh mesh = test::torus(96, 16, 1.0, 0.05);
  RetileOptions options;
  options.edge_length = 0.5;
  RetileFailure failure;
  Result<RetileResult> r = retile(mesh, options, &failure);
  ASSERT_FALSE(r.is_ok());
  ASSERT_EQ(r.status().code(), StatusCode::kRetileFailure);
  EXPECT_DOUBLE_EQ(failure.edge_length, 0.5);
  EXPECT_NEAR(failure.thickness, 0.1, 0.01);
  EXPECT_NE(failure.message().find(" thick here, L = 0.5"), std::string::npos) << failure.message();
  EXPECT_EQ(r.status().message(), failure.message());
  // A Retiler on its own leaves it unknown, and measure_failure_thickness() fills it.
  Result<std::unique_ptr<Retiler>> retiler = Retiler::create(mesh, options);
  ASSERT_TRUE(retiler.is_ok());
  ASSERT_EQ((*retiler)->run().code(), StatusCode::kRetileFailure);
  RetileFailure alone = *(*retiler)->failure();
  EXPECT_EQ(alone.thickness, std::numeric_limits<double>::infinity());
  EXPECT_EQ(alone.message().find("thick here"), std::string::npos);
  measure_failure_thickness(mesh, &alone);
  EXPECT_NEAR(alone.thickness, 0.1, 0.01);
}

}  // namespace
}  // namespace sww
