// Rate-distortion bookkeeping (see rate_distortion.h).
#include "rate_distortion.h"

#include <algorithm>

namespace sww::viewer {

void RdCurve::add(const RdPoint& point) {
  const auto at =
      std::lower_bound(points_.begin(), points_.end(), point.target_bytes,
                       [](const RdPoint& p, uint64_t bytes) { return p.target_bytes < bytes; });
  if (at != points_.end() && at->target_bytes == point.target_bytes) {
    *at = point;
  } else {
    points_.insert(at, point);
  }
}

std::vector<float> RdCurve::l2_series() const {
  std::vector<float> series;
  series.reserve(points_.size());
  for (const RdPoint& p : points_) series.push_back(static_cast<float>(p.l2_pct));
  return series;
}

}  // namespace sww::viewer
