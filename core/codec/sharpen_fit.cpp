// Choosing the sharpening threshold by measuring each candidate against M.
#include "codec/sharpen_fit.h"

#include "geometry/lift.h"
#include "geometry/sharpen.h"
#include "metrics/surface_distance.h"
#include "retile/retiler.h"

namespace sww {
namespace {

Result<double> symmetric_rms(const IndexedMesh& original, const IndexedMesh& test) {
  Result<SurfaceDistance> d = measure_surface_distance(original, test);
  if (!d.is_ok()) return d.status();
  return d->symmetric.rms;
}

}  // namespace

Result<SharpenFit> fit_sharpen_code(const IndexedMesh& original, const IndexedMesh& decoded) {
  SharpenFit fit;
  Result<double> before = symmetric_rms(original, decoded);
  if (!before.is_ok()) return before.status();
  fit.rms_before = fit.rms_after = *before;
  for (uint8_t code : kSharpenCandidates) {
    IndexedMesh sharp = decoded;
    SharpenStats stats;
    sharpen_mesh(sharp.positions, sharp.triangles, code, &stats);
    if (stats.split_faces == 0) continue;
    Result<double> after = symmetric_rms(original, sharp);
    if (!after.is_ok()) return after.status();
    if (*after < fit.rms_after) {
      fit.rms_after = *after;
      fit.code = code;
    }
  }
  return fit;
}

Result<SharpenFit> fit_sharpen(const IndexedMesh& original, const RetileResult& retiled,
                               uint8_t lift) {
  return fit_sharpen_code(original, decoded_mesh(retiled, lift, 0));
}

IndexedMesh decoded_mesh(const RetileResult& retiled, uint8_t lift, uint8_t sharpen) {
  IndexedMesh m = without_holes(retiled);
  apply_lift(m.positions, m.triangles, lift);
  sharpen_mesh(m.positions, m.triangles, sharpen);
  return m;
}

}  // namespace sww
