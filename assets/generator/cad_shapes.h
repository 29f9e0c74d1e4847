// CAD-like shapes for the hard-input tests: meshes triangulated the way CAD exporters write
// them, with large flat faces made of a few triangles, long slivers, and fans at holes and caps
// (the inputs on which sampling fails most: handles, thin walls, faces far larger than the new
// triangles).
#pragma once

#include <cstdint>

#include "mesh/indexed_mesh.h"

namespace sww::assets {

// A plate of nx x ny unit cells, `thickness` thick, with a round through-hole of radius
// `hole_radius` (< 0.5) in the middle of every cell: a closed surface of genus nx * ny. Top and
// bottom are one flat face each, triangulated by fans from the cell corners to the holes' rims
// (4 + `hole_segments` triangles per cell); the hole walls and the outer walls are single strips
// of long triangles.
IndexedMesh make_holed_plate(uint32_t nx, uint32_t ny, uint32_t hole_segments, double hole_radius,
                             double thickness);

// A closed cylinder of radius 1 and height `height` around the z axis, `segments` around: the
// caps are fans from their centres, the side one strip of long triangles.
IndexedMesh make_fan_cylinder(uint32_t segments, double height);

// The cube [-1, 1]^3 with every edge chamfered by `chamfer`: six flat squares of two triangles,
// twelve thin chamfer strips of two triangles and eight corner triangles (44 triangles).
IndexedMesh make_chamfered_box(double chamfer);

// A slab of thickness `thickness` shaped like a D: the square [-1, 0] x [-1, 1] joined to the
// half disc of radius 1 right of it, the arc in `segments` pieces. Both flat caps are fans from
// the corner (-1, -1), the way CAD exporters write a planar face: long slivers towards the arc,
// and a few large triangles; the side is one strip. Genus 0, 4 * segments + 8 triangles.
IndexedMesh make_sliver_slab(uint32_t segments, double thickness);

// An L-shaped angle bracket with square through-holes, built on a grid of cubes of edge `cell`:
// a base flange 12 x 1 x 6 cells (x, y, z) and an upright flange 1 x 8 x 6 cells sharing its
// first column, each flange pierced by two holes of 2 x 2 cells (four in all: genus 4). The
// surface is the boundary of the filled cells, two triangles per exposed cell face, vertices
// shared; all its edges are flat or 90-degree creases.
IndexedMesh make_hole_bracket(double cell);

}  // namespace sww::assets
