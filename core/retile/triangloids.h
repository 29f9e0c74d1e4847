// Triangloids (section 3.3 of the paper): the region of M that one triangle of M' stands for.
//
// A triangloid is bounded by the committed paths of its triangle's three edges (chains of mesh
// edges, see paths.h). It is the set of faces reached by flooding from the left side of that
// loop without crossing a path edge, and it is accepted only when it is a disk that touches no
// other triangloid:
//   - the flood must not reach M's boundary, nor a face already marked;
//   - it must not reach its own loop from the other side (the region would hold the end of a
//     handle: the paper's figure 5);
//   - its Euler characteristic must be 1;
//   - its area must stay below a bound (a flood that escapes wraps around the surface).
#pragma once

#include <cstdint>
#include <vector>

#include "retile/retile_types.h"
#include "retile/search_scratch.h"
#include "retile/surface.h"

namespace sww::retiling {

// Marks the region left of the closed loop of M's vertices `loop` (counter-clockwise around it,
// consecutive vertices joined by edges of M) as triangloid `id`. False, with `why` filled and
// nothing marked, when the region is not a disk as described above or its area exceeds
// `area_limit`.
bool mark_triangloid(Surface& surface, SearchScratch& scratch, const std::vector<VH>& loop,
                     int32_t id, double area_limit, Rejection* why);

}  // namespace sww::retiling
