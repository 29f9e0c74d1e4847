// Snapping strip vertices onto planes and corners (see snapping.h).
#include "sharpen/snapping.h"

#include <algorithm>
#include <glm/geometric.hpp>

#include "sharpen/guards.h"

namespace sww::sharpening {
namespace {

// The plane nearest to x among the (up to three) heaviest of `heaviest` (sides by decreasing
// weight, SideSet::by_weight()) that weigh at least kMinSnapWeight of the heaviest (a lone flat
// face inside a strip is no side); false if there are fewer than two sides.
bool nearest_plane(const std::vector<Side>& heaviest, const glm::dvec3& x, Side& plane) {
  if (heaviest.size() < 2) return false;
  double best = HUGE_VAL;
  const double light = kMinSnapWeight * heaviest[0].weight;
  for (size_t s = 0; s < heaviest.size() && s < 3 && heaviest[s].weight >= light; ++s) {
    const double d = std::abs(glm::dot(heaviest[s].unit, x) - heaviest[s].offset);
    if (d < best) {
      best = d;
      plane = heaviest[s];
    }
  }
  return true;
}

}  // namespace

std::vector<uint32_t> take_corners(
    const std::vector<std::pair<uint32_t, CornerCandidate>>& candidates) {
  std::vector<uint32_t> order(candidates.size());
  for (uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    const double da = candidates[a].second.distance2, db = candidates[b].second.distance2;
    return da < db || (da == db && a < b);
  });
  std::vector<uint32_t> taken;
  for (uint32_t i : order) {
    const CornerCandidate& c = candidates[i].second;
    bool same = false;
    for (uint32_t j : taken) {
      const glm::dvec3 d = candidates[j].second.point - c.point;
      same = same || glm::dot(d, d) <= 4 * c.shortest2;
    }
    if (!same) taken.push_back(i);
  }
  return taken;
}

bool snap_target(const std::vector<glm::dvec3>& p, const std::vector<Triangle>& triangles,
                 const Topology& topo, const std::vector<uint8_t>& kind, uint32_t v, SideSet& sides,
                 glm::dvec3& target, Side* chosen, CornerCandidate* corner) {
  sides.clear();
  double shortest = HUGE_VAL;
  bool chamfer = false;
  for (uint32_t i = topo.star_start[v]; i < topo.star_start[v + 1]; ++i) {
    const uint32_t f = topo.star_faces[i];
    if (kind[f] == kFixed) return false;
    if (kind[f] != kChamfer) continue;
    chamfer = true;
    add_star_sides(topo, kind, triangles[f], sides);
    for (uint32_t w : triangles[f]) {
      const glm::dvec3 e = p[w] - p[v];
      if (w != v) shortest = std::min(shortest, glm::dot(e, e));
    }
  }
  if (!chamfer || sides.size() < 2) return false;
  const std::vector<Side>& heaviest = sides.by_weight();
  Side plane;
  if (!nearest_plane(heaviest, p[v], plane)) return false;
  const double d = glm::dot(plane.unit, p[v]) - plane.offset;
  if (!(d * d <= kMaxSnapEdges * kMaxSnapEdges * shortest)) return false;
  target = p[v] - d * plane.unit;
  if (chosen != nullptr) *chosen = plane;
  if (corner != nullptr && heaviest.size() >= 3) {
    glm::dvec3 x;
    if (heaviest[2].weight >= kMinSnapWeight * heaviest[0].weight &&
        meet_three(heaviest[0], heaviest[1], heaviest[2], x)) {
      const glm::dvec3 e = x - p[v];
      if (glm::dot(e, e) <= kMaxCornerEdges * kMaxCornerEdges * shortest) {
        *corner = {x, glm::dot(e, e), shortest};
      }
    }
  }
  return true;
}

std::vector<uint32_t> snap_strip_vertices(std::vector<glm::dvec3>& p,
                                          const std::vector<Triangle>& triangles,
                                          const Topology& topo, const FaceGeometry& g,
                                          const std::vector<uint8_t>& kind, double cos_t,
                                          double min_shape) {
  const auto num_vertices = static_cast<uint32_t>(p.size());
  std::vector<std::pair<uint32_t, glm::dvec3>> moves;
  SideSet sides(g, num_vertices, cos_t);
  for (uint32_t v = 0; v < num_vertices; ++v) {
    glm::dvec3 target;
    if (snap_target(p, triangles, topo, kind, v, sides, target)) moves.emplace_back(v, target);
  }
  std::vector<uint32_t> moved;
  for (const auto& [v, target] : moves) {
    if (move_keeping_faces(p, triangles, topo, g, v, target, min_shape)) moved.push_back(v);
  }
  return moved;
}

StripLabels label_strip_vertices(std::vector<glm::dvec3>& p, const std::vector<Triangle>& triangles,
                                 const Topology& topo, const FaceGeometry& g,
                                 const std::vector<uint8_t>& kind, double cos_t,
                                 SharpenStats& out) {
  const auto nv = static_cast<uint32_t>(p.size());
  StripLabels labels{std::vector<uint8_t>(nv, 0),
                     std::vector<uint8_t>(nv, 0),
                     std::vector<uint32_t>(nv, kNone),
                     {}};
  // The targets come from the positions before any move; the moves go in vertex order. Only
  // strip vertices have a target (in the order of `labels.planes`) or a corner candidate.
  std::vector<std::pair<uint32_t, glm::dvec3>> targets;
  std::vector<std::pair<uint32_t, CornerCandidate>> candidates;
  SideSet sides(g, nv, cos_t);
  for (uint32_t v = 0; v < nv; ++v) {
    glm::dvec3 target;
    Side plane;
    CornerCandidate corner;
    if (!snap_target(p, triangles, topo, kind, v, sides, target, &plane, &corner)) continue;
    labels.labelled[v] = 1;
    labels.plane_of[v] = static_cast<uint32_t>(labels.planes.size());
    labels.planes.push_back(plane);
    targets.emplace_back(v, target);
    if (corner.distance2 < HUGE_VAL) candidates.emplace_back(v, corner);
  }
  for (uint32_t i : take_corners(candidates)) {
    const uint32_t v = candidates[i].first;
    targets[labels.plane_of[v]].second = candidates[i].second.point;
    labels.corner[v] = 1;
  }
  for (const auto& [v, target] : targets) {
    if (move_keeping_faces(p, triangles, topo, g, v, target, kMinPartShape)) {
      ++out.snapped_vertices;
    } else {
      labels.labelled[v] = 0;
      labels.corner[v] = 0;
    }
  }
  return labels;
}

}  // namespace sww::sharpening
