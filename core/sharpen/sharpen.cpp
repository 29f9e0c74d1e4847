// The sharpener's plans (see sharpen.h): the passes a code names, run one after the other on
// the whole mesh. The pieces, one job per file:
//   topology.h         opposite corners, vertex stars, the faces no pass may change
//   face_classes.h     face normals, centroids and areas; sharp edges; flat, smooth, chamfer
//   sides.h            the smooth sides of a chamfer face, their planes, where planes meet
//   guards.h           the fold and sliver checks every move, split, cut and flip passes
//   snapping.h         strip vertices onto their sides' planes and corners
//   crease_pass.h      the crease pass: edges cut along the planes' lines, faces along the cuts
//   face_split_pass.h  the face-split pass: chamfer faces split where planes meet, and flips
#include "sharpen/sharpen.h"

#include "sharpen/crease_pass.h"
#include "sharpen/face_split_pass.h"
#include "sharpen/guards.h"

namespace sww {
namespace {

// The face-split passes of a version 2 file.
constexpr int kPasses = 2;

}  // namespace

void sharpen_face_splits(std::vector<glm::dvec3>& positions, std::vector<Triangle>& triangles,
                         uint8_t code, SharpenStats* stats) {
  SharpenStats local;
  SharpenStats& out = stats != nullptr ? *stats : local;
  out = SharpenStats{};
  if (code == 0 || triangles.empty()) return;
  const double cos_t = sharpen_cos_threshold(code);
  // A second pass finds the chamfer faces the first one left (strips two wide, faces that saw
  // one plane only) among the snapped vertices and split parts.
  for (int pass = 0; pass < kPasses; ++pass) {
    sharpening::face_split_pass(positions, triangles, cos_t, 0.0, out);
  }
}

void sharpen_mesh(std::vector<glm::dvec3>& positions, std::vector<Triangle>& triangles,
                  uint8_t code, SharpenStats* stats) {
  SharpenStats local;
  SharpenStats& out = stats != nullptr ? *stats : local;
  out = SharpenStats{};
  if (!valid_sharpen_code(code) || triangles.empty()) return;
  const double cos_t = sharpen_cos_threshold(sharpen_threshold_code(code));
  for (const SharpenPass pass : sharpen_passes(sharpen_plan(code))) {
    if (pass == SharpenPass::kCreases) sharpening::crease_pass(positions, triangles, cos_t, out);
    if (pass == SharpenPass::kFaceSplits) {
      sharpening::face_split_pass(positions, triangles, cos_t, sharpening::kMinPartShape, out);
    }
  }
}

}  // namespace sww
