// Quadric-error simplification: full-edge collapses to the point that minimises the summed
// plane distances, on flat arrays, recorded as a sequence so that every intermediate triangle
// count can be rebuilt cheaply (for a rate search).
//
// Based on M. Garland and P. Heckbert, "Surface simplification using quadric error metrics"
// (1997): area-weighted face quadrics, the optimal position from the 3x3 system, boundary edges
// kept by perpendicular constraint planes; on T. Dey, H. Edelsbrunner, S. Guha, D. Nekhayev,
// "Topology preserving edge contraction" (1999) for the link condition (with a virtual vertex
// joined to every boundary vertex, so that boundaries are handled by the same test); and on
// H. Hoppe, "New quadric metric for simplifying meshes with appearance attributes" (1999) for
// the small regularisation of the position towards the edge's midpoint.
//
// What a collapse keeps. An edge (a, b) is collapsed only when
//   - the vertices both neighbour are exactly the edge's opposite vertices (and the virtual
//     boundary vertex exactly when the edge is on the boundary): the mesh stays a manifold with
//     the same genus, components and boundary loops;
//   - it does not shrink a closed component below a tetrahedron or an open one below a single
//     triangle;
//   - no remaining face around a or b turns its normal by the pass's limit or more (a first
//     pass allows strict_normal_turn_deg, a second, once the first runs out of collapses,
//     max_normal_turn_deg), or becomes degenerate or a sliver worse than it was
//     (`min_triangle_quality`).
// The merged vertex goes to the quadric's minimiser; when that breaks a rule, to the cheapest of
// the midpoint and the two endpoints that does not, and the edge goes back into the heap at
// that position's cost. The heap holds edges by (cost, lower vertex, higher vertex), so the
// result is deterministic; the lower vertex is the one kept.
// Work is O(n log n): each collapse pushes the edges around the merged vertex again, and those
// of its neighbours that had a collapse refused (their neighbourhood changed, so the refusal may
// no longer hold).
//
// The sequence. SimplificationSequence::build() simplifies once down to the smallest target and
// records each collapse (kept vertex, removed vertex, new position of the kept one, triangles
// left). mesh_after(k) replays the first k collapses without any geometry: the removed vertices
// point at the vertex they merged into (a union-find over the first k entries), the kept ones
// take their last recorded position, and a face survives when its three vertices still map to
// three different vertices (the link condition guarantees that only the faces of the collapsed
// edges degenerate). That is O(vertices + faces) per call, whatever k. mesh_on_grid(k, q, compact)
// is the same mesh with its vertices placed on the lossless coder's grid at q bits (the compact,
// float grid as the simplification codes it) by their quadrics (the quadrics are additive: a
// merged vertex's is the sum of its input vertices', which the sequence keeps), a
// quantization-aware placement for the rate search.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "codec/lossless_grid.h"
#include "common/status.h"
#include "mesh/indexed_mesh.h"
#include "simplify/quadric.h"

namespace sww {

struct SimplifyOptions {
  // Stop once the mesh has at most this many triangles. A collapse removes two triangles (one
  // on a boundary), so the result has `target_triangles` or one fewer; more when no legal
  // collapse is left (a closed component stops at 4 faces, a torus at its smallest
  // triangulation, and so on). 0 simplifies as far as the rules allow.
  size_t target_triangles = 0;
  // Weight of the plane through each boundary edge, perpendicular to its face, against the
  // face planes (both scale with area: the constraint weighs boundary_weight * |edge|^2, a face
  // its area). Measured on the Stanford bunny (5 holes) and beetle-alt (11) at 1/4, 1/16, 1/64
  // of their triangles: 0 lets the boundaries drift (L2 x1.6 to x40), 1 is best, 100 costs up
  // to 10 % more L2 and 1000 up to 40 %.
  double boundary_weight = 1.0;
  // Edges whose faces' normals differ by more than this many degrees get the same
  // perpendicular planes on both sides, weighted crease_weight * |edge|^2. 180 turns the crease
  // constraints off (the default): the face quadrics alone then hold the creases, since a crease
  // vertex carries both planes. Measured at equal triangle count: 30 or 60 degrees with weight
  // 0.3 or 3 gains at most 2 % L2 on fandisk and loses 7 to 18 % on assets/cad.
  double crease_angle_deg = 180.0;
  double crease_weight = 1.0;
  // A collapse is refused when a remaining face's normal turns by this many degrees or more.
  // A first pass allows only turns below strict_normal_turn_deg; once no such collapse is left
  // (and the target is not reached), a second pass allows up to max_normal_turn_deg. (Thin
  // walls: a collapse across one is cheap for the quadrics but turns the faces around it.)
  double strict_normal_turn_deg = 45.0;
  double max_normal_turn_deg = 90.0;
  // A collapse is refused when a face it changes ends with a quality 4 sqrt(3) area / (sum of
  // squared edge lengths) (1 for an equilateral triangle, 0 for a degenerate one) below this
  // and below the quality it had.
  double min_triangle_quality = 0.02;
};

// One edge collapse: `removed` merges into `kept`, which moves to `position`.
struct EdgeCollapse {
  uint32_t kept = 0;
  uint32_t removed = 0;
  glm::dvec3 position{0.0};
  uint32_t triangles_after = 0;  // triangles of the mesh once this collapse is done
  double cost = 0;               // the quadric error of the new position (squared units x area)
};

// The input mesh and the collapses that simplify it, in order. Holds a copy of the input.
class SimplificationSequence {
 public:
  // Simplifies `mesh` down to options.target_triangles and records every collapse. The mesh
  // must be a manifold, consistently oriented triangle mesh (as load_mesh returns), with any
  // number of components, open or closed. kInvalidMesh (naming the element) for no faces, an
  // index out of range, a non-finite coordinate, a non-manifold edge or vertex or inconsistent
  // orientation; kInvalidArgument for an option out of range (a negative weight, an angle
  // outside 0..180, a quality outside 0..1).
  static Result<SimplificationSequence> build(const IndexedMesh& mesh,
                                              const SimplifyOptions& options);

  const IndexedMesh& input() const { return input_; }
  const std::vector<EdgeCollapse>& collapses() const { return collapses_; }
  size_t num_collapses() const { return collapses_.size(); }
  // Triangles after the first `collapses` collapses (the input's count for 0).
  size_t triangles_after(size_t collapses) const;
  // The smallest count reached (after every collapse).
  size_t min_triangles() const { return triangles_after(collapses_.size()); }
  // The fewest collapses after which at most `triangles` remain (all of them when `triangles`
  // is below min_triangles()).
  size_t collapses_for(size_t triangles) const;

  // The mesh after the first `collapses` collapses (clamped to num_collapses()): the surviving
  // vertices in input order, renumbered, and the surviving faces in input order.
  IndexedMesh mesh_after(size_t collapses) const;
  // mesh_after(collapses_for(triangles)): the mesh with the most triangles that has at most
  // `triangles`, or the smallest one when the sequence does not get that far.
  IndexedMesh mesh_at(size_t triangles) const { return mesh_after(collapses_for(triangles)); }

  // mesh_after(collapses) placed for the lossless coder at `quantization_bits` (clamped to
  // 1..kMaxQuantizationBits), with a compact grid or not as the coder will be asked
  // (LosslessEncodeOptions::compact_grid): each vertex moves to the corner of its cell of the
  // coder's grid (fit_lossless_grid() of that mesh) where the quadric it has gathered (the
  // planes of every input face merged into it) is lowest, instead of the nearest grid point the
  // coder would round it to; the vertices that hold the bounding box (on its lower faces, and on
  // the upper faces along its longest side) go to their nearest grid point. So every coordinate
  // is a grid point, as the decoder computes it, and the coder keeps it bit for bit, as long as
  // the grid the coder fits to the result is the same grid. Where it is not (the new box's
  // sides round to other floats, or its far side to another double step), the box's own
  // coordinates stay where they are and the others stay inside the box, which keeps the grid.
  // Same vertices and faces as mesh_after(collapses).
  IndexedMesh mesh_on_grid(size_t collapses, int quantization_bits, bool compact_grid) const;

 private:
  // The mesh after `collapses` and, for each input vertex, the output vertex it merged into
  // (kInvalidIndex for unused vertices).
  IndexedMesh replay(size_t collapses, std::vector<uint32_t>* output_of_input) const;
  // Moves each vertex of `mesh` to the grid point among its choices (the grid lines around each
  // coordinate, see mesh_on_grid) where its quadric is lowest; `keep_box` keeps the box.
  void place_on_grid(IndexedMesh& mesh, const std::vector<Quadric>& quadrics,
                     const LosslessGrid& grid, bool keep_box) const;

  IndexedMesh input_;
  std::vector<EdgeCollapse> collapses_;
  glm::dvec3 centre_{0.0};         // the quadrics are relative to it
  std::vector<Quadric> quadrics_;  // each input vertex's, before any collapse
};

// Simplifies `mesh` to options.target_triangles (see SimplifyOptions for what is reached):
// SimplificationSequence::build(mesh, options) and its last mesh. Fails as build() does.
Result<IndexedMesh> simplify_quadric(const IndexedMesh& mesh, const SimplifyOptions& options);

}  // namespace sww
