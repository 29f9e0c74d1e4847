// The local thickness of a solid, as its shape diameter: how far a ray cast inward from a point
// of the surface travels before it leaves the solid through the far wall.
//
// Based on:
//  - L. Shapira, A. Shamir and D. Cohen-Or, "Consistent mesh partitioning and skeletonisation
//    using the shape diameter function" (The Visual Computer, 2008): rays in a cone around the
//    inward normal, hits on the inside of the far wall only, a robust middle value of their
//    lengths (here the plain median, and a narrower cone: 20 degrees against their 60, so that
//    a bar or a plate measures its width or thickness within a few per cent).
//
// retile/length_prediction.h turns the map into the largest L the retiler can work with.
// Rays are cast against the BVH of the whole mesh (metrics/triangle_bvh.h), which is built once
// per map; the rays of a point follow a golden-angle spiral over the cone's solid angle, so
// every result is a fixed function of the mesh and the options, for any thread count.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <limits>
#include <vector>

#include "common/status.h"
#include "mesh/indexed_mesh.h"

namespace sww {

class TriangleBvh;  // metrics/triangle_bvh.h

// "No thickness here": more than half of the rays left the mesh without meeting a far wall (an
// open sheet, the rim of a hole), or the point has no normal (an unused or degenerate vertex).
constexpr double kNoThickness = std::numeric_limits<double>::infinity();

struct ThicknessOptions {
  // Rays per point, the first along the inward normal; odd, so that the median is one of them
  // (an even count takes the lower middle). 1 to 1025.
  uint32_t rays = 7;
  // Half-angle of the cone around the inward normal, in degrees, in [0, 90). A slab of thickness
  // t measures between t and t / cos(angle), a cylinder of diameter d between d cos(angle) and
  // d / cos(angle): the median lies within 3 % of t and d at 20 degrees (at 7 rays, a slab
  // measures 2.6 % over).
  double cone_degrees = 20;
  // Threads for thickness_map (0: std::thread::hardware_concurrency()); the same map for any.
  uint32_t num_threads = 0;
};

// Per vertex of `mesh`, its thickness in mesh units: the median length of `options.rays` rays
// cast from the vertex against its area-weighted normal (the mesh is taken to be oriented
// outward, as the retiler's input is), counting only hits on triangles whose normal points
// along the ray and a ray that misses as +infinity; kNoThickness where the median is infinite
// or the vertex has no normal. Fails with kInvalidMesh as TriangleBvh::build does, and with
// kInvalidArgument for options out of range.
Result<std::vector<double>> thickness_map(const IndexedMesh& mesh,
                                          const ThicknessOptions& options = {});
// The same with the BVH of `mesh` already built (TriangleBvh::build(mesh), of this very mesh:
// kInvalidArgument when its triangle count differs). The BVH is only read.
Result<std::vector<double>> thickness_map(const IndexedMesh& mesh, const TriangleBvh& bvh,
                                          const ThicknessOptions& options = {});

// The thickness at `point` of triangle `face` (an index into the mesh the BVH was built from),
// cast against that triangle's normal from the point's closest point on it, the triangle
// itself skipped. kNoThickness when the face is out of range or degenerate, or the rays find no
// far wall. options.rays rays: tens of microseconds on a built BVH.
double thickness_at(const TriangleBvh& bvh, const glm::dvec3& point, uint32_t face,
                    const ThicknessOptions& options = {});

}  // namespace sww
