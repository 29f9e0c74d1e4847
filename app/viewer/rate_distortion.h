// The rate-distortion points of the current model: one per target size retiled, with its L2
// and Hausdorff distances in % of the diagonal. A size tried again replaces its point.
#pragma once

#include <cstdint>
#include <vector>

namespace sww::viewer {

struct RdPoint {
  uint64_t target_bytes = 0;
  double estimated_bytes = 0;  // clers entropy + angle bits, until the codec exists
  double l2_pct = 0;
  double hausdorff_pct = 0;
};

class RdCurve {
 public:
  // Inserts `point` in order of target size, replacing one with the same size.
  void add(const RdPoint& point);
  void clear() { points_.clear(); }
  const std::vector<RdPoint>& points() const { return points_; }
  // The L2 values in order of size, for ImGui::PlotLines.
  std::vector<float> l2_series() const;

 private:
  std::vector<RdPoint> points_;
};

}  // namespace sww::viewer
