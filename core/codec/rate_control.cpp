// Choosing L for a byte budget (see rate_control.h).
#include "codec/rate_control.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <system_error>
#include <thread>

#include "codec/lift_fit.h"
#include "codec/sharpen_fit.h"
#include "codec/surface_probe.h"
#include "common/checks.h"
#include "common/numeric.h"
#include "geometry/lift.h"
#include "mesh/mesh_measures.h"
#include "sharpen/sharpen.h"

namespace sww {
namespace {

// The bits per triangle at which the paper's formula (which assumes 4) gives the L that met the
// target: that L was 0.62, 0.69 and 0.65 times the paper's for the bunny at 4,000 bytes, the
// beetle once subdivided at 5,000 and the bunny twice subdivided at 8,000 (bench/speed_bench.cpp),
// 4 ratio^2 = 1.5, 1.9 and 1.7. (The files spend 1.7 to 2.0 bits per triangle: the retiler
// makes fewer triangles than the area over an equilateral triangle's.)
constexpr double kFirstBitsPerTriangle = 1.7;
// Near the target the size goes about as L^-1.5 (between the first two trials: -1.47 on the
// bunny, -1.35 on the beetle, -1.59 on the million-triangle bunny), less steeply than the
// triangle count because the angles cost more per triangle at a larger L. The search assumes it
// until its trials span enough of L to fit one.
constexpr double kDefaultSlope = -1.5;
constexpr double kMinFitSpan = 0.1;  // of log(L), for a fitted slope
// A round's two L lie this far each side of its guess (relative): the first round's guess is
// the roughest, and two sizes 6 % apart cover a target 6 % off it with a 3 % tolerance.
constexpr double kFirstSpread = 0.02;
constexpr double kSpread = 0.01;

std::string format_length(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.5g", value);
  return text;
}

// The L whose size the trials that retiled predict to be `target`: a line fitted to log(bytes)
// against log(L) over the trials within a factor 1.5 of the target (all of them when fewer than
// two are), with kDefaultSlope until they span kMinFitSpan of log(L). Sizes near the target
// scatter by a few percent about the trend, which a fit averages and a secant through the last
// two trials would follow.
double fitted_length(const std::vector<SwingWrapperTrial>& trials, double target) {
  std::vector<std::pair<double, double>> near, all;  // (log L, log bytes)
  for (const SwingWrapperTrial& t : trials) {
    if (!t.ok) continue;
    const double y = std::log(static_cast<double>(t.bytes));
    all.emplace_back(std::log(t.requested_length), y);
    if (std::abs(y - std::log(target)) < std::log(1.5)) near.push_back(all.back());
  }
  const std::vector<std::pair<double, double>>& points = near.size() >= 2 ? near : all;
  double mx = 0, my = 0, lo = HUGE_VAL, hi = -HUGE_VAL;
  for (const auto& [x, y] : points) {
    mx += x;
    my += y;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  const auto n = static_cast<double>(points.size());
  mx /= n;
  my /= n;
  double slope = kDefaultSlope;
  if (hi - lo >= kMinFitSpan) {
    double sxy = 0, sxx = 0;
    for (const auto& [x, y] : points) {
      sxy += (x - mx) * (y - my);
      sxx += (x - mx) * (x - mx);
    }
    slope = std::clamp(sxy / sxx, -3.0, -0.75);
  }
  return std::exp(mx + (std::log(target) - my) / slope);
}

// Whether a trial's retiling passed the triangle ceiling (L too small for the budget).
bool at_ceiling(const SwingWrapperTrial& t) {
  return !t.ok && t.retile_failure && t.retile_failure->triangle_ceiling > 0;
}

// After a trial passed the ceiling: half way (geometrically) to the nearest larger L tried,
// when that retiled or failed more than 10 % above; 1.5 times the L when none was tried; 0
// (stop) when a failure lies just above, which leaves no L between.
double above_ceiling(const std::vector<SwingWrapperTrial>& trials) {
  const double length = trials.back().requested_length;
  double above = 0;
  bool above_ok = false;
  for (const SwingWrapperTrial& t : trials) {
    if (t.requested_length <= length || (above > 0 && t.requested_length >= above)) continue;
    above = t.requested_length;
    above_ok = t.ok;
  }
  if (above == 0) return 1.5 * length;
  if (!above_ok && above < 1.1 * length) return 0;
  return std::sqrt(above * length);
}

// The next L to try from the trials so far (sizes fall as L grows); 0 when none is left.
double next_length(const std::vector<SwingWrapperTrial>& trials, double target) {
  const SwingWrapperTrial& last = trials.back();
  if (at_ceiling(last)) return above_ceiling(trials);
  double above = 0, below = 0;  // largest L still too big a file, smallest L already too small
  double failed = 0;            // smallest L that did not retile (below the ceiling)
  double ceiling = 0;           // largest L that passed the ceiling
  for (const SwingWrapperTrial& t : trials) {
    if (at_ceiling(t)) {
      ceiling = std::max(ceiling, t.requested_length);
      continue;
    }
    if (!t.ok) {
      failed = failed == 0 ? t.requested_length : std::min(failed, t.requested_length);
      continue;
    }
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
  double length = fitted_length(trials, target);
  // Stay inside the bracket and below the smallest failure.
  if (above > 0 && below > 0 && (length <= above || length >= below)) {
    length = std::sqrt(above * below);
  }
  if (failed > 0 && length >= failed) {
    const double lo = std::max(above, last.requested_length);
    length = std::sqrt(lo * failed);
  }
  if (ceiling > 0 && length <= ceiling) length = std::sqrt(ceiling * last.requested_length);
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
                      SharpenFit* sharpen, DenoiseFit* denoise) {
  if (!settings.auto_lift && !settings.auto_sharpen && !settings.auto_denoise) return Status::ok();
  Result<SurfaceProbe> probe = SurfaceProbe::build(mesh);
  if (!probe.is_ok()) return probe.status();
  // What the decoder delivers before its last steps, lifted in place once the lift is known.
  IndexedMesh delivered = without_holes(retiled);
  if (settings.auto_lift) codec.lift = fit_lift_code(*probe, delivered);
  if (!settings.auto_sharpen && !settings.auto_denoise) return Status::ok();
  // The sharpening and denoising decisions after a lift (code `lift`), and the L2 they leave.
  struct Finish {
    SharpenFit sharpen;
    DenoiseFit denoise;
    double rms = 0;
  };
  auto finish = [&](IndexedMesh m, uint8_t lift) {
    Finish f;
    apply_lift(m.positions, m.triangles, lift);
    f.sharpen.code = codec.sharpen;
    if (settings.auto_sharpen) f.sharpen = fit_sharpen_code(*probe, m);
    f.rms = f.sharpen.code != 0 ? f.sharpen.rms_after : f.sharpen.rms_before;
    f.denoise.code = codec.denoise;
    if (settings.auto_denoise) {
      sharpen_mesh(m.positions, m.triangles, f.sharpen.code);
      // f.rms is m's: the sharpening fit measured this very mesh (or m unsharpened), unless it
      // did not decide the sharpening.
      f.denoise = fit_denoise_code(*probe, m, settings.auto_sharpen ? f.rms : -1);
      if (f.denoise.code != 0) f.rms = f.denoise.rms_after;
    }
    return f;
  };
  Finish best = finish(delivered, codec.lift);
  // The lift is fitted to the rounded mesh; where sharpening restores creases it can cost more
  // than it gains there: without it, when that ends closer to M (both branches measured, so
  // only when the encoder decides the sharpening).
  if (settings.auto_lift && settings.auto_sharpen && codec.lift != 0 && best.sharpen.code != 0) {
    Finish unlifted = finish(delivered, 0);
    if (unlifted.rms < best.rms) {
      best = unlifted;
      codec.lift = 0;
    }
  }
  if (settings.auto_sharpen) *sharpen = best.sharpen;
  if (settings.auto_denoise) *denoise = best.denoise;
  codec.sharpen = best.sharpen.code;
  codec.denoise = best.denoise.code;
  return Status::ok();
}

double first_bits_per_triangle() {
  return kFirstBitsPerTriangle;
}

double first_edge_length(double area, size_t target_bytes) {
  // The paper's L at 4 bits per triangle; the triangles go as 1 / L^2.
  return paper_edge_length(area, target_bytes) * std::sqrt(kFirstBitsPerTriangle / 4);
}

Result<SwingWrapperEncoding> encode_mesh_swingwrapper(const IndexedMesh& mesh,
                                                      const SwingWrapperEncodeSettings& settings,
                                                      RetileFailure* failure) {
  RetileOptions options = settings.retile;
  if (settings.auto_angle_bits) {
    options.angle_bits = auto_angle_bits(options.edge_length, bounding_box_diagonal(mesh));
  }
  RetileFailure report;
  Result<RetileResult> retiled = retile(mesh, options, &report);
  if (!retiled.is_ok()) {
    if (failure != nullptr && retiled.status().code() == StatusCode::kRetileFailure) {
      *failure = report;
    }
    return retiled.status();
  }
  SwingWrapperEncoding out;
  SwingWrapperEncodeOptions codec = settings.codec;
  codec.angle_bits = options.angle_bits;
  SWW_RETURN_IF_ERROR(fit_last_steps(mesh, settings, *retiled, codec, &out.sharpen, &out.denoise));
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
    run.codec.sharpen = kDefaultSharpenCode;
  }
  // And the denoising code, after the sharpening.
  if (settings.auto_denoise) {
    run.auto_denoise = false;
    run.codec.denoise = 1;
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

// A trial's retiling and encoding at L = length (any thread), and how long it took.
struct Attempt {
  double length = 0;
  Result<SwingWrapperEncoding> encoded = Status(StatusCode::kCancelled, "not run");
  std::optional<RetileFailure> failure;  // the retiler's report, when it failed
  double seconds = 0;
};

// Whether a second trial would get a core of its own: two cores or more, and (where the system
// tells) a load average that leaves one free. On a busy machine two trials at once share one
// core and the first, which decides most searches, takes twice as long.
bool two_cores_idle() {
  const unsigned cores = std::thread::hardware_concurrency();
  if (cores < 2) return false;
#if defined(__unix__) || defined(__APPLE__)
  double load = 0;
  if (getloadavg(&load, 1) == 1) return load + 1.5 <= static_cast<double>(cores);
#endif
  return true;
}

bool within_tolerance(size_t bytes, double target, const TargetSizeOptions& options) {
  return std::abs(static_cast<double>(bytes) / target - 1) <= options.tolerance;
}

// What the trials of a round share while they run: the first of them (in the round's order)
// known to be within tolerance. Those after it are dropped whatever they give, so they stop.
struct RoundState {
  std::atomic<size_t> first_hit{SIZE_MAX};
};

// What a round's trial needs besides its L.
struct AttemptContext {
  const IndexedMesh& mesh;
  const SwingWrapperEncodeSettings& run;
  const TargetSizeOptions& options;
  const std::function<bool()>& cancelled;
  double target = 0;
};

// The attempt numbered `number` (from 1 in the search), `index` in its round.
Attempt attempt(const AttemptContext& context, double length, size_t number, size_t index,
                RoundState& round) {
  SwingWrapperEncodeSettings run = context.run;
  run.retile.edge_length = length;
  const std::function<bool(size_t)> caller = run.retile.on_progress;
  run.retile.on_progress = [&context, &round, caller, number, index](size_t triangles) {
    if (context.options.on_growth) context.options.on_growth(number, triangles);
    if (caller && !caller(triangles)) return false;
    if (round.first_hit.load() < index) return false;  // dropped anyway
    return !(context.cancelled && context.cancelled());
  };
  Attempt a;
  a.length = length;
  const auto start = std::chrono::steady_clock::now();
  RetileFailure failure;
  a.encoded = encode_mesh_swingwrapper(context.mesh, run, &failure);
  if (!a.encoded.is_ok() && a.encoded.status().code() == StatusCode::kRetileFailure &&
      !failure.stage.empty()) {
    a.failure = failure;
  }
  a.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (a.encoded.is_ok() &&
      within_tolerance(a.encoded->file.size(), context.target, context.options)) {
    size_t hit = round.first_hit.load();
    while (index < hit && !round.first_hit.compare_exchange_weak(hit, index)) {
    }
  }
  return a;
}

// The trial an attempt makes, kept in out.best when it comes closest so far. A retiling failure
// is a trial that failed; any other error ends the search.
Result<SwingWrapperTrial> judge(Attempt& a, SwingWrapperEncodeSettings& run, double target,
                                TargetSizeResult& out, SizeSearch& search) {
  SwingWrapperTrial trial;
  trial.requested_length = a.length;
  trial.seconds = a.seconds;
  if (!a.encoded.is_ok()) {
    if (a.encoded.status().code() != StatusCode::kRetileFailure) return a.encoded.status();
    if (search.first_failure.is_ok()) search.first_failure = a.encoded.status();
    trial.failure = a.encoded.status().message();
    trial.retile_failure = std::move(a.failure);
    trial.angle_bits = run.retile.angle_bits;
    out.smallest_failed_length =
        out.smallest_failed_length == 0 ? a.length : std::min(out.smallest_failed_length, a.length);
    return trial;
  }
  // The adaptive field's strength, range and grading stay the caller's: only L is searched. Its
  // reference curvature (κ in model units, so it holds at any L) comes from the first trial's
  // uniform run, and later trials reuse it instead of running their own.
  if (run.retile.adapt.strength > 0 && !(run.retile.adapt.reference_curvature > 0)) {
    run.retile.adapt.reference_curvature = a.encoded->retiled.reference_curvature;
  }
  trial.ok = true;
  trial.bytes = a.encoded->file.size();
  trial.angle_bits = a.encoded->stats.angle_bits;
  out.largest_workable_length = std::max(out.largest_workable_length, a.length);
  const double error = std::abs(std::log(static_cast<double>(trial.bytes) / target));
  if (error < search.best_error) {
    search.best_error = error;
    out.best = std::move(*a.encoded);
  }
  return trial;
}

// Fits the decoder's last steps to the chosen trial and encodes it again with them.
Status fit_best_last_steps(const IndexedMesh& mesh, const SwingWrapperEncodeSettings& settings,
                           const SwingWrapperEncodeSettings& run, SwingWrapperEncoding& best) {
  SwingWrapperEncodeOptions codec = run.codec;
  codec.angle_bits = best.stats.angle_bits;
  if (settings.auto_lift) codec.lift = 0;
  SWW_RETURN_IF_ERROR(
      fit_last_steps(mesh, settings, best.retiled, codec, &best.sharpen, &best.denoise));
  Result<std::vector<uint8_t>> file = encode_swingwrapper(best.retiled, codec, &best.stats);
  if (!file.is_ok()) return file.status();
  best.file = std::move(*file);
  return Status::ok();
}

// The L of the next round: the guess (the first L, or next_length()), and beside it a second
// when two trials are left and the trials so far all retiled (a failure makes the search bisect,
// one L at a time), and the adaptive field's reference curvature is known (the first trial
// fixes it for the others). Empty when the guess repeats the last L (no progress left).
std::vector<double> round_lengths(const std::vector<SwingWrapperTrial>& trials, double target,
                                  double first_length, int trials_left, bool adapt_pending,
                                  double floor_length) {
  const double guess = trials.empty() ? first_length : next_length(trials, target);
  if (!(guess >= floor_length)) return {};  // more triangles than the budget can hold
  if (!trials.empty() && std::abs(guess / trials.back().requested_length - 1) < 1e-4) return {};
  const bool all_ok =
      std::all_of(trials.begin(), trials.end(), [](const SwingWrapperTrial& t) { return t.ok; });
  if (trials_left < 2 || !all_ok || adapt_pending) return {guess};
  const double spread = 1 + (trials.empty() ? kFirstSpread : kSpread);
  return {guess / spread, guess * spread};
}

// Runs attempts at `lengths`, numbered from `first_number`, on one thread each (on this one
// when no thread can be started).
std::vector<Attempt> run_round(const AttemptContext& context, const std::vector<double>& lengths,
                               size_t first_number) {
  RoundState round;
  std::vector<Attempt> attempts(lengths.size());
  std::vector<uint8_t> started(lengths.size(), 0);
  std::vector<std::thread> workers;
  for (size_t i = 1; i < lengths.size(); ++i) {
    try {
      workers.emplace_back(
          [&, i] { attempts[i] = attempt(context, lengths[i], first_number + i, i, round); });
      started[i] = 1;
    } catch (const std::system_error&) {
      break;
    }
  }
  for (size_t i = 0; i < lengths.size(); ++i) {
    if (!started[i]) attempts[i] = attempt(context, lengths[i], first_number + i, i, round);
  }
  for (std::thread& w : workers) w.join();
  return attempts;
}

// The error when no trial retiled: the range of L tried and the first failure.
Status no_retiling(const TargetSizeResult& out, const TargetSizeOptions& options,
                   const Status& first_failure) {
  double lo = HUGE_VAL, hi = 0;
  for (const SwingWrapperTrial& t : out.trials) {
    lo = std::min(lo, t.requested_length);
    hi = std::max(hi, t.requested_length);
  }
  const std::string floor = lo < out.floor_length * 1.5
                                ? "; no finer L than " + format_length(out.floor_length) +
                                      " is tried: about " + std::to_string(out.max_triangles) +
                                      " triangles, what " + std::to_string(options.target_bytes) +
                                      " bytes can hold at the format's smallest bits per triangle"
                                : "";
  return Status(StatusCode::kRetileFailure,
                "no retiling succeeded for " + std::to_string(options.target_bytes) +
                    " bytes at any L tried (" + format_length(lo) + " to " + format_length(hi) +
                    (hi <= out.first_length ? "; the size may be too small for this shape" : "") +
                    floor + "): " + first_failure.message());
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
  const double area = surface_area(mesh);
  out.first_length = paper_edge_length(area, options.target_bytes);
  // k stays matched to the paper's L, as it was before the first L moved.
  SwingWrapperEncodeSettings run = trial_settings(mesh, settings, out.first_length);
  // The triangle ceiling of every trial, and the finest L the search tries (codec/
  // swingwrapper_codec.h: what the budget can hold at the format's fewest bits per triangle).
  out.max_triangles = max_triangles_for_bytes(options.target_bytes);
  if (run.retile.max_triangles == 0 || run.retile.max_triangles > out.max_triangles) {
    run.retile.max_triangles = out.max_triangles;
    run.retile.ceiling_bytes = options.target_bytes;
  }
  out.floor_length = edge_length_for_triangles(mesh, static_cast<double>(out.max_triangles));
  const bool parallel = options.threads >= 2 || (options.threads == 0 && two_cores_idle());
  SizeSearch search;
  // Rounds of trials from the first L, each round's L from the sizes so far, until one is within
  // tolerance. One thread runs a round's trials in order and stops at the first within it; two
  // threads run them at once and drop those after it: the same trials either way.
  while (!out.within_tolerance && static_cast<int>(out.trials.size()) < options.max_trials) {
    const int left = options.max_trials - static_cast<int>(out.trials.size());
    const bool adapt_pending =
        run.retile.adapt.strength > 0 && !(run.retile.adapt.reference_curvature > 0);
    const std::vector<double> lengths =
        round_lengths(out.trials, target, first_edge_length(area, options.target_bytes), left,
                      adapt_pending, out.floor_length);
    if (lengths.empty()) break;  // no progress left
    for (size_t next = 0; next < lengths.size() && !out.within_tolerance;) {
      if (cancelled && cancelled()) {
        return Status(StatusCode::kCancelled, "encode_to_size: cancelled after " +
                                                  std::to_string(out.trials.size()) + " trials");
      }
      // In parallel the round's trials all run now; one after the other, the next alone.
      const size_t count = parallel ? lengths.size() - next : 1;
      const std::vector<double> now(lengths.begin() + static_cast<std::ptrdiff_t>(next),
                                    lengths.begin() + static_cast<std::ptrdiff_t>(next + count));
      next += count;
      const AttemptContext context{mesh, run, options, cancelled, target};
      for (Attempt& a : run_round(context, now, out.trials.size() + 1)) {
        if (out.within_tolerance) break;  // dropped: one thread would not have run it
        Result<SwingWrapperTrial> trial = judge(a, run, target, out, search);
        if (!trial.is_ok()) return trial.status();
        out.trials.push_back(*trial);
        if (progress) progress(*trial);
        out.within_tolerance = trial->ok && within_tolerance(trial->bytes, target, options);
      }
    }
  }
  // The closest trial, or why there is none.
  if (out.best.file.empty()) return no_retiling(out, options, search.first_failure);
  if (settings.auto_lift || settings.auto_sharpen || settings.auto_denoise) {
    SWW_RETURN_IF_ERROR(fit_best_last_steps(mesh, settings, run, out.best));
  }
  if (!out.within_tolerance) out.note = size_note(out, options);
  return out;
}

}  // namespace sww
