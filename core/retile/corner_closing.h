// Corner closing (RetileOptions::close_corners), a rule of this project, not of the paper.
//
// Before the paper's snap, a border vertex v at an end of the gate whose corner one more
// triangle would close (its border neighbour w as the tip, giving an L or R) gets that triangle
// now when v would then have 6 triangles and the corner's angle is below 100 degrees, or more
// than 6 and below 120; provided M does not bulge over the corner (the sample lies within 0.1 L
// of the closing triangle's plane) and neither vertex is on M's boundary, where the corner
// belongs to the boundary's shape. It raises the share of valence-6 vertices from about 76 %
// to 86 % at the same or lower error per triangle; the clers string records the choice, so the
// decoder does not care.
#pragma once

#include <cstdint>
#include <vector>

#include "edgebreaker/active_boundary.h"
#include "retile/retile_types.h"
#include "retile/surface.h"

namespace sww::retiling {

class CornerCloser {
 public:
  CornerCloser(const Surface& surface, const ActiveBoundary& border, const Scale& scale)
      : surface_(surface), border_(border), scale_(scale) {}

  // Whether the triangle across the gate with tip w, the border neighbour of the gate's end v
  // (the other end: `other`), should be tried before the paper's snap. `positions`: decoded
  // positions of M'; `samples`: their samples on M; `sample`: the circle's sample, if any.
  bool closes_corner(uint32_t v, uint32_t other, uint32_t w, uint32_t behind,
                     const std::vector<glm::dvec3>& positions, const std::vector<VH>& samples,
                     const glm::dvec3* sample);

 private:
  // The triangles of M' so far at vertex v (counted lazily from the border's triangles).
  uint32_t incident_faces(uint32_t v);

  const Surface& surface_;
  const ActiveBoundary& border_;
  const Scale& scale_;
  std::vector<uint32_t> incident_;
  size_t counted_ = 0;  // the triangles counted in incident_
};

}  // namespace sww::retiling
