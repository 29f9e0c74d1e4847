// Edgebreaker compression of a closed manifold mesh: the clers string in traversal order.
//
// Based on Rossignac's Edgebreaker (1999) and its handle extension. Every component starts from
// its lowest-numbered face; then each step attaches the face across the gate and labels it by
// whether its tip is new (C) and which of its two other neighbours are already visited (L, R, E),
// or, when neither is, whether the tip lies on the current loop (S) or a stacked one (M, a handle).
// The decoder recomputes S offsets from the string alone (see clers_lengths.h); an M carries its
// stacked loop's depth, the tip's offset on it and that loop's length.
#pragma once

#include <cstdint>
#include <vector>

#include "common/status.h"
#include "edgebreaker/active_boundary.h"
#include "edgebreaker/clers.h"
#include "mesh/corner_table.h"

namespace sww {

struct ClersTraversal {
  ClersString clers;
  std::vector<Triangle> triangles;     // faces in traversal order, vertices in decode order
  std::vector<uint32_t> opposites;     // corner table O array of `triangles`
  std::vector<uint32_t> vertex_order;  // decode index -> input vertex
  std::vector<uint32_t> face_order;    // traversal index -> input face
};

// Traverses a closed (boundary-free) manifold mesh. kInvalidMesh when it has a boundary edge.
Result<ClersTraversal> traverse_clers(const CornerTable& table);

}  // namespace sww
