// Opposite corners and vertex stars (see topology.h).
#include "sharpen/topology.h"

#include <utility>

#include "geometry/vertex_stars.h"

namespace sww::sharpening {
namespace {

// A corner and where its edge ends.
struct OutCorner {
  uint32_t corner, to;
};

// The faces around each vertex, in face order, one entry per time the face holds the vertex;
// entry i of `out` is the corner of that same entry, whose edge starts at the vertex.
void build_stars(size_t num_vertices, const std::vector<Triangle>& triangles, Topology& topo,
                 std::vector<OutCorner>& out) {
  VertexStars stars = vertex_stars(num_vertices, triangles, true);
  out.resize(3 * triangles.size());
  for (uint32_t c = 0; c < out.size(); ++c) {
    out[stars.slot[c]] = {c, triangles[c / 3][(c % 3 + 1) % 3]};
  }
  topo.star_start = std::move(stars.start);
  topo.star_faces = std::move(stars.faces);
}

// How many times vertex v appears in t (1 unless t is degenerate).
uint32_t occurrences(const Triangle& t, uint32_t v) {
  return static_cast<uint32_t>(t[0] == v) + static_cast<uint32_t>(t[1] == v) +
         static_cast<uint32_t>(t[2] == v);
}

// Corner c's opposite: the one corner running the other way, none other the same way; kNone
// on a boundary or a non-manifold edge. Each corner is weighed by how often its face holds
// c's first vertex, so a degenerate face that holds it twice counts twice.
uint32_t find_opposite(const std::vector<Triangle>& triangles, const std::vector<uint32_t>& start,
                       const std::vector<OutCorner>& corners, uint32_t c) {
  const uint32_t a = triangles[c / 3][c % 3], b = triangles[c / 3][(c % 3 + 1) % 3];
  uint32_t opposite = kNone, count = 0;
  for (uint32_t i = start[b]; i < start[b + 1]; ++i) {
    if (corners[i].to != a) continue;
    opposite = corners[i].corner;
    count += occurrences(triangles[opposite / 3], a);
  }
  for (uint32_t i = start[a]; i < start[a + 1] && count < 2; ++i) {
    if (corners[i].to == b && corners[i].corner != c) {
      count += 2 * occurrences(triangles[corners[i].corner / 3], a);
    }
  }
  return count == 1 ? opposite : kNone;
}

}  // namespace

Topology build_topology(size_t num_vertices, const std::vector<Triangle>& triangles) {
  const size_t n = triangles.size();
  Topology topo;
  topo.opposite.assign(3 * n, kNone);
  topo.fixed.assign(n, 0);
  std::vector<OutCorner> corners;
  build_stars(num_vertices, triangles, topo, corners);
  const std::vector<uint32_t>& start = topo.star_start;
  // When c finds its opposite o and c's face holds o's first vertex once, o's search would
  // find c: it is set here and skipped.
  std::vector<uint8_t> known(3 * n, 0);
  for (size_t f = 0; f < n; ++f) {
    const Triangle& t = triangles[f];
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) topo.fixed[f] = 1;
    for (uint32_t k = 0; k < 3; ++k) {
      const auto c = static_cast<uint32_t>(3 * f + k);
      if (known[c] == 0) {
        const uint32_t o = find_opposite(triangles, start, corners, c);
        topo.opposite[c] = o;
        if (o != kNone && occurrences(t, t[(k + 1) % 3]) == 1) {
          topo.opposite[o] = c;
          known[o] = 1;
        }
      }
      if (topo.opposite[c] == kNone) topo.fixed[f] = 1;
    }
  }
  return topo;
}

}  // namespace sww::sharpening
