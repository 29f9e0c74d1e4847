// CornerTable: Rossignac's corner table (V and O arrays) over a manifold triangle mesh.
//
// Corner c belongs to face c / 3; next(c) and prev(c) walk around that face counter-clockwise.
// V[c] is the vertex of corner c; O[c] is the corner opposite c across the edge
// (V[next(c)], V[prev(c)]), or kInvalidIndex when that edge is on a boundary.
// Hot loops use the flat arrays directly; the typed accessors are for everything else.
#pragma once

#include <cstdint>
#include <vector>

#include "common/invalid_index.h"
#include "common/status.h"
#include "mesh/indexed_mesh.h"

namespace sww {

class CornerTable {
 public:
  // Builds the table. Fails (kInvalidMesh, naming the edge) when an edge has more than two
  // faces or two faces use it in the same direction (inconsistent orientation), and when an
  // index is out of range. Does not check vertex manifoldness: see is_vertex_manifold().
  static Result<CornerTable> build(const std::vector<Triangle>& triangles, uint32_t num_vertices);

  uint32_t num_corners() const { return static_cast<uint32_t>(v_.size()); }
  uint32_t num_faces() const { return num_corners() / 3; }
  uint32_t num_vertices() const { return num_vertices_; }

  static uint32_t next(uint32_t c) { return c % 3 == 2 ? c - 2 : c + 1; }
  static uint32_t prev(uint32_t c) { return c % 3 == 0 ? c + 2 : c - 1; }
  static uint32_t face(uint32_t c) { return c / 3; }

  uint32_t vertex(uint32_t c) const { return v_[c]; }
  uint32_t opposite(uint32_t c) const { return o_[c]; }
  bool is_boundary(uint32_t c) const { return o_[c] == kInvalidIndex; }
  // Whether any edge has a single face (the mesh has holes).
  bool has_boundary() const {
    for (uint32_t o : o_) {
      if (o == kInvalidIndex) return true;
    }
    return false;
  }

  // Some corner of vertex v (kInvalidIndex for an unreferenced vertex).
  uint32_t corner_of_vertex(uint32_t v) const { return vertex_corner_[v]; }

  // Swinging around the vertex of corner c: the corner of the same vertex in the face across
  // the edge (V[c], V[prev(c)]) (swing_right) or (V[c], V[next(c)]) (swing_left);
  // kInvalidIndex at a boundary.
  uint32_t swing_right(uint32_t c) const {
    const uint32_t o = o_[next(c)];
    return o == kInvalidIndex ? kInvalidIndex : next(o);
  }
  uint32_t swing_left(uint32_t c) const {
    const uint32_t o = o_[prev(c)];
    return o == kInvalidIndex ? kInvalidIndex : prev(o);
  }

  // Vertices whose faces do not form a single fan (disk or half-disk), in increasing order.
  // O(corners) for the whole mesh.
  std::vector<uint32_t> non_manifold_vertices() const;

  const std::vector<uint32_t>& v_array() const { return v_; }
  const std::vector<uint32_t>& o_array() const { return o_; }

 private:
  std::vector<uint32_t> v_;
  std::vector<uint32_t> o_;
  std::vector<uint32_t> vertex_corner_;
  uint32_t num_vertices_ = 0;
};

}  // namespace sww
