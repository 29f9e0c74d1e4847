// The adaptive edge length (issue 12) against today's uniform L: symmetric L2 distance (RMS, %
// of the bounding-box diagonal) and valence-6 share at equal triangle count (retile only, at a
// tenth and a quarter of the input's triangles), and at equal bytes through encode_to_size().
//
// Equal count: L is corrected (L·sqrt(count / target)) until the count is within 1.5 % of the
// target (at most 4 runs), then the error is scaled by count / target (L2 goes as h², so as
// 1 / count). The reference curvature of every variant is the median estimate of the uniform
// retiling at the same target (what retile() picks), so all variants share it.
//
// Usage: [SWW_VARIANTS=name,...] sww_adaptive_bench [count|bytes|all] [model ...]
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
  // The signalled variants (their codes aim at M's own curvature; retile() centres them).
  o = base;
  o.signal = sww::SizingSignal::kCodes;
  v.push_back({"codes", o});
  o.signal = sww::SizingSignal::kCombined;
  v.push_back({"combined (derived + codes)", o});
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
  o.signal = sww::SizingSignal::kCombined;
  v.push_back({"combined, matched angles", o});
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

void equal_count(const char* model) {
  sww::Result<sww::IndexedMesh> input = sww::load_mesh(sww::bench::model_path(model), {}, nullptr);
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

void equal_bytes(const char* model, size_t bytes) {
  sww::Result<sww::IndexedMesh> input = sww::load_mesh(sww::bench::model_path(model), {}, nullptr);
  if (!sww::bench::usable(input)) return;
  std::printf("%s at %zu bytes:\n", model, bytes);
  std::vector<Variant> all = {{"uniform", SizingOptions{}}};
  for (const Variant& v : variants()) all.push_back(v);
  double uniform_l2 = 0, uniform_l2_bytes = 0;
  for (const Variant& v : all) {
    sww::SwingWrapperEncodeSettings settings;
    settings.retile.adapt = v.adapt;
    sww::TargetSizeOptions target;
    target.target_bytes = bytes;
    sww::Result<sww::TargetSizeResult> r = sww::encode_to_size(*input, settings, target);
    if (!r.is_ok()) {
      std::printf("  %-32s failed: %s\n", v.name, r.status().message().c_str());
      continue;
    }
    const double l2 = l2_pct(*input, r->best.retiled);
    // L2 x bytes corrects the rate control's few per cent of miss (L2 goes about as 1 / bytes).
    const double l2_bytes = l2 * static_cast<double>(r->best.file.size());
    if (v.adapt.strength == 0) {
      uniform_l2 = l2;
      uniform_l2_bytes = l2_bytes;
    }
    std::printf(
        "  %-32s %6zu B (%zu trials%s)  %6zu tris  L2 %.4f%%  ratio %.3f  L2 x bytes %.3f  "
        "valence6 %.1f%%\n",
        v.name, r->best.file.size(), r->trials.size(), r->within_tolerance ? "" : ", MISSED",
        r->best.retiled.mesh.num_triangles(), l2, uniform_l2 > 0 ? l2 / uniform_l2 : 0,
        uniform_l2_bytes > 0 ? l2_bytes / uniform_l2_bytes : 0,
        100 * r->best.retiled.stats.valence6_fraction);
    std::fflush(stdout);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "all";
  std::vector<const char*> models;
  for (int i = 2; i < argc; ++i) models.push_back(argv[i]);
  if (models.empty()) models = {"glmark2-bunny.obj", "spot.obj", "rocker-arm.obj"};
  if (mode == "count" || mode == "all") {
    for (const char* m : models) equal_count(m);
  }
  if (mode == "bytes" || mode == "all") {
    for (const char* m : models) {
      const size_t bytes = std::strstr(m, "bunny") != nullptr    ? 3478
                           : std::strstr(m, "rocker") != nullptr ? 1000
                                                                 : 2000;
      equal_bytes(m, bytes);
    }
  }
  return 0;
}
