// The fallback path search of paths.h: a shortest path through the unmarked part of M over a
// graph of M's vertices and Steiner points on its edges, with a bound on the work.
//
// Moves stay inside one face, so a path can leave a vertex through a wedge of a single face
// and follows geodesics far better than mesh edges; each edge carries points about `spacing`
// apart (at least its midpoint), so the graph stays fine where M's faces are much larger than
// the new triangles (CAD models, or retiling finer than the input).
//
// The search is A* with the straight distance to the target, and it only looks inside the
// ellipse of the paths no longer than `limit` (a node x with |a x| + |x b| > limit cannot be on
// one), so it works on the part of M near the two ends and never on what lies beyond. On top
// of that it carries an explicit budget of moves (graph edges relaxed): an input whose faces
// were split into fans of long slivers can crowd the ellipse with nodes, and the budget turns
// that into a reported failure instead of a search that runs for minutes.
#pragma once

#include <cstddef>
#include <vector>

#include "retile/paths.h"

namespace sww::retiling {

enum class SteinerOutcome { kFound, kNoPath, kOverBudget };

struct SteinerQuery {
  VH from, to;
  double spacing = 0;     // Steiner points about this far apart on each edge
  double limit = 0;       // the longest path worth finding
  size_t max_moves = 0;   // the budget: graph edges relaxed
  size_t moves_used = 0;  // out: how many it took
};

// The path's nodes between (not including) query.from and query.to, in order, into `out`.
// `tracer` says which vertices a path may pass through (PathTracer::vertex_free).
SteinerOutcome steiner_path(const Surface& surface, SearchScratch& scratch,
                            const PathTracer& tracer, SteinerQuery* query,
                            std::vector<PathNode>* out);

}  // namespace sww::retiling
