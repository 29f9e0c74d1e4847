// Shapes for the project's test assets, built in code: a torus, closed surfaces of genus 2 and 3
// (Catmull-Clark smoothed voxel plates with holes), icospheres, a sphere with holes, and the
// small meshes behind the broken files.
//
// Based on E. Catmull and J. Clark, "Recursively generated B-spline surfaces on arbitrary
// topological meshes" (1978) for the smoothing, and on the usual icosahedron subdivision.
// Everything is deterministic: the same mesh on every run and platform (coordinates are rounded
// to a few decimals when written, which absorbs last-bit differences of sin and cos).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "mesh/indexed_mesh.h"

namespace sww::assets {

// A closed quad mesh, counter-clockwise seen from outside.
struct QuadMesh {
  std::vector<glm::dvec3> positions;
  std::vector<std::array<uint32_t, 4>> quads;
};

// Torus around the z axis: major radius R, minor radius r, `segments_major` x `segments_minor`
// quads, each split into two triangles.
IndexedMesh make_torus(double major_radius, double minor_radius, uint32_t segments_major,
                       uint32_t segments_minor);

// The boundary of a plate of (2g+1) x 3 x 1 unit cubes with the cubes (2i+1, 1) removed: a
// closed quad surface of genus g.
QuadMesh make_voxel_plate(uint32_t genus);

// One Catmull-Clark step on a closed manifold quad mesh (each quad becomes four).
QuadMesh catmull_clark(const QuadMesh& mesh);

// Splits each quad along its shorter diagonal.
IndexedMesh triangulate(const QuadMesh& mesh);

// The genus-g plate, smoothed by `levels` Catmull-Clark steps, centred and scaled by `scale`.
IndexedMesh make_genus_surface(uint32_t genus, uint32_t levels, double scale);

// An icosahedron subdivided `levels` times (20 * 4^levels triangles) on the sphere of `radius`
// around `center`.
IndexedMesh make_icosphere(uint32_t levels, double radius, const glm::dvec3& center);

// Removes every triangle touching a vertex within `hole_angle_rad` of one of `directions`
// (seen from the centre) and drops the vertices left unused: one boundary loop per direction
// when the caps are disjoint.
IndexedMesh cut_holes(const IndexedMesh& sphere, const glm::dvec3& center,
                      const std::vector<glm::dvec3>& directions, double hole_angle_rad);

// The disjoint union of two meshes (b's indices shifted).
IndexedMesh merge(const IndexedMesh& a, const IndexedMesh& b);

// A Moebius strip of `segments` quads (two triangles each) around a circle of radius 1.
IndexedMesh make_moebius(uint32_t segments, double half_width);

}  // namespace sww::assets
