// The encoder's decisions on sharpening (sharpen/sharpen.h) and denoising (geometry/denoise.h):
// it sharpens the mesh the decoder will have (M' without its hole faces, lifted as the header
// says) at each of a few thresholds with the default plan, then with the other plans at the best
// threshold, measures the symmetric L2 distance to M of each (SurfaceProbe's estimate on about
// 20,000 samples a side), and keeps the best code only when it beats the unsharpened mesh; then
// the same for the denoising codes on that mesh.
#pragma once

#include <cstdint>

#include "geometry/denoise.h"
#include "mesh/indexed_mesh.h"
#include "sharpen/sharpen.h"

namespace sww {

struct RetileResult;
class SurfaceProbe;

// What a decision on one of the decoder's last steps measured.
struct LastStepFit {
  uint8_t code = 0;       // the step's code for the header, 0: leave its flag off
  double rms_before = 0;  // symmetric L2 of the mesh without the step against M (the probe's)
  double rms_after = 0;   // and with the chosen code (rms_before when code is 0)
};
using SharpenFit = LastStepFit;  // code: the sharpening code (threshold and plan)

// The thresholds tried, as threshold codes (about 14, 18, 22, 29, 40 and 48 degrees), with
// the default plan; then the other plans at the best of them.
constexpr uint8_t kSharpenThresholds[] = {32, 40, 48, 64, 88, 104};
constexpr SharpenPlan kSharpenDefaultPlan = SharpenPlan::kCreasesThenFaces;
constexpr SharpenPlan kSharpenOtherPlans[] = {SharpenPlan::kTwoCreasesThenFaces,
                                              SharpenPlan::kTwoCreases, SharpenPlan::kCreases,
                                              SharpenPlan::kFaceSplits};

// The best code for `decoded` (as the decoder has it before sharpening) against the probe's M.
SharpenFit fit_sharpen_code(const SurfaceProbe& probe, const IndexedMesh& decoded);

// The denoising decision (geometry/denoise.h), the same way, on the lifted and sharpened mesh.
using DenoiseFit = LastStepFit;  // code: the denoising code

// The codes tried: (σ, normal passes, vertex passes) = (0.3, 1, 3), (0.5, 1, 3), (0.4, 2, 5),
// (0.6, 2, 5), (0.5, 3, 10), (0.6, 4, 20) and (0.8, 3, 20): from light ones that suit scans
// to strong ones for CAD parts, in that order; the search stops after two in a row that do not
// beat the best so far.
constexpr uint8_t kDenoiseCandidates[] = {
    denoise_code(3, 1, 0), denoise_code(5, 1, 0), denoise_code(4, 2, 1), denoise_code(6, 2, 1),
    denoise_code(5, 3, 2), denoise_code(6, 4, 3), denoise_code(8, 3, 3)};

// `rms_before`: decoded's symmetric RMS when the caller has measured it already (< 0: measure).
DenoiseFit fit_denoise_code(const SurfaceProbe& probe, const IndexedMesh& decoded,
                            double rms_before = -1);

// The mesh a decoder delivers for `retiled` with these lift, sharpening and denoising codes.
IndexedMesh decoded_mesh(const RetileResult& retiled, uint8_t lift, uint8_t sharpen,
                         uint8_t denoise = 0);

}  // namespace sww
