// The largest L at which the retiler can cross a mesh, predicted from its thickness map
// (metrics/thickness.h) and its size, without retiling it: what find_largest_length() finds by
// a dozen retilings, to within about 25 % where nothing but thickness and size limit L (see
// README: sww_thickness_bench table).
//
// The rule, per component of M, the mesh's prediction being the smallest:
//  - Size: a closed surface needs a few triangles at least, and the retiler's runs (the first
//    triangle, a sphere of radius L meeting M, the circles of radius L·√3/2 around the first
//    gates) stop working below about kFewestTriangles of them: L at most the edge of
//    kFewestTriangles equilateral triangles of the component's area. The count is calibrated on
//    the genus-0 inputs, where nothing else limits L (7 to 32 triangles at the largest L found;
//    the middle, 10, is the constant).
//  - Thickness, on a component with handles: a handle's bar (a torus's tube, the bar between a
//    plate's holes) is wrapped by at least three edges of M' around its perimeter, about π t
//    for a bar t thick, so L ≤ π t / 3, where t is the thickness below which
//    kThicknessQuantile of the component's area lies (the thinnest parts the retiling may have
//    to wrap). A genus-0 component is not limited by its thin parts: where the circle reaches
//    the far side of a thin plate or an ear, the triangles span it like a pillow's, and M' keeps
//    M's topology all the same.
//
// What the rule does not see (sww_thickness_bench table): sharp creases (fandisk retiles only
// up to about 32 triangles' size), thin parts that carry no handle (the rocker arm retiles at
// 3.6 times its 10 % thickness), open tubes, which are wrapped like handles (the teapot's
// handle and spout), components that retile with fewer triangles (suzanne's eyes, about 5) or
// open sheets that need more (the alligator, about 17).
#pragma once

#include <cstdint>
#include <vector>

#include "common/status.h"
#include "mesh/indexed_mesh.h"

namespace sww {

constexpr double kFewestTriangles = 10;
constexpr double kThicknessQuantile = 0.1;
constexpr double kThicknessToLength = 1.0471975511965976;  // π / 3

struct LengthPrediction {
  double edge_length = 0;  // the prediction: the smallest of the components' limits
  // For the component that sets it: its limits, its genus, and the thickness quantile used
  // (+infinity where no vertex has a thickness, as on an open sheet).
  double size_limit = 0;
  double thickness_limit = 0;  // +infinity on a genus-0 component
  double thickness = 0;
  int64_t genus = 0;
  uint32_t component = 0;        // in the order of compute_topology (mesh/topology.h)
  double measured_fraction = 0;  // the share of the whole area with a thickness
};

// The prediction for a manifold `mesh` from its `thickness` map (per vertex, as
// thickness_map() returns it; kNoThickness where none). kInvalidArgument when the map's size
// is not the mesh's vertex count, kInvalidMesh for a mesh without area or whose corner table
// cannot be built (an edge of three triangles).
Result<LengthPrediction> predict_largest_length(const IndexedMesh& mesh,
                                                const std::vector<double>& thickness);

// The same, the map computed with the default ThicknessOptions on the way.
Result<LengthPrediction> predict_largest_length(const IndexedMesh& mesh);

}  // namespace sww
