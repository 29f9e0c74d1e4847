// Rate-distortion points: ordered by file size, a target size coded again replaces its point.
#include "rate_distortion.h"

#include <gtest/gtest.h>

namespace sww::viewer {
namespace {

TEST(RdCurve, OrdersByFileSizeAndReplacesByTarget) {
  RdCurve curve;
  curve.add({4000, 4100, 0.5, 1.0});
  curve.add({1000, 990, 2.0, 4.0});
  curve.add({8000, 7900, 0.2, 0.5});
  curve.add({4000, 3950, 0.4, 0.9});  // the same target again, coded with other settings
  ASSERT_EQ(curve.points().size(), 3u);
  EXPECT_EQ(curve.points()[0].file_bytes, 990u);
  EXPECT_EQ(curve.points()[1].file_bytes, 3950u);
  EXPECT_EQ(curve.points()[2].target_bytes, 8000u);
  curve.clear();
  EXPECT_TRUE(curve.points().empty());
  EXPECT_TRUE(curve.plot_points().empty());
}

TEST(RdCurve, PlotsLogFileSizeAgainstL2) {
  RdCurve curve;
  curve.add({1000, 1000, 2.0, 4.0});
  EXPECT_FLOAT_EQ(curve.plot_points()[0].x, 0.5f);  // one point: centred
  EXPECT_FLOAT_EQ(curve.plot_points()[0].y, 1.0f);
  curve.add({4000, 4000, 1.0, 2.0});
  curve.add({2000, 2000, 0.5, 1.0});
  const std::vector<RdPlotPoint> points = curve.plot_points();
  ASSERT_EQ(points.size(), 3u);
  EXPECT_FLOAT_EQ(points[0].x, 0.0f);
  EXPECT_FLOAT_EQ(points[1].x, 0.5f);  // 2000 is half way between 1000 and 4000 on a log scale
  EXPECT_FLOAT_EQ(points[2].x, 1.0f);
  EXPECT_FLOAT_EQ(points[0].y, 1.0f);
  EXPECT_FLOAT_EQ(points[1].y, 0.25f);
  EXPECT_FLOAT_EQ(points[2].y, 0.5f);
}

}  // namespace
}  // namespace sww::viewer
