// The simplification path at a byte budget: quadric simplification (simplify_quadric.h) followed
// by the lossless coder (codec/lossless_codec.h), with the triangle count and the quantization
// chosen together by measuring the error of each candidate.
//
// The search. The input is simplified once as far as the rules allow, recording the collapses
// (SimplificationSequence). For each quantization q in [min, max], the count is searched on the
// sequence, each probe a mesh of the sequence placed on q's grid (mesh_on_grid, unless
// place_on_grid is off) and encoded with the compact grid (LosslessEncodeOptions::compact_grid:
// 16 bytes fewer, a format version 4 file, unless the model lies too far from the origin): the
// smallest mesh first (when even it does not fit, q has no candidate), then the input (taken whole
// when it fits), then between the most collapses known not to fit and the fewest known to fit: the
// count that fitted at the previous q, then the secant through the last two probes (triangles
// against bytes), the bracket's middle when the secant leaves the bracket or two steps did not
// halve it. It stops when the bracket closes or a fitting file is within `size_tolerance` of the
// budget. File sizes are far from monotone near the input (a regular input codes in fewer bits per
// triangle than its first simplifications) and jitter by a few bytes from one count to the next, so
// the result is the fitting file with the most triangles among those tried, which may be a few
// triangles short of the largest fitting count.
//
// The choice. Each q's file is decoded with the container decoder (decode_swg) and screened
// (symmetric L2 against the input with `screening_samples` samples per direction); the
// `finalists` best are measured again with `measure` (by default as compare/compare.h
// measures), and the lowest L2 wins, ties to the smaller file.
//
// Bounded work: with C collapses in the sequence and Q = max_q - min_q + 1, at most
// Q * (2 + 2 * ceil(log2(C + 1))) lossless encodes, 2 Q decodes, Q screening measures and
// `finalists` full ones (Q full ones and no screening when screening_samples is 0). The bunny
// (69,666 triangles, ~34,800 collapses): at most 11 * 34 = 374 encodes at the default 6..16, in
// practice 2 to 10 per q (66 at 1 bit per input triangle).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/status.h"
#include "mesh/indexed_mesh.h"
#include "metrics/surface_distance.h"
#include "simplify/simplify_quadric.h"

namespace sww {

struct SimplifiedSizeOptions {
  int min_quantization_bits = 6;
  int max_quantization_bits = 16;
  // Stop refining a q once a fitting file is at least (1 - size_tolerance) * budget bytes.
  double size_tolerance = 0.005;
  // Place the vertices on the coder's grid by their quadrics (SimplificationSequence::
  // mesh_on_grid) rather than leaving the coder to round them to the nearest grid point. It
  // costs bytes (up to a fifth more at the same count: the residuals grow) but lowers the
  // error more: at equal budget L2 0.052 against 0.059 % on the bunny at 0.4 bits per input
  // triangle, 0.0008 against 0.0016 % at 8 (the whole mesh at q 13); 0.028 against 0.035 % on
  // spot at 4; one loss, torus_chain_g10 at 4 bits (0.0111 against 0.0104 %).
  bool place_on_grid = true;
  // The simplifier's rules; target_triangles is ignored (the sequence goes as far as it can).
  SimplifyOptions simplify;
  // How the winner is measured (the defaults are those of compare/compare.h).
  MeasureOptions measure;
  // Each q's fit is first screened with this many samples per direction (0: no screening,
  // every fit measured with `measure`); the `finalists` best screened are then measured with
  // `measure`, which decides.
  uint64_t screening_samples = 100'000;
  size_t finalists = 2;
  // With screening: q goes up from min until this many screened fits in a row lie above the
  // best one (the error as a function of q falls to one minimum, then rises); 0: every q.
  int stop_after_worse = 2;
};

// One quantization's best fit, decoded and measured. Errors are symmetric, in % of the input's
// bounding-box diagonal; -1 where not measured.
struct SimplifiedCandidate {
  int quantization_bits = 0;
  size_t triangles = 0;          // of the encoded (and decoded) mesh
  size_t bytes = 0;              // the .swg file
  double screening_l2_pct = -1;  // with the screening samples
  double l2_pct = -1;            // with the full measure (finalists only)
  double hausdorff_pct = -1;
  size_t encodes = 0;  // lossless encodes this q took
};

struct SimplifiedEncoding {
  std::vector<uint8_t> file;  // a lossless .swg file (container mode kLossless), compact grid
  IndexedMesh decoded;        // decode_swg(file): what was measured
  size_t triangles = 0;
  int quantization_bits = 0;
  double l2_pct = 0;  // symmetric, in % of the input's diagonal
  double hausdorff_pct = 0;
  std::vector<SimplifiedCandidate> candidates;  // one per q that fits, in increasing q
  size_t encodes = 0;                           // lossless encodes in all
};

// The lowest-error simplified lossless file of at most `budget_bytes` bytes for `mesh` (a
// manifold mesh, as SimplificationSequence::build takes). Fails as build() does on the mesh,
// with kInvalidArgument for quantization bits outside 1..kMaxQuantizationBits (or min > max), a
// tolerance outside [0, 1), no finalist or more than kMaxSamples screening samples, and when
// nothing fits (the smallest mesh's file exceeds the budget at
// every q). A failure of the coder, the decoder or the measure is returned as it is (kInternal
// when the file does not decode).
Result<SimplifiedEncoding> encode_simplified_to_size(const IndexedMesh& mesh, size_t budget_bytes,
                                                     const SimplifiedSizeOptions& options = {});

// The same search on a sequence already built (to serve several budgets from one
// simplification); the error is measured against sequence.input(). options.simplify is unused.
Result<SimplifiedEncoding> encode_sequence_to_size(const SimplificationSequence& sequence,
                                                   size_t budget_bytes,
                                                   const SimplifiedSizeOptions& options = {});

}  // namespace sww
