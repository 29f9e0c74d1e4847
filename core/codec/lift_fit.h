// The encoder's choice of the lift strength (geometry/lift.h): the c that minimises the squared
// distance from M' to M after the lift, by two Gauss-Newton steps on area-weighted samples of
// M' (the centroid and three inner points of each triangle), each measured along the normal of
// M's closest face; kept only when it lowers the symmetric error (the larger of the two
// directions' mean squares, on about 20,000 samples of each side), else 0.
#pragma once

#include <cstdint>

#include "mesh/indexed_mesh.h"

namespace sww {

class SurfaceProbe;

// The lift code (1..255, or 0 when lifting does not help) for the decoded mesh `decoded`
// (visible faces only) of the probe's M.
uint8_t fit_lift_code(const SurfaceProbe& probe, const IndexedMesh& decoded);

}  // namespace sww
