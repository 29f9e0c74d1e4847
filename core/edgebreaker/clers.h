// The Edgebreaker clers symbols: the label of each triangle in traversal order, as the coders
// write it, the retiler records it and the viewer colours it.
//
// Based on J. Rossignac, "Edgebreaker: connectivity compression for triangle meshes" (IEEE TVCG
// 1999), with M for the merge of two loops where a handle closes. What each symbol does to the
// active boundary is drawn in edgebreaker/active_boundary.h.
#pragma once

#include <cstdint>

namespace sww {

// The numeric values are those of the streams' symbol alphabets: do not reorder.
enum class Clers : uint8_t { kC = 0, kL = 1, kE = 2, kR = 3, kS = 4, kM = 5 };

constexpr int kNumClersSymbols = 6;

// 'C', 'L', 'E', 'R', 'S' or 'M'; '?' for a value outside the enum.
char clers_char(Clers symbol);

}  // namespace sww
