// CPU-side vertex arrays (see draw_data.h).
#include "draw_data.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

namespace sww::viewer {
namespace {

constexpr double kTwoPi = 6.283185307179586;

void set3(float* dst, const glm::vec3& v) {
  dst[0] = v.x;
  dst[1] = v.y;
  dst[2] = v.z;
}

bool in_range(const Triangle& t, size_t n) {
  return t[0] < n && t[1] < n && t[2] < n;
}

// Any unit vector perpendicular to the unit vector `n`.
glm::dvec3 perpendicular(const glm::dvec3& n) {
  const glm::dvec3 helper = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  return glm::normalize(glm::cross(n, helper));
}

}  // namespace

std::vector<glm::vec3> vertex_normals(const std::vector<glm::dvec3>& positions,
                                      const std::vector<Triangle>& triangles) {
  std::vector<glm::dvec3> sums(positions.size(), glm::dvec3(0.0));
  for (const Triangle& t : triangles) {
    if (!in_range(t, positions.size())) continue;
    // The cross product's length is twice the area: the sum is area weighted.
    const glm::dvec3 n =
        glm::cross(positions[t[1]] - positions[t[0]], positions[t[2]] - positions[t[0]]);
    for (uint32_t v : t) sums[v] += n;
  }
  std::vector<glm::vec3> normals(positions.size(), glm::vec3(0.0f));
  for (size_t i = 0; i < sums.size(); ++i) {
    const double len = glm::length(sums[i]);
    if (len > 0.0) normals[i] = glm::vec3(sums[i] / len);
  }
  return normals;
}

std::vector<DrawVertex> build_soup(const std::vector<glm::dvec3>& positions,
                                   const std::vector<Triangle>& triangles, size_t first,
                                   size_t last, const std::vector<glm::vec3>* normals,
                                   const SoupColors& colors) {
  last = std::min(last, triangles.size());
  std::vector<DrawVertex> soup;
  if (first >= last) return soup;
  soup.reserve((last - first) * 3);
  for (size_t f = first; f < last; ++f) {
    const Triangle& t = triangles[f];
    if (!in_range(t, positions.size())) continue;
    glm::vec3 face_normal(0.0f);
    if (normals == nullptr) {
      const glm::dvec3 n =
          glm::cross(positions[t[1]] - positions[t[0]], positions[t[2]] - positions[t[0]]);
      const double len = glm::length(n);
      if (len > 0.0) face_normal = glm::vec3(n / len);
    }
    for (uint32_t v : t) {
      DrawVertex dv{};
      set3(dv.position, glm::vec3(positions[v]));
      set3(dv.normal, normals != nullptr && v < normals->size() ? (*normals)[v] : face_normal);
      if (colors.per_face != nullptr && f < colors.per_face->size()) {
        dv.color = (*colors.per_face)[f];
      } else if (colors.per_vertex != nullptr && v < colors.per_vertex->size()) {
        dv.color = (*colors.per_vertex)[v];
      } else {
        dv.color = colors.uniform;
      }
      soup.push_back(dv);
    }
  }
  return soup;
}

IndexedDrawData build_indexed(const std::vector<glm::dvec3>& positions,
                              const std::vector<Triangle>& triangles,
                              const std::vector<glm::vec3>& normals, const SoupColors& colors) {
  IndexedDrawData data;
  data.vertices.resize(positions.size());
  for (size_t v = 0; v < positions.size(); ++v) {
    DrawVertex& dv = data.vertices[v];
    set3(dv.position, glm::vec3(positions[v]));
    set3(dv.normal, v < normals.size() ? normals[v] : glm::vec3(0.0f));
    dv.color = colors.per_vertex != nullptr && v < colors.per_vertex->size()
                   ? (*colors.per_vertex)[v]
                   : colors.uniform;
  }
  data.indices.reserve(triangles.size() * 3);
  for (const Triangle& t : triangles) {
    if (!in_range(t, positions.size())) continue;
    data.indices.insert(data.indices.end(), t.begin(), t.end());
  }
  return data;
}

void append_polyline(const std::vector<glm::dvec3>& points, bool closed, Rgba8 color,
                     std::vector<LineVertex>* out) {
  if (points.size() < 2) return;
  const size_t segments = closed ? points.size() : points.size() - 1;
  for (size_t i = 0; i < segments; ++i) {
    for (const glm::dvec3& p : {points[i], points[(i + 1) % points.size()]}) {
      LineVertex lv{};
      set3(lv.position, glm::vec3(p));
      lv.color = color;
      out->push_back(lv);
    }
  }
}

void append_circle(const glm::dvec3& center, const glm::dvec3& axis, double radius, int segments,
                   Rgba8 color, std::vector<LineVertex>* out) {
  const double axis_len = glm::length(axis);
  if (!(axis_len > 0.0) || !(radius > 0.0) || segments < 3) return;
  const glm::dvec3 n = axis / axis_len;
  const glm::dvec3 u = perpendicular(n);
  const glm::dvec3 w = glm::cross(n, u);
  std::vector<glm::dvec3> points;
  points.reserve(static_cast<size_t>(segments));
  for (int i = 0; i < segments; ++i) {
    const double a = kTwoPi * i / segments;
    points.push_back(center + radius * (std::cos(a) * u + std::sin(a) * w));
  }
  append_polyline(points, true, color, out);
}

void append_cross(const glm::dvec3& p, double size, Rgba8 color, std::vector<LineVertex>* out) {
  for (int axis = 0; axis < 3; ++axis) {
    glm::dvec3 d(0.0);
    d[axis] = size;
    append_polyline({p - d, p + d}, false, color, out);
  }
}

double MeshBounds::diagonal() const {
  return glm::length(max - min);
}

MeshBounds mesh_bounds(const IndexedMesh& mesh) {
  MeshBounds b;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  b.min = glm::dvec3(kInf);
  b.max = glm::dvec3(-kInf);
  const auto grow = [&b](const glm::dvec3& p) {
    b.min = glm::min(b.min, p);
    b.max = glm::max(b.max, p);
  };
  if (mesh.triangles.empty()) {
    for (const glm::dvec3& p : mesh.positions) grow(p);
  } else {
    for (const Triangle& t : mesh.triangles) {
      if (!in_range(t, mesh.positions.size())) continue;
      for (uint32_t v : t) grow(mesh.positions[v]);
    }
  }
  if (b.min.x > b.max.x) b.min = b.max = glm::dvec3(0.0);
  return b;
}

double mesh_area(const IndexedMesh& mesh) {
  double area = 0.0;
  for (const Triangle& t : mesh.triangles) {
    if (!in_range(t, mesh.positions.size())) continue;
    const glm::dvec3& a = mesh.positions[t[0]];
    area += 0.5 * glm::length(glm::cross(mesh.positions[t[1]] - a, mesh.positions[t[2]] - a));
  }
  return area;
}

}  // namespace sww::viewer
