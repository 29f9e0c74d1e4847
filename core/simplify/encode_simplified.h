// The simplification path at a byte budget: quadric simplification (simplify_quadric.h) followed
// by the lossless coder (codec/lossless_codec.h), with the triangle count and the quantization
// chosen together by measuring the error of each candidate.
//
// The search. The input is simplified once as far as the rules allow, recording the collapses
// (SimplificationSequence). For each quantization q in [min, max], the count is searched on the
// sequence: the smallest mesh is encoded first (when even it does not fit, q has no candidate),
// then the input (when it fits it is taken whole), then a bracketing search between the most
// collapses known not to fit and the fewest known to fit: a guess interpolated from the sizes at
// the bracket's ends, or the bracket's middle after a guess that shrank it by less than half.
// It stops when the bracket closes or a fitting file is within `size_tolerance` of the budget.
// File sizes are nearly but not exactly monotone in the count, so the result is the file with
// the most triangles among those tried that fit, which may be a few triangles short of the
// largest fitting count. Each q's file is decoded with the container decoder (decode_swg) and
// measured (symmetric L2 against the input, as compare/compare.h measures); the lowest L2 wins,
// ties to the smaller file.
//
// Bounded work: with C collapses in the sequence, at most
//   (max_q - min_q + 1) * (2 + 2 * ceil(log2(C + 1)))
// lossless encodes, and one decode and one measurement per q that fits (so at most
// max_q - min_q + 1 of each). The bunny (69,666 triangles) simplifies to ~35,000 collapses: at
// most 11 * 34 = 374 encodes at the default 6..16, in practice 4 to 8 per q.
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
  double size_tolerance = 0.002;
  // The simplifier's rules; target_triangles is ignored (the sequence goes as far as it can).
  SimplifyOptions simplify;
  // How candidates are measured (the defaults are those of compare/compare.h).
  MeasureOptions measure;
};

// One quantization's best fit, decoded and measured.
struct SimplifiedCandidate {
  int quantization_bits = 0;
  size_t triangles = 0;  // of the encoded (and decoded) mesh
  size_t bytes = 0;      // the .swg file
  double l2_pct = 0;     // symmetric L2 in % of the input's bounding-box diagonal
  double hausdorff_pct = 0;
  size_t encodes = 0;  // lossless encodes this q took
};

struct SimplifiedEncoding {
  std::vector<uint8_t> file;  // a lossless .swg file (container mode kLossless)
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
// with kInvalidArgument for quantization bits outside 1..kMaxQuantizationBits (or min > max) or a
// tolerance outside 0..1, and when nothing fits (the smallest mesh's file exceeds the budget at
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
