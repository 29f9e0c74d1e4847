// The sharpener's view of a triangle list (see sharpen.h): per corner, the corner across its
// edge; per vertex, the faces around it (its star); per face, whether no pass may change it (on
// a boundary, at a non-manifold edge, degenerate; face_geometry() adds the faces of zero area).
//
// Corner c = 3 f + k stands for face f's edge from t[k] to t[k + 1].
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "mesh/indexed_mesh.h"

namespace sww::sharpening {

// No corner, face, vertex or point.
constexpr uint32_t kNone = 0xffffffffu;

struct Topology {
  std::vector<uint32_t> opposite;  // per corner, the corner of the same edge in the other face
  std::vector<uint8_t> fixed;      // per face: on a boundary, a non-manifold edge, degenerate
  std::vector<uint32_t> star_start, star_faces;  // faces around each vertex, in face order
};

// The opposites, the stars and the fixed faces of `triangles`, whose indices are all below
// num_vertices. An edge has an opposite only when one corner runs along it the other way and
// none other the same way (a degenerate face that holds a vertex twice counts twice).
Topology build_topology(size_t num_vertices, const std::vector<Triangle>& triangles);

}  // namespace sww::sharpening
