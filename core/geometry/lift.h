// The lift: a last decoding step that moves each vertex of M' off M along its normal, by a
// strength the encoder fits and the header carries, so that the flat triangles straddle the
// curved surface instead of cutting under it.
//
// Every vertex of a retiling lies on M (up to the angle's quantization), so on a convex region
// every triangle's interior lies inside M and the chordal error is one-sided: it is zero at the
// corners and largest at the centre. Moving the vertices outwards by about half that depth
// turns it into an error of both signs with half the size, the way quadric decimation places
// its vertices off the surface. The depth is proportional to the curvature times the squared
// edge length, which the umbrella vector measures: for a vertex x with neighbours y_1..y_n,
// u = (Σ y_j) / n - x has a normal component of about -κ_H L² / 4 (κ_H the mean curvature, L
// the edge length). The lift moves x by -c (u · n) n, with n the vertex's normal (the sum of
// its faces' cross products, normalised) and c = code / kLiftSteps. It costs no bits beyond
// the strength: both sides compute it from the decoded mesh.
//
// Vertices on a boundary of the decoded mesh (holes of M, and any non-manifold edge) do not
// move: their umbrella is one-sided. Each vertex's offset is computed from the unlifted
// positions, with plain IEEE double arithmetic in the order of the triangle list (sqrt the only
// function, FP contraction off), so the result is the same on every platform.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "mesh/indexed_mesh.h"

namespace sww {

constexpr uint32_t kLiftSteps = 256;  // c = code / kLiftSteps, codes 1..255 (0: no lift)

inline double lift_strength(uint8_t code) {
  return static_cast<double>(code) / static_cast<double>(kLiftSteps);
}

// The offset of every vertex at strength 1 (zero for boundary and unreferenced vertices).
std::vector<glm::dvec3> lift_offsets(const std::vector<glm::dvec3>& positions,
                                     const std::vector<Triangle>& triangles);

// positions += lift_strength(code) * lift_offsets(positions, triangles); code 0 leaves them.
void apply_lift(std::vector<glm::dvec3>& positions, const std::vector<Triangle>& triangles,
                uint8_t code);

}  // namespace sww
