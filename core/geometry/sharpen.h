// The sharpener: a last decoding step (after the lift) that restores the sharp edges and
// corners a retiling rounds off, with no information beyond one threshold in the header.
//
// Based on the description of EdgeSharpener (M. Attene, B. Falcidieno, J. Rossignac and
// M. Spagnuolo, "EdgeSharpener: recovering sharp features in triangulations of non-adaptively
// re-meshed surfaces", referenced by section 5 of the SwingWrapper paper): samples of a uniform
// retiling do not fall on the sharp edges of M, so each edge of M turns into a strip of
// "chamfer" triangles, one or two wide, that cut across it and whose normals agree with neither
// smooth region beside them. Each chamfer triangle is split at a new vertex placed where the
// planes of the smooth regions around it meet (the line of two planes, at the point nearest the
// triangle's centroid; the point of three at a corner), and the edges between two split
// chamfer triangles whose ends lie on different sides are flipped so that the new vertices join
// up along the recovered edge. Before the splits, the vertices of chamfer triangles (those in
// the rounded strip) move onto the nearest side's plane, and the faces are classified again.
// The whole runs twice: the second pass finds what the first left rounded.
//
// The classification, for a threshold angle θ (cos θ = 1 - 2 (code / 256)², so that the code is
// 256 sin(θ/2) and no trigonometry is needed to decode it):
//   - an edge is sharp when the unit normals of its two faces have a dot product below cos θ;
//   - a face is flat when none of its edges is sharp, and smooth when it is flat or joins a
//     flat face across an edge that is not sharp; every other face is a chamfer face;
//   - the sides of a chamfer face are the smooth faces around its corners (around those of its
//     edge neighbours when its own corners see fewer than two), grouped greedily by normal
//     (within θ of a group's mean); a group's plane has the mean normal of its faces within
//     about 5 degrees of the group's mean and runs through their centroids;
//   - a strip vertex (of a chamfer face, none of its faces fixed) goes onto the plane nearest
//     to it among the up to three heaviest sides its chamfer faces see that weigh at least a
//     third of the heaviest, if that is within two of its shortest chamfer edges and turns none
//     of its faces over.
// A new vertex is kept only if it lies within twice the face's longest edge of its centroid and
// none of the three new triangles turns over against the old face; a flip only if neither new
// triangle turns over. Faces on a boundary, a non-manifold edge or of zero area are never
// changed. Splits and flips keep the mesh a closed manifold of the same genus.
//
// Plain IEEE double arithmetic in the order of the triangle list (sqrt the only function, FP
// contraction off), so that the result is the same on every platform; it does not depend on
// the vertex numbering beyond its order, so dropping unused vertices first changes nothing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "mesh/indexed_mesh.h"

namespace sww {

// cos θ of the threshold angle θ of a code 1..255 (θ = 2 asin(code / 256)).
inline double sharpen_cos_threshold(uint8_t code) {
  const double s = static_cast<double>(code) / 256.0;
  return 1.0 - 2.0 * s * s;
}

// The threshold a decoder told to sharpen a file without one uses: θ = 30 degrees.
constexpr uint8_t kDefaultSharpenCode = 66;

struct SharpenStats {
  size_t chamfer_faces = 0;     // faces classified as chamfer (summed over the passes)
  size_t split_faces = 0;       // chamfer faces split at a new vertex
  size_t flipped_edges = 0;     // edges turned to run along a recovered feature
  size_t snapped_vertices = 0;  // strip vertices moved onto a side's plane
};

// Sharpens the mesh in place: new vertices are appended to `positions`; each split face keeps
// its slot for its first part, the other two parts and nothing else are appended to
// `triangles` (flipped edges rewrite the parts they touch). Code 0 leaves the mesh as it is.
void sharpen_mesh(std::vector<glm::dvec3>& positions, std::vector<Triangle>& triangles,
                  uint8_t code, SharpenStats* stats = nullptr);

}  // namespace sww
