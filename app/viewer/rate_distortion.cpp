// The rate-distortion plot: its points, their layout and their measuring (see rate_distortion.h).
#include "rate_distortion.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace sww::viewer {
namespace {

constexpr size_t kMinBudget = 64;

// The reference's quantization range, as sww_mixed_bench and the README's table search it.
constexpr int kReferenceMinBits = 6, kReferenceMaxBits = 14;

// An axis on the log scale from lo to hi: where `value` lies, clamped to [0, 1]; 0.5 when the
// range is empty.
float on_log_axis(double value, double lo, double hi) {
  const double l = std::log(lo), h = std::log(hi);
  if (!(h > l)) return 0.5f;
  return static_cast<float>(std::clamp((std::log(value) - l) / (h - l), 0.0, 1.0));
}

bool plottable(const RdValue& v) {
  return v.ok && v.bytes > 0 && v.l2_pct > 0 && std::isfinite(v.l2_pct);
}

}  // namespace

const char* rd_series_name(RdSeries series) {
  switch (series) {
    case RdSeries::kRetiled:
      return "retiled";
    case RdSeries::kSimplified:
      return "simplified";
    case RdSeries::kReference:
      return "decimated + Draco";
  }
  return "?";
}

void RdPlot::add(const RdSample& sample) {
  samples_.erase(std::remove_if(samples_.begin(), samples_.end(),
                                [&](const RdSample& s) { return s.budget == sample.budget; }),
                 samples_.end());
  const auto at =
      std::upper_bound(samples_.begin(), samples_.end(), sample.budget,
                       [](size_t budget, const RdSample& s) { return budget < s.budget; });
  samples_.insert(at, sample);
}

RdLayout RdPlot::layout(size_t target_bytes, const std::vector<RdValue>& marks) const {
  RdLayout out;
  double bytes_lo = std::numeric_limits<double>::infinity(), bytes_hi = 0;
  double l2_lo = std::numeric_limits<double>::infinity(), l2_hi = 0;
  auto extend = [&](const RdValue& v) {
    if (!plottable(v)) return;
    bytes_lo = std::min(bytes_lo, static_cast<double>(v.bytes));
    bytes_hi = std::max(bytes_hi, static_cast<double>(v.bytes));
    l2_lo = std::min(l2_lo, v.l2_pct);
    l2_hi = std::max(l2_hi, v.l2_pct);
  };
  for (const RdSample& s : samples_) {
    for (const RdValue& v : s.values) extend(v);
  }
  for (const RdValue& v : marks) extend(v);
  if (!(bytes_hi > 0)) return out;
  out.bytes_lo = bytes_lo;
  out.bytes_hi = bytes_hi;
  out.l2_lo = l2_lo;
  out.l2_hi = l2_hi;
  auto point = [&](const RdValue& v) {
    return RdPlotPoint{on_log_axis(static_cast<double>(v.bytes), bytes_lo, bytes_hi),
                       on_log_axis(v.l2_pct, l2_lo, l2_hi)};
  };
  for (const RdSample& s : samples_) {
    for (int i = 0; i < kNumRdSeries; ++i) {
      const RdValue& v = s.values[static_cast<size_t>(i)];
      if (plottable(v)) out.curves[static_cast<size_t>(i)].push_back(point(v));
    }
  }
  for (const RdValue& v : marks) {
    if (plottable(v)) out.marks.push_back(point(v));
  }
  out.target_x =
      on_log_axis(static_cast<double>(std::max<size_t>(target_bytes, 1)), bytes_lo, bytes_hi);
  return out;
}

std::vector<size_t> rd_budgets(size_t triangles, const std::vector<double>& rates) {
  std::vector<size_t> out;
  for (double rate : rates) {
    const auto budget =
        static_cast<size_t>(std::llround(rate * static_cast<double>(triangles) / 8.0));
    if (budget >= kMinBudget) out.push_back(budget);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

Result<RdSample> measure_rd_sample(const LoadedModel& model, size_t budget,
                                   const RetileSettings& settings, JobProgress& progress) {
  RdSample sample;
  sample.budget = budget;
  const double limit = static_cast<double>(budget) * (1.0 + TargetSizeOptions{}.tolerance);
  char stage[96];
  std::snprintf(stage, sizeof stage, "%zu B: simplifying", budget);
  progress.set(0.05f, stage);
  Result<SimplifiedEncoding> simplified = encode_simplified_to_size(model.mesh, budget);
  if (simplified) {
    sample.values[static_cast<size_t>(RdSeries::kSimplified)] = {true, simplified->file.size(),
                                                                 simplified->l2_pct};
  }
  if (progress.is_cancelled()) return Status(StatusCode::kCancelled, "cancelled");
  std::snprintf(stage, sizeof stage, "%zu B: decimating + Draco", budget);
  progress.set(0.2f, stage);
  Result<BaselineResult> reference =
      baseline_at_budget(model.mesh, budget, kReferenceMinBits, kReferenceMaxBits);
  if (reference) {
    sample.values[static_cast<size_t>(RdSeries::kReference)] = {true, reference->measured.bytes,
                                                                reference->measured.l2_pct};
  }
  if (progress.is_cancelled()) return Status(StatusCode::kCancelled, "cancelled");
  std::snprintf(stage, sizeof stage, "%zu B: retiling", budget);
  progress.set(0.4f, stage);
  Result<SwingWrapperMeasured> retiled =
      swingwrapper_at_size(model.mesh, budget, codec_settings(settings),
                           [&progress] { return progress.is_cancelled(); });
  if (progress.is_cancelled()) return Status(StatusCode::kCancelled, "cancelled");
  // A retiling that fails or misses the budget has no point; one whose own file does not decode
  // is an error.
  if (!retiled) {
    const StatusCode code = retiled.status().code();
    if (code == StatusCode::kCorruptData || code == StatusCode::kTruncated ||
        code == StatusCode::kUnsupported) {
      return retiled.status().with_context("decoding the retiled .swg");
    }
  } else if (static_cast<double>(retiled->measured.bytes) <= limit) {
    sample.values[static_cast<size_t>(RdSeries::kRetiled)] = {true, retiled->measured.bytes,
                                                              retiled->measured.l2_pct};
  }
  progress.set(1.0f, "done");
  return sample;
}

}  // namespace sww::viewer
