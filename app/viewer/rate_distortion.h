// The rate-distortion plot of the current model: at a few budgets (bits per input triangle),
// the retiling, the simplification and the reference (decimation + Draco, compare/compare.h),
// each file's real size against its symmetric L2 distance to M in % of the diagonal. The points
// are measured in the background, a budget at a time, and fill the plot as they come; the
// current coding's files are marked on it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "background_job.h"
#include "model_pipeline.h"

namespace sww::viewer {

enum class RdSeries { kRetiled = 0, kSimplified, kReference };
constexpr int kNumRdSeries = 3;
const char* rd_series_name(RdSeries series);  // "retiled", "simplified", "decimated + Draco"

// One file of one series; ok false where that coding has nothing at the budget.
struct RdValue {
  bool ok = false;
  size_t bytes = 0;
  double l2_pct = 0;
};

struct RdSample {
  size_t budget = 0;
  std::array<RdValue, kNumRdSeries> values{};
};

// A point of the plot, both coordinates in [0, 1]: x the log of the file size, y the log of the
// L2 distance, between the smallest and the largest of all points and marks.
struct RdPlotPoint {
  float x = 0, y = 0;
};

struct RdLayout {
  std::array<std::vector<RdPlotPoint>, kNumRdSeries> curves;  // in order of budget
  std::vector<RdPlotPoint> marks;                             // as given to layout()
  float target_x = -1;  // the target's x; -1 when no point is plotted
  double bytes_lo = 0, bytes_hi = 0, l2_lo = 0, l2_hi = 0;  // the axes' ranges
};

class RdPlot {
 public:
  // Inserts `sample` in order of budget, replacing the one with the same budget.
  void add(const RdSample& sample);
  void clear() { samples_.clear(); }
  const std::vector<RdSample>& samples() const { return samples_; }
  // The curves on log-log axes spanning every point and every mark (bytes, L2 %) with a positive
  // L2, and the target's place on the x axis (clamped to the axis). A single size or a single
  // error sits at 0.5.
  RdLayout layout(size_t target_bytes, const std::vector<RdValue>& marks = {}) const;

 private:
  std::vector<RdSample> samples_;
};

// The plot's budgets for a model of `triangles` triangles at `rates` bits per input triangle;
// budgets under 64 bytes (no file that small holds a mesh) are left out, duplicates merged.
std::vector<size_t> rd_budgets(size_t triangles, const std::vector<double>& rates);

// The three codings of `model` at `budget` bytes, each measured against M: the retiling with
// `settings` (encode_to_size), the simplification (encode_simplified_to_size) and the reference
// (decimation + Draco, quantization 6..14). A coding that fails or misses the budget by more
// than the rate control's tolerance has no value. kCancelled when `progress` is cancelled.
Result<RdSample> measure_rd_sample(const LoadedModel& model, size_t budget,
                                   const RetileSettings& settings, JobProgress& progress);

}  // namespace sww::viewer
