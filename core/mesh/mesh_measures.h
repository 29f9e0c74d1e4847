// Whole-mesh measures every module needs: surface area and bounding-box diagonal.
#pragma once

#include "mesh/indexed_mesh.h"

namespace sww {

// Sum of the triangles' areas.
double surface_area(const IndexedMesh& mesh);

// Length of the diagonal of the axis-aligned box around all positions (0 for none).
double bounding_box_diagonal(const IndexedMesh& mesh);

}  // namespace sww
