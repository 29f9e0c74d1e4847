// Corner table construction by sorting directed edges (no hashing, linear memory): a counting
// sort by the lower vertex, then each vertex's few edges by (higher vertex, corner).
#include "mesh/corner_table.h"

#include <algorithm>
#include <string>

#include "mesh/mesh_checks.h"

namespace sww {
namespace {

struct DirectedEdge {
  uint32_t lo, hi;  // vertex ids, lo < hi
  uint32_t corner;  // the corner opposite the edge
  bool forward;     // true when the face runs lo -> hi
};

std::string edge_name(uint32_t a, uint32_t b) {
  return "edge (" + std::to_string(a) + ", " + std::to_string(b) + ")";
}

// The V array and a first corner of each vertex; kInvalidMesh for an index out of range.
Status fill_corners(const std::vector<Triangle>& triangles, uint32_t num_vertices,
                    std::vector<uint32_t>& v_array, std::vector<uint32_t>& vertex_corner) {
  for (uint32_t f = 0; f < triangles.size(); ++f) {
    for (uint32_t k = 0; k < 3; ++k) {
      const uint32_t v = triangles[f][k];
      if (v >= num_vertices) return vertex_index_error(f, v, num_vertices);
      v_array[3 * f + k] = v;
      if (vertex_corner[v] == kInvalidIndex) vertex_corner[v] = 3 * f + k;
    }
  }
  return Status::ok();
}

// The edge opposite each corner, grouped by lower vertex: bucket v is
// edges[start[v] .. start[v + 1]).
struct EdgeBuckets {
  std::vector<DirectedEdge> edges;
  std::vector<uint32_t> start;
};

// Buckets the edges by their lower vertex (counting sort, stable in corner order); kInvalidMesh
// for a face that repeats a vertex.
Result<EdgeBuckets> bucket_edges(const std::vector<uint32_t>& v_array, uint32_t num_vertices) {
  const auto num_corners = static_cast<uint32_t>(v_array.size());
  EdgeBuckets buckets;
  std::vector<uint32_t>& bucket_start = buckets.start;
  bucket_start.assign(size_t{num_vertices} + 1, 0);
  for (uint32_t c = 0; c < num_corners; ++c) {
    const uint32_t a = v_array[CornerTable::next(c)];
    const uint32_t b = v_array[CornerTable::prev(c)];
    if (a == b) {
      return Status(StatusCode::kInvalidMesh,
                    "face " + std::to_string(c / 3) + " repeats vertex " + std::to_string(a));
    }
    ++bucket_start[std::min(a, b) + 1];
  }
  for (uint32_t v = 0; v < num_vertices; ++v) bucket_start[v + 1] += bucket_start[v];
  buckets.edges.resize(num_corners);
  std::vector<uint32_t> fill(bucket_start.begin(), bucket_start.end() - 1);
  for (uint32_t c = 0; c < num_corners; ++c) {
    const uint32_t a = v_array[CornerTable::next(c)];
    const uint32_t b = v_array[CornerTable::prev(c)];
    buckets.edges[fill[std::min(a, b)]++] = {std::min(a, b), std::max(a, b), c, a < b};
  }
  return buckets;
}

// Within a bucket, order by the higher vertex; corners are already increasing, so a stable
// insertion sort gives the (lo, hi, corner) order. Large buckets (high valence) use std::sort.
void sort_buckets(EdgeBuckets& buckets) {
  const auto less = [](const DirectedEdge& x, const DirectedEdge& y) {
    if (x.hi != y.hi) return x.hi < y.hi;
    return x.corner < y.corner;
  };
  for (size_t v = 0; v + 1 < buckets.start.size(); ++v) {
    DirectedEdge* first = buckets.edges.data() + buckets.start[v];
    DirectedEdge* last = buckets.edges.data() + buckets.start[v + 1];
    if (last - first > 32) {
      std::sort(first, last, less);
      continue;
    }
    if (last - first < 2) continue;  // also keeps `first + 1` off a null pointer (no edges)
    for (DirectedEdge* i = first + 1; i < last; ++i) {
      const DirectedEdge e = *i;
      DirectedEdge* j = i;
      for (; j > first && less(e, *(j - 1)); --j) *j = *(j - 1);
      *j = e;
    }
  }
}

// Pairs the two corners of each interior edge in `o` (the edges sorted by lo, hi, corner);
// kInvalidMesh for an edge of more than two faces or two faces that use it in one direction.
Status match_edges(const std::vector<DirectedEdge>& edges, std::vector<uint32_t>& o) {
  for (size_t i = 0; i < edges.size();) {
    size_t j = i + 1;
    while (j < edges.size() && edges[j].lo == edges[i].lo && edges[j].hi == edges[i].hi) ++j;
    if (j - i > 2) {
      return Status(StatusCode::kInvalidMesh,
                    "non-manifold " + edge_name(edges[i].lo, edges[i].hi) + " is shared by " +
                        std::to_string(j - i) + " faces");
    }
    if (j - i == 2) {
      if (edges[i].forward == edges[i + 1].forward) {
        return Status(StatusCode::kInvalidMesh,
                      "inconsistent orientation at " + edge_name(edges[i].lo, edges[i].hi) +
                          " (faces " + std::to_string(edges[i].corner / 3) + " and " +
                          std::to_string(edges[i + 1].corner / 3) + ")");
      }
      o[edges[i].corner] = edges[i + 1].corner;
      o[edges[i + 1].corner] = edges[i].corner;
    }
    i = j;
  }
  return Status::ok();
}

}  // namespace

Result<CornerTable> CornerTable::build(const std::vector<Triangle>& triangles,
                                       uint32_t num_vertices) {
  if (triangles.size() > (kInvalidIndex - 1) / 3) {
    return Status(StatusCode::kInvalidMesh, "too many triangles for 32-bit corner ids");
  }
  CornerTable table;
  table.num_vertices_ = num_vertices;
  const auto num_corners = static_cast<uint32_t>(triangles.size() * 3);
  table.v_.resize(num_corners);
  table.o_.assign(num_corners, kInvalidIndex);
  table.vertex_corner_.assign(num_vertices, kInvalidIndex);
  SWW_RETURN_IF_ERROR(fill_corners(triangles, num_vertices, table.v_, table.vertex_corner_));

  // Sort the directed edges by (lower vertex, higher vertex, corner) and glue the pairs.
  Result<EdgeBuckets> buckets = bucket_edges(table.v_, num_vertices);
  if (!buckets.is_ok()) return buckets.status();
  sort_buckets(*buckets);
  SWW_RETURN_IF_ERROR(match_edges(buckets->edges, table.o_));

  // Start each vertex's fan at a boundary corner when it has one, so that swinging right from
  // corner_of_vertex() visits the whole fan.
  for (uint32_t c = 0; c < num_corners; ++c) {
    if (table.o_[prev(c)] == kInvalidIndex) table.vertex_corner_[table.v_[c]] = c;
  }
  return table;
}

std::vector<uint32_t> CornerTable::non_manifold_vertices() const {
  std::vector<uint32_t> corners_per_vertex(num_vertices_, 0);
  for (uint32_t v : v_) ++corners_per_vertex[v];
  std::vector<uint32_t> result;
  for (uint32_t v = 0; v < num_vertices_; ++v) {
    const uint32_t start = vertex_corner_[v];
    if (start == kInvalidIndex) continue;
    // corner_of_vertex() starts open fans at their left end, so one swing right covers the fan.
    uint32_t reached = 0;
    uint32_t c = start;
    do {
      ++reached;
      c = swing_right(c);
    } while (c != kInvalidIndex && c != start && reached <= corners_per_vertex[v]);
    if (reached != corners_per_vertex[v]) result.push_back(v);
  }
  return result;
}

}  // namespace sww
