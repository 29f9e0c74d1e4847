// The guards every change of the sharpener passes (see sharpen.h): no face may turn over
// against the normal it had, and in format version 3's passes none may become a sliver; a new
// vertex stays within reach of the face it splits. A vertex moves only if its whole star
// passes, else it goes back where it was.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "mesh/indexed_mesh.h"
#include "sharpen/face_classes.h"
#include "sharpen/topology.h"

namespace sww::sharpening {

// A new vertex stays within this many longest edges of its face's centroid.
constexpr double kMaxReachEdges = 2.0;
// A new triangle's unit normal must keep at least this dot product with the one it replaces.
constexpr double kMinTurnCos = 0.02;
// The min_shape of format version 3's passes.
constexpr double kMinPartShape = 1e-6;

// Whether triangle (a, b, c) faces the way of `normal` (a unit vector), within kMinTurnCos,
// and (with min_shape > 0) has twice its area at least min_shape times its longest edge
// squared: format version 3 refuses near-degenerate parts, which version 2 did not look for.
inline bool keeps_facing(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                         const glm::dvec3& normal, double min_shape = 0.0) {
  const glm::dvec3 n = glm::cross(b - a, c - a);
  const double length = std::sqrt(glm::dot(n, n));
  if (!(length > 0 && glm::dot(n, normal) > kMinTurnCos * length)) return false;
  if (min_shape > 0) {
    const double longest =
        std::max({glm::dot(b - a, b - a), glm::dot(c - b, c - b), glm::dot(a - c, a - c)});
    if (!(length >= min_shape * longest)) return false;
  }
  return true;
}

// The squared length of face t's longest edge.
double longest_edge2(const std::vector<glm::dvec3>& p, const Triangle& t);

// Moves vertex v to `target` unless a face around it would turn over against its normal in `g`
// (or, with min_shape > 0, become a sliver, see keeps_facing()); true when it moved, and
// otherwise p[v] is as it was.
bool move_keeping_faces(std::vector<glm::dvec3>& p, const std::vector<Triangle>& triangles,
                        const Topology& topo, const FaceGeometry& g, uint32_t v,
                        const glm::dvec3& target, double min_shape);

// Whether splitting face t (of unit normal `normal`) at x keeps x within kMaxReachEdges
// longest edges of `centroid` and turns none of its three parts over (nor, with
// min_shape > 0, makes one a sliver).
bool valid_split(const std::vector<glm::dvec3>& p, const Triangle& t, const glm::dvec3& normal,
                 const glm::dvec3& centroid, const glm::dvec3& x, double min_shape);

}  // namespace sww::sharpening
