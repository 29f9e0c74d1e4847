// The face-split pass and its flips (see face_split_pass.h).
#include "sharpen/face_split_pass.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>

#include "sharpen/face_classes.h"
#include "sharpen/guards.h"
#include "sharpen/sides.h"
#include "sharpen/snapping.h"
#include "sharpen/topology.h"

namespace sww::sharpening {
namespace {

// A chamfer face's new vertex and, per corner, the index of the plane its vertex is nearest.
struct Split {
  glm::dvec3 point{0.0};
  std::array<uint8_t, 3> side{};
};

// Tries the corner of the three heaviest sides, then the line of the two heaviest.
bool place_split(const std::vector<glm::dvec3>& p, const Triangle& t, const glm::dvec3& normal,
                 const glm::dvec3& centroid, const std::vector<Side>& sides, double min_shape,
                 Split& split) {
  size_t used = 0;
  if (sides.size() >= 3 && meet_three(sides[0], sides[1], sides[2], split.point) &&
      valid_split(p, t, normal, centroid, split.point, min_shape)) {
    used = 3;
  } else if (meet_two(sides[0], sides[1], centroid, split.point) &&
             valid_split(p, t, normal, centroid, split.point, min_shape)) {
    used = 2;
  }
  if (used == 0) return false;
  for (uint32_t k = 0; k < 3; ++k) {
    double best = HUGE_VAL;
    for (size_t s = 0; s < used; ++s) {
      const double d = std::abs(glm::dot(sides[s].unit, p[t[k]]) - sides[s].offset);
      if (d < best) {
        best = d;
        split.side[k] = static_cast<uint8_t>(s);
      }
    }
  }
  return true;
}

// The new vertex of every chamfer face that has one; split_of[f] indexes `splits` or is kNone.
struct SplitPlan {
  std::vector<uint32_t> split_of;
  std::vector<Split> splits;
};

SplitPlan plan_splits(const std::vector<glm::dvec3>& p, const std::vector<Triangle>& triangles,
                      const Topology& topo, const FaceGeometry& g, const std::vector<uint8_t>& kind,
                      double cos_t, double min_shape, SharpenStats& stats) {
  SplitPlan plan;
  plan.split_of.assign(triangles.size(), kNone);
  SideSet sides(g, p.size(), cos_t);
  for (size_t f = 0; f < triangles.size(); ++f) {
    if (kind[f] != kChamfer) continue;
    ++stats.chamfer_faces;
    sides.clear();
    add_star_sides(topo, kind, triangles[f], sides);
    // A face in the middle of a strip two wide sees one side only: look one face further.
    for (size_t c = 3 * f; c < 3 * f + 3 && sides.size() < 2; ++c) {
      const uint32_t o = topo.opposite[c];
      if (o != kNone && kind[o / 3] == kChamfer)
        add_star_sides(topo, kind, triangles[o / 3], sides);
    }
    if (sides.size() < 2) continue;
    Split split;
    if (!place_split(p, triangles[f], g.unit_normal[f], g.centroid[f], sides.by_weight(), min_shape,
                     split)) {
      continue;
    }
    plan.split_of[f] = static_cast<uint32_t>(plan.splits.size());
    plan.splits.push_back(split);
  }
  return plan;
}

// Splits each planned face into three at its new vertex; returns, per corner of a split face,
// the triangle that now holds its edge (kNone for faces not split).
std::vector<uint32_t> apply_splits(std::vector<glm::dvec3>& p, std::vector<Triangle>& triangles,
                                   const SplitPlan& plan) {
  const size_t n = plan.split_of.size();
  std::vector<uint32_t> part(3 * n, kNone);
  for (size_t f = 0; f < n; ++f) {
    if (plan.split_of[f] == kNone) continue;
    const auto x = static_cast<uint32_t>(p.size());
    p.push_back(plan.splits[plan.split_of[f]].point);
    const Triangle t = triangles[f];
    triangles[f] = {t[0], t[1], x};
    part[3 * f] = static_cast<uint32_t>(f);
    for (uint32_t k = 1; k < 3; ++k) {
      part[3 * f + k] = static_cast<uint32_t>(triangles.size());
      triangles.push_back({t[k], t[(k + 1) % 3], x});
    }
  }
  return part;
}

glm::dvec3 unit_or_zero(const glm::dvec3& v) {
  const double length = std::sqrt(glm::dot(v, v));
  return length > 0 ? v / length : glm::dvec3(0.0);
}

// Flips the edge between two split faces when its ends lie on different sides of both, so that
// the two new vertices join along the feature:
//
//        w                  w
//      / | .              /   .
//     y  |  x    ->      y --- x
//      . | /              .   /
//        u                  u
size_t flip_feature_edges(const std::vector<glm::dvec3>& p, std::vector<Triangle>& triangles,
                          const std::vector<Triangle>& original, const Topology& topo,
                          const SplitPlan& plan, const std::vector<uint32_t>& part,
                          double min_shape) {
  size_t flips = 0;
  for (size_t c = 0; c < topo.opposite.size(); ++c) {
    const uint32_t o = topo.opposite[c];
    if (o == kNone || o < c || part[c] == kNone || part[o] == kNone) continue;
    const Split& a = plan.splits[plan.split_of[c / 3]];
    const Split& b = plan.splits[plan.split_of[o / 3]];
    const uint32_t ka = static_cast<uint32_t>(c % 3), kb = o % 3;
    if (a.side[ka] == a.side[(ka + 1) % 3] || b.side[kb] == b.side[(kb + 1) % 3]) continue;
    const Triangle& ta = original[c / 3];
    const Triangle& tb = original[o / 3];
    if (tb[(kb + 2) % 3] == ta[(ka + 2) % 3]) continue;  // the same face twice
    const uint32_t u = ta[ka], w = ta[(ka + 1) % 3];
    const uint32_t x = triangles[part[c]][2], y = triangles[part[o]][2];
    const glm::dvec3 before = unit_or_zero(unit_or_zero(glm::cross(p[w] - p[u], p[x] - p[u])) +
                                           unit_or_zero(glm::cross(p[u] - p[w], p[y] - p[w])));
    if (!keeps_facing(p[u], p[y], p[x], before, min_shape) ||
        !keeps_facing(p[y], p[w], p[x], before, min_shape)) {
      continue;
    }
    triangles[part[c]] = {u, y, x};
    triangles[part[o]] = {y, w, x};
    ++flips;
  }
  return flips;
}

}  // namespace

void face_split_pass(std::vector<glm::dvec3>& positions, std::vector<Triangle>& triangles,
                     double cos_t, double min_shape, SharpenStats& out) {
  Topology topo = build_topology(positions.size(), triangles);
  FaceGeometry geometry = face_geometry(positions, triangles, topo);
  FaceClasses classes = classify_faces(topo, geometry, cos_t);
  const std::vector<uint32_t> moved =
      snap_strip_vertices(positions, triangles, topo, geometry, classes.kind, cos_t, min_shape);
  out.snapped_vertices += moved.size();
  // Classify again on the snapped strips: faces now in a side's plane are no longer chamfers.
  update_face_geometry(positions, triangles, moved, geometry, topo);
  const FaceGeometry& snapped = geometry;
  reclassify_faces(topo, snapped, cos_t, moved, classes);
  const std::vector<uint8_t>& kind = classes.kind;
  const SplitPlan plan =
      plan_splits(positions, triangles, topo, snapped, kind, cos_t, min_shape, out);
  out.split_faces += plan.splits.size();
  if (plan.splits.empty()) return;
  const std::vector<Triangle> original = triangles;
  const std::vector<uint32_t> part = apply_splits(positions, triangles, plan);
  out.flipped_edges +=
      flip_feature_edges(positions, triangles, original, topo, plan, part, min_shape);
}

}  // namespace sww::sharpening
