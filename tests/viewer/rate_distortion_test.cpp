// The rate-distortion plot: samples ordered by budget (a budget measured again replaces its
// sample), log-log layout over every series and mark, the budgets of a model, and real points
// measured on a small CAD part.
#include "rate_distortion.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/test_support.h"

namespace sww::viewer {
namespace {

RdSample sample(size_t budget, RdValue retiled, RdValue simplified, RdValue reference) {
  RdSample s;
  s.budget = budget;
  s.values = {retiled, simplified, reference};
  return s;
}

TEST(RdPlot, OrdersByBudgetAndReplacesByBudget) {
  RdPlot plot;
  plot.add(sample(4000, {true, 4100, 0.5}, {}, {}));
  plot.add(sample(1000, {true, 990, 2.0}, {}, {}));
  plot.add(sample(8000, {true, 7900, 0.2}, {}, {}));
  plot.add(sample(4000, {true, 3950, 0.4}, {}, {}));  // the same budget again, other settings
  ASSERT_EQ(plot.samples().size(), 3u);
  EXPECT_EQ(plot.samples()[0].budget, 1000u);
  EXPECT_EQ(plot.samples()[1].values[0].bytes, 3950u);
  EXPECT_EQ(plot.samples()[2].budget, 8000u);
  plot.clear();
  EXPECT_TRUE(plot.samples().empty());
  EXPECT_LT(plot.layout(1000).target_x, 0.0f);  // nothing to plot
}

TEST(RdPlot, LaysOutEverySeriesOnOneLogLogScale) {
  RdPlot plot;
  plot.add(sample(1000, {true, 1000, 4.0}, {true, 990, 1.0}, {true, 1000, 2.0}));
  plot.add(sample(4000, {true, 4000, 1.0}, {false, 0, 0}, {true, 3900, 0.25}));
  const RdLayout layout = plot.layout(2000, {{true, 2000, 2.0}});
  EXPECT_DOUBLE_EQ(layout.bytes_lo, 990);
  EXPECT_DOUBLE_EQ(layout.bytes_hi, 4000);
  EXPECT_DOUBLE_EQ(layout.l2_lo, 0.25);
  EXPECT_DOUBLE_EQ(layout.l2_hi, 4.0);
  ASSERT_EQ(layout.curves[0].size(), 2u);
  ASSERT_EQ(layout.curves[1].size(), 1u);  // a coding with nothing at a budget has no point
  ASSERT_EQ(layout.curves[2].size(), 2u);
  EXPECT_FLOAT_EQ(layout.curves[0][0].y, 1.0f);   // 4 %: the top
  EXPECT_FLOAT_EQ(layout.curves[2][1].y, 0.0f);   // 0.25 %: the bottom
  EXPECT_FLOAT_EQ(layout.curves[2][0].y, 0.75f);  // 2 %: three quarters up, on the log scale
  EXPECT_FLOAT_EQ(layout.curves[0][1].x, 1.0f);
  const float x2000 = static_cast<float>(std::log(2000.0 / 990) / std::log(4000.0 / 990));
  EXPECT_FLOAT_EQ(layout.target_x, x2000);
  ASSERT_EQ(layout.marks.size(), 1u);
  EXPECT_FLOAT_EQ(layout.marks[0].x, x2000);
  EXPECT_FLOAT_EQ(plot.layout(100000).target_x, 1.0f);  // clamped to the axis
}

TEST(RdPlot, BudgetsFollowTheRatesAndSkipTinyFiles) {
  const std::vector<size_t> budgets = rd_budgets(12946, {0.01, 0.1, 0.4, 1, 2, 4});
  EXPECT_EQ(budgets, (std::vector<size_t>{162, 647, 1618, 3237, 6473}));  // 16 B: no file
  EXPECT_TRUE(rd_budgets(100, {0.1, 1}).empty());
}

// A real point: the genus-4 bracket at 8 bits per triangle, each coding that fits within the
// budget and measured, the simplification (exact on its flat faces) below the reference.
TEST(RdPlot, MeasuresTheThreeCodingsOfACadPart) {
  JobProgress progress;
  Result<LoadedModel> model =
      load_model((test::assets_dir() / "cad" / "bracket_g4.obj").string(), progress);
  ASSERT_TRUE(model.is_ok()) << model.status().message();
  const std::vector<size_t> budgets = rd_budgets(model->mesh.num_triangles(), {8});
  ASSERT_EQ(budgets.size(), 1u);
  Result<RdSample> s = measure_rd_sample(*model, budgets[0], RetileSettings{}, progress);
  ASSERT_TRUE(s.is_ok()) << s.status().message();
  for (const RdValue& v : s->values) {
    if (!v.ok) continue;
    EXPECT_LE(static_cast<double>(v.bytes), budgets[0] * 1.03);
    EXPECT_GT(v.l2_pct, 0.0);
  }
  const RdValue& simplified = s->values[static_cast<size_t>(RdSeries::kSimplified)];
  const RdValue& reference = s->values[static_cast<size_t>(RdSeries::kReference)];
  ASSERT_TRUE(simplified.ok);
  ASSERT_TRUE(reference.ok);
  EXPECT_LT(simplified.l2_pct, reference.l2_pct);
}

}  // namespace
}  // namespace sww::viewer
