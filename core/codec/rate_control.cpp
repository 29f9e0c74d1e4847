// Choosing L for a byte budget (see rate_control.h).
#include "codec/rate_control.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "codec/lift_fit.h"
#include "codec/surface_probe.h"
#include "common/checks.h"
#include "common/numeric.h"
#include "mesh/mesh_measures.h"

namespace sww {
namespace {

std::string format_length(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.5g", value);
  return text;
}

// The next L to try from the trials so far (sizes fall as L grows).
double next_length(const std::vector<SwingWrapperTrial>& trials, double target) {
  const SwingWrapperTrial& last = trials.back();
  double above = 0, below = 0;  // largest L still too big a file, smallest L already too small
  double failed = 0;            // smallest L that did not retile
  const SwingWrapperTrial* prev_ok = nullptr;
  for (const SwingWrapperTrial& t : trials) {
    if (!t.ok) {
      failed = failed == 0 ? t.requested_length : std::min(failed, t.requested_length);
      continue;
    }
    if (&t != &last) prev_ok = &t;
    if (static_cast<double>(t.bytes) > target) above = std::max(above, t.requested_length);
    if (static_cast<double>(t.bytes) < target) {
      below = below == 0 ? t.requested_length : std::min(below, t.requested_length);
    }
  }
  if (!last.ok) {
    // Bisect towards the largest smaller L that worked.
    double best_ok = 0;
    for (const SwingWrapperTrial& t : trials) {
      if (t.ok && t.requested_length < last.requested_length) {
        best_ok = std::max(best_ok, t.requested_length);
      }
    }
    if (best_ok > 0) return std::sqrt(best_ok * last.requested_length);
    // A failure below a working L (a path that found no way at this L): step back half way.
    double above_ok = 0;
    for (const SwingWrapperTrial& t : trials) {
      if (t.ok && (above_ok == 0 || t.requested_length < above_ok)) above_ok = t.requested_length;
    }
    if (above_ok > 0) {
      return std::sqrt(above_ok * last.requested_length) *
             (1 + 1e-3 * static_cast<double>(trials.size()));
    }
    // Nothing retiled yet. L may be too large for the shape (shrink), or a path may have found
    // no way through at this L only (a local accident): alternate ever smaller and slightly
    // larger L around the first guess.
    const double k = std::ceil(static_cast<double>(trials.size()) / 2);
    const double factor = trials.size() % 2 == 1 ? std::pow(0.7, k) : 1 + 0.15 * k;
    return trials.front().requested_length * factor;
  }
  // Secant on log(bytes) against log(L); -2 (area over L^2) until there are two points.
  double slope = -2;
  if (prev_ok != nullptr && prev_ok->requested_length != last.requested_length) {
    slope = (std::log(static_cast<double>(last.bytes)) -
             std::log(static_cast<double>(prev_ok->bytes))) /
            (std::log(last.requested_length) - std::log(prev_ok->requested_length));
    slope = std::clamp(slope, -4.0, -0.5);
  }
  double length =
      last.requested_length * std::exp((std::log(target) - std::log(last.bytes)) / slope);
  // Stay inside the bracket and below the smallest failure.
  if (above > 0 && below > 0 && (length <= above || length >= below)) {
    length = std::sqrt(above * below);
  }
  if (failed > 0 && length >= failed) {
    const double lo = std::max(above, last.requested_length);
    length = std::sqrt(lo * failed);
  }
  return length;
}

}  // namespace

int auto_angle_bits(double edge_length, double diagonal) {
  if (!(edge_length > 0) || !(diagonal > 0)) return 8;
  const double k = std::ceil(std::log2(diagonal / edge_length));
  return static_cast<int>(std::clamp(k, 4.0, 12.0));
}

double paper_edge_length(double area, size_t target_bytes) {
  const double bits = 8.0 * static_cast<double>(target_bytes);
  return 4 * std::sqrt(area / (bits * kSqrt3));
}

Status fit_last_steps(const IndexedMesh& mesh, const SwingWrapperEncodeSettings& settings,
                      const RetileResult& retiled, SwingWrapperEncodeOptions& codec,
                      SharpenFit* sharpen) {
  if (!settings.auto_lift && !settings.auto_sharpen) return Status::ok();
  Result<SurfaceProbe> probe = SurfaceProbe::build(mesh);
  if (!probe.is_ok()) return probe.status();
  if (settings.auto_lift) codec.lift = fit_lift(*probe, retiled);
  if (settings.auto_sharpen) {
    *sharpen = fit_sharpen(*probe, retiled, codec.lift);
    codec.sharpen = sharpen->code;
  }
  return Status::ok();
}

Result<SwingWrapperEncoding> encode_mesh_swingwrapper(const IndexedMesh& mesh,
                                                      const SwingWrapperEncodeSettings& settings) {
  RetileOptions options = settings.retile;
  if (settings.auto_angle_bits) {
    options.angle_bits = auto_angle_bits(options.edge_length, bounding_box_diagonal(mesh));
  }
  Result<RetileResult> retiled = retile(mesh, options);
  if (!retiled.is_ok()) return retiled.status();
  SwingWrapperEncoding out;
  SwingWrapperEncodeOptions codec = settings.codec;
  codec.angle_bits = options.angle_bits;
  SWW_RETURN_IF_ERROR(fit_last_steps(mesh, settings, *retiled, codec, &out.sharpen));
  Result<std::vector<uint8_t>> file = encode_swingwrapper(*retiled, codec, &out.stats);
  if (!file.is_ok()) return file.status();
  out.file = std::move(*file);
  out.retiled = std::move(*retiled);
  out.requested_length = options.edge_length;
  return out;
}

namespace {

// The settings of every trial. k is matched to the first guess and then kept: a k that changed
// between trials would make the size jump by a sixth at the switch and the search could not
// settle near it.
SwingWrapperEncodeSettings trial_settings(const IndexedMesh& mesh,
                                          const SwingWrapperEncodeSettings& settings,
                                          double first_length) {
  SwingWrapperEncodeSettings run = settings;
  // The lift is fitted once, to the chosen trial; the trials carry a placeholder strength so
  // that their sizes count its header byte.
  if (settings.auto_lift) {
    run.auto_lift = false;
    run.codec.lift = 1;
  }
  // So is the sharpening threshold, after the lift.
  if (settings.auto_sharpen) {
    run.auto_sharpen = false;
    run.codec.sharpen = 1;
  }
  if (settings.auto_angle_bits) {
    run.auto_angle_bits = false;
    run.retile.angle_bits = auto_angle_bits(first_length, bounding_box_diagonal(mesh));
  }
  return run;
}

// What the search keeps besides its result.
struct SizeSearch {
  double best_error = HUGE_VAL;  // |log(bytes / target)| of out.best
  Status first_failure;
};

// One trial at L = length, kept in out.best when it comes closest so far. A retiling failure is
// a trial that failed; any other error ends the search.
Result<SwingWrapperTrial> run_trial(const IndexedMesh& mesh, SwingWrapperEncodeSettings& run,
                                    double length, double target, TargetSizeResult& out,
                                    SizeSearch& search) {
  run.retile.edge_length = length;
  const auto start = std::chrono::steady_clock::now();
  Result<SwingWrapperEncoding> encoded = encode_mesh_swingwrapper(mesh, run);
  SwingWrapperTrial trial;
  trial.requested_length = length;
  trial.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!encoded.is_ok()) {
    if (encoded.status().code() != StatusCode::kRetileFailure) return encoded.status();
    if (search.first_failure.is_ok()) search.first_failure = encoded.status();
    trial.failure = encoded.status().message();
    out.smallest_failed_length =
        out.smallest_failed_length == 0 ? length : std::min(out.smallest_failed_length, length);
    return trial;
  }
  // The adaptive field's strength, range and grading stay the caller's: only L is searched. Its
  // reference curvature (κ in model units, so it holds at any L) comes from the first trial's
  // uniform run, and later trials reuse it instead of running their own.
  if (run.retile.adapt.strength > 0 && !(run.retile.adapt.reference_curvature > 0)) {
    run.retile.adapt.reference_curvature = encoded->retiled.reference_curvature;
  }
  trial.ok = true;
  trial.bytes = encoded->file.size();
  trial.angle_bits = encoded->stats.angle_bits;
  out.largest_workable_length = std::max(out.largest_workable_length, length);
  const double error = std::abs(std::log(static_cast<double>(trial.bytes) / target));
  if (error < search.best_error) {
    search.best_error = error;
    out.best = std::move(*encoded);
  }
  return trial;
}

// Fits the decoder's last steps to the chosen trial and encodes it again with them.
Status fit_best_last_steps(const IndexedMesh& mesh, const SwingWrapperEncodeSettings& settings,
                           const SwingWrapperEncodeSettings& run, SwingWrapperEncoding& best) {
  SwingWrapperEncodeOptions codec = run.codec;
  codec.angle_bits = best.stats.angle_bits;
  if (settings.auto_lift) codec.lift = 0;
  SWW_RETURN_IF_ERROR(fit_last_steps(mesh, settings, best.retiled, codec, &best.sharpen));
  Result<std::vector<uint8_t>> file = encode_swingwrapper(best.retiled, codec, &best.stats);
  if (!file.is_ok()) return file.status();
  best.file = std::move(*file);
  return Status::ok();
}

// The error when no trial retiled: the range of L tried and the first failure.
Status no_retiling(const TargetSizeResult& out, const TargetSizeOptions& options,
                   const Status& first_failure) {
  double lo = HUGE_VAL, hi = 0;
  for (const SwingWrapperTrial& t : out.trials) {
    lo = std::min(lo, t.requested_length);
    hi = std::max(hi, t.requested_length);
  }
  return Status(StatusCode::kRetileFailure,
                "no retiling succeeded for " + std::to_string(options.target_bytes) +
                    " bytes at any L tried (" + format_length(lo) + " to " + format_length(hi) +
                    (hi <= out.first_length ? "; the size may be too small for this shape" : "") +
                    "): " + first_failure.message());
}

// Why the best trial missed the tolerance: the shape's largest workable L, or the trials ran out.
std::string size_note(const TargetSizeResult& out, const TargetSizeOptions& options) {
  const size_t got = out.best.file.size();
  if (got > options.target_bytes && out.smallest_failed_length > 0) {
    return "the requested size needs a larger L than the shape can take: retiling fails at "
           "L = " +
           format_length(out.smallest_failed_length) + "; the largest workable L found is " +
           format_length(out.largest_workable_length) + ", giving " + std::to_string(got) +
           " bytes";
  }
  return "closest size reached in " + std::to_string(out.trials.size()) + " trials is " +
         std::to_string(got) + " bytes (L = " + format_length(out.best.requested_length) + ")";
}

}  // namespace

Result<TargetSizeResult> encode_to_size(
    const IndexedMesh& mesh, const SwingWrapperEncodeSettings& settings,
    const TargetSizeOptions& options, const std::function<void(const SwingWrapperTrial&)>& progress,
    const std::function<bool()>& cancelled) {
  SWW_RETURN_IF_ERROR(check_positive(static_cast<double>(options.target_bytes), "the target size"));
  const auto target = static_cast<double>(options.target_bytes);
  TargetSizeResult out;
  out.first_length = paper_edge_length(surface_area(mesh), options.target_bytes);
  SwingWrapperEncodeSettings run = trial_settings(mesh, settings, out.first_length);
  SizeSearch search;
  // Trials from the paper's L, each L from the sizes so far, until one is within tolerance.
  double length = out.first_length;
  for (int t = 0; t < options.max_trials; ++t) {
    if (cancelled && cancelled()) {
      return Status(StatusCode::kCancelled,
                    "encode_to_size: cancelled after " + std::to_string(t) + " trials");
    }
    Result<SwingWrapperTrial> trial = run_trial(mesh, run, length, target, out, search);
    if (!trial.is_ok()) return trial.status();
    out.trials.push_back(*trial);
    if (progress) progress(*trial);
    if (trial->ok &&
        std::abs(static_cast<double>(trial->bytes) / target - 1) <= options.tolerance) {
      out.within_tolerance = true;
      break;
    }
    const double next = next_length(out.trials, target);
    if (std::abs(next / length - 1) < 1e-4) break;  // no progress left
    length = next;
  }
  // The closest trial, or why there is none.
  if (out.best.file.empty()) return no_retiling(out, options, search.first_failure);
  if (settings.auto_lift || settings.auto_sharpen) {
    SWW_RETURN_IF_ERROR(fit_best_last_steps(mesh, settings, run, out.best));
  }
  if (!out.within_tolerance) out.note = size_note(out, options);
  return out;
}

}  // namespace sww
