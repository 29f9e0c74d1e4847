// Validation and repair of a triangle soup before it becomes a corner table: coordinates,
// indices, degenerate and duplicate faces, unreferenced vertices, non-manifold edges and
// vertices, and face orientation (made consistent per component by a breadth-first flip).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "common/status.h"
#include "mesh/indexed_mesh.h"
#include "mesh/topology.h"

namespace sww {

struct ValidateOptions {
  // Make non-manifold input usable instead of refusing it: drop duplicate faces, drop the faces
  // beyond two at a non-manifold edge, and split each non-manifold vertex into one copy per fan.
  bool repair = false;
  // Join vertices at exactly the same position (weld.h: seams of per-vertex normals and UVs),
  // except where that would give an edge more than two faces or make two faces alike; a bow
  // tie made by welding is split per fan without `repair`. load_mesh() welds by default.
  bool weld = false;
};

// What loading and validation found and changed. Counts are of input elements unless noted.
struct MeshReport {
  size_t input_vertices = 0;
  size_t input_faces = 0;               // polygons as read, before triangulation
  size_t polygons_triangulated = 0;     // input faces with more than three corners
  size_t input_triangles = 0;           // after triangulation
  size_t degenerate_faces_removed = 0;  // zero-area triangles (always removed)
  size_t unreferenced_vertices_removed = 0;
  size_t duplicate_vertices = 0;      // vertices at the position of another one
  size_t vertices_welded = 0;         // of those, joined to another (ValidateOptions::weld)
  size_t weld_kept_apart = 0;         // of those, kept apart: welding would spoil an edge
  size_t welded_vertices_split = 0;   // copies added where welding made a bow tie
  size_t duplicate_faces = 0;         // faces with the vertex set of an earlier face
  size_t non_manifold_edges = 0;      // edges with more than two faces
  size_t non_manifold_vertices = 0;   // vertices whose faces form more than one fan
  size_t vertices_split = 0;          // copies added when splitting non-manifold vertices
  size_t faces_dropped = 0;           // duplicate faces and faces beyond two at an edge
  size_t faces_flipped = 0;           // reversed to make the orientation consistent
  std::vector<std::string> warnings;  // one sentence per change or oddity, for the user
  TopologyInfo topology;              // of the returned mesh
};

// Checks `mesh` and returns the cleaned mesh: with `options.weld`, vertices at one position
// joined; degenerate faces and unreferenced vertices removed (vertices renumbered, order kept),
// inconsistently oriented faces flipped and, with `options.repair`, non-manifold elements
// repaired. The result always builds a CornerTable. Where welding would make a component
// non-orientable, the mesh is validated again without welding (and a warning says so).
//
// Fails with kInvalidMesh, naming the element, on: no faces, a NaN or infinite coordinate, an
// index out of range, a face repeating a vertex, a non-orientable component; and, unless
// `options.repair`, on duplicate faces, non-manifold edges and non-manifold vertices: then one
// message lists every kind found, each with its count and one example ("1 duplicate face, e.g.
// ...; 3 non-manifold edges, e.g. edge (12, 40) shared by 3 faces; rerun with --repair"); the
// counts are those a repair would meet (edges after dropping duplicates, and so on).
// Vertex numbers in messages are those of the input; face numbers count the input triangles.
//
// `report` may be null. Its input_* and polygons_triangulated fields are left as the caller
// (the loader) set them, except that input_vertices and input_triangles are filled in when zero.
// On failure it holds what was found up to the failing check.
Result<IndexedMesh> validate_mesh(IndexedMesh mesh, const ValidateOptions& options,
                                  MeshReport* report);

}  // namespace sww
