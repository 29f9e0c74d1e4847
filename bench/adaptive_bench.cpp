// The adaptive edge length (issue 12) against today's uniform L: symmetric L2 distance (RMS, %
// of the bounding-box diagonal) and valence-6 share at equal triangle count (retile only, at a
// tenth and a quarter of the input's triangles), and at equal bytes through encode_to_size().
//
// Equal count: L is corrected (L·sqrt(count / target)) until the count is within 1.5 % of the
// target (at most 4 runs), then the error is scaled by count / target (L2 goes as h², so as
// 1 / count). The reference curvature of every variant is the median estimate of the uniform
// retiling at the same target (what retile() picks), so all variants share it.
//
// Equal bytes: L2 x bytes against uniform (the rate control misses by a few per cent, and L2
// goes about as 1 / bytes), each the mean over three budgets 3 % apart. Uniform's own three
// would be equal were the error exactly ∝ 1 / bytes: how far they spread is the noise, and a
// variant gains only where its mean lies below 1 by more than that.
// Non-manifold models (suzanne, teapot) are loaded repaired, as `encode --repair` does.
//
// Usage: [SWW_VARIANTS=name,...] sww_adaptive_bench [count|bytes|all] [model[@bytes] ...]
// (bytes: every model at its budgets in kBudgets, or @bytes alone)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "bench_support.h"
#include "codec/rate_control.h"
#include "mesh/mesh_io.h"
#include "metrics/surface_distance.h"
#include "retile/retiler.h"

namespace {

using sww::RetileOptions;
using sww::RetileResult;
using sww::SizingOptions;

struct Variant {
  const char* name;
  SizingOptions adapt;
};

std::vector<Variant> variants() {
  std::vector<Variant> v;
  SizingOptions base;
  base.strength = 1;
  base.range = 2;
  base.grading = 1.25;
  v.push_back({"s1 r2 g1.25 k^-1/3 gate+behind", base});
  SizingOptions o = base;
  o.grading = 1.1;
  v.push_back({"grading 1.1", o});
  o = base;
  o.grading = 1.5;
  v.push_back({"grading 1.5", o});
  o = base;
  o.range = 3;
  v.push_back({"range 3", o});
  o = base;
  o.exponent = sww::SizingExponent::kHalf;
  v.push_back({"exponent -1/2", o});
  o = base;
  o.exponent = sww::SizingExponent::kSixth;
  v.push_back({"exponent -1/6", o});
  o = base;
  o.estimator = sww::SizingEstimator::kGate;
  v.push_back({"estimator gate only", o});
  o = base;
  o.strength = 0.5;
  v.push_back({"strength 0.5", o});
  o = base;
  o.estimator = sww::SizingEstimator::kSmoothed;
  v.push_back({"estimator smoothed", o});
  o.exponent = sww::SizingExponent::kSixth;
  v.push_back({"smoothed, exponent -1/6", o});
  // The signalled variant (its codes aim at M's own curvature; retile() centres it).
  o = base;
  o.signal = sww::SizingSignal::kCodes;
  v.push_back({"codes", o});
  o = base;
  o.signal = sww::SizingSignal::kDerivedSteps;
  v.push_back({"steps", o});
  o.match_angle_step = true;
  v.push_back({"steps, matched angles", o});
  // The angle step matched to L_g.
  o = base;
  o.match_angle_step = true;
  v.push_back({"matched angles", o});
  o.signal = sww::SizingSignal::kCodes;
  v.push_back({"codes, matched angles", o});
  // SWW_VARIANTS=a,b keeps the variants whose name contains one of them.
  const char* only = std::getenv("SWW_VARIANTS");
  if (only == nullptr || *only == '\0') return v;
  std::vector<Variant> kept;
  for (const Variant& x : v) {
    std::string list = only;
    for (size_t at = 0; at <= list.size();) {
      const size_t end = std::min(list.find(',', at), list.size());
      const std::string part = list.substr(at, end - at);
      if (!part.empty() && std::string(x.name).find(part) != std::string::npos) {
        kept.push_back(x);
        break;
      }
      at = end + 1;
    }
  }
  return kept;
}

double median(std::vector<double> x) {
  if (x.empty()) return 0;
  std::nth_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(x.size() / 2), x.end());
  return x[x.size() / 2];
}

double l2_pct(const sww::IndexedMesh& input, const RetileResult& r) {
  sww::Result<sww::SurfaceDistance> d = sww::measure_surface_distance(input, sww::without_holes(r));
  return d.is_ok() ? d->symmetric.rms_pct : -1;
}

struct CountRun {
  bool ok = false;
  size_t triangles = 0;
  double l2 = 0, corrected = 0, valence6 = 0, lmin = 0, lmax = 0;
  double reference = 0;
};

// Retiles to about `target` triangles with `options` (edge_length is the first guess).
CountRun at_count(const sww::IndexedMesh& input, RetileOptions options, double target,
                  RetileResult* kept = nullptr) {
  CountRun run;
  for (int k = 0; k < 4; ++k) {
    sww::Result<RetileResult> r = sww::retile(input, options);
    if (!r.is_ok()) {
      std::printf("    failed at L = %.5g: %s\n", options.edge_length,
                  r.status().message().c_str());
      return run;
    }
    const auto n = static_cast<double>(r->mesh.num_triangles());
    const bool close = std::abs(n / target - 1) <= 0.015;
    if (close || k == 3) {
      run.ok = true;
      run.triangles = r->mesh.num_triangles();
      run.l2 = l2_pct(input, *r);
      run.corrected = run.l2 * n / target;
      run.valence6 = r->stats.valence6_fraction;
      run.lmin = run.lmax = r->edge_length;
      for (double l : r->c_lengths) {
        run.lmin = std::min(run.lmin, l);
        run.lmax = std::max(run.lmax, l);
      }
      run.lmin /= r->edge_length;
      run.lmax /= r->edge_length;
      run.reference = median(r->sizing_estimates);
      if (kept != nullptr) *kept = std::move(*r);
      return run;
    }
    options.edge_length *= std::sqrt(n / target);
  }
  return run;
}

// A shared model, repaired when it is not manifold.
sww::Result<sww::IndexedMesh> load_model(const std::string& model) {
  const std::string path = sww::bench::model_path(model.c_str());
  sww::Result<sww::IndexedMesh> input = sww::load_mesh(path, {}, nullptr);
  if (input.is_ok()) return input;
  sww::LoadOptions repair;
  repair.repair = true;
  input = sww::load_mesh(path, repair, nullptr);
  if (input.is_ok()) std::printf("%s: not manifold, repaired\n", model.c_str());
  return input;
}

void equal_count(const char* model) {
  sww::Result<sww::IndexedMesh> input = load_model(model);
  if (!sww::bench::usable(input)) return;
  for (double fraction : {0.1, 0.25}) {
    const double target = fraction * static_cast<double>(input->num_triangles());
    RetileOptions options;
    options.edge_length = sww::edge_length_for_triangles(*input, target);
    RetileResult uniform_result;
    const CountRun uniform = at_count(*input, options, target, &uniform_result);
    if (!uniform.ok) continue;
    const double kappa = std::sqrt(uniform.reference) / uniform_result.edge_length;
    std::printf("%s, %.0f triangles (%.2f of %zu), reference kappa %.4g:\n", model, target,
                fraction, input->num_triangles(), kappa);
    std::printf("  %-32s %7zu tris  L2 %.4f%% (at target %.4f%%)  valence6 %.1f%%\n", "uniform",
                uniform.triangles, uniform.l2, uniform.corrected, 100 * uniform.valence6);
    for (const Variant& v : variants()) {
      RetileOptions adaptive = options;
      adaptive.edge_length = uniform_result.edge_length;
      adaptive.adapt = v.adapt;
      // kCodes centres on M's median curvature, which retile() picks when none is given.
      if (v.adapt.signal != sww::SizingSignal::kCodes) adaptive.adapt.reference_curvature = kappa;
      const CountRun a = at_count(*input, adaptive, target);
      if (!a.ok) {
        std::printf("  %-32s failed\n", v.name);
        continue;
      }
      std::printf(
          "  %-32s %7zu tris  L2 %.4f%% (at target %.4f%%)  valence6 %.1f%%  ratio %.3f  "
          "L_g/L %.2f..%.2f\n",
          v.name, a.triangles, a.l2, a.corrected, 100 * a.valence6, a.corrected / uniform.corrected,
          a.lmin, a.lmax);
    }
    std::fflush(stdout);
  }
}

struct BytesRun {
  bool ok = false;
  size_t bytes = 0, trials = 0, triangles = 0;
  bool within_tolerance = false;
  double l2 = 0, valence6 = 0;
};

BytesRun at_bytes(const sww::IndexedMesh& input, const SizingOptions& adapt, size_t bytes) {
  BytesRun run;
  sww::SwingWrapperEncodeSettings settings;
  settings.retile.adapt = adapt;
  sww::TargetSizeOptions target;
  target.target_bytes = bytes;
  sww::Result<sww::TargetSizeResult> r = sww::encode_to_size(input, settings, target);
  if (!r.is_ok()) {
    std::printf("    failed at %zu bytes: %s\n", bytes, r.status().message().c_str());
    return run;
  }
  run.ok = true;
  run.bytes = r->best.file.size();
  run.trials = r->trials.size();
  run.within_tolerance = r->within_tolerance;
  run.triangles = r->best.retiled.mesh.num_triangles();
  run.l2 = l2_pct(input, r->best.retiled);
  run.valence6 = r->best.retiled.stats.valence6_fraction;
  return run;
}

// Each variant at 3 % fewer, the same and 3 % more bytes: one encoding's L2 x bytes moves by
// several per cent with the details of its growth, and their mean by less.
constexpr double kBudgetSteps[3] = {0.97, 1.0, 1.03};

struct BytesMean {
  bool ok = false;
  double l2_bytes[3] = {0, 0, 0};
  double mean = 0;
  BytesRun at;  // the run at the budget itself
};

BytesMean at_budgets(const sww::IndexedMesh& input, const SizingOptions& adapt, size_t bytes) {
  BytesMean m;
  for (int i = 0; i < 3; ++i) {
    const auto budget =
        static_cast<size_t>(std::lround(kBudgetSteps[i] * static_cast<double>(bytes)));
    const BytesRun run = at_bytes(input, adapt, budget);
    if (!run.ok) return m;
    m.l2_bytes[i] = run.l2 * static_cast<double>(run.bytes);
    m.mean += m.l2_bytes[i] / 3;
    if (i == 1) m.at = run;
  }
  m.ok = true;
  return m;
}

void equal_bytes(const std::string& model, size_t bytes) {
  sww::Result<sww::IndexedMesh> input = load_model(model);
  if (!sww::bench::usable(input)) return;
  std::printf("%s at %zu bytes (L2 x bytes: the mean of 0.97, 1 and 1.03 x the budget):\n",
              model.c_str(), bytes);
  const BytesMean uniform = at_budgets(*input, SizingOptions{}, bytes);
  if (!uniform.ok) return;
  const auto print = [&](const char* name, const BytesMean& m) {
    const BytesRun& run = m.at;
    std::printf(
        "  %-32s %6zu B (%zu trials%s)  %6zu tris  L2 %.4f%%  valence6 %.1f%%  L2 x bytes %.3f "
        "(%.3f %.3f %.3f)\n",
        name, run.bytes, run.trials, run.within_tolerance ? "" : ", MISSED", run.triangles, run.l2,
        100 * run.valence6, m.mean / uniform.mean, m.l2_bytes[0] / uniform.mean,
        m.l2_bytes[1] / uniform.mean, m.l2_bytes[2] / uniform.mean);
    std::fflush(stdout);
  };
  print("uniform", uniform);
  // The noise: how far uniform's own three runs lie from their mean.
  double noise = 0;
  for (double x : uniform.l2_bytes) noise = std::max(noise, std::abs(x / uniform.mean - 1));
  std::printf("  noise: uniform's runs within %.3f of their mean\n", noise);
  for (const Variant& v : variants()) {
    const BytesMean m = at_budgets(*input, v.adapt, bytes);
    if (!m.ok) {
      std::printf("  %-32s failed\n", v.name);
      continue;
    }
    print(v.name, m);
  }
}

// Equal-bytes budgets: the README's three models, then the other smooth shared models.
struct Budget {
  const char* model;
  size_t bytes;
};
constexpr Budget kBudgets[] = {
    {"glmark2-bunny.obj", 3478},  {"glmark2-bunny.obj", 2000},  {"spot.obj", 2000},
    {"spot.obj", 1000},           {"rocker-arm.obj", 1000},     {"rocker-arm.obj", 2000},
    {"stanford-bunny.obj", 3478}, {"stanford-bunny.obj", 2000}, {"beetle-alt.obj", 4000},
    {"beetle-alt.obj", 2000},     {"alligator.obj", 2000},      {"alligator.obj", 1000},
    {"teapot.obj", 2000},         {"teapot.obj", 1000},         {"suzanne.obj", 800},
    {"suzanne.obj", 400}};

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "all";
  std::vector<std::string> models;
  for (int i = 2; i < argc; ++i) models.push_back(argv[i]);
  if (mode == "count" || mode == "all") {
    const std::vector<std::string> count_models =
        models.empty() ? std::vector<std::string>{"glmark2-bunny.obj", "spot.obj", "rocker-arm.obj"}
                       : models;
    for (const std::string& m : count_models) equal_count(m.substr(0, m.find('@')).c_str());
  }
  if (mode == "bytes" || mode == "all") {
    for (const Budget& b : kBudgets) {
      if (!models.empty() && std::find(models.begin(), models.end(), b.model) == models.end())
        continue;
      equal_bytes(b.model, b.bytes);
    }
    for (const std::string& m : models) {
      const size_t at = m.find('@');
      if (at != std::string::npos) equal_bytes(m.substr(0, at), std::stoul(m.substr(at + 1)));
    }
  }
  return 0;
}
