// The sharpener: a last decoding step (after the lift) that restores the sharp edges and
// corners a retiling rounds off, with no information beyond one code byte in the header.
//
// Based on the description of EdgeSharpener (M. Attene, B. Falcidieno, J. Rossignac and
// M. Spagnuolo, "EdgeSharpener: recovering sharp features in triangulations of non-adaptively
// re-meshed surfaces", referenced by section 5 of the SwingWrapper paper): samples of a uniform
// retiling do not fall on the sharp edges of M, so each edge of M turns into a strip of
// "chamfer" triangles, one or two wide, that cut across it and whose normals agree with neither
// smooth region beside them. The vertices of those triangles move onto the planes of the smooth
// regions beside them, and new vertices go where those planes meet. Two kinds of pass do it:
//   - a crease pass (format version 3): each strip vertex goes onto the nearest of its sides'
//     planes and remembers it, or, where its three heaviest sides meet in a corner within its
//     shortest chamfer edge, onto that corner (only the vertex nearest to it, for each corner);
//     every edge whose two ends went onto planes that meet at more than the threshold angle is
//     cut where the two planes' line passes nearest its midpoint (a corner vertex's edges are
//     not), and each face is cut along its cut edges (one: two parts; two: three; three: six
//     around the point where its vertices' three planes meet). The recovered edge is the chain
//     of cut points, joined through the faces, with no gap between two faces;
//   - a face-split pass (format version 2, then as the last pass of some plans): each chamfer
//     triangle is split at a new vertex placed where the planes of the smooth regions around it
//     meet (the line of two planes, at the point nearest the triangle's centroid; the point of
//     three at a corner), and the edges between two split chamfer triangles whose ends lie on
//     different sides are flipped so that the new vertices join up along the recovered edge;
//     before the splits, the strip vertices move onto the nearest side's plane, and the faces
//     are classified again.
// Version 2 files run two face-split passes; version 3 codes name a plan of passes (SharpenPlan).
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
// A new vertex is kept only if it lies within twice the face's longest edge of its centroid (a
// cut point: within the edge's length of its midpoint) and none of the new triangles turns
// over against the old face; a flip only if neither new triangle turns over. Faces on a
// boundary, a non-manifold edge or of zero area are never changed. The result is a closed
// manifold of the same genus.
//
// Plain IEEE double arithmetic in the order of the triangle list (sqrt the only function, FP
// contraction off), so that the result is the same on every platform; it does not depend on
// the vertex numbering beyond its order, so dropping unused vertices first changes nothing.
//
// The pieces of a pass live in this folder, one job per file; sharpen.cpp lists them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "mesh/indexed_mesh.h"

namespace sww {

// cos θ of the threshold angle θ of a threshold code 1..255 (θ = 2 asin(code / 256)).
inline double sharpen_cos_threshold(uint8_t code) {
  const double s = static_cast<double>(code) / 256.0;
  return 1.0 - 2.0 * s * s;
}

// A version 3 code: bits 3-7 the threshold (its threshold code is code & 0xF8, so 8 to 248 in
// steps of about 3.6 degrees), bits 0-2 the plan (0 to 4; 5 to 7 are corrupt).
enum class SharpenPlan : uint8_t {
  kCreasesThenFaces = 0,     // a crease pass, then a face-split pass
  kTwoCreasesThenFaces = 1,  // two crease passes, then a face-split pass
  kTwoCreases = 2,           // two crease passes
  kCreases = 3,              // one crease pass
  kFaceSplits = 4,           // two face-split passes (version 2's, refusing slivers)
};
constexpr uint8_t kNumSharpenPlans = 5;
enum class SharpenPass : uint8_t { kCreases, kFaceSplits };

constexpr uint8_t sharpen_code(uint8_t threshold_code, SharpenPlan plan) {
  return static_cast<uint8_t>((threshold_code & 0xF8) | static_cast<uint8_t>(plan));
}
constexpr uint8_t sharpen_threshold_code(uint8_t code) {
  return code & 0xF8;
}
constexpr SharpenPlan sharpen_plan(uint8_t code) {
  return static_cast<SharpenPlan>(code & 7);
}
// Whether a version 3 code has a threshold and a plan.
constexpr bool valid_sharpen_code(uint8_t code) {
  return sharpen_threshold_code(code) != 0 && (code & 7) < kNumSharpenPlans;
}

// "crease + face-split", "2 crease + face-split", "2 crease", "crease" or "2 face-split"
// (passes).
inline const char* sharpen_plan_name(SharpenPlan plan) {
  switch (plan) {
    case SharpenPlan::kCreasesThenFaces:
      return "crease + face-split";
    case SharpenPlan::kTwoCreasesThenFaces:
      return "2 crease + face-split";
    case SharpenPlan::kTwoCreases:
      return "2 crease";
    case SharpenPlan::kCreases:
      return "crease";
    case SharpenPlan::kFaceSplits:
      break;
  }
  return "2 face-split";
}

// The passes of a valid plan, in order (up to three).
struct SharpenPasses {
  SharpenPass pass[3];
  int count;
  const SharpenPass* begin() const { return pass; }
  const SharpenPass* end() const { return pass + count; }
};
constexpr SharpenPasses sharpen_passes(SharpenPlan plan) {
  using P = SharpenPass;
  switch (plan) {
    case SharpenPlan::kCreasesThenFaces:
      return {{P::kCreases, P::kFaceSplits, P::kCreases}, 2};
    case SharpenPlan::kTwoCreasesThenFaces:
      return {{P::kCreases, P::kCreases, P::kFaceSplits}, 3};
    case SharpenPlan::kTwoCreases:
      return {{P::kCreases, P::kCreases, P::kCreases}, 2};
    case SharpenPlan::kCreases:
      return {{P::kCreases, P::kCreases, P::kCreases}, 1};
    case SharpenPlan::kFaceSplits:
      break;
  }
  return {{P::kFaceSplits, P::kFaceSplits, P::kFaceSplits}, 2};
}

// The code a decoder told to sharpen a file without one uses: θ about 29 degrees, a crease
// pass and a face-split pass. Version 2 files: kDefaultFaceSplitCode, θ = 30 degrees.
constexpr uint8_t kDefaultSharpenCode = sharpen_code(64, SharpenPlan::kCreasesThenFaces);
constexpr uint8_t kDefaultFaceSplitCode = 66;

struct SharpenStats {
  size_t chamfer_faces = 0;     // faces classified as chamfer (summed over the passes)
  size_t split_faces = 0;       // chamfer faces split at a new vertex, faces cut at creases
  size_t flipped_edges = 0;     // edges turned to run along a recovered feature
  size_t snapped_vertices = 0;  // strip vertices moved onto a side's plane
};

// Sharpens the mesh in place with a version 3 code (SharpenPlan): new vertices are appended to
// `positions`; each split or cut face keeps its slot for its first part, the other parts and
// nothing else are appended to `triangles` (flipped edges rewrite the parts they touch). An
// invalid code (0 to 3) leaves the mesh as it is.
void sharpen_mesh(std::vector<glm::dvec3>& positions, std::vector<Triangle>& triangles,
                  uint8_t code, SharpenStats* stats = nullptr);

// The sharpener of format version 2 files: two face-split passes at threshold code `code`
// (1..255; 0 leaves the mesh as it is), the same way.
void sharpen_face_splits(std::vector<glm::dvec3>& positions, std::vector<Triangle>& triangles,
                         uint8_t code, SharpenStats* stats = nullptr);

}  // namespace sww
