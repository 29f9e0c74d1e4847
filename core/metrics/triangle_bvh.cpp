// TriangleBvh: binned-SAH build into a flat depth-first node array, nearest-first closest-point
// queries, and the region-based closest point on a triangle (see triangle_bvh.h for sources).
#include "metrics/triangle_bvh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <string>
#include <utility>

#include "common/assert.h"
#include "mesh/mesh_checks.h"

namespace sww {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr uint32_t kSahBins = 16;
// Below this depth splits follow the SAH; deeper ones split at the median, which bounds the
// depth by kSahMaxDepth + 32 for any input (and so the traversal stack).
constexpr uint32_t kSahMaxDepth = 64;
constexpr uint32_t kStackSize = 128;
// A triangle whose |ab x ac|^2 is below this fraction of |ab|^2 |ac|^2 (sin^2 of its angle at
// a) is treated as its three edges: beyond that point the plane through it is less accurate
// (error ~ eps / sin) than the edges are close to it (error ~ sin).
constexpr double kDegenerateSin2 = 1e-16;
// Ray tests: a hit within this much of a triangle's edges (in barycentric coordinates) counts,
// so that a ray through a shared edge hits both triangles rather than neither; a ray whose
// direction makes a sine below kParallelSin with a triangle's plane misses it.
constexpr double kBarycentricTolerance = 1e-10;
constexpr double kParallelSin = 1e-12;
// A box's far slab distances are stretched by this factor (more than the rounding of one
// subtraction and one multiplication, as in Ize's 1 + 2 gamma(3)), so that no box misses a
// ray its triangles catch.
constexpr double kSlabPad = 1.0 + 1e-12;

glm::dvec3 closest_point_on_segment(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double len_sq = glm::dot(ab, ab);
  if (!(len_sq > 0.0)) return a;
  const double t = std::clamp(glm::dot(p - a, ab) / len_sq, 0.0, 1.0);
  return a + t * ab;
}

double distance_sq(const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 d = a - b;
  return glm::dot(d, d);
}

glm::dvec3 closest_point_on_edges(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                                  const glm::dvec3& c) {
  const std::array<glm::dvec3, 3> candidates = {closest_point_on_segment(p, a, b),
                                                closest_point_on_segment(p, b, c),
                                                closest_point_on_segment(p, c, a)};
  glm::dvec3 best = candidates[0];
  double best_sq = distance_sq(p, best);
  for (size_t i = 1; i < candidates.size(); ++i) {
    const double d = distance_sq(p, candidates[i]);
    if (d < best_sq) {
      best_sq = d;
      best = candidates[i];
    }
  }
  return best;
}

struct Box {
  glm::dvec3 lo{std::numeric_limits<double>::infinity()};
  glm::dvec3 hi{-std::numeric_limits<double>::infinity()};

  void grow(const glm::dvec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  void grow(const Box& b) {
    lo = glm::min(lo, b.lo);
    hi = glm::max(hi, b.hi);
  }
  double half_area() const {
    const glm::dvec3 e = hi - lo;
    if (e.x < 0.0) return 0.0;
    return e.x * e.y + e.y * e.z + e.z * e.x;
  }
};

// Squared distance from p to the box [lo, hi] (0 inside).
double box_distance_sq(const glm::dvec3& p, const glm::dvec3& lo, const glm::dvec3& hi) {
  const glm::dvec3 d = glm::max(glm::max(lo - p, p - hi), glm::dvec3(0.0));
  return glm::dot(d, d);
}

// Where the ray enters box [lo, hi] within [ray.t_min, t_far], or +infinity when it misses it.
// `inverse` is 1 / direction; a zero component is tested apart (its slab distances could be
// NaN).
double box_entry(const Ray& ray, const glm::dvec3& inverse, const glm::dvec3& lo,
                 const glm::dvec3& hi, double t_far) {
  double t0 = ray.t_min;
  double t1 = t_far;
  for (int k = 0; k < 3; ++k) {
    if (ray.direction[k] == 0.0) {
      if (ray.origin[k] < lo[k] || ray.origin[k] > hi[k]) return kInfinity;
      continue;
    }
    const double a = (lo[k] - ray.origin[k]) * inverse[k];
    const double b = (hi[k] - ray.origin[k]) * inverse[k];
    t0 = std::max(t0, std::min(a, b));
    t1 = std::min(t1, std::max(a, b) * kSlabPad);
  }
  return t0 <= t1 ? t0 : kInfinity;
}

// The recursive build state: triangle boxes and centroids, and the order being partitioned.
struct Builder {
  std::vector<Box> boxes;
  std::vector<glm::dvec3> centroids;
  std::vector<uint32_t> order;
};

int largest_axis(const glm::dvec3& extent) {
  if (extent.x >= extent.y && extent.x >= extent.z) return 0;
  return extent.y >= extent.z ? 1 : 2;
}

// Splits order[begin, end) in two non-empty halves; returns the middle.
uint32_t split_range(Builder& b, uint32_t begin, uint32_t end, uint32_t depth) {
  Box centroid_box;
  for (uint32_t i = begin; i < end; ++i) centroid_box.grow(b.centroids[b.order[i]]);
  const int axis = largest_axis(centroid_box.hi - centroid_box.lo);
  const double lo = centroid_box.lo[axis];
  const double extent = centroid_box.hi[axis] - lo;
  const auto first = b.order.begin() + begin;
  const auto last = b.order.begin() + end;
  if (!(extent > 0.0) || depth >= kSahMaxDepth) {
    const uint32_t mid = begin + (end - begin) / 2;
    std::nth_element(first, b.order.begin() + mid, last, [&](uint32_t x, uint32_t y) {
      return b.centroids[x][axis] < b.centroids[y][axis] ||
             (b.centroids[x][axis] == b.centroids[y][axis] && x < y);
    });
    return mid;
  }
  const double scale = static_cast<double>(kSahBins) / extent;
  auto bin_of = [&](uint32_t t) {
    const double x = (b.centroids[t][axis] - lo) * scale;
    return std::min(static_cast<uint32_t>(x), kSahBins - 1);
  };
  std::array<Box, kSahBins> bin_box;
  std::array<uint32_t, kSahBins> bin_count{};
  for (uint32_t i = begin; i < end; ++i) {
    const uint32_t k = bin_of(b.order[i]);
    bin_box[k].grow(b.boxes[b.order[i]]);
    ++bin_count[k];
  }
  // Sweep from the right to get the cost of every right part, then from the left.
  std::array<double, kSahBins> right_cost{};
  Box acc;
  uint32_t count = 0;
  for (uint32_t k = kSahBins - 1; k > 0; --k) {
    acc.grow(bin_box[k]);
    count += bin_count[k];
    right_cost[k] = acc.half_area() * count;
  }
  acc = Box();
  count = 0;
  uint32_t best_split = 1;
  double best_cost = std::numeric_limits<double>::infinity();
  for (uint32_t k = 1; k < kSahBins; ++k) {
    acc.grow(bin_box[k - 1]);
    count += bin_count[k - 1];
    const double cost = acc.half_area() * count + right_cost[k];
    if (cost < best_cost) {
      best_cost = cost;
      best_split = k;
    }
  }
  // The lowest and highest centroids fall in bins 0 and kSahBins - 1, so both sides are
  // non-empty.
  const auto mid =
      std::stable_partition(first, last, [&](uint32_t t) { return bin_of(t) < best_split; });
  return static_cast<uint32_t>(mid - b.order.begin());
}

}  // namespace

glm::dvec3 closest_point_on_triangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                                     const glm::dvec3& c) {
  const glm::dvec3 ab = b - a;
  const glm::dvec3 ac = c - a;
  const glm::dvec3 n = glm::cross(ab, ac);
  const double nn = glm::dot(n, n);
  if (!(nn > kDegenerateSin2 * glm::dot(ab, ab) * glm::dot(ac, ac))) {
    return closest_point_on_edges(p, a, b, c);
  }
  // Voronoi regions of a, b, ab, c, ac, bc, then the face. With the triangle non-degenerate,
  // every edge length below is positive.
  const glm::dvec3 ap = p - a;
  const double d1 = glm::dot(ab, ap);
  const double d2 = glm::dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const glm::dvec3 bp = p - b;
  const double d3 = glm::dot(ab, bp);
  const double d4 = glm::dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;
  const glm::dvec3 cp = p - c;
  const double d5 = glm::dot(ab, cp);
  const double d6 = glm::dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  const double e43 = d4 - d3;
  const double e56 = d5 - d6;
  if (va <= 0.0 && e43 >= 0.0 && e56 >= 0.0) return b + (e43 / (e43 + e56)) * (c - b);
  // Face region: the projection onto the plane is more accurate for slivers than barycentric
  // coordinates built from the differences above.
  return p - (glm::dot(ap, n) / nn) * n;
}

Result<TriangleBvh> TriangleBvh::build(const IndexedMesh& mesh) {
  const size_t num_faces = mesh.triangles.size();
  if (num_faces == 0) return Status(StatusCode::kInvalidMesh, "mesh has no triangles");
  if (num_faces > kInvalidIndex / 4) {
    return Status(StatusCode::kInvalidMesh,
                  "mesh has " + std::to_string(num_faces) + " triangles, too many for the BVH");
  }
  // Validate indices and positions, collecting each triangle's box and centroid.
  Builder b;
  b.boxes.resize(num_faces);
  b.centroids.resize(num_faces);
  b.order.resize(num_faces);
  for (uint32_t f = 0; f < num_faces; ++f) {
    for (uint32_t v : mesh.triangles[f]) {
      if (v >= mesh.positions.size()) return vertex_index_error(f, v, mesh.positions.size());
      const glm::dvec3& q = mesh.positions[v];
      if (!is_finite(q)) return non_finite_vertex_error(v);
      b.boxes[f].grow(q);
    }
    b.centroids[f] = (b.boxes[f].lo + b.boxes[f].hi) * 0.5;
    b.order[f] = f;
  }

  // Build depth-first with an explicit stack of pending right children.
  TriangleBvh bvh;
  bvh.nodes_.reserve(2 * num_faces / kMaxLeafTriangles + 1);
  struct Pending {
    uint32_t begin, end, depth, parent;  // parent = kInvalidIndex for the root
  };
  std::vector<Pending> pending = {{0, static_cast<uint32_t>(num_faces), 0, kInvalidIndex}};
  while (!pending.empty()) {
    const Pending task = pending.back();
    pending.pop_back();
    const auto index = static_cast<uint32_t>(bvh.nodes_.size());
    if (task.parent != kInvalidIndex) bvh.nodes_[task.parent].first = index;
    Box box;
    for (uint32_t i = task.begin; i < task.end; ++i) box.grow(b.boxes[b.order[i]]);
    bvh.nodes_.push_back({box.lo, box.hi, task.begin, task.end - task.begin});
    // The left child is popped next, so it directly follows its parent; the right child
    // links itself into the parent's `first` when its turn comes.
    if (task.end - task.begin > kMaxLeafTriangles) {
      const uint32_t mid = split_range(b, task.begin, task.end, task.depth);
      bvh.nodes_[index].count = 0;
      pending.push_back({mid, task.end, task.depth + 1, index});
      pending.push_back({task.begin, mid, task.depth + 1, kInvalidIndex});
    }
  }
  SWW_ASSERT(bvh.nodes_.size() < 2 * num_faces);

  // Store corners in leaf order so a leaf's triangles are contiguous in memory.
  bvh.corners_.resize(3 * num_faces);
  bvh.face_of_slot_ = b.order;
  bvh.slot_of_face_.resize(num_faces);
  for (uint32_t s = 0; s < num_faces; ++s) {
    const Triangle& t = mesh.triangles[b.order[s]];
    for (uint32_t k = 0; k < 3; ++k) bvh.corners_[3 * s + k] = mesh.positions[t[k]];
    bvh.slot_of_face_[b.order[s]] = s;
  }
  return bvh;
}

double TriangleBvh::slot_distance_sq(const glm::dvec3& p, uint32_t slot, glm::dvec3* point) const {
  const glm::dvec3* t = &corners_[3 * static_cast<size_t>(slot)];
  *point = closest_point_on_triangle(p, t[0], t[1], t[2]);
  return distance_sq(p, *point);
}

ClosestPoint TriangleBvh::closest_point(const glm::dvec3& p) const {
  return search(p, std::numeric_limits<double>::infinity(), kInvalidIndex);
}

ClosestPoint TriangleBvh::closest_point(const glm::dvec3& p, uint32_t hint_face) const {
  if (hint_face >= slot_of_face_.size()) return closest_point(p);
  const uint32_t slot = slot_of_face_[hint_face];
  glm::dvec3 point;
  return search(p, slot_distance_sq(p, slot, &point), slot);
}

ClosestPoint TriangleBvh::search(const glm::dvec3& p, double best_sq, uint32_t best_slot) const {
  // Nearest-first: descend into the nearer child, push the farther one with its box distance,
  // and drop every node whose box is no nearer than the best triangle so far.
  struct Entry {
    uint32_t node;
    double distance_sq;
  };
  std::array<Entry, kStackSize> stack;
  uint32_t top = 0;
  uint32_t node = 0;
  double node_sq = box_distance_sq(p, nodes_[0].lo, nodes_[0].hi);
  for (;;) {
    if (node_sq < best_sq) {
      const Node& n = nodes_[node];
      if (n.count > 0) {
        for (uint32_t s = n.first; s < n.first + n.count; ++s) {
          glm::dvec3 q;
          const double d = slot_distance_sq(p, s, &q);
          if (d < best_sq || best_slot == kInvalidIndex) {
            best_sq = d;
            best_slot = s;
          }
        }
      } else {
        uint32_t near_node = node + 1;
        uint32_t far_node = n.first;
        double near_sq = box_distance_sq(p, nodes_[near_node].lo, nodes_[near_node].hi);
        double far_sq = box_distance_sq(p, nodes_[far_node].lo, nodes_[far_node].hi);
        if (far_sq < near_sq) {
          std::swap(near_node, far_node);
          std::swap(near_sq, far_sq);
        }
        if (far_sq < best_sq) {
          SWW_ASSERT(top < kStackSize);
          stack[top++] = {far_node, far_sq};
        }
        node = near_node;
        node_sq = near_sq;
        continue;
      }
    }
    // Pop the next node that may still hold something nearer.
    while (top > 0 && !(stack[top - 1].distance_sq < best_sq)) --top;
    if (top == 0) break;
    --top;
    node = stack[top].node;
    node_sq = stack[top].distance_sq;
  }
  ClosestPoint result;
  if (best_slot == kInvalidIndex) {  // only for a query with a NaN coordinate
    result.distance = std::numeric_limits<double>::quiet_NaN();
    result.point = glm::dvec3(result.distance);
    result.face = kInvalidIndex;
    return result;
  }
  result.face = face_of_slot_[best_slot];
  slot_distance_sq(p, best_slot, &result.point);
  result.distance = std::sqrt(best_sq);
  return result;
}

}  // namespace sww

namespace sww {

std::array<glm::dvec3, 3> TriangleBvh::triangle(uint32_t face) const {
  SWW_ASSERT(face < slot_of_face_.size());
  const glm::dvec3* t = &corners_[3 * static_cast<size_t>(slot_of_face_[face])];
  return {t[0], t[1], t[2]};
}

double TriangleBvh::slot_ray_t(const Ray& ray, RayFacing facing, uint32_t slot) const {
  // Moller-Trumbore, whose determinant is -n . direction; the degenerate and parallel checks
  // only for a ray that passes the others (they cost a product each).
  const glm::dvec3* c = &corners_[3 * static_cast<size_t>(slot)];
  const glm::dvec3 e1 = c[1] - c[0];
  const glm::dvec3 e2 = c[2] - c[0];
  const glm::dvec3 n = glm::cross(e1, e2);
  const double along = glm::dot(n, ray.direction);
  if (facing == RayFacing::kAway ? !(along > 0.0) : !(along != 0.0)) return kInfinity;
  const double inverse = -1.0 / along;
  const glm::dvec3 s = ray.origin - c[0];
  const glm::dvec3 p = glm::cross(ray.direction, e2);
  const double u = glm::dot(s, p) * inverse;
  if (!(u >= -kBarycentricTolerance && u <= 1.0 + kBarycentricTolerance)) return kInfinity;
  const glm::dvec3 q = glm::cross(s, e1);
  const double v = glm::dot(ray.direction, q) * inverse;
  if (!(v >= -kBarycentricTolerance && u + v <= 1.0 + kBarycentricTolerance)) return kInfinity;
  const double t = glm::dot(e2, q) * inverse;
  if (!(t > ray.t_min && t <= ray.t_max)) return kInfinity;
  const double nn = glm::dot(n, n);
  if (!(nn > kDegenerateSin2 * glm::dot(e1, e1) * glm::dot(e2, e2))) return kInfinity;
  if (!(along * along > kParallelSin * kParallelSin * nn)) return kInfinity;
  return t;
}

RayHit TriangleBvh::intersect(const Ray& ray, RayFacing facing) const {
  RayHit best;
  if (!is_finite(ray.origin) || !is_finite(ray.direction)) return best;
  const glm::dvec3 inverse = 1.0 / ray.direction;  // infinite where a component is 0: unused
  uint32_t best_slot = kInvalidIndex;
  // Nearer child first; a node is dropped when the ray enters its box past the best hit (a box
  // entered exactly there may still hold a tie with a lower face index).
  struct Entry {
    uint32_t node;
    double t;
  };
  std::array<Entry, kStackSize> stack;
  uint32_t top = 0;
  double root_t = box_entry(ray, inverse, nodes_[0].lo, nodes_[0].hi, ray.t_max);
  if (root_t < kInfinity) stack[top++] = {0, root_t};
  while (top > 0) {
    const Entry e = stack[--top];
    if (e.t > best.t) continue;
    const Node& n = nodes_[e.node];
    if (n.count > 0) {
      for (uint32_t s = n.first; s < n.first + n.count; ++s) {
        const uint32_t face = face_of_slot_[s];
        if (face == ray.skip_face) continue;
        const double t = slot_ray_t(ray, facing, s);
        if (t < best.t || (t == best.t && t < kInfinity && face < best.face)) {
          best.t = t;
          best.face = face;
          best_slot = s;
        }
      }
      continue;
    }
    const double t_far = std::min(ray.t_max, best.t);
    Entry near_child{e.node + 1,
                     box_entry(ray, inverse, nodes_[e.node + 1].lo, nodes_[e.node + 1].hi, t_far)};
    Entry far_child{n.first,
                    box_entry(ray, inverse, nodes_[n.first].lo, nodes_[n.first].hi, t_far)};
    if (far_child.t < near_child.t) std::swap(near_child, far_child);
    // Pushed far first, so the near one is popped next.
    SWW_ASSERT(top + 2 <= kStackSize);
    if (far_child.t < kInfinity) stack[top++] = far_child;
    if (near_child.t < kInfinity) stack[top++] = near_child;
  }
  if (best_slot != kInvalidIndex) best.point = ray.origin + best.t * ray.direction;
  return best;
}

}  // namespace sww
