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

// Where M has creases (faces meeting at more than kSeedCreaseDegrees), a seed within
// kSeedCreaseDistance L of one moves to a point of a nearby face of its component (by
// adjacency, at most kSeedSearchFaces away): each face offers its centroid and a point next to
// each corner, and the seed's number chooses among the first kSeedChoices points that keep
// that distance from every crease (and how near its corner a point lies); with none, the point
// farthest from the creases that the search met. The first
// triangles of a component then lie on one smooth part of M, not folded over an edge of a CAD
// part. The point becomes a vertex of M (a face split). Seeds on smooth M stay where they are.
constexpr double kSeedCreaseDegrees = 60;
constexpr double kSeedCreaseDistance = 1.5;
constexpr size_t kSeedSearchFaces = 20000;
constexpr size_t kSeedChoices = 16;
void move_seeds_off_creases(Surface& surface, Components* components, size_t real_faces, bool fans,
                            double target_length);

}  // namespace sww::retiling
