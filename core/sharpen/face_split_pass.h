// The face-split pass (format version 2's, and the last pass of some version 3 plans; see
// sharpen.h): the strip vertices go onto their nearest side's plane (snapping.h), the faces are
// classified again, each chamfer face is split at a new vertex where the planes of the sides
// around it meet (three planes at a corner, else the line of two, nearest its centroid), and
// the edges between two split faces whose ends lie on different sides are flipped so that the
// new vertices join up along the recovered edge. Every split and flip passes the guards
// (guards.h).
#pragma once

#include <glm/vec3.hpp>
#include <vector>

#include "mesh/indexed_mesh.h"
#include "sharpen/sharpen.h"

namespace sww::sharpening {

// One pass: classify the faces, snap the strips, classify again, split, then flip, for the
// threshold whose cosine is cos_t; min_shape as keeps_facing() takes it (0 for version 2's
// passes, kMinPartShape for version 3's). Split faces keep their slot for their first part.
void face_split_pass(std::vector<glm::dvec3>& positions, std::vector<Triangle>& triangles,
                     double cos_t, double min_shape, SharpenStats& out);

}  // namespace sww::sharpening
