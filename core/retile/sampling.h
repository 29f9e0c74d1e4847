// Sampling the next tip (section 3.1 of the paper): where M meets the circle of radius
// L·√3/2 around a gate's midpoint in the gate's bisecting plane, and the border vertices of M'
// near a sample (the candidates for a snap).
//
// The circle is found by walking the bisecting plane on M from where the gate's own path
// crosses it, once to each side. With dummy-vertex holes a walk that leaves M through its
// boundary short of the circle (or a little beyond it) yields a point on the boundary instead,
// so that no strip too thin for a triangle is left along a hole.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "edgebreaker/active_boundary.h"
#include "retile/retile_types.h"
#include "retile/search_scratch.h"
#include "retile/surface.h"

namespace sww::retiling {

// Tips go onto M's boundary where it is within this many heights of the gate (dummy-vertex
// holes).
constexpr double kBoundaryReach = 1.3;

// A point where the sampling circle meets M.
struct Candidate {
  glm::dvec3 point{0.0};
  EH edge;  // the edge it lies on, or invalid when it is inside `face`
  FH face;
  bool on_boundary = false;  // where the walk left M through its boundary, short of the circle
};

class Sampler {
 public:
  // `boundary_tips`: dummy-vertex holes (tips may stand on M's boundary). `border` tells which
  // vertices of M' are on the active border.
  Sampler(const Surface& surface, SearchScratch& scratch, const Scale& scale,
          const ActiveBoundary& border, bool boundary_tips)
      : surface_(surface),
        scratch_(scratch),
        scale_(scale),
        border_(border),
        boundary_tips_(boundary_tips) {}

  // Where M meets the circle of radius scale.height around `mid` in the plane through `mid`
  // with normal `axis`, starting from where `gate_path` crosses that plane; at most one
  // candidate per side.
  std::vector<Candidate> circle_candidates(const glm::dvec3& mid, const glm::dvec3& axis,
                                           const std::vector<VH>& gate_path) const;
  // Whether c lies in a triangloid already marked (which one: `which`).
  bool in_triangloid(const Candidate& c, int32_t* which) const;
  // Border vertices of M' other than a and b whose samples lie within `radius` of c along M's
  // edges, nearest first (the paper's spiral search by adjacency, as Dijkstra). With
  // `max_found`, the search stops at the first `max_found` of them: the same ones, in the same
  // order, as the first `max_found` of the whole list (Dijkstra settles in order of distance).
  // `reachable`, when given, holds the sample point of every border vertex the search could find
  // (those within `radius` in a straight line, or more): the search then returns at once when
  // it is empty, stops once it has found them all, and does not go on from a vertex v when
  // distance(v) + |v - nearest reachable point| exceeds the radius. None of that changes the
  // result: no vertex on the way to a border vertex within the radius is left out.
  std::vector<std::pair<double, uint32_t>> border_vertices_near(
      const Candidate& c, double radius, uint32_t a, uint32_t b, size_t max_found = SIZE_MAX,
      const std::vector<glm::dvec3>* reachable = nullptr);
  // The nearest point of M's boundary within `radius` of c (along M), as a candidate.
  bool nearest_boundary_point(const Candidate& c, double radius, Candidate* out);
  // Walks M's boundary from v (forward: M on the left) over free boundary edges for at most
  // `distance`: the first point where it crosses the plane (origin, normal) at least half a
  // height from origin, or else the point at `distance`.
  bool along_boundary(VH v, bool forward, double distance, const glm::dvec3& origin,
                      const glm::dvec3& normal, Candidate* out) const;

 private:
  const Surface& surface_;
  SearchScratch& scratch_;
  const Scale& scale_;
  const ActiveBoundary& border_;
  bool boundary_tips_;
};

}  // namespace sww::retiling
