// Vertex arrays for the GL layer, built on the CPU: a triangle soup (three vertices per face, so
// that per-face colours need no index tricks) and line segments for paths, gates and circles.
//
// Flat shading needs no per-face normals here: the fragment shader derives the face normal from
// dFdx/dFdy of the position, so one buffer serves smooth and flat shading.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "palette.h"
#include "sww.h"

namespace sww::viewer {

// 28 bytes; the layout the mesh shader expects (locations 0, 1, 2).
struct DrawVertex {
  float position[3];
  float normal[3];
  Rgba8 color;
};
static_assert(sizeof(DrawVertex) == 28, "DrawVertex must stay tightly packed");

struct LineVertex {
  float position[3];
  Rgba8 color;
};
static_assert(sizeof(LineVertex) == 16, "LineVertex must stay tightly packed");

// How a soup gets its colours: one for all, one per face, or one per vertex of the mesh.
struct SoupColors {
  Rgba8 uniform{200, 200, 200, 255};
  const std::vector<Rgba8>* per_face = nullptr;    // indexed by face
  const std::vector<Rgba8>* per_vertex = nullptr;  // indexed by vertex
};

// Area-weighted vertex normals (unit length; zero for unused or degenerate-only vertices).
std::vector<glm::vec3> vertex_normals(const std::vector<glm::dvec3>& positions,
                                      const std::vector<Triangle>& triangles);

// Three DrawVertex per face of `triangles[first, last)`. `normals` gives smooth normals per
// vertex; when null each corner gets its face's normal. Faces with an index out of range are
// skipped (the stream view feeds partial meshes, which never have any, but stay safe).
std::vector<DrawVertex> build_soup(const std::vector<glm::dvec3>& positions,
                                   const std::vector<Triangle>& triangles, size_t first,
                                   size_t last, const std::vector<glm::vec3>* normals,
                                   const SoupColors& colors);

// Shared vertices (one DrawVertex per position, per-vertex colours or the uniform one) and
// three indices per triangle, for meshes without per-face attributes.
struct IndexedDrawData {
  std::vector<DrawVertex> vertices;
  std::vector<uint32_t> indices;
};
IndexedDrawData build_indexed(const std::vector<glm::dvec3>& positions,
                              const std::vector<Triangle>& triangles,
                              const std::vector<glm::vec3>& normals, const SoupColors& colors);

// Appends the segments of an open polyline (closed: back to its first point) as GL_LINES pairs.
void append_polyline(const std::vector<glm::dvec3>& points, bool closed, Rgba8 color,
                     std::vector<LineVertex>* out);
// Appends a circle of `segments` segments around `center` in the plane normal to `axis`.
void append_circle(const glm::dvec3& center, const glm::dvec3& axis, double radius, int segments,
                   Rgba8 color, std::vector<LineVertex>* out);
// Appends a small three-axis cross of half-size `size` at `p` (a marked point).
void append_cross(const glm::dvec3& p, double size, Rgba8 color, std::vector<LineVertex>* out);

struct MeshBounds {
  glm::dvec3 min{0.0}, max{0.0};
  glm::dvec3 center() const { return (min + max) * 0.5; }
  double diagonal() const;
};
// The box of the vertices used by `triangles` (all vertices when there are no triangles).
MeshBounds mesh_bounds(const IndexedMesh& mesh);
// The total area of the triangles.
double mesh_area(const IndexedMesh& mesh);

}  // namespace sww::viewer
