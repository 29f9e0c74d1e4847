// Rate-distortion points: ordered by size, a size tried again replaces its point.
#include "rate_distortion.h"

#include <gtest/gtest.h>

namespace sww::viewer {
namespace {

TEST(RdCurve, OrdersAndReplaces) {
  RdCurve curve;
  curve.add({4000, 0, 0.5, 1.0});
  curve.add({1000, 0, 2.0, 4.0});
  curve.add({8000, 0, 0.2, 0.5});
  curve.add({4000, 0, 0.4, 0.9});
  ASSERT_EQ(curve.points().size(), 3u);
  EXPECT_EQ(curve.points()[0].target_bytes, 1000u);
  EXPECT_EQ(curve.points()[2].target_bytes, 8000u);
  EXPECT_EQ(curve.l2_series(), (std::vector<float>{2.0f, 0.4f, 0.2f}));
  curve.clear();
  EXPECT_TRUE(curve.points().empty());
}

}  // namespace
}  // namespace sww::viewer
