// The faces around each vertex of a triangle list (its star), shared by the decoder's last
// steps that walk them (the sharpener, the denoiser).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "mesh/indexed_mesh.h"

namespace sww {

// Compressed rows in the order of the triangle list, one entry per time a face holds the
// vertex: faces[start[v] .. start[v + 1]) are v's faces, and with slots, slot[3 f + k] is the
// entry of face f's corner k. Every index of `triangles` must be below num_vertices.
struct VertexStars {
  std::vector<uint32_t> start, faces, slot;
  const uint32_t* begin(uint32_t v) const { return faces.data() + start[v]; }
  const uint32_t* end(uint32_t v) const { return faces.data() + start[v + 1]; }
};

inline VertexStars vertex_stars(size_t num_vertices, const std::vector<Triangle>& triangles,
                                bool with_slots = false) {
  VertexStars stars;
  stars.start.assign(num_vertices + 1, 0);
  for (const Triangle& t : triangles) {
    for (uint32_t v : t) ++stars.start[v + 1];
  }
  for (size_t v = 0; v < num_vertices; ++v) stars.start[v + 1] += stars.start[v];
  stars.faces.resize(stars.start[num_vertices]);
  if (with_slots) stars.slot.resize(3 * triangles.size());
  std::vector<uint32_t> fill(stars.start.begin(), stars.start.end() - 1);
  for (size_t f = 0; f < triangles.size(); ++f) {
    for (size_t k = 0; k < 3; ++k) {
      const uint32_t i = fill[triangles[f][k]]++;
      stars.faces[i] = static_cast<uint32_t>(f);
      if (with_slots) stars.slot[3 * f + k] = i;
    }
  }
  return stars;
}

}  // namespace sww
