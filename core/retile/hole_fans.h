// Holes as Edgebreaker dummy vertices (HoleMode::kDummyFans, the first choice of kAuto).
//
// The growth stops at M's boundary: samples near it move onto it, and arcs of the boundary
// between consecutive samples are paths (paths.h, sampling.h). Each gate that runs along a hole
// gets one virtual triangle to the hole's dummy vertex: a C the first time (the dummy is placed
// at that gate's midpoint and has no geometry), an L, R, E, S or M onto it afterwards. The
// active border then skips the gates that touch a dummy, so real vertices are only ever created
// across real gates, and the triangles at a dummy are the hole's faces.
#pragma once

#include <cstdint>
#include <vector>

#include "common/invalid_index.h"
#include "edgebreaker/active_boundary.h"
#include "mesh/corner_table.h"
#include "retile/paths.h"
#include "retile/surface.h"

namespace sww::retiling {

class HoleFans {
 public:
  explicit HoleFans(bool enabled) : enabled_(enabled) {}
  bool enabled() const { return enabled_; }

  // Numbers M's boundary loops (compute_topology's order); the first `real_vertices` vertices
  // of the surface are M's own.
  void init_loops(const CornerTable& table, size_t real_vertices);
  // The boundary loop of M through v: an input vertex knows it; a vertex made by splitting a
  // boundary edge finds the next input vertex along the boundary. -1 when v is on none.
  int32_t loop_of(const SurfaceMesh& m, VH v) const;
  size_t num_loops() const { return dummy_of_loop_.size(); }
  // The dummy vertex of M' of a loop, kInvalidIndex until a gate reaches the loop.
  uint32_t& dummy_of_loop(size_t loop) { return dummy_of_loop_[loop]; }

  // A gate along a hole: its path runs on M's boundary, with M on its left (the side of the
  // triangle behind) and nothing on its right.
  bool is_hole_gate(const Surface& surface, const EdgePaths& paths, const ActiveBoundary& border,
                    uint32_t a, uint32_t b) const;

  // Per triangle of `border`: 1 where it touches a dummy vertex.
  static std::vector<uint8_t> hole_faces(const ActiveBoundary& border);

 private:
  bool enabled_;
  size_t real_vertices_ = 0;
  std::vector<int32_t> loop_of_vertex_;  // per input vertex, -1 for none
  std::vector<uint32_t> dummy_of_loop_;
};

}  // namespace sww::retiling
