// Edgebreaker decompression in one forward pass over the clers string.
//
// Vertices are numbered in order of creation: a component's first triangle creates three, each
// C one more. S offsets come from compute_s_offsets(); M steps carry their own (MergeInfo).
// The decoder is incremental: ClersDecoder::step() applies one symbol, so that a streaming
// reader can hand out triangles as soon as their symbols arrive.
#pragma once

#include <cstdint>
#include <vector>

#include "common/status.h"
#include "edgebreaker/active_boundary.h"
#include "edgebreaker/clers_traversal.h"

namespace sww {

class ClersDecoder {
 public:
  ClersDecoder();

  void reserve(size_t faces, size_t vertices) { boundary_.reserve(faces, vertices); }

  // True when the previous component is finished (or none was started): the next step must be
  // start_component().
  bool needs_component() const { return !boundary_.has_gate(); }
  // Creates the first triangle of a component and its three vertices.
  void start_component();
  // Applies one symbol. `s_offset` is used by S, `merge` by M.
  // With `dummy`, a C creates a hole's dummy vertex; after every step the gate moves past edges
  // that touch dummy vertices.
  Status step(Clers symbol, uint32_t s_offset, const MergeInfo& merge, bool dummy = false);

  uint32_t num_vertices() const { return num_vertices_; }
  const ActiveBoundary& boundary() const { return boundary_; }
  const std::vector<Triangle>& triangles() const { return boundary_.triangles(); }
  const std::vector<uint32_t>& opposites() const { return boundary_.opposites(); }

 private:
  ActiveBoundary boundary_;
  uint32_t num_vertices_ = 0;
};

struct DecodedConnectivity {
  std::vector<Triangle> triangles;
  std::vector<uint32_t> opposites;
  uint32_t num_vertices = 0;
};

// Decodes a whole clers string (S offsets recomputed from it).
Result<DecodedConnectivity> decode_clers(const ClersString& clers);

}  // namespace sww
