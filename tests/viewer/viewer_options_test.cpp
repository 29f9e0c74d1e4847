// Command-line parsing of swingwrapper-viewer.
#include "viewer_options.h"

#include <gtest/gtest.h>

namespace sww::viewer {
namespace {

TEST(ViewerOptions, DefaultsToTheGlmarkBunny) {
  Result<ViewerOptions> options = parse_viewer_options({});
  ASSERT_TRUE(options.is_ok());
  EXPECT_EQ(options->model_path, kDefaultModelPath);
  EXPECT_TRUE(options->screenshot_path.empty());
  EXPECT_EQ(options->view, ViewKind::kOriginal);
  EXPECT_TRUE(options->auto_angle_bits);
  EXPECT_TRUE(options->close_corners);
}

TEST(ViewerOptions, ParsesScriptedCapture) {
  Result<ViewerOptions> options = parse_viewer_options(
      {"assets/torus_g1.obj", "--screenshot", "out.png", "--view", "clers", "--size", "3000",
       "--snap", "0.25", "--angle-bits", "6", "--corners", "off"});
  ASSERT_TRUE(options.is_ok()) << options.status().message();
  EXPECT_EQ(options->model_path, "assets/torus_g1.obj");
  EXPECT_EQ(options->screenshot_path, "out.png");
  EXPECT_EQ(options->view, ViewKind::kClers);
  EXPECT_EQ(options->target_size_bytes, 3000u);
  EXPECT_DOUBLE_EQ(options->snap_threshold_rel, 0.25);
  EXPECT_FALSE(options->auto_angle_bits);
  EXPECT_EQ(options->angle_bits, 6);
  EXPECT_FALSE(options->close_corners);
  options = parse_viewer_options({"--angle-bits", "6", "--angle-bits", "auto"});
  ASSERT_TRUE(options.is_ok()) << options.status().message();
  EXPECT_TRUE(options->auto_angle_bits);
}

TEST(ViewerOptions, ParsesTheAdaptiveEdgeLengthAndTheLift) {
  Result<ViewerOptions> options = parse_viewer_options({});
  ASSERT_TRUE(options.is_ok());
  EXPECT_DOUBLE_EQ(options->adapt_strength, 0.0);
  EXPECT_EQ(options->adapt_signal, SizingSignal::kDerived);
  EXPECT_TRUE(options->auto_lift);
  EXPECT_TRUE(options->sharpen);
  EXPECT_FALSE(options->error_on_input);
  options = parse_viewer_options({"--view", "L_g", "--adapt", "0.6", "--adapt-signal", "codes",
                                  "--lift", "off", "--sharpen", "off", "--error-on", "input"});
  ASSERT_TRUE(options.is_ok()) << options.status().message();
  EXPECT_EQ(options->view, ViewKind::kLengths);
  EXPECT_DOUBLE_EQ(options->adapt_strength, 0.6);
  EXPECT_EQ(options->adapt_signal, SizingSignal::kCodes);
  EXPECT_FALSE(options->auto_lift);
  EXPECT_FALSE(options->sharpen);
  EXPECT_TRUE(options->error_on_input);
  options = parse_viewer_options({"--adapt-signal", "steps", "--adapt-angles", "matched"});
  ASSERT_TRUE(options.is_ok()) << options.status().message();
  EXPECT_EQ(options->adapt_signal, SizingSignal::kDerivedSteps);
  EXPECT_TRUE(options->adapt_matched_angles);
  // The retired combined field is no option any more.
  EXPECT_FALSE(parse_viewer_options({"--adapt-signal", "combined"}).is_ok());
  EXPECT_FALSE(parse_viewer_options({"--adapt-angles", "on"}).is_ok());
  options = parse_viewer_options({"--view", "lg"});
  ASSERT_TRUE(options.is_ok()) << options.status().message();
  EXPECT_EQ(options->view, ViewKind::kLengths);
}

TEST(ViewerOptions, ParsesTheModeTheSecondViewAndThePlot) {
  Result<ViewerOptions> o = parse_viewer_options(
      {"m.obj", "--mode", "simplify", "--beside", "simplified", "--rd-rates", "0.1,1,4"});
  ASSERT_TRUE(o.is_ok()) << o.status().message();
  EXPECT_EQ(o->mode, EncodeMode::kSimplify);
  ASSERT_TRUE(o->beside.has_value());
  EXPECT_EQ(*o->beside, ViewKind::kSimplified);
  EXPECT_EQ(o->rd_rates, (std::vector<double>{0.1, 1, 4}));
  EXPECT_TRUE(o->rd_rates_given);
  Result<ViewerOptions> off = parse_viewer_options({"--rd-rates", "off"});
  ASSERT_TRUE(off.is_ok());
  EXPECT_TRUE(off->rd_rates.empty());
  const Result<ViewerOptions> defaults = parse_viewer_options({});
  EXPECT_EQ(defaults->mode, EncodeMode::kAuto);
  EXPECT_FALSE(defaults->beside.has_value());
  EXPECT_EQ(defaults->rd_rates, (std::vector<double>{0.1, 0.4, 1, 2, 4}));
  EXPECT_FALSE(defaults->rd_rates_given);
}

TEST(ViewerOptions, ParsesTheLengthModeAndTheTrialToShow) {
  Result<ViewerOptions> o =
      parse_viewer_options({"plate.obj", "--length", "0.125", "--show-trial", "3"});
  ASSERT_TRUE(o.is_ok()) << o.status().message();
  EXPECT_EQ(o->edge_length, 0.125);
  EXPECT_EQ(o->show_trial, 3u);
  const Result<ViewerOptions> defaults = parse_viewer_options({});
  EXPECT_EQ(defaults->edge_length, 0.0);
  EXPECT_EQ(defaults->show_trial, 0u);
  for (const std::vector<std::string>& bad :
       std::vector<std::vector<std::string>>{{"--length", "0"},
                                             {"--length", "-1"},
                                             {"--length", "x"},
                                             {"--show-trial", "0"},
                                             {"--show-trial", "1001"},
                                             {"--show-trial", "-2"}}) {
    Result<ViewerOptions> options = parse_viewer_options(bad);
    ASSERT_FALSE(options.is_ok()) << bad[0] << " " << bad[1];
    EXPECT_NE(options.status().message().find(bad[0]), std::string::npos)
        << options.status().message();
  }
}

TEST(ViewerOptions, RejectsBadValuesNamingTheFlag) {
  const std::vector<std::vector<std::string>> bad = {
      {"--size", "abc"},       {"--size", "0"},          {"--size", "-5"},
      {"--view", "top"},       {"--snap", "2"},          {"--angle-bits", "1"},
      {"--angle-bits", "17"},  {"--angle-bits", "Auto"}, {"--size"},
      {"--frobnicate", "1"},   {"a.obj", "b.obj"},       {"--benchmark-frames", "0"},
      {"--corners", "yes"},    {"--adapt", "1.5"},       {"--adapt", "-0.1"},
      {"--adapt-signal", "x"}, {"--lift", "on"},         {"--sharpen", "on"},
      {"--error-on", "M"},     {"--mode", "best"},       {"--beside", "top"},
      {"--rd-rates", "1,0.5"}, {"--rd-rates", "0"},      {"--rd-rates", "1,,2"},
      {"--combined", "1"}};
  for (const auto& args : bad) {
    Result<ViewerOptions> options = parse_viewer_options(args);
    ASSERT_FALSE(options.is_ok()) << args.front();
    EXPECT_EQ(options.status().code(), StatusCode::kInvalidArgument);
    EXPECT_FALSE(options.status().message().empty());
  }
  EXPECT_NE(parse_viewer_options({"--size", "x"}).status().message().find("--size"),
            std::string::npos);
}

TEST(ViewerOptions, ViewNamesRoundTrip) {
  for (int i = 0; i < kNumViewKinds; ++i) {
    const auto view = static_cast<ViewKind>(i);
    EXPECT_EQ(parse_view_name(view_name(view)), view);
  }
  EXPECT_FALSE(parse_view_name("Original").has_value());
}

}  // namespace
}  // namespace sww::viewer
