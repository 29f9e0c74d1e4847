// The components of M and where the growth of each starts.
//
// Components are retiled one after another, in the order of their lowest face. Each starts
// from a seed vertex (the user's, when it lies in the component, else the component's lowest
// vertex), moved away from M's holes: a patch meets M at a fold, and with dummy-vertex holes the
// first triangle should lie on M, so the seed keeps about 1.5 L from M's boundary.
#pragma once

#include <cstdint>
#include <vector>

#include "retile/surface.h"

namespace sww::retiling {

struct Components {
  std::vector<std::vector<uint32_t>> faces;  // faces of M in each component
  std::vector<VH> seeds;                     // per component
  size_t next = 0;                           // the next to start
};

// The components of `surface` and their seeds. `seed_vertex`: the user's (kInvalidIndex for
// none); faces from `real_faces` on and vertices from `real_vertices` on close M's holes;
// `fans`: dummy-vertex holes (seeds keep `target_length`-scaled distance from M's boundary).
Components find_components(const Surface& surface, uint32_t seed_vertex, size_t real_faces,
                           size_t real_vertices, bool fans, double target_length);

}  // namespace sww::retiling
