// The viewer's work: loading and coding a model, coding it with SwingWrapper at a target size.
#include "model_pipeline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "codec/stream_decoder.h"
#include "support/test_support.h"

namespace sww::viewer {
namespace {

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

TEST(ModelPipeline, CodesAnAssetNearTheTargetSize) {
  JobProgress progress;
  Result<LoadedModel> model = load_model((test::assets_dir() / "torus_g1.obj").string(), progress);
  ASSERT_TRUE(model.is_ok());
  RetileSettings settings;
  settings.target_bytes = 1500;
  Result<RetiledModel> retiled = retile_model(*model, settings, progress);
  ASSERT_TRUE(retiled.is_ok()) << retiled.status().message();
  ASSERT_TRUE(retiled->encoded) << retiled->failure_message;
  EXPECT_FALSE(retiled->failure.has_value());
  // The real file: its size, the codec's split and L as decoded.
  ASSERT_NE(retiled->swg, nullptr);
  EXPECT_EQ(retiled->stats.total_bytes, retiled->swg->size());
  EXPECT_GT(retiled->stats.connectivity_bytes, 0u);
  EXPECT_GT(retiled->stats.geometry_bytes, 0u);
  EXPECT_LT(retiled->stats.connectivity_bytes + retiled->stats.geometry_bytes,
            retiled->stats.total_bytes);
  EXPECT_GT(retiled->stats.edge_length, 0.0);
  EXPECT_GT(retiled->requested_length, 0.0);
  ASSERT_FALSE(retiled->trials.empty());
  if (retiled->within_tolerance) {
    EXPECT_NEAR(static_cast<double>(retiled->swg->size()), 1500.0, 1500.0 * 0.03);
    EXPECT_TRUE(retiled->note.empty());
  } else {
    EXPECT_FALSE(retiled->note.empty());
  }
  // Automatic k: the codec's match to the first guess of L.
  EXPECT_EQ(retiled->stats.angle_bits,
            auto_angle_bits(paper_edge_length(model->area, 1500), model->bounds.diagonal()));
  // The views show the delivered M', one label per face; the file decodes to it.
  EXPECT_EQ(retiled->labels.size(), retiled->mesh.num_triangles());
  size_t total = 0;
  for (size_t c : retiled->histogram) total += c;
  EXPECT_EQ(total, retiled->labels.size());
  Result<IndexedMesh> decoded =
      decode_swg(*retiled->swg, {SharpenMode::kOff});  // M' itself, unsharpened
  ASSERT_TRUE(decoded.is_ok()) << decoded.status().message();
  EXPECT_EQ(decoded->num_triangles(), retiled->mesh.num_triangles());
  EXPECT_EQ(decoded->num_vertices(), retiled->mesh.num_vertices());
  EXPECT_FALSE(retiled->paths.empty());
  EXPECT_TRUE(retiled->measured);
  EXPECT_EQ(retiled->vertex_distances.size(), retiled->mesh.num_vertices());
  EXPECT_GT(retiled->distance.symmetric.rms_pct, 0.0);
  EXPECT_FLOAT_EQ(progress.fraction(), 1.0f);
}

// Length mode: the file at exactly L is `swingwrapper encode --length`'s
// (encode_mesh_swingwrapper() at that L), kept as the one trial, decoded and measured.
TEST(ModelPipeline, LengthModeCodesAtExactlyL) {
  JobProgress progress;
  Result<LoadedModel> model = load_model((test::assets_dir() / "torus_g1.obj").string(), progress);
  ASSERT_TRUE(model.is_ok());
  RetileSettings settings;
  settings.edge_length = edge_length_for_triangles(model->mesh, 800);
  Result<RetiledModel> retiled = retile_model(*model, settings, progress);
  ASSERT_TRUE(retiled.is_ok()) << retiled.status().message();
  ASSERT_TRUE(retiled->encoded) << retiled->failure_message;
  EXPECT_EQ(retiled->requested_length, settings.edge_length);
  ASSERT_EQ(retiled->trials.size(), 1u);
  EXPECT_TRUE(retiled->trials[0].ok);
  EXPECT_EQ(retiled->trials[0].requested_length, settings.edge_length);
  EXPECT_EQ(retiled->trials[0].bytes, retiled->swg->size());
  EXPECT_EQ(retiled->trials[0].angle_bits, retiled->stats.angle_bits);
  EXPECT_TRUE(retiled->within_tolerance);  // no target to miss
  EXPECT_TRUE(retiled->measured);
  SwingWrapperEncodeSettings codec = codec_settings(settings);
  codec.retile.edge_length = settings.edge_length;
  Result<SwingWrapperEncoding> at_length = encode_mesh_swingwrapper(model->mesh, codec);
  ASSERT_TRUE(at_length.is_ok()) << at_length.status().message();
  EXPECT_TRUE(at_length->file == *retiled->swg);
  ASSERT_NE(retiled->delivered, nullptr);
  EXPECT_TRUE(*retiled->delivered == *retiled->swg);
}

// Length mode at an L near the thin plate's bars (0.1 wide, 0.04 thick) fails: the trial
// carries the RetileFailure, the views show the run as far as it got, and a Retiler made with
// trial_retile_options() stops at the same step.
TEST(ModelPipeline, LengthModeShowsTheFailureOfAFailingL) {
  JobProgress progress;
  Result<LoadedModel> model =
      load_model((test::assets_dir() / "cad" / "thin_plate_g12.obj").string(), progress);
  ASSERT_TRUE(model.is_ok()) << model.status().message();
  RetileSettings settings;
  settings.edge_length = 0.08;
  Result<RetiledModel> retiled = retile_model(*model, settings, progress);
  ASSERT_TRUE(retiled.is_ok()) << retiled.status().message();
  ASSERT_FALSE(retiled->encoded);
  ASSERT_EQ(retiled->trials.size(), 1u);
  const SwingWrapperTrial& trial = retiled->trials[0];
  EXPECT_FALSE(trial.ok);
  EXPECT_FALSE(trial.failure.empty());
  ASSERT_TRUE(trial.retile_failure.has_value()) << trial.failure;
  ASSERT_TRUE(retiled->failure.has_value()) << retiled->failure_message;
  EXPECT_EQ(retiled->failure->step, trial.retile_failure->step);
  EXPECT_EQ(retiled->failure->original_face, trial.retile_failure->original_face);
  EXPECT_EQ(retiled->failure_message, retiled->failure->message());
  const RetileOptions options = trial_retile_options(settings, trial);
  EXPECT_EQ(options.edge_length, 0.08);
  EXPECT_EQ(options.angle_bits, trial.angle_bits);
  Result<std::unique_ptr<Retiler>> retiler = Retiler::create(model->mesh, options);
  ASSERT_TRUE(retiler.is_ok()) << retiler.status().message();
  EXPECT_EQ((*retiler)->run().code(), StatusCode::kRetileFailure);
  ASSERT_NE((*retiler)->failure(), nullptr);
  EXPECT_EQ((*retiler)->failure()->step, trial.retile_failure->step);
}

TEST(ModelPipeline, ExplicitAngleBitsReachTheFile) {
  JobProgress progress;
  Result<LoadedModel> model = load_model((test::assets_dir() / "torus_g1.obj").string(), progress);
  ASSERT_TRUE(model.is_ok());
  RetileSettings settings;
  settings.target_bytes = 1500;
  settings.auto_angle_bits = false;
  settings.angle_bits = 9;
  Result<RetiledModel> retiled = retile_model(*model, settings, progress);
  ASSERT_TRUE(retiled.is_ok()) << retiled.status().message();
  ASSERT_TRUE(retiled->encoded) << retiled->failure_message;
  EXPECT_EQ(retiled->stats.angle_bits, 9);
}

TEST(ModelPipeline, AdaptiveEdgeLengthAndLiftReachTheFile) {
  JobProgress progress;
  Result<LoadedModel> model = load_model((test::assets_dir() / "torus_g2.obj").string(), progress);
  ASSERT_TRUE(model.is_ok());
  for (SizingSignal signal : {SizingSignal::kDerived, SizingSignal::kCodes}) {
    SCOPED_TRACE(static_cast<int>(signal));
    RetileSettings settings;
    settings.target_bytes = 1500;
    settings.adapt_strength = 0.8;
    settings.adapt_signal = signal;
    Result<RetiledModel> retiled = retile_model(*model, settings, progress);
    ASSERT_TRUE(retiled.is_ok()) << retiled.status().message();
    ASSERT_TRUE(retiled->encoded) << retiled->failure_message;
    EXPECT_TRUE(retiled->sizing.enabled());
    EXPECT_EQ(retiled->sizing.signalled(), signal == SizingSignal::kCodes);
    EXPECT_EQ(retiled->stats.sizing_bytes > 0, signal == SizingSignal::kCodes);
    EXPECT_GT(retiled->reference_curvature, 0.0);
    // One L_g / L per shown face, within the range; the derived field varies on this torus,
    // whose curvature is too even at this scale for the codes to move their field much.
    ASSERT_EQ(retiled->face_length_ratios.size(), retiled->mesh.num_triangles());
    const auto [lo, hi] =
        std::minmax_element(retiled->face_length_ratios.begin(), retiled->face_length_ratios.end());
    EXPECT_GE(*lo, 1 / std::sqrt(2.0) - 1e-9);
    EXPECT_LE(*hi, std::sqrt(2.0) + 1e-9);
    if (signal == SizingSignal::kDerived) {
      EXPECT_GT(*hi / *lo, 1.1);
    }
    // M' is shown as decoded: with the fitted lift applied (before any sharpening).
    DecodeOptions unsharpened;
    unsharpened.sharpen = SharpenMode::kOff;
    Result<IndexedMesh> decoded = decode_swg(*retiled->swg, unsharpened);
    ASSERT_TRUE(decoded.is_ok()) << decoded.status().message();
    EXPECT_EQ(decoded->positions, retiled->mesh.positions);
  }
  RetileSettings uniform;
  uniform.target_bytes = 1500;
  uniform.auto_lift = false;
  Result<RetiledModel> retiled = retile_model(*model, uniform, progress);
  ASSERT_TRUE(retiled.is_ok()) << retiled.status().message();
  ASSERT_TRUE(retiled->encoded) << retiled->failure_message;
  EXPECT_FALSE(retiled->sizing.enabled());
  EXPECT_EQ(retiled->stats.lift, 0);
  EXPECT_EQ(retiled->stats.sizing_bytes, 0u);
  for (double ratio : retiled->face_length_ratios) EXPECT_DOUBLE_EQ(ratio, 1.0);
}

TEST(ModelPipeline, HoleFacesAreNotShown) {
  JobProgress progress;
  Result<LoadedModel> model =
      load_model((test::assets_dir() / "sphere_3holes.obj").string(), progress);
  ASSERT_TRUE(model.is_ok()) << model.status().message();
  RetileSettings settings;
  settings.target_bytes = 800;
  Result<RetiledModel> retiled = retile_model(*model, settings, progress);
  ASSERT_TRUE(retiled.is_ok()) << retiled.status().message();
  ASSERT_TRUE(retiled->encoded) << retiled->failure_message;
  // The stream holds the hole faces too, so that the traversal closes; the decoder drops them.
  EXPECT_GT(retiled->stats.triangles, retiled->mesh.num_triangles());
  EXPECT_EQ(retiled->labels.size(), retiled->mesh.num_triangles());
  Result<IndexedMesh> decoded =
      decode_swg(*retiled->swg, {SharpenMode::kOff});  // M' itself, unsharpened
  ASSERT_TRUE(decoded.is_ok()) << decoded.status().message();
  EXPECT_EQ(decoded->num_triangles(), retiled->mesh.num_triangles());
}

// The sharpened M' of a flagged CAD model: more triangles than M' (split chamfer faces), a lower
// L2, the decoder's labels; the sharpen toggle picks which one the clers and error views show.
void expect_sharpened_view(const std::string& path, uint64_t target_bytes) {
  SCOPED_TRACE(path);
  JobProgress progress;
  Result<LoadedModel> model = load_model(path, progress);
  ASSERT_TRUE(model.is_ok()) << model.status().message();
  RetileSettings settings;
  settings.target_bytes = target_bytes;
  settings.mode = EncodeMode::kRetile;  // auto would simplify these small parts at such budgets
  Result<RetiledModel> retiled = retile_model(*model, settings, progress);
  ASSERT_TRUE(retiled.is_ok()) << retiled.status().message();
  ASSERT_TRUE(retiled->encoded) << retiled->failure_message;
  ASSERT_NE(retiled->stats.sharpen, 0) << "the encoder did not flag the file";
  EXPECT_EQ(retiled->sharpen_fit.code, retiled->stats.sharpen);
  EXPECT_LT(retiled->sharpen_fit.rms_after, retiled->sharpen_fit.rms_before);
  ASSERT_TRUE(retiled->sharpened.has_value());
  const SharpenedView& sharp = *retiled->sharpened;
  // What a decoder delivers by default, with one label per face.
  Result<IndexedMesh> delivered = decode_swg(*retiled->swg);
  ASSERT_TRUE(delivered.is_ok()) << delivered.status().message();
  EXPECT_EQ(sharp.mesh.triangles, delivered->triangles);
  EXPECT_EQ(sharp.mesh.positions, delivered->positions);
  ASSERT_EQ(sharp.labels.size(), sharp.mesh.num_triangles());
  EXPECT_GT(sharp.mesh.num_triangles(), retiled->mesh.num_triangles());
  EXPECT_EQ(sharp.split_faces, sharp.mesh.num_triangles() - retiled->mesh.num_triangles());
  EXPECT_EQ(sharp.vertex_distances.size(), sharp.mesh.num_vertices());
  EXPECT_LT(sharp.distance.symmetric.rms_pct, retiled->distance.symmetric.rms_pct);
  // The toggle: on shows the sharpened mesh and its error, off M' as before.
  const ShownCoding on = shown_coding(*retiled, true);
  EXPECT_TRUE(on.sharpened);
  EXPECT_EQ(on.mesh, &sharp.mesh);
  EXPECT_EQ(on.vertex_distances, &sharp.vertex_distances);
  EXPECT_EQ(on.input_distances, &sharp.input_distances);
  EXPECT_EQ(on.distance->symmetric.rms_pct, sharp.distance.symmetric.rms_pct);
  // One error scale for both: the larger of their largest distances.
  const double max_plain =
      *std::max_element(retiled->vertex_distances.begin(), retiled->vertex_distances.end());
  const double max_sharp =
      *std::max_element(sharp.vertex_distances.begin(), sharp.vertex_distances.end());
  EXPECT_DOUBLE_EQ(coding_error_max(*retiled), std::max(max_plain, max_sharp));
  // Seen from M: M' rounds its creases off, the sharpened M' less so.
  ASSERT_EQ(retiled->input_distances.size(), model->mesh.num_vertices());
  ASSERT_EQ(sharp.input_distances.size(), model->mesh.num_vertices());
  double plain_sum = 0, sharp_sum = 0;
  for (size_t v = 0; v < model->mesh.num_vertices(); ++v) {
    plain_sum += retiled->input_distances[v] * retiled->input_distances[v];
    sharp_sum += sharp.input_distances[v] * sharp.input_distances[v];
  }
  EXPECT_LT(sharp_sum, plain_sum);
  EXPECT_GE(coding_error_max(*retiled, true),
            *std::max_element(sharp.input_distances.begin(), sharp.input_distances.end()));
  const ShownCoding off = shown_coding(*retiled, false);
  EXPECT_FALSE(off.sharpened);
  EXPECT_EQ(off.mesh, &retiled->mesh);
  EXPECT_EQ(off.distance, &retiled->distance);
}

TEST(ModelPipeline, FlaggedCadModelIsShownSharpened) {
  // 400 bytes: below the part's lossless file at 16 bits, which --mode retile writes where it fits.
  expect_sharpened_view((test::assets_dir() / "cad/fan_cylinder.obj").string(), 400);
}

TEST(ModelPipeline, FlaggedFandiskIsShownSharpened) {
  SWW_REQUIRE_MODEL(path, "fandisk.obj");
  expect_sharpened_view(path.string(), 4000);
}

TEST(ModelPipeline, UnflaggedFileHasNoSharpenedView) {
  JobProgress progress;
  Result<LoadedModel> model = load_model((test::assets_dir() / "torus_g1.obj").string(), progress);
  ASSERT_TRUE(model.is_ok());
  RetileSettings settings;
  settings.target_bytes = 1500;
  Result<RetiledModel> retiled = retile_model(*model, settings, progress);
  ASSERT_TRUE(retiled.is_ok()) << retiled.status().message();
  ASSERT_TRUE(retiled->encoded) << retiled->failure_message;
  if (retiled->stats.sharpen != 0) GTEST_SKIP() << "the encoder flagged the smooth torus";
  EXPECT_FALSE(retiled->sharpened.has_value());
  // On or off, the views show M' itself.
  EXPECT_FALSE(shown_coding(*retiled, true).sharpened);
  EXPECT_EQ(shown_coding(*retiled, true).mesh, &retiled->mesh);
  EXPECT_EQ(sharpen_decode_options(true).sharpen, SharpenMode::kAuto);
  EXPECT_EQ(sharpen_decode_options(false).sharpen, SharpenMode::kOff);
}

TEST(ModelPipeline, CancelStopsCoding) {
  JobProgress progress;
  Result<LoadedModel> model = load_model((test::assets_dir() / "torus_g1.obj").string(), progress);
  ASSERT_TRUE(model.is_ok());
  progress.cancel();
  Result<RetiledModel> retiled = retile_model(*model, RetileSettings{}, progress);
  ASSERT_FALSE(retiled.is_ok());
  EXPECT_EQ(retiled.status().code(), StatusCode::kCancelled);
}

TEST(ModelPipeline, PartitionBoundariesSeparateTriangloids) {
  // A unit square as two triangles: one boundary segment on the diagonal when they differ.
  IndexedMesh square;
  square.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  square.triangles = {{0, 1, 2}, {0, 2, 3}};
  const auto lines = partition_boundaries(square, {4, 7});
  ASSERT_EQ(lines.size(), 1u);
  ASSERT_EQ(lines[0].size(), 2u);
  EXPECT_EQ(lines[0][0], glm::dvec3(0, 0, 0));
  EXPECT_EQ(lines[0][1], glm::dvec3(1, 1, 0));
  EXPECT_TRUE(partition_boundaries(square, {4, 4}).empty());
}

// Auto on a CAD part at 4 bits per triangle: the simplification wins, the file delivered is the
// simplified one, the retiling beside it still has its views, and one error scale spans both.
TEST(ModelPipeline, AutoDeliversTheBetterCandidateWithTheOtherBesideIt) {
  JobProgress progress;
  Result<LoadedModel> model =
      load_model((test::assets_dir() / "cad" / "bracket_g4.obj").string(), progress);
  ASSERT_TRUE(model.is_ok()) << model.status().message();
  RetileSettings settings;
  settings.target_bytes = 278;
  Result<RetiledModel> r = retile_model(*model, settings, progress);
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  ASSERT_EQ(r->parts.size(), 1u);
  const PartReport& part = r->parts.front();
  EXPECT_EQ(part.chosen, EncodeMode::kSimplify) << part.reason;
  ASSERT_TRUE(part.retile.ok && part.simplify.ok) << part.reason;
  EXPECT_LT(part.simplify.l2_pct, part.retile.l2_pct);
  ASSERT_TRUE(r->simplified.has_value());
  ASSERT_NE(r->delivered, nullptr);
  EXPECT_EQ(*r->delivered, *r->simplified->swg);
  EXPECT_LE(r->delivered->size(), 278u);
  EXPECT_EQ(r->simplified->vertex_distances.size(), r->simplified->mesh.num_vertices());
  EXPECT_EQ(r->simplified->input_distances.size(), model->mesh.num_vertices());
  EXPECT_NEAR(r->simplified->distance.symmetric.rms_pct, part.simplify.l2_pct,
              0.05 * part.simplify.l2_pct);
  // The retiling, with its views, is the one the report measured.
  ASSERT_TRUE(r->encoded && r->measured);
  EXPECT_EQ(r->swg->size(), part.retile.bytes);
  EXPECT_FALSE(r->partition_ids.empty());
  const double scale = coding_error_max(*r);
  for (double d : r->simplified->vertex_distances) EXPECT_LE(d, scale);
  for (double d : r->vertex_distances) EXPECT_LE(d, scale);
}

// Simplification asked: no retiling runs (and nothing failed), the delivered file is the
// simplification, and it decodes to a closed mesh of M's genus.
TEST(ModelPipeline, SimplifyModeDeliversTheSimplificationAlone) {
  JobProgress progress;
  Result<LoadedModel> model = load_model((test::assets_dir() / "torus_g2.obj").string(), progress);
  ASSERT_TRUE(model.is_ok());
  RetileSettings settings;
  settings.target_bytes = 800;
  settings.mode = EncodeMode::kSimplify;
  Result<RetiledModel> r = retile_model(*model, settings, progress);
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  EXPECT_FALSE(r->encoded);
  EXPECT_FALSE(r->failure.has_value());
  EXPECT_FALSE(r->retile_skipped.empty());
  ASSERT_TRUE(r->simplified.has_value());
  ASSERT_NE(r->delivered, nullptr);
  EXPECT_EQ(*r->delivered, *r->simplified->swg);
  Result<IndexedMesh> decoded = decode_swg(*r->delivered);
  ASSERT_TRUE(decoded.is_ok());
  MeshReport report;
  ASSERT_TRUE(validate_mesh(*decoded, ValidateOptions{}, &report).is_ok());
  EXPECT_EQ(report.topology.genus, 2);
  EXPECT_EQ(report.topology.num_boundary_loops, 0u);
}

// Two components: the file holds two parts, decoded and measured as delivered, while the
// retiling and simplification views are of the whole model at the same bytes.
TEST(ModelPipeline, TwoComponentsAreCodedAsParts) {
  JobProgress progress;
  Result<LoadedModel> model =
      load_model((test::assets_dir() / "two_spheres.obj").string(), progress);
  ASSERT_TRUE(model.is_ok());
  RetileSettings settings;
  settings.target_bytes = 1200;
  Result<RetiledModel> r = retile_model(*model, settings, progress);
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  ASSERT_EQ(r->parts.size(), 2u);
  ASSERT_TRUE(r->mixed.has_value());
  ASSERT_NE(r->delivered, nullptr);
  EXPECT_EQ(*r->mixed->swg, *r->delivered);
  EXPECT_LE(r->delivered->size(), 1200u * 103 / 100);
  EXPECT_GT(r->mixed->distance.symmetric.rms_pct, 0.0);
  ASSERT_TRUE(r->encoded) << r->retile_skipped;
  EXPECT_LE(r->swg->size(), 1200u * 103 / 100);
  ASSERT_TRUE(r->simplified.has_value());
  EXPECT_LE(r->simplified->swg->size(), 1200u);
}

}  // namespace
}  // namespace sww::viewer
