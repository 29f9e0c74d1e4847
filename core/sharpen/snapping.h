// Snapping strip vertices onto planes and corners (see sharpen.h): a strip vertex (of a chamfer
// face, none of its faces fixed) goes onto the nearest plane of the heaviest sides its chamfer
// faces see, if that is near enough; in a crease pass, the vertex nearest to a corner where its
// three heaviest sides meet goes onto that corner instead, and each vertex remembers where it
// went. Every move passes the guards (guards.h) or is undone.
#pragma once

#include <cmath>
#include <cstdint>
#include <glm/vec3.hpp>
#include <utility>
#include <vector>

#include "mesh/indexed_mesh.h"
#include "sharpen/face_classes.h"
#include "sharpen/sharpen.h"
#include "sharpen/sides.h"
#include "sharpen/topology.h"

namespace sww::sharpening {

// How far a strip vertex may move onto a side's plane, in shortest edges around it.
constexpr double kMaxSnapEdges = 2.0;
// A side a strip vertex may snap to weighs at least this fraction of the heaviest side.
constexpr double kMinSnapWeight = 0.34;

// How far a strip vertex may move onto a corner, in shortest chamfer edges around it: a
// corner farther than that is one of curved sides that only seem to meet.
constexpr double kMaxCornerEdges = 1.0;

// A strip vertex whose three heaviest sides meet in a corner near it (crease passes).
struct CornerCandidate {
  glm::dvec3 point{0.0};
  double distance2 = HUGE_VAL;  // from the vertex to the point, squared
  double shortest2 = 0;         // the vertex's shortest chamfer edge, squared
};

// Where vertex v of a chamfer face goes: onto the nearest plane of the sides its chamfer faces
// see, if that is within reach (false when it stays); with `chosen`, that plane. With
// `corner`: when the three heaviest sides each weigh at least kMinSnapWeight of the
// heaviest and meet in a corner within kMaxCornerEdges of v, that corner (distance2 stays
// HUGE_VAL otherwise).
bool snap_target(const std::vector<glm::dvec3>& p, const std::vector<Triangle>& triangles,
                 const Topology& topo, const std::vector<uint8_t>& kind, uint32_t v, SideSet& sides,
                 glm::dvec3& target, Side* chosen = nullptr, CornerCandidate* corner = nullptr);

// Moves the vertices of chamfer faces (the rounded strips) onto the nearest plane of the smooth
// sides beside them, each move kept only if no face around the vertex turns over; the targets
// come from the positions before any move, the moves are tried in vertex order. Returns the
// vertices moved.
std::vector<uint32_t> snap_strip_vertices(std::vector<glm::dvec3>& p,
                                          const std::vector<Triangle>& triangles,
                                          const Topology& topo, const FaceGeometry& g,
                                          const std::vector<uint8_t>& kind, double cos_t,
                                          double min_shape);

// Strip vertices and the plane each went onto (see snap_target()), or the corner of three; a
// vertex whose move would turn a face over stays where it is, unlabelled.
struct StripLabels {
  std::vector<uint8_t> labelled;   // per vertex
  std::vector<uint8_t> corner;     // per vertex: it went onto a corner
  std::vector<uint32_t> plane_of;  // per vertex: its entry in `planes`, or kNone
  std::vector<Side> planes;

  // Vertex v's plane (valid where labelled).
  const Side& plane(uint32_t v) const {
    static const Side none;
    return plane_of[v] == kNone ? none : planes[plane_of[v]];
  }
};

// Of the vertices whose sides meet in a corner, the nearest to its corner takes it, in order of
// that distance (ties by vertex); a corner within two of its shortest chamfer edges of one
// already taken is the same corner. Returns the vertices that take one.
// `candidates` holds (vertex, candidate) in vertex order; the result indexes it.
std::vector<uint32_t> take_corners(
    const std::vector<std::pair<uint32_t, CornerCandidate>>& candidates);

// The strip vertices of a crease pass on their planes or corners: the targets come from the
// positions before any move, the moves go in vertex order and count in out.snapped_vertices;
// a vertex whose move fails the guards (with kMinPartShape) stays where it is, unlabelled.
StripLabels label_strip_vertices(std::vector<glm::dvec3>& p, const std::vector<Triangle>& triangles,
                                 const Topology& topo, const FaceGeometry& g,
                                 const std::vector<uint8_t>& kind, double cos_t, SharpenStats& out);

}  // namespace sww::sharpening
