// Per-vertex and per-face L_g of a retiling (see edge_lengths.h).
#include "edge_lengths.h"

#include <string>

namespace sww::viewer {

Result<std::vector<double>> vertex_edge_lengths(const RetileResult& result) {
  const size_t n = result.mesh.num_vertices();
  // Mark the vertices that are not C vertices: first vertices, then dummies.
  std::vector<bool> not_c(n, false);
  for (size_t f = 0; f < result.mesh.num_triangles() && f < result.starts_component.size(); ++f) {
    if (result.starts_component[f] == 0) continue;
    for (uint32_t v : result.mesh.triangles[f]) {
      if (v < n) not_c[v] = true;
    }
  }
  for (size_t v = 0; v < n && v < result.dummy_vertices.size(); ++v) {
    if (result.dummy_vertices[v] != 0) not_c[v] = true;
  }
  std::vector<double> lengths(n, result.edge_length);
  size_t next = 0;
  for (size_t v = 0; v < n; ++v) {
    if (not_c[v]) continue;
    if (next < result.c_lengths.size()) lengths[v] = result.c_lengths[next];
    ++next;
  }
  if (next != result.c_lengths.size()) {
    return Status(StatusCode::kInvalidArgument,
                  "L_g: the retiling has " + std::to_string(next) + " C vertices and " +
                      std::to_string(result.c_lengths.size()) + " lengths");
  }
  return lengths;
}

std::vector<double> face_length_ratios(const RetileResult& result,
                                       const std::vector<double>& vertex_lengths) {
  std::vector<double> ratios;
  ratios.reserve(result.mesh.num_triangles());
  const double scale = result.edge_length > 0 ? 1.0 / result.edge_length : 0.0;
  for (size_t f = 0; f < result.mesh.num_triangles(); ++f) {
    if (f < result.hole_faces.size() && result.hole_faces[f] != 0) continue;
    double sum = 0;
    for (uint32_t v : result.mesh.triangles[f]) {
      sum += v < vertex_lengths.size() ? vertex_lengths[v] : result.edge_length;
    }
    ratios.push_back(sum / 3.0 * scale);
  }
  return ratios;
}

}  // namespace sww::viewer
