// The Edgebreaker clers symbols (the label of each triangle in traversal order, as the coders
// write it, the retiler records it and the viewer colours it) and the clers string with the
// data its S and M symbols carry.
//
// Based on J. Rossignac, "Edgebreaker: connectivity compression for triangle meshes" (IEEE TVCG
// 1999), with M for the merge of two loops where a handle closes. What each symbol does to the
// active boundary is drawn in edgebreaker/active_boundary.h.
#pragma once

#include <cstdint>
#include <vector>

namespace sww {

// The numeric values are those of the streams' symbol alphabets: do not reorder.
enum class Clers : uint8_t { kC = 0, kL = 1, kE = 2, kR = 3, kS = 4, kM = 5 };

constexpr int kNumClersSymbols = 6;

// 'C', 'L', 'E', 'R', 'S' or 'M'; '?' for a value outside the enum.
char clers_char(Clers symbol);

struct MergeInfo {
  uint32_t depth = 0;   // stacked loop, 0 = the next to be resumed
  uint32_t offset = 0;  // tip position on it, from its gate node
  uint32_t length = 0;  // its number of nodes
};

struct ClersString {
  std::vector<Clers> symbols;              // one per face after each component's first
  std::vector<uint32_t> component_starts;  // index of each component's first symbol
  std::vector<MergeInfo> merges;           // one per M, in order
  std::vector<uint32_t> s_offsets;         // one per S, in order (the decoder derives them)
  // Symbols (indices into `symbols`, ascending) whose C creates a hole's dummy vertex (see
  // ActiveBoundary::skip_dummy_gates). With dummies the S offsets are taken as given: the
  // backward pass that derives them assumes the plain traversal.
  std::vector<uint32_t> dummy_symbols;
};

}  // namespace sww
