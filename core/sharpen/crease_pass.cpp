// The crease pass (see crease_pass.h).
#include "sharpen/crease_pass.h"

#include <algorithm>
#include <array>
#include <glm/geometric.hpp>

#include "sharpen/face_classes.h"
#include "sharpen/guards.h"
#include "sharpen/sides.h"

namespace sww::sharpening {
namespace {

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

}  // namespace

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

}  // namespace sww::sharpening
