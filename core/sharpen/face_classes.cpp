// Face geometry and face classes (see face_classes.h).
#include "sharpen/face_classes.h"

#include <cmath>
#include <glm/geometric.hpp>

namespace sww::sharpening {
namespace {

// Face f's normal, centroid and area; a face without area becomes fixed.
void set_face_geometry(const std::vector<glm::dvec3>& p, const Triangle& t, size_t f,
                       FaceGeometry& g, Topology& topo) {
  const glm::dvec3 n = glm::cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]);
  const double length = std::sqrt(glm::dot(n, n));
  g.area2[f] = length;
  g.unit_normal[f] = length > 0 ? n / length : glm::dvec3(0.0);
  g.centroid[f] = (p[t[0]] + p[t[1]] + p[t[2]]) / 3.0;
  if (!(length > 0)) topo.fixed[f] = 1;
}

void set_sharp(const Topology& topo, const FaceGeometry& g, double cos_t, size_t c,
               FaceClasses& classes) {
  const uint32_t o = topo.opposite[c];
  classes.sharp[c] = o != kNone && glm::dot(g.unit_normal[c / 3], g.unit_normal[o / 3]) < cos_t;
}

void set_flat(const Topology& topo, size_t f, FaceClasses& classes) {
  const std::vector<uint8_t>& sharp = classes.sharp;
  classes.flat[f] =
      topo.fixed[f] == 0 && sharp[3 * f] == 0 && sharp[3 * f + 1] == 0 && sharp[3 * f + 2] == 0;
}

void set_kind(const Topology& topo, size_t f, FaceClasses& classes) {
  if (topo.fixed[f] != 0) {
    classes.kind[f] = kFixed;
    return;
  }
  bool smooth = classes.flat[f] != 0;
  for (size_t c = 3 * f; c < 3 * f + 3 && !smooth; ++c) {
    const uint32_t o = topo.opposite[c];
    smooth = o != kNone && classes.sharp[c] == 0 && classes.flat[o / 3] != 0;
  }
  classes.kind[f] = classes.flat[f] != 0 ? kFlat : smooth ? kSmooth : kChamfer;
}

}  // namespace

FaceGeometry face_geometry(const std::vector<glm::dvec3>& p, const std::vector<Triangle>& triangles,
                           Topology& topo) {
  FaceGeometry g;
  g.unit_normal.resize(triangles.size());
  g.centroid.resize(triangles.size());
  g.area2.resize(triangles.size());
  for (size_t f = 0; f < triangles.size(); ++f) set_face_geometry(p, triangles[f], f, g, topo);
  return g;
}

void update_face_geometry(const std::vector<glm::dvec3>& p, const std::vector<Triangle>& triangles,
                          const std::vector<uint32_t>& moved, FaceGeometry& g, Topology& topo) {
  for (uint32_t v : moved) {
    for (uint32_t i = topo.star_start[v]; i < topo.star_start[v + 1]; ++i) {
      const uint32_t f = topo.star_faces[i];
      set_face_geometry(p, triangles[f], f, g, topo);
    }
  }
}

FaceClasses classify_faces(const Topology& topo, const FaceGeometry& g, double cos_t) {
  const size_t n = topo.fixed.size();
  FaceClasses classes{std::vector<uint8_t>(3 * n, 0), std::vector<uint8_t>(n, 0),
                      std::vector<uint8_t>(n, kFixed)};
  for (size_t c = 0; c < 3 * n; ++c) set_sharp(topo, g, cos_t, c, classes);
  for (size_t f = 0; f < n; ++f) set_flat(topo, f, classes);
  for (size_t f = 0; f < n; ++f) set_kind(topo, f, classes);
  return classes;
}

void reclassify_faces(const Topology& topo, const FaceGeometry& g, double cos_t,
                      const std::vector<uint32_t>& moved, FaceClasses& classes) {
  // Each face once per list: `turned` (around a moved vertex), `near` (turned or beside one).
  std::vector<uint8_t> seen(classes.kind.size(), 0);
  std::vector<uint32_t> turned, near;
  for (uint32_t v : moved) {
    for (uint32_t i = topo.star_start[v]; i < topo.star_start[v + 1]; ++i) {
      const uint32_t f = topo.star_faces[i];
      if (seen[f] == 0) turned.push_back(f);
      seen[f] = 1;
    }
  }
  for (uint32_t f : turned) {
    near.push_back(f);
    for (size_t c = 3 * size_t{f}; c < 3 * size_t{f} + 3; ++c) {
      set_sharp(topo, g, cos_t, c, classes);
      const uint32_t o = topo.opposite[c];
      if (o == kNone) continue;
      set_sharp(topo, g, cos_t, o, classes);
      if (seen[o / 3] == 0) near.push_back(o / 3);
      seen[o / 3] = 1;
    }
  }
  for (uint32_t f : near) set_flat(topo, f, classes);
  for (uint32_t f : near) {
    if (seen[f] != 2) set_kind(topo, f, classes);
    seen[f] = 2;
    for (size_t c = 3 * size_t{f}; c < 3 * size_t{f} + 3; ++c) {
      const uint32_t o = topo.opposite[c];
      if (o == kNone || seen[o / 3] == 2) continue;
      set_kind(topo, o / 3, classes);
      seen[o / 3] = 2;
    }
  }
}

}  // namespace sww::sharpening
