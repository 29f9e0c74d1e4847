// The adaptive models of the lossless coder (internal to core/codec), shared by its encoder
// (lossless_encoder.cpp) and decoder (lossless_decoder.cpp), which must update them in step:
// their contexts are part of the stream format (see the payload layout in lossless_codec.h).
#pragma once

#include <cstdint>

#include "edgebreaker/clers.h"
#include "entropy/models.h"

namespace sww::lossless {

constexpr uint32_t kNoSymbol = kNumClersSymbols;  // context for "no previous symbol"

// Each clers symbol is coded with the two previous ones as context; an M's merge data follows.
struct ClersModels {
  BitTreeModel<3> by_context[kNumClersSymbols + 1][kNumClersSymbols + 1];
  AdaptiveUIntCoder merge_depth, merge_offset, merge_length;
};

// Residual contexts: parallelograms available (0-3) x neighbourhood activity (the mean bit length
// of the decoded neighbours' largest residuals, 0-7) x axis.
constexpr int kActivityBuckets = 8;

// Constrained multi-parallelogram prediction uses up to kMaxParallelograms candidates; each
// one's use flag has the candidate count (2-4), its index, whether an earlier one is used and
// its spread bucket (0-3) as context.
constexpr int kMaxParallelograms = 4;
constexpr int kSpreadBuckets = 4;

struct GeometryModels {
  AdaptiveSIntCoder residual[4][kActivityBuckets][3];
  BitModel use[kMaxParallelograms - 1][kMaxParallelograms][2][kSpreadBuckets];
  AdaptiveUIntCoder hole_gap;
};

}  // namespace sww::lossless
