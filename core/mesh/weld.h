// Welding by exact position (internal to mesh/; validate_mesh() runs it with
// ValidateOptions::weld). Files that carry normals or texture coordinates per vertex (glTF, OBJ
// with v/vt/vn, most DCC exports) split a vertex wherever a normal or a UV changes: a textured
// sphere arrives as open sheets. The codec keeps positions only, so vertices at exactly the
// same position (the same doubles) become one.
//
// Welding must not make a surface out of what was two: where joining vertices would give an
// edge more than two faces or make two faces alike (two sheets back to back, an instance placed
// twice), those vertices are kept apart as the file has them. A bow tie that welding makes (two
// fans meeting at one welded vertex) is left to validation's per-fan split, which runs for
// welded vertices without --repair.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "mesh/indexed_mesh.h"

namespace sww {

struct WeldResult {
  size_t vertices_welded = 0;      // used vertices now replaced by another at their position
  size_t vertices_kept_apart = 0;  // used vertices at a shared position left as they were
  // Per vertex of the mesh: it now stands for several of the file's vertices.
  std::vector<uint8_t> joined;
};

// Rewrites `mesh.triangles` so that every vertex at a position another vertex has, except those
// kept apart (above), is replaced by the first vertex with that position. Positions are left as
// they are (the replaced ones become unreferenced). Faces that repeat a vertex cannot arise
// from valid input (two corners at one position make a zero-area face, which validation then
// removes). Work: O(F log F) per pass, at most kMaxWeldPasses passes.
WeldResult weld_by_position(IndexedMesh& mesh);

// Each pass keeps apart the vertices of every edge or face that welding spoiled; the passes
// end when none is left. Past this many the mesh keeps the file's vertices everywhere.
constexpr int kMaxWeldPasses = 32;

}  // namespace sww
