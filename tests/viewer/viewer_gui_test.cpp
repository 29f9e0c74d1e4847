// GUI smoke tests: the real swingwrapper-viewer under X (ctest runs under xvfb-run), with
// --screenshot for each view on the glmark2 bunny at a fixed size. Skipped without DISPLAY.
//
// Checks: exit status, a PNG of 1280x800 that is not blank (non-background pixels and distinct
// colours in the 3D area), and for the clers view that the label colours' pixel shares rank
// like the retiler's label counts printed by the viewer; for the error view of a flagged CAD
// part, that the sharpen toggle switches between the sharpened and the unsharpened M'; for the
// thickness view of a thin plate, that its red follows L and the panel's predicted L is
// predict_largest_length()'s. Each view's capture is kept as screenshots/view-NAME.png in the
// build tree.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <utility>

#include "image_stats.h"
#include "support/synthetic_meshes.h"
#include "support/test_support.h"

namespace sww::viewer {
namespace {

namespace fs = std::filesystem;

constexpr const char* kBunny = "/usr/share/glmark2/models/bunny.obj";
constexpr int kPanelWidth = 380;                  // ViewerApp::kPanelWidth
constexpr uint8_t kBackground[3] = {41, 41, 43};  // Renderer's clear colour (0.16, 0.16, 0.17)

struct RunResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

fs::path viewer_binary() {
  return test::bin_dir() / "swingwrapper-viewer";
}

// Runs the viewer with `args` (already quoted) and an optional DISPLAY override.
// The captures: the bunny at the README's 4,000 bytes; in the sanitizer tree a small generated
// model at 1,500 bytes (the same code paths, a tenth of the work).
std::string capture_model() {
  return test::kSanitized ? (test::assets_dir() / "torus_g2.obj").string() : kBunny;
}
std::string capture_size() {
  return test::kSanitized ? "1500" : "4000";
}

RunResult run_viewer(const std::string& args, bool unset_display = false) {
  static int counter = 0;
  const fs::path log = fs::temp_directory_path() / ("sww_viewer_test_" + std::to_string(getpid()) +
                                                    "_" + std::to_string(++counter) + ".log");
  // Under the sanitizer build, LeakSanitizer reports allocations inside Mesa's GL driver,
  // which is loaded and unloaded at run time (its frames show as "<unknown module>"): leak
  // checks stay on for the viewer's own logic tests, off for the real window here. ASan and
  // UBSan still check every access of the viewer process.
  const std::string command = std::string(unset_display ? "env -u DISPLAY " : "") +
                              "ASAN_OPTIONS=\"${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0\" "
                              "MESA_SHADER_CACHE_DISABLE=true '" +
                              viewer_binary().string() + "' " + args + " > '" + log.string() +
                              "' 2>&1";
  RunResult result;
  const int status = std::system(command.c_str());
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  result.output = text.str();
  fs::remove(log);
  return result;
}

#define SWW_REQUIRE_DISPLAY()                                                         \
  if (std::getenv("DISPLAY") == nullptr || *std::getenv("DISPLAY") == '\0') {         \
    GTEST_SKIP() << "no DISPLAY: run under xvfb-run -a -s \"-screen 0 1280x800x24\""; \
  }                                                                                   \
  if (!fs::exists(viewer_binary())) GTEST_SKIP() << viewer_binary() << " not built"

// The 3D area, minus the legend in its top-right corner.
ImageStats view_stats(const RgbImage& image) {
  const PixelRect area{kPanelWidth, 0, image.width, image.height};
  const std::vector<PixelRect> legend = {{image.width - 400, 0, image.width, 260}};
  return measure_image(image, area, legend, kBackground);
}

// Where the view captures are kept: screenshots/ next to bin/ in the build tree.
fs::path kept_screenshot(const std::string& view) {
  const fs::path dir = test::bin_dir().parent_path() / "screenshots";
  fs::create_directories(dir);
  return dir / ("view-" + view + ".png");
}

// Shares of the 3D area's pixels (legend excluded, as view_stats) that are clearly blue and
// clearly red.
std::pair<double, double> blue_and_red_shares(const RgbImage& image) {
  size_t blue = 0, red = 0, pixels = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = kPanelWidth; x < image.width; ++x) {
      if (x >= image.width - 400 && y < 260) continue;
      const size_t at =
          (static_cast<size_t>(y) * static_cast<size_t>(image.width) + static_cast<size_t>(x)) * 3;
      const int r = image.rgb[at], g = image.rgb[at + 1], b = image.rgb[at + 2];
      ++pixels;
      if (b > r + 40 && b > g + 20) ++blue;
      if (r > b + 40 && r > g + 40) ++red;
    }
  }
  return {static_cast<double>(blue) / static_cast<double>(pixels),
          static_cast<double>(red) / static_cast<double>(pixels)};
}

class ViewerScreenshot : public ::testing::TestWithParam<const char*> {};

TEST_P(ViewerScreenshot, BunnyViewIsNotBlank) {
  SWW_REQUIRE_DISPLAY();
  if (!fs::exists(capture_model())) GTEST_SKIP() << capture_model() << " missing";
  const std::string view = GetParam();
  const fs::path png = fs::temp_directory_path() / ("sww_view_" + view + ".png");
  fs::remove(png);
  // The L_g view needs an adaptive field for its colours to vary.
  const std::string adapt = view == "L_g" ? " --adapt 0.8" : "";
  const RunResult run = run_viewer("'" + capture_model() + "' --screenshot '" + png.string() +
                                   "' --view " + view + " --size " + capture_size() + adapt);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  Result<RgbImage> image = read_image(png.string());
  ASSERT_TRUE(image.is_ok()) << image.status().message();
  EXPECT_EQ(image->width, 1280);
  EXPECT_EQ(image->height, 800);
  const ImageStats stats = view_stats(*image);
  EXPECT_GT(stats.non_background, stats.pixels / 50) << run.output;
  if (view == "stream") {
    // The stream plays the SwingWrapper file of the retiling, not the lossless one.
    EXPECT_NE(run.output.find("stream plays the SwingWrapper .swg"), std::string::npos)
        << run.output;
  }
  if (view == "L_g") {
    // Shorter and longer than L both show: blue and red triangles.
    const auto [blue, red] = blue_and_red_shares(*image);
    EXPECT_GT(blue, 0.005) << run.output;
    EXPECT_GT(red, 0.005) << run.output;
  }
  EXPECT_GT(stats.distinct_colors, 50u);
  fs::copy_file(png, kept_screenshot(view), fs::copy_options::overwrite_existing);
  fs::remove(png);
}

INSTANTIATE_TEST_SUITE_P(Views, ViewerScreenshot,
                         ::testing::Values("original", "partition", "clers", "error", "stream",
                                           "L_g", "simplified"));

// Both candidates on one error scale beside each other, with the rate-distortion plot of the
// three codings: on a CAD part at 4 bits per triangle auto delivers the simplification (lower
// L2), the stream plays it, and the plot has the points that fit at 2, 4 and 8 bits.
TEST(ViewerGui, CandidatesSideBySideWithTheirPlot) {
  SWW_REQUIRE_DISPLAY();
  const fs::path model = test::assets_dir() / "cad" / "bracket_g4.obj";
  const fs::path png = fs::temp_directory_path() / "sww_view_candidates.png";
  fs::remove(png);
  const RunResult run = run_viewer("'" + model.string() + "' --screenshot '" + png.string() +
                                   "' --view error --beside simplified --size 278 --rd-rates "
                                   "2,4,8");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("parts simplified"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("stream plays the simplified lossless .swg"), std::string::npos)
      << run.output;
  std::smatch m;
  const std::regex simplified("simplified (\\d+) triangles, (\\d+) bytes");
  ASSERT_TRUE(std::regex_search(run.output, m, simplified)) << run.output;
  EXPECT_LE(std::stoi(m[2].str()), 278 * 103 / 100);
  // The retiling beside it: "retiled 570 triangles, L 0.25, 280 bytes (target 278), L2 0.8 %".
  const std::regex retiled("retiled (\\d+) triangles, L [0-9.e-]+, (\\d+) bytes");
  ASSERT_TRUE(std::regex_search(run.output, m, retiled)) << run.output;
  EXPECT_LE(std::stoi(m[2].str()), 278 * 103 / 100);
  // "rate-distortion points 139:-+- 278:++- 556:+++": retiled, simplified, reference. At 139
  // bytes only the simplification fits the bracket (with the compact grid), at 278 the reference
  // does not, at 556 all three do.
  const std::regex points("rate-distortion points 139:-\\+- 278:\\+\\+- 556:\\+\\+\\+");
  EXPECT_TRUE(std::regex_search(run.output, points)) << run.output;
  Result<RgbImage> image = read_image(png.string());
  ASSERT_TRUE(image.is_ok()) << image.status().message();
  // Each half of the 3D area shows its candidate.
  const int half = kPanelWidth + (image->width - kPanelWidth) / 2;
  for (const PixelRect& area : {PixelRect{kPanelWidth, 0, half, image->height},
                                PixelRect{half, 0, image->width, image->height}}) {
    const ImageStats stats =
        measure_image(*image, area, {{area.x1 - 400, 0, area.x1, 260}}, kBackground);
    EXPECT_GT(stats.non_background, stats.pixels / 50) << run.output;
  }
  fs::copy_file(png, kept_screenshot("error-simplified"), fs::copy_options::overwrite_existing);
  fs::remove(png);
}

TEST(ViewerGui, ClersColoursMatchTheRetilersCounts) {
  SWW_REQUIRE_DISPLAY();
  if (!fs::exists(capture_model())) GTEST_SKIP() << capture_model() << " missing";
  const fs::path png = fs::temp_directory_path() / "sww_view_clers_ratio.png";
  const RunResult run = run_viewer("'" + capture_model() + "' --screenshot '" + png.string() +
                                   "' --view clers --size " + capture_size());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  // "labels C=138 L=0 E=4 R=96 S=4 M=0"
  std::smatch m;
  const std::regex pattern("labels C=(\\d+) L=(\\d+) E=(\\d+) R=(\\d+) S=(\\d+) M=(\\d+)");
  ASSERT_TRUE(std::regex_search(run.output, m, pattern)) << run.output;
  std::array<double, kNumClersSymbols> counts{};
  double total_count = 0;
  for (int i = 0; i < kNumClersSymbols; ++i) {
    counts[static_cast<size_t>(i)] = std::stod(m[i + 1].str());
    total_count += counts[static_cast<size_t>(i)];
  }
  ASSERT_GT(total_count, 0.0);
  Result<RgbImage> image = read_image(png.string());
  ASSERT_TRUE(image.is_ok());
  const ImageStats stats = view_stats(*image);
  double total_pixels = 0;
  for (size_t p : stats.label_pixels) total_pixels += static_cast<double>(p);
  ASSERT_GT(total_pixels, 1000.0);
  for (int i = 0; i < kNumClersSymbols; ++i) {
    const double count_share = counts[static_cast<size_t>(i)] / total_count;
    const double pixel_share =
        static_cast<double>(stats.label_pixels[static_cast<size_t>(i)]) / total_pixels;
    SCOPED_TRACE(std::string("label ") + "CLERSM"[i]);
    if (count_share == 0.0) {
      EXPECT_LT(pixel_share, 0.01);  // absent labels do not show (legend excluded)
    } else if (count_share > 0.1) {
      // Projected areas differ and half the model faces away: a loose ratio.
      EXPECT_GT(pixel_share, count_share * 0.4);
      EXPECT_LT(pixel_share, count_share * 2.5);
    }
  }
  // The most frequent label has the most pixels.
  size_t top_count = 0, top_pixels = 0;
  for (size_t i = 1; i < counts.size(); ++i) {
    if (counts[i] > counts[top_count]) top_count = i;
    if (stats.label_pixels[i] > stats.label_pixels[top_pixels]) top_pixels = i;
  }
  EXPECT_EQ(top_count, top_pixels);
  fs::remove(png);
}

// The error view of a flagged CAD model retiled (auto would not retile its 256 triangles, and
// at 400 bytes, below its lossless file at 16 bits, --mode retile does) with the sharpen toggle
// on and off: on shows the
// sharpened M' (more triangles, lower L2, printed in the summary), off M' as coded. Both
// captures are kept as screenshots/view-error-sharpened.png and view-error-unsharpened.png.
TEST(ViewerGui, ErrorViewShowsTheSharpenedMeshOrNot) {
  SWW_REQUIRE_DISPLAY();
  const fs::path model = test::assets_dir() / "cad" / "fan_cylinder.obj";
  std::array<double, 2> l2{};
  std::array<size_t, 2> shown_triangles{};
  for (int on = 1; on >= 0; --on) {
    const std::string name = on ? "sharpened" : "unsharpened";
    SCOPED_TRACE(name);
    const fs::path png = fs::temp_directory_path() / ("sww_view_error_" + name + ".png");
    fs::remove(png);
    const RunResult run =
        run_viewer("'" + model.string() + "' --screenshot '" + png.string() +
                   "' --view error --size 400 --mode retile --sharpen " + (on ? "auto" : "off"));
    ASSERT_EQ(run.exit_code, 0) << run.output;
    // "retiled 1234 triangles, L ..., L2 0.05 %; sharpen flag 44, denoise code 5, sharpened
    // 1300 triangles, L2 0.03 %, shown sharpened"
    std::smatch m;
    const std::regex pattern(
        "retiled (\\d+) triangles.*L2 ([0-9.e-]+) %; sharpen flag (\\d+), denoise code \\d+, "
        "sharpened (\\d+) triangles, L2 ([0-9.e-]+) %, shown (\\w+)");
    ASSERT_TRUE(std::regex_search(run.output, m, pattern)) << run.output;
    EXPECT_NE(std::stoi(m[3].str()), 0);
    EXPECT_GT(std::stoul(m[4].str()), std::stoul(m[1].str()));
    EXPECT_LT(std::stod(m[5].str()), std::stod(m[2].str()));
    EXPECT_EQ(m[6].str(), name);
    shown_triangles[static_cast<size_t>(on)] = std::stoul(m[on ? 4 : 1].str());
    l2[static_cast<size_t>(on)] = std::stod(m[on ? 5 : 2].str());
    Result<RgbImage> image = read_image(png.string());
    ASSERT_TRUE(image.is_ok()) << image.status().message();
    const ImageStats stats = view_stats(*image);
    EXPECT_GT(stats.non_background, stats.pixels / 50) << run.output;
    EXPECT_GT(stats.distinct_colors, 50u);
    fs::copy_file(png, kept_screenshot("error-" + name), fs::copy_options::overwrite_existing);
    fs::remove(png);
  }
  // The same coding both times: the toggle only changes what is shown.
  EXPECT_GT(shown_triangles[1], shown_triangles[0]);
  EXPECT_LT(l2[1], l2[0]);
}

// Pixels of the panel (left of the views) in the failure report's red (viewer_trials.cpp).
size_t panel_red_pixels(const RgbImage& image) {
  size_t red = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < kPanelWidth && x < image.width; ++x) {
      const size_t at =
          (static_cast<size_t>(y) * static_cast<size_t>(image.width) + static_cast<size_t>(x)) * 3;
      const int r = image.rgb[at], g = image.rgb[at + 1], b = image.rgb[at + 2];
      if (r > 180 && g < 120 && b < 120) ++red;
    }
  }
  return red;
}

// The failure debugger on the thin plate at 1,000 bytes, where L is larger than its bars: the
// size search's trials listed with their failures, and trial 1 shown (--show-trial 1) as "Show
// this trial" does: length mode at its L and k fails the same way, and the step-through runs to
// the failure and stops at its step, the camera flown to it. The panel shows the trials table
// and the failure report in red. Kept as screenshots/view-trial-failure.png.
TEST(ViewerGui, FailedTrialOpensInTheStepThroughAtItsFailure) {
  SWW_REQUIRE_DISPLAY();
  const fs::path model = test::assets_dir() / "cad" / "thin_plate_g12.obj";
  const fs::path png = fs::temp_directory_path() / "sww_view_trial_failure.png";
  fs::remove(png);
  const RunResult run = run_viewer("'" + model.string() + "' --screenshot '" + png.string() +
                                   "' --view partition --size 1000 --mode retile --show-trial 1");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  // "trials 10 (4 failed): 1 L=0.0806 k=6 failed at step 21 (snap), 2 L=0.0839 k=6 ..."
  std::smatch m;
  ASSERT_TRUE(std::regex_search(run.output, m, std::regex("trials (\\d+) \\((\\d+) failed\\):")))
      << run.output;
  const int trials = std::stoi(m[1].str()), failed = std::stoi(m[2].str());
  EXPECT_GT(failed, 0) << run.output;
  EXPECT_LT(failed, trials) << run.output;  // the search retiled at a finer L
  const std::regex first(": 1 L=[0-9.e+-]+ k=\\d+ failed at step (\\d+) \\((\\w+)\\)");
  ASSERT_TRUE(std::regex_search(run.output, m, first)) << "trial 1 should fail\n" << run.output;
  const std::string failure_step = m[1].str();
  // "step-through at step 21 (failed), failure at step 21": stopped at the trial's failure.
  const std::regex stepped("step-through at step (\\d+) \\(failed\\), failure at step (\\d+)");
  ASSERT_TRUE(std::regex_search(run.output, m, stepped)) << run.output;
  EXPECT_EQ(m[2].str(), failure_step) << run.output;
  EXPECT_EQ(m[1].str(), failure_step) << run.output;
  Result<RgbImage> image = read_image(png.string());
  ASSERT_TRUE(image.is_ok()) << image.status().message();
  const ImageStats stats = view_stats(*image);
  EXPECT_GT(stats.non_background, stats.pixels / 50) << run.output;
  EXPECT_GT(stats.distinct_colors, 50u);
  // The failed trials' cells, the report and the step-through's "failed:" are red text.
  EXPECT_GT(panel_red_pixels(*image), 300u);
  fs::copy_file(png, kept_screenshot("trial-failure"), fs::copy_options::overwrite_existing);
  fs::remove(png);
}

// Length mode from the command line: the thin plate at L = 0.08 fails (near its first trial's
// L at 1,000 bytes); the panel shows the L beside the target bytes and the failure report in
// red, the views M' as far as the run got. Kept as screenshots/view-length-failure.png.
TEST(ViewerGui, LengthModeShowsTheFailureReport) {
  SWW_REQUIRE_DISPLAY();
  const fs::path model = test::assets_dir() / "cad" / "thin_plate_g12.obj";
  const fs::path png = fs::temp_directory_path() / "sww_view_length_failure.png";
  fs::remove(png);
  const RunResult run = run_viewer("'" + model.string() + "' --screenshot '" + png.string() +
                                   "' --view partition --length 0.08");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("length mode at L 0.08"), std::string::npos) << run.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(run.output, m,
                                std::regex("retiled (\\d+) triangles \\(failed at step (\\d+)\\)")))
      << run.output;
  EXPECT_GT(std::stoi(m[1].str()), 0);
  // The views show M' up to the failing step: one triangle per step.
  EXPECT_LE(std::stoi(m[1].str()), std::stoi(m[2].str()));
  Result<RgbImage> image = read_image(png.string());
  ASSERT_TRUE(image.is_ok()) << image.status().message();
  const ImageStats stats = view_stats(*image);
  EXPECT_GT(stats.non_background, stats.pixels / 50) << run.output;
  EXPECT_GT(panel_red_pixels(*image), 100u);
  fs::copy_file(png, kept_screenshot("length-failure"), fs::copy_options::overwrite_existing);
  fs::remove(png);
}

// The thickness view's capture of thin_plate_g12 at `length` (length mode): its output and
// image, kept as screenshots/view-thickness-L.png.
struct ThicknessCapture {
  RunResult run;
  RgbImage image;
};
ThicknessCapture capture_thickness(const std::string& length) {
  const fs::path model = test::assets_dir() / "cad" / "thin_plate_g12.obj";
  const fs::path png = fs::temp_directory_path() / ("sww_view_thickness_" + length + ".png");
  fs::remove(png);
  ThicknessCapture capture;
  capture.run = run_viewer("'" + model.string() + "' --screenshot '" + png.string() +
                           "' --view thickness --length " + length);
  Result<RgbImage> image = read_image(png.string());
  if (image.is_ok()) capture.image = std::move(*image);
  if (fs::exists(png)) {
    fs::copy_file(png, kept_screenshot("thickness-" + length),
                  fs::copy_options::overwrite_existing);
    fs::remove(png);
  }
  return capture;
}

// "thickness view at L 0.08 (length mode): 100.0 % of M's area thinner than L": the share.
double thinner_share(const std::string& output) {
  std::smatch m;
  const std::regex pattern("thickness view at L [0-9.e+-]+ \\(length mode\\): ([0-9.]+) % of M's");
  if (!std::regex_search(output, m, pattern)) return -1;
  return std::stod(m[1].str());
}

// The thickness view of the thin plate (0.04 thick) follows L, its map measured once: at L =
// 0.03 the plate is thicker than L (blue), at L = 0.08 thinner (red), in the summary's share of
// the area and in the pixels of the 3D area; neither capture is blank. The L = 0.08 capture is
// docs/view-thickness.png.
TEST(ViewerGui, ThicknessViewScaleFollowsL) {
  SWW_REQUIRE_DISPLAY();
  const ThicknessCapture fine = capture_thickness("0.03");
  const ThicknessCapture coarse = capture_thickness("0.08");
  for (const ThicknessCapture* c : {&fine, &coarse}) {
    ASSERT_EQ(c->run.exit_code, 0) << c->run.output;
    ASSERT_EQ(c->image.width, 1280) << c->run.output;
    const ImageStats stats = view_stats(c->image);
    EXPECT_GT(stats.non_background, stats.pixels / 20) << c->run.output;
    EXPECT_GT(stats.distinct_colors, 50u);
  }
  const double fine_share = thinner_share(fine.run.output);
  const double coarse_share = thinner_share(coarse.run.output);
  EXPECT_GE(fine_share, 0.0) << fine.run.output;
  EXPECT_LT(fine_share, 5.0) << fine.run.output;
  EXPECT_GT(coarse_share, 90.0) << coarse.run.output;
  const auto [fine_blue, fine_red] = blue_and_red_shares(fine.image);
  const auto [coarse_blue, coarse_red] = blue_and_red_shares(coarse.image);
  std::printf("thickness view: red %.3f -> %.3f, blue %.3f -> %.3f of the 3D area\n", fine_red,
              coarse_red, fine_blue, coarse_blue);
  EXPECT_GT(coarse_red, fine_red + 0.1);
  EXPECT_GT(fine_blue, coarse_blue + 0.1);
  // The same plate's failure at 0.08, its thickness in the report.
  EXPECT_NE(coarse.run.output.find("the part is 0.041 thick here, L = 0.08"), std::string::npos)
      << coarse.run.output;
}

// The retile panel's predicted largest L is predict_largest_length() on the part as loaded,
// printed in full and as the panel shows it.
TEST(ViewerGui, PanelPredictsTheLargestLength) {
  SWW_REQUIRE_DISPLAY();
  const ThicknessCapture capture = capture_thickness("0.08");
  ASSERT_EQ(capture.run.exit_code, 0) << capture.run.output;
  std::smatch m;
  const std::regex pattern("predicted largest L ([0-9.e+-]+) \\(panel ([0-9.e+-]+)\\), by (\\w+)");
  ASSERT_TRUE(std::regex_search(capture.run.output, m, pattern)) << capture.run.output;
  const fs::path model = test::assets_dir() / "cad" / "thin_plate_g12.obj";
  Result<IndexedMesh> mesh = load_mesh(model.string(), LoadOptions{}, nullptr);  // as the viewer
  ASSERT_TRUE(mesh.is_ok()) << mesh.status().message();
  Result<LengthPrediction> expected = predict_largest_length(*mesh);
  ASSERT_TRUE(expected.is_ok()) << expected.status().message();
  EXPECT_NEAR(std::stod(m[1].str()), expected->edge_length, expected->edge_length * 1e-8);
  char shown[32];
  std::snprintf(shown, sizeof shown, "%.4g", expected->edge_length);
  EXPECT_EQ(m[2].str(), shown);
  EXPECT_EQ(m[3].str(), "thickness");  // genus 12: its bars limit L
}

TEST(ViewerGui, UnreadableModelFailsWithAMessage) {
  SWW_REQUIRE_DISPLAY();
  const fs::path png = fs::temp_directory_path() / "sww_view_broken.png";
  const RunResult run =
      run_viewer("'" + (test::assets_dir() / "broken" / "nonmanifold_edge.obj").string() +
                 "' --screenshot '" + png.string() + "'");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.output.find("swingwrapper-viewer: error:"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("nonmanifold_edge.obj"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(png));
}

TEST(ViewerGui, BadOptionFailsWithUsage) {
  if (!fs::exists(viewer_binary())) GTEST_SKIP() << viewer_binary() << " not built";
  const RunResult run = run_viewer("--view sideways");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.output.find("--view"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("usage:"), std::string::npos) << run.output;
}

TEST(ViewerGui, WithoutDisplayGlfwInitFailsCleanly) {
  if (!fs::exists(viewer_binary())) GTEST_SKIP() << viewer_binary() << " not built";
  const RunResult run = run_viewer("--screenshot /tmp/sww_never.png", /*unset_display=*/true);
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.output.find("cannot start GLFW"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("DISPLAY"), std::string::npos) << run.output;
}

// Writes a torus of about 100k triangles as OBJ.
fs::path write_big_torus() {
  const fs::path path = fs::temp_directory_path() / "sww_viewer_bench_torus.obj";
  // 100,480 triangles (6,400 in the sanitizer tree, where only the code path is checked).
  const IndexedMesh mesh = test::kSanitized ? test::torus(80, 40) : test::torus(320, 157);
  std::ofstream out(path);
  for (const glm::dvec3& p : mesh.positions) out << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
  for (const Triangle& t : mesh.triangles) {
    out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  }
  return path;
}

// Prints the mean frame time at 1280x800 with a 100k-triangle model (the goal is 30 fps on
// llvmpipe); it does not fail on the number, only on the run.
TEST(ViewerGui, BenchmarkFrameTime100kTriangles) {
  SWW_REQUIRE_DISPLAY();
  const fs::path model = write_big_torus();
  for (const char* view : {"original", "error"}) {
    const std::string frames = test::kSanitized ? "5 --size 1500" : "60";
    const RunResult run =
        run_viewer("'" + model.string() + "' --benchmark-frames " + frames + " --view " + view);
    ASSERT_EQ(run.exit_code, 0) << run.output;
    const size_t at = run.output.find("benchmark:");
    ASSERT_NE(at, std::string::npos) << run.output;
    std::printf("%s", run.output.substr(at).c_str());
  }
  fs::remove(model);
}

}  // namespace
}  // namespace sww::viewer
