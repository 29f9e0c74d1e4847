// Holes closed by patches (HoleMode::kPatches, and the fallback of HoleMode::kAuto).
//
// Each boundary loop of M is closed by a patch of virtual faces (they come after the input's),
// so that the retiler walks a closed surface; the retiled triangles that stand mostly for
// virtual faces become M''s holes again. A patch is the loop's ear-clipping triangulation,
// refined by longest-edge bisection until its faces are about as small as the loop's edges (so
// the walks work on it as anywhere else on M), then bulged out so that it meets M at a crease;
// where that fails, a web of shrinking rings.
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/corner_table.h"
#include "mesh/indexed_mesh.h"
#include "retile/surface.h"

namespace sww::retiling {

// M with every boundary loop closed by a patch. `patch_of_face` receives, per virtual face
// (index - mesh.num_triangles()), the number of its loop.
IndexedMesh close_holes_with_patches(const IndexedMesh& mesh, const CornerTable& table,
                                     std::vector<uint32_t>* patch_of_face);

// Per triangle of M' (`triangles`, over `num_vertices` vertices): 1 where it closes a hole.
// A triangle is a hole's when less than half of its triangloid lies on M's own faces (the first
// `real_faces` input faces); of each hole's such triangles only the largest edge-connected
// group is kept, every hole gets at least its most virtual triangle, and a triangle stays when
// dropping it would leave a vertex of M' non-manifold.
std::vector<uint8_t> patch_hole_faces(const Surface& surface, size_t real_faces,
                                      size_t real_vertices,
                                      const std::vector<uint32_t>& patch_of_face,
                                      const std::vector<Triangle>& triangles, size_t num_vertices);

}  // namespace sww::retiling
