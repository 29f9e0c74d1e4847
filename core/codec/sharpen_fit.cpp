// Choosing the sharpening threshold by measuring each candidate against M (codec/surface_probe.h).
#include "codec/sharpen_fit.h"

#include <cmath>

#include "codec/surface_probe.h"
#include "geometry/lift.h"
#include "retile/retiler.h"
#include "sharpen/sharpen.h"

namespace sww {
namespace {

double symmetric_rms(const SurfaceProbe& probe, const IndexedMesh& test) {
  return std::sqrt(probe.symmetric_error(test));
}

}  // namespace

SharpenFit fit_sharpen_code(const SurfaceProbe& probe, const IndexedMesh& decoded) {
  SharpenFit fit;
  fit.rms_before = fit.rms_after = symmetric_rms(probe, decoded);
  const auto measure = [&](uint8_t code) {
    IndexedMesh sharp = decoded;
    SharpenStats stats;
    sharpen_mesh(sharp.positions, sharp.triangles, code, &stats);
    if (stats.split_faces == 0 && stats.snapped_vertices == 0) return;
    const double after = symmetric_rms(probe, sharp);
    if (after < fit.rms_after) {
      fit.rms_after = after;
      fit.code = code;
    }
  };
  for (uint8_t threshold : kSharpenThresholds)
    measure(sharpen_code(threshold, kSharpenDefaultPlan));
  if (fit.code == 0) return fit;
  const uint8_t threshold = sharpen_threshold_code(fit.code);
  for (SharpenPlan plan : kSharpenOtherPlans) measure(sharpen_code(threshold, plan));
  return fit;
}

DenoiseFit fit_denoise_code(const SurfaceProbe& probe, const IndexedMesh& decoded,
                            double rms_before) {
  DenoiseFit fit;
  fit.rms_before = fit.rms_after = rms_before >= 0 ? rms_before : symmetric_rms(probe, decoded);
  int misses = 0;
  for (uint8_t code : kDenoiseCandidates) {
    IndexedMesh smooth = decoded;
    denoise_mesh(smooth.positions, smooth.triangles, code);
    const double after = symmetric_rms(probe, smooth);
    // The candidates grow stronger: two misses in a row end the search.
    if (!(after < fit.rms_after)) {
      if (++misses == 2) break;
      continue;
    }
    misses = 0;
    fit.rms_after = after;
    fit.code = code;
  }
  return fit;
}

IndexedMesh decoded_mesh(const RetileResult& retiled, uint8_t lift, uint8_t sharpen,
                         uint8_t denoise) {
  IndexedMesh m = without_holes(retiled);
  apply_lift(m.positions, m.triangles, lift);
  sharpen_mesh(m.positions, m.triangles, sharpen);
  denoise_mesh(m.positions, m.triangles, denoise);
  return m;
}

}  // namespace sww
