// The denoiser's normal filter and vertex update (see denoise.h).
#include "geometry/denoise.h"

#include <cmath>
#include <glm/geometric.hpp>

#include "geometry/vertex_stars.h"

namespace sww {
namespace {

// One pass of the bilateral filter: each normal becomes the weighted mean of those around it.
void filter_normals(const std::vector<Triangle>& triangles, const VertexStars& vf,
                    const std::vector<double>& area, double inv_sigma2,
                    const std::vector<glm::dvec3>& normal, std::vector<glm::dvec3>& filtered) {
  for (size_t i = 0; i < triangles.size(); ++i) {
    if (!(area[i] > 0)) {
      filtered[i] = normal[i];
      continue;
    }
    glm::dvec3 sum = area[i] * normal[i];
    for (uint32_t v : triangles[i]) {
      for (const uint32_t* j = vf.begin(v); j != vf.end(v); ++j) {
        if (*j == i) continue;
        const glm::dvec3 d = normal[i] - normal[*j];
        const double w = 1 - glm::dot(d, d) * inv_sigma2;
        if (w > 0) sum += (area[*j] * w * w) * normal[*j];
      }
    }
    const double length = std::sqrt(glm::dot(sum, sum));
    filtered[i] = length > 0 ? sum / length : normal[i];
  }
}

}  // namespace

DenoiseParams denoise_params(uint8_t code) {
  DenoiseParams p;
  p.sigma = static_cast<double>(code & 15) / 10.0;
  p.normal_iterations = 1 + ((code >> 4) & 3);
  p.vertex_iterations = kDenoiseVertexIterations[code >> 6];
  return p;
}

void denoise_mesh(std::vector<glm::dvec3>& positions, const std::vector<Triangle>& triangles,
                  uint8_t code) {
  if (!valid_denoise_code(code) || triangles.empty()) return;
  const size_t n = positions.size(), num_faces = triangles.size();
  for (const Triangle& t : triangles) {
    for (uint32_t v : t) {
      if (v >= n) return;
    }
  }
  const DenoiseParams p = denoise_params(code);
  const VertexStars vf = vertex_stars(n, triangles);

  std::vector<glm::dvec3> normal(num_faces), filtered(num_faces);
  std::vector<double> area(num_faces);
  for (size_t f = 0; f < num_faces; ++f) {
    const Triangle& t = triangles[f];
    const glm::dvec3 cross =
        glm::cross(positions[t[1]] - positions[t[0]], positions[t[2]] - positions[t[0]]);
    const double length = std::sqrt(glm::dot(cross, cross));
    area[f] = length / 2;
    normal[f] = length > 0 ? cross / length : glm::dvec3(0.0);
  }
  const double inv_sigma2 = 1 / (p.sigma * p.sigma);
  for (int it = 0; it < p.normal_iterations; ++it) {
    filter_normals(triangles, vf, area, inv_sigma2, normal, filtered);
    normal.swap(filtered);
  }

  // Each vertex moves towards the planes through its faces' centroids with the filtered normals.
  std::vector<glm::dvec3> centroid(num_faces), moved(positions);
  for (int it = 0; it < p.vertex_iterations; ++it) {
    for (size_t f = 0; f < num_faces; ++f) {
      const Triangle& t = triangles[f];
      centroid[f] = (positions[t[0]] + positions[t[1]] + positions[t[2]]) / 3.0;
    }
    for (uint32_t v = 0; v < n; ++v) {
      glm::dvec3 d(0.0);
      uint32_t count = 0;
      for (const uint32_t* f = vf.begin(v); f != vf.end(v); ++f) {
        if (!(area[*f] > 0)) continue;
        d += glm::dot(normal[*f], centroid[*f] - positions[v]) * normal[*f];
        ++count;
      }
      if (count > 0) moved[v] = positions[v] + d / static_cast<double>(count);
    }
    positions.swap(moved);  // vertices with no face are the same in both
  }
}

}  // namespace sww
