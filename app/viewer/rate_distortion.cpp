// Rate-distortion bookkeeping (see rate_distortion.h).
#include "rate_distortion.h"

#include <algorithm>
#include <cmath>

namespace sww::viewer {

void RdCurve::add(const RdPoint& point) {
  points_.erase(
      std::remove_if(points_.begin(), points_.end(),
                     [&](const RdPoint& p) { return p.target_bytes == point.target_bytes; }),
      points_.end());
  const auto at =
      std::upper_bound(points_.begin(), points_.end(), point.file_bytes,
                       [](size_t bytes, const RdPoint& p) { return bytes < p.file_bytes; });
  points_.insert(at, point);
}

std::vector<RdPlotPoint> RdCurve::plot_points() const {
  std::vector<RdPlotPoint> out;
  if (points_.empty()) return out;
  const double lo = std::log(static_cast<double>(std::max<size_t>(points_.front().file_bytes, 1)));
  const double hi = std::log(static_cast<double>(std::max<size_t>(points_.back().file_bytes, 1)));
  double l2_max = 0;
  for (const RdPoint& p : points_) l2_max = std::max(l2_max, p.l2_pct);
  out.reserve(points_.size());
  for (const RdPoint& p : points_) {
    const double x = std::log(static_cast<double>(std::max<size_t>(p.file_bytes, 1)));
    RdPlotPoint q;
    q.x = hi > lo ? static_cast<float>((x - lo) / (hi - lo)) : 0.5f;
    q.y = l2_max > 0 ? static_cast<float>(p.l2_pct / l2_max) : 0.0f;
    out.push_back(q);
  }
  return out;
}

}  // namespace sww::viewer
