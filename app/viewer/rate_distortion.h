// The rate-distortion points of the current model: one per target size coded, with the real
// size of its SwingWrapper file and its L2 and Hausdorff distances in % of the diagonal. A target
// size coded again replaces its point.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sww::viewer {

struct RdPoint {
  uint64_t target_bytes = 0;
  size_t file_bytes = 0;  // the .swg obtained for target_bytes
  double l2_pct = 0;
  double hausdorff_pct = 0;
};

// A point of the plot, both coordinates in [0, 1]: x the log of the file size between the
// smallest and the largest, y the L2 distance over the largest.
struct RdPlotPoint {
  float x = 0, y = 0;
};

class RdCurve {
 public:
  // Inserts `point` in order of file size, replacing the one with the same target size.
  void add(const RdPoint& point);
  void clear() { points_.clear(); }
  const std::vector<RdPoint>& points() const { return points_; }
  // The points in order of file size; a single point or equal sizes sit at x = 0.5, a curve
  // with no error at y = 0.
  std::vector<RdPlotPoint> plot_points() const;

 private:
  std::vector<RdPoint> points_;
};

}  // namespace sww::viewer
