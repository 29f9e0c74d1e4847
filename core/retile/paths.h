// Bounding paths on M (section 3.2 of the paper): the approximate geodesic between the samples
// of two vertices of M', through the part of M no triangloid has claimed yet.
//
// A path is first traced as a polyline of edge crossings, then shortened, then committed to M
// by splitting the crossed edges, so that every path becomes a chain of mesh edges:
//   1. the plane through A and B parallel to n_A + n_B, walked on M from A towards B;
//   2. where that walk is blocked, a shortest path over a graph of M's vertices and Steiner
//      points on its edges (about L/4 apart), moving inside one face at a time, with a budget
//      of work (steiner_search.h);
//   3. with dummy-vertex holes, two samples on the same boundary loop of M take the arc of the
//      loop between them.
// Crossings slide along their edges to shorten the path (the paper's local snaps); a crossing
// reaches an end of its edge only where that vertex is free, so a path never runs along the
// border of a triangloid.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "retile/retile_types.h"
#include "retile/search_scratch.h"
#include "retile/surface.h"

namespace sww::retiling {

// A node of a path before it is committed: a vertex of M, or a point on an edge.
struct PathNode {
  VH vertex;
  EH edge;
  double t = 0;  // from the edge's halfedge 0 start
};

// Marks (delta > 0) or unmarks the edges of a committed path as path edges of M.
void flag_path(Surface& surface, const std::vector<VH>& path, int delta);

// The committed path of each edge of M', as vertices of M.
class EdgePaths {
 public:
  bool has(uint32_t a, uint32_t b) const { return paths_.count(edge_key(a, b)) != 0; }
  // The path of edge {from, to}, running from `from` to `to` (the edge must have one).
  std::vector<VH> between(uint32_t from, uint32_t to) const;
  // Records `path`, which runs from a to b, as the path of edge {a, b}.
  void store(uint32_t a, uint32_t b, const std::vector<VH>& path);
  // An edge to a hole's dummy vertex: it stands for no part of M, and keeps a path it has.
  void store_virtual(uint32_t a, uint32_t b) { paths_.emplace(edge_key(a, b), std::vector<VH>{}); }
  // Every edge with a path on M, as polylines, in the order of their keys.
  std::vector<std::vector<glm::dvec3>> polylines(const Surface& surface) const;

 private:
  std::unordered_map<uint64_t, std::vector<VH>> paths_;  // from the lower vertex id to the higher
};

class PathTracer {
 public:
  // `boundary_arcs`: with dummy-vertex holes, arcs of M's boundary are paths too.
  PathTracer(Surface& surface, SearchScratch& scratch, const Scale& scale, int iterations,
             bool boundary_arcs);

  // The path from a to b, committed to M (not yet flagged: see flag_path). False, with `why`
  // filled, when none of the three ways finds one.
  bool trace(VH a, VH b, std::vector<VH>* out, Rejection* why);

  // The pieces of trace(), public for the tests.
  bool plane_path(VH a, VH b, std::vector<PathNode>* crossings) const;
  void shorten(VH a, VH b, std::vector<PathNode>* nodes) const;
  bool graph_path(VH a, VH b, std::vector<PathNode>* nodes);
  bool commit_path(VH a, VH b, const std::vector<PathNode>& nodes, std::vector<VH>* out);
  bool boundary_arc(VH a, VH b, std::vector<VH>* out) const;
  // A vertex a path may pass through: no sample, on no triangloid or path, not on M's boundary.
  bool vertex_free(VH v) const;

  size_t plane_paths() const { return plane_paths_; }  // boundary arcs included
  size_t fallback_paths() const { return fallback_paths_; }

 private:
  Surface& surface_;
  SearchScratch& scratch_;
  const Scale& scale_;
  int iterations_;
  bool boundary_arcs_;
  double input_faces_per_area_ = 0;  // of M as given, for the fallback's budget
  bool over_budget_ = false;         // the last fallback search ran out of its budget
  size_t plane_paths_ = 0, fallback_paths_ = 0;
};

}  // namespace sww::retiling
