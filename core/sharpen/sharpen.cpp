// The sharpener (see sharpen.h): chamfer faces found by normals, split at the meeting point of
// the smooth sides' planes, and the edges between split faces flipped onto the feature.
#include "sharpen/sharpen.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <utility>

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

// One pass: classify the faces, snap the strips, classify again, split, then flip; min_shape
// as keeps_facing() takes it.
void sharpen_pass(std::vector<glm::dvec3>& positions, std::vector<Triangle>& triangles,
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

// The crease points: per corner, the index in `points` of the point its edge is cut at (the
// same for both corners of the edge), or kNone. An edge is cut when its ends went onto planes
// that meet at more than the threshold angle, at the point of the planes' line nearest to its
// midpoint, if that is within the edge's length of the midpoint.
struct CreasePoints {
  std::vector<uint32_t> point_of;
  std::vector<glm::dvec3> points;
};

CreasePoints crease_points(const std::vector<glm::dvec3>& p, const std::vector<Triangle>& triangles,
                           const Topology& topo, const StripLabels& labels, double cos_t) {
  CreasePoints cp{std::vector<uint32_t>(3 * triangles.size(), kNone), {}};
  for (uint32_t c = 0; c < cp.point_of.size(); ++c) {
    const uint32_t o = topo.opposite[c];
    if (o == kNone || o < c) continue;
    const Triangle& t = triangles[c / 3];
    const uint32_t u = t[c % 3], w = t[(c % 3 + 1) % 3];
    if (labels.labelled[u] == 0 || labels.labelled[w] == 0) continue;
    // A corner vertex lies on its three planes: its edges are not cut.
    if (labels.corner[u] != 0 || labels.corner[w] != 0) continue;
    const Side& a = labels.plane(u);
    const Side& b = labels.plane(w);
    if (!(glm::dot(a.unit, b.unit) < cos_t)) continue;
    const glm::dvec3 mid = 0.5 * (p[u] + p[w]);
    glm::dvec3 x;
    if (!meet_two(a, b, mid, x)) continue;
    const glm::dvec3 e = p[w] - p[u], d = x - mid;
    if (!(glm::dot(d, d) <= glm::dot(e, e))) continue;
    cp.point_of[c] = cp.point_of[o] = static_cast<uint32_t>(cp.points.size());
    cp.points.push_back(x);
  }
  return cp;
}

// Ids in a cut: below num_vertices a vertex, then the crease points, then kCenter.
constexpr uint32_t kCenter = kNone - 1;

// Face f cut along its crease points (none: no parts). One cut edge: two parts; two: the
// vertex between them alone, the other two with the shorter diagonal; three (a corner): six
// parts around a centre.
// `nv`: the vertices before the pass (crease point i has id nv + i).
void cut_face(const std::vector<glm::dvec3>& p, uint32_t nv, const Triangle& t, uint32_t f,
              const CreasePoints& cp, std::vector<Triangle>& parts) {
  parts.clear();
  std::array<uint32_t, 3> e{};
  int cuts = 0;
  for (uint32_t k = 0; k < 3; ++k) {
    const uint32_t i = cp.point_of[3 * f + k];
    e[k] = i == kNone ? kNone : nv + i;
    cuts += i != kNone ? 1 : 0;
  }
  const auto at = [&](uint32_t id) { return id < nv ? p[id] : cp.points[id - nv]; };
  if (cuts == 1) {
    uint32_t k = 0;
    while (e[k] == kNone) ++k;
    parts.push_back({t[k], e[k], t[(k + 2) % 3]});
    parts.push_back({e[k], t[(k + 1) % 3], t[(k + 2) % 3]});
  } else if (cuts == 2) {
    uint32_t k = 0;  // edges k and k + 1 are cut, around t[k + 1]
    while (e[k] == kNone || e[(k + 1) % 3] == kNone) ++k;
    const uint32_t a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
    const uint32_t x = e[k], y = e[(k + 1) % 3];
    parts.push_back({x, b, y});
    const glm::dvec3 d1 = at(a) - at(y), d2 = at(x) - at(c);
    if (glm::dot(d1, d1) <= glm::dot(d2, d2)) {
      parts.push_back({a, x, y});
      parts.push_back({a, y, c});
    } else {
      parts.push_back({a, x, c});
      parts.push_back({x, y, c});
    }
  } else if (cuts == 3) {
    for (uint32_t k = 0; k < 3; ++k) {
      parts.push_back({t[k], e[k], kCenter});
      parts.push_back({t[k], kCenter, e[(k + 2) % 3]});
    }
  }
}

// A corner face's centre: where the planes of its three vertices meet, if they make a corner
// within reach of the face, else the mean of its three crease points.
glm::dvec3 corner_center(const std::vector<glm::dvec3>& p, const Triangle& t, uint32_t f,
                         const FaceGeometry& g, const StripLabels& labels, const CreasePoints& cp) {
  glm::dvec3 x;
  if (meet_three(labels.plane(t[0]), labels.plane(t[1]), labels.plane(t[2]), x)) {
    const glm::dvec3 d = x - g.centroid[f];
    if (glm::dot(d, d) <= kMaxReachEdges * kMaxReachEdges * longest_edge2(p, t)) return x;
  }
  const std::vector<uint32_t>& at = cp.point_of;
  return (cp.points[at[3 * f]] + cp.points[at[3 * f + 1]] + cp.points[at[3 * f + 2]]) / 3.0;
}

bool is_corner(const CreasePoints& cp, uint32_t f) {
  return cp.point_of[3 * f] != kNone && cp.point_of[3 * f + 1] != kNone &&
         cp.point_of[3 * f + 2] != kNone;
}

// Drops the crease points of every face that is fixed or whose parts would turn over against
// it. A face across a dropped point is looked at again, once per such edge, so the work is
// linear in the faces.
void drop_folding_cuts(const std::vector<glm::dvec3>& p, const std::vector<Triangle>& triangles,
                       const Topology& topo, const FaceGeometry& g, const StripLabels& labels,
                       CreasePoints& cp) {
  const auto nv = static_cast<uint32_t>(p.size());
  std::vector<uint32_t> queue;  // the cut faces in face order, then the faces to look at again
  for (uint32_t f = 0; f < triangles.size(); ++f) {
    if (cp.point_of[3 * f] != kNone || cp.point_of[3 * f + 1] != kNone ||
        cp.point_of[3 * f + 2] != kNone) {
      queue.push_back(f);
    }
  }
  std::vector<Triangle> parts;
  for (size_t i = 0; i < queue.size(); ++i) {
    const uint32_t f = queue[i];
    cut_face(p, nv, triangles[f], f, cp, parts);
    if (parts.empty()) continue;
    const glm::dvec3 center =
        is_corner(cp, f) ? corner_center(p, triangles[f], f, g, labels, cp) : glm::dvec3(0.0);
    const auto at = [&](uint32_t id) {
      return id == kCenter ? center : id < nv ? p[id] : cp.points[id - nv];
    };
    bool ok = topo.fixed[f] == 0;
    for (size_t k = 0; k < parts.size() && ok; ++k) {
      ok = keeps_facing(at(parts[k][0]), at(parts[k][1]), at(parts[k][2]), g.unit_normal[f],
                        kMinPartShape);
    }
    if (ok) continue;
    for (uint32_t c = 3 * f; c < 3 * f + 3; ++c) {
      if (cp.point_of[c] == kNone) continue;
      const uint32_t o = topo.opposite[c];
      cp.point_of[o] = kNone;
      cp.point_of[c] = kNone;
      queue.push_back(o / 3);
    }
  }
}

// Cuts the faces: crease points that are used and corner centres become vertices (in face
// order), each cut face keeps its slot for its first part and the others are appended.
void commit_cuts(std::vector<glm::dvec3>& p, std::vector<Triangle>& triangles,
                 const FaceGeometry& g, const StripLabels& labels, const CreasePoints& cp,
                 SharpenStats& out) {
  const auto nv = static_cast<uint32_t>(p.size());
  const auto num_faces = static_cast<uint32_t>(triangles.size());
  std::vector<uint32_t> vertex_of(cp.points.size(), kNone);
  std::vector<Triangle> parts;
  for (uint32_t f = 0; f < num_faces; ++f) {
    cut_face(p, nv, triangles[f], f, cp, parts);
    if (parts.empty()) continue;
    ++out.split_faces;
    uint32_t center = kNone;
    if (is_corner(cp, f)) {
      const glm::dvec3 x = corner_center(p, triangles[f], f, g, labels, cp);
      center = static_cast<uint32_t>(p.size());
      p.push_back(x);
    }
    const auto vertex = [&](uint32_t id) {
      if (id == kCenter) return center;
      if (id < nv) return id;
      uint32_t& v = vertex_of[id - nv];
      if (v == kNone) {
        v = static_cast<uint32_t>(p.size());
        p.push_back(cp.points[id - nv]);
      }
      return v;
    };
    for (size_t i = 0; i < parts.size(); ++i) {
      const Triangle q{vertex(parts[i][0]), vertex(parts[i][1]), vertex(parts[i][2])};
      if (i == 0) {
        triangles[f] = q;
      } else {
        triangles.push_back(q);
      }
    }
  }
}

// One crease pass: classify, put the strip vertices onto their planes, cut the edges between
// two planes at the planes' line and the faces along those cuts.
void crease_pass(std::vector<glm::dvec3>& positions, std::vector<Triangle>& triangles, double cos_t,
                 SharpenStats& out) {
  Topology topo = build_topology(positions.size(), triangles);
  const FaceGeometry g = face_geometry(positions, triangles, topo);  // marks faces without area
  const FaceClasses classes = classify_faces(topo, g, cos_t);
  out.chamfer_faces += static_cast<size_t>(
      std::count(classes.kind.begin(), classes.kind.end(), static_cast<uint8_t>(kChamfer)));
  const StripLabels labels =
      label_strip_vertices(positions, triangles, topo, g, classes.kind, cos_t, out);
  CreasePoints cp = crease_points(positions, triangles, topo, labels, cos_t);
  drop_folding_cuts(positions, triangles, topo, g, labels, cp);
  commit_cuts(positions, triangles, g, labels, cp, out);
}

}  // namespace
}  // namespace sww::sharpening

namespace sww {
namespace {

// The face-split passes of a version 2 file.
constexpr int kPasses = 2;

}  // namespace

void sharpen_face_splits(std::vector<glm::dvec3>& positions, std::vector<Triangle>& triangles,
                         uint8_t code, SharpenStats* stats) {
  SharpenStats local;
  SharpenStats& out = stats != nullptr ? *stats : local;
  out = SharpenStats{};
  if (code == 0 || triangles.empty()) return;
  const double cos_t = sharpen_cos_threshold(code);
  // A second pass finds the chamfer faces the first one left (strips two wide, faces that saw
  // one plane only) among the snapped vertices and split parts.
  for (int pass = 0; pass < kPasses; ++pass) {
    sharpening::sharpen_pass(positions, triangles, cos_t, 0.0, out);
  }
}

void sharpen_mesh(std::vector<glm::dvec3>& positions, std::vector<Triangle>& triangles,
                  uint8_t code, SharpenStats* stats) {
  SharpenStats local;
  SharpenStats& out = stats != nullptr ? *stats : local;
  out = SharpenStats{};
  if (!valid_sharpen_code(code) || triangles.empty()) return;
  const double cos_t = sharpen_cos_threshold(sharpen_threshold_code(code));
  for (const SharpenPass pass : sharpen_passes(sharpen_plan(code))) {
    if (pass == SharpenPass::kCreases) sharpening::crease_pass(positions, triangles, cos_t, out);
    if (pass == SharpenPass::kFaceSplits) {
      sharpening::sharpen_pass(positions, triangles, cos_t, sharpening::kMinPartShape, out);
    }
  }
}

}  // namespace sww
