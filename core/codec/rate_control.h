// Rate control: choosing L (and the angle bits) so that a SwingWrapper file meets a byte budget.
//
// Based on section 3.5 of the SwingWrapper paper: the first guess assumes equilateral triangles
// of edge L at 4 bits each, L = 4·sqrt(A / (S·√3)) for a surface of area A and S bits. Each trial
// is a real retiling and encoding. Our coder spends far fewer bits per triangle than the paper's
// 4, so the first L tried is the same formula at first_bits_per_triangle(); L is then refined
// by a fit of log(size) against log(L) over the trials near the target (size goes roughly as
// L^-1.5), and when a trial fails because L is too large for the shape, by bisection towards
// the last L that worked (the paper's "largest workable L" search). The trials go in rounds of
// two L straddling the guess, which run at once on two threads.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "codec/sharpen_fit.h"
#include "codec/swingwrapper_codec.h"
#include "common/status.h"
#include "mesh/indexed_mesh.h"
#include "retile/retiler.h"

namespace sww {

// Angle bits matched to L: the quantization error h·π/2^k then shrinks with L as the retiling's
// own error does, a fixed fraction of it (k = ceil(log2(diagonal / L)), clamped to 4..12).
// Measured on the bunny at 7,000 triangles: k = 6 costs no L2 against k = 8 and saves 0.9 bits
// per triangle (bench/swingwrapper_bench.cpp).
int auto_angle_bits(double edge_length, double diagonal);

// The paper's first guess of L for `target_bytes`.
double paper_edge_length(double area, size_t target_bytes);

// The bits per triangle that encode_to_size()'s first L assumes (the paper's formula with this
// instead of 4), and that L.
double first_bits_per_triangle();
double first_edge_length(double area, size_t target_bytes);

struct SwingWrapperEncodeSettings {
  RetileOptions retile;             // edge_length and angle_bits are set per trial when automatic
  bool auto_angle_bits = true;      // k from auto_angle_bits(); false: retile.angle_bits
  SwingWrapperEncodeOptions codec;  // its angle_bits is set from the retiling's
  // Fit the lift strength to the input (codec/lift_fit.h); false: codec.lift as given.
  bool auto_lift = true;
  // Decide the sharpening threshold by measuring against the input (codec/sharpen_fit.h),
  // after the lift; false: codec.sharpen as given.
  bool auto_sharpen = true;
  // Decide the denoising code the same way, after the sharpening; false: codec.denoise as given.
  bool auto_denoise = true;
};

// One retiling plus encoding at a given L.
struct SwingWrapperTrial {
  double requested_length = 0;
  int angle_bits = 0;  // k of the trial's retiling (failed or not)
  bool ok = false;
  std::string failure;  // why the retiling failed, when !ok
  // Where and at which step it failed, when !ok: the report of retile()'s first run (its
  // seed, no repairs), so that a Retiler created with the trial's L and k stops at the same
  // step. Empty when the failure was no retiling failure of a run (e.g. a bad option).
  std::optional<RetileFailure> retile_failure;
  size_t bytes = 0;
  double seconds = 0;
};

struct SwingWrapperEncoding {
  std::vector<uint8_t> file;
  RetileResult retiled;
  SwingWrapperEncodeStats stats;
  double requested_length = 0;  // the L given to the retiler (stats.edge_length is the derived L)
  SharpenFit sharpen;           // what the sharpening decision measured (zeros when not decided)
  DenoiseFit denoise;           // and the denoising decision
};

// The decoder's last steps for a retiling of `mesh`, fitted as `settings` asks (auto_lift,
// auto_sharpen, auto_denoise; the others keep codec's values): the lift strength, the
// sharpening threshold on the lifted mesh, then the denoising code on the sharpened one, all
// against one SurfaceProbe of `mesh`.
Status fit_last_steps(const IndexedMesh& mesh, const SwingWrapperEncodeSettings& settings,
                      const RetileResult& retiled, SwingWrapperEncodeOptions& codec,
                      SharpenFit* sharpen, DenoiseFit* denoise);

// Retiles `mesh` at settings.retile.edge_length (or the automatic k) and encodes it.
// kRetileFailure when L does not fit the shape; `failure`, when given, then receives retile()'s
// report (the first run's: where, at which step and why), and is left alone otherwise.
Result<SwingWrapperEncoding> encode_mesh_swingwrapper(const IndexedMesh& mesh,
                                                      const SwingWrapperEncodeSettings& settings,
                                                      RetileFailure* failure = nullptr);

struct TargetSizeOptions {
  size_t target_bytes = 0;
  double tolerance = 0.03;  // relative
  int max_trials = 10;
  // Threads for the two trials of a round: 1 runs them one after the other, 2 or more at once,
  // 0 at once when the machine has two cores and its load average leaves one free. The file is
  // the same for any number: a round's trials are judged in order, and those after the first
  // within tolerance are dropped, as if never run.
  int threads = 0;
  // Called about every RetileOptions::progress_steps triangles of a trial's retiling with the
  // trial's number (1 for the first, in the order `progress` sees them) and the triangles grown
  // so far. Called from the thread running the trial: two calls may overlap.
  std::function<void(size_t trial, size_t triangles)> on_growth;
};

struct TargetSizeResult {
  SwingWrapperEncoding best;  // the trial closest to the target
  std::vector<SwingWrapperTrial> trials;
  bool within_tolerance = false;
  double first_length = 0;             // the paper's guess
  double largest_workable_length = 0;  // the largest L that retiled (0 if none tried failed)
  double smallest_failed_length = 0;   // the smallest L that failed (0 if none)
  std::string note;                    // why the target was missed, when it was
  // The triangle ceiling of the trials (max_triangles_for_bytes() of the target) and the L at
  // which the surface's area holds that many equilateral triangles: no finer L is tried.
  size_t max_triangles = 0;
  double floor_length = 0;
};

// Searches L for a file of about options.target_bytes. Every trial's retiling stops past
// max_triangles_for_bytes(target) triangles (RetileOptions::max_triangles, stage "ceiling"), no
// L is tried below the one at which the surface holds that many equilateral triangles
// (TargetSizeResult::floor_length), and after a trial that passed the ceiling the next L is
// larger. With an adaptive edge length
// (settings.retile.adapt) the strength is fixed and L alone is searched. Fails with kRetileFailure
// when no trial retiles at all (the size is too small for any retiling of this shape),
// kInvalidArgument for a zero target. `progress`, when given, sees every trial kept, in order, on
// the calling thread. `cancelled`, when given, is asked before each trial and during it (every
// RetileOptions::progress_steps triangles, from the thread running it); true stops the search
// with kCancelled. A round's trial that will be dropped stops as soon as that is known.
Result<TargetSizeResult> encode_to_size(
    const IndexedMesh& mesh, const SwingWrapperEncodeSettings& settings,
    const TargetSizeOptions& options,
    const std::function<void(const SwingWrapperTrial&)>& progress = {},
    const std::function<bool()>& cancelled = {});

}  // namespace sww
