// Triangulation of polygons read from OBJ, OFF and PLY files: a fan for convex polygons, ear
// clipping in the plane of the Newell normal for the others (Eberly, "Triangulation by Ear
// Clipping", 2002).
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/indexed_mesh.h"

namespace sww {

// Splits `polygon` (indices into `positions`, at least three, already range-checked) into
// polygon.size() - 2 triangles appended to `triangles`, keeping the polygon's orientation.
// Returns false when ear clipping found no ear (a self-intersecting or collinear polygon, or one
// with more than kMaxEarClipCorners corners); the rest of the polygon is then fanned, and the
// zero-area triangles this may give are left to validation. A polygon that touches itself at a
// corner (two corners at one position: pinched, or slit to reach a hole) is clipped inside; its
// triangles at the touching point may be flat.
bool triangulate_polygon(const std::vector<glm::dvec3>& positions,
                         const std::vector<uint32_t>& polygon, std::vector<Triangle>& triangles);

// Ear clipping is quadratic; longer polygons are fanned.
constexpr size_t kMaxEarClipCorners = 4096;

}  // namespace sww
