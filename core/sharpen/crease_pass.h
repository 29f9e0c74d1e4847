// The crease pass (format version 3; see sharpen.h): the strip vertices go onto their planes
// or corners (snapping.h), every edge whose two ends went onto planes that meet at more than
// the threshold angle is cut where the planes' line passes nearest its midpoint, and each face
// is cut along its cut edges (one: two parts; two: three; three: six around a corner). A face
// whose parts would fold or be slivers keeps its edges whole, and so does the face across each
// of them.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "mesh/indexed_mesh.h"
#include "sharpen/sharpen.h"
#include "sharpen/snapping.h"
#include "sharpen/topology.h"

namespace sww::sharpening {

// The crease points: per corner, the index in `points` of the point its edge is cut at (the
// same for both corners of the edge), or kNone. An edge is cut when its ends went onto planes
// that meet at more than the threshold angle, at the point of the planes' line nearest to its
// midpoint, if that is within the edge's length of the midpoint.
struct CreasePoints {
  std::vector<uint32_t> point_of;
  std::vector<glm::dvec3> points;
};

// The crease points of the edges between strip vertices, on `labels`' planes, for the
// threshold whose cosine is cos_t.
CreasePoints crease_points(const std::vector<glm::dvec3>& p, const std::vector<Triangle>& triangles,
                           const Topology& topo, const StripLabels& labels, double cos_t);

// One crease pass: classify, put the strip vertices onto their planes, cut the edges between
// two planes at the planes' line and the faces along those cuts.
void crease_pass(std::vector<glm::dvec3>& positions, std::vector<Triangle>& triangles, double cos_t,
                 SharpenStats& out);

}  // namespace sww::sharpening
