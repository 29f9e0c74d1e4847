// The encoder's curvature of M at scale L (see surface_curvature.h).
#include "retile/surface_curvature.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numeric>

namespace sww::retiling {
namespace {

// Large inputs are probed at an even stride so that the ball sums stay about linear in size.
constexpr size_t kMaxProbes = 100'000;
constexpr double kInnerRadius = 0.3;  // of r
// at() averages the probes within this many r: the codes follow a smooth field, not the
// probes' scatter (measured on the bunny: 1.3 bits per code with the nearest probe alone,
// 0.4 with this average).
constexpr double kSmoothing = 2;
constexpr int64_t kKeyOffset = int64_t{1} << 20;

}  // namespace

SurfaceCurvature::SurfaceCurvature(const IndexedMesh& mesh, size_t vertices, double radius,
                                   double edge_length)
    : radius_(radius > 0 ? radius : 1), cell_(kSmoothing * radius_) {
  vertices = std::min(vertices, mesh.num_vertices());
  std::vector<glm::dvec3> normal(vertices, glm::dvec3(0.0));
  std::vector<double> area(vertices, 0.0);
  for (const Triangle& t : mesh.triangles) {
    const glm::dvec3 c = glm::cross(mesh.positions[t[1]] - mesh.positions[t[0]],
                                    mesh.positions[t[2]] - mesh.positions[t[0]]);
    const double a = std::sqrt(glm::dot(c, c)) / 6;
    for (uint32_t v : t) {
      if (v >= vertices) continue;
      normal[v] += c;
      area[v] += a;
    }
  }
  const size_t stride = (vertices + kMaxProbes - 1) / kMaxProbes;
  std::vector<glm::dvec3> probe_normals;
  std::vector<double> probe_areas;
  for (size_t v = 0; v < vertices; v += std::max<size_t>(stride, 1)) {
    const double length = std::sqrt(glm::dot(normal[v], normal[v]));
    if (!(length > 0) || !std::isfinite(length)) continue;
    probes_.push_back(static_cast<uint32_t>(v));
    position_.push_back(mesh.positions[v]);
    probe_normals.push_back(normal[v] / length);
    probe_areas.push_back(area[v]);
  }
  sorted_.resize(probes_.size());
  std::iota(sorted_.begin(), sorted_.end(), 0u);
  std::vector<uint64_t> keys(probes_.size());
  for (size_t i = 0; i < probes_.size(); ++i) keys[i] = key_of(position_[i]);
  std::stable_sort(sorted_.begin(), sorted_.end(),
                   [&](uint32_t a, uint32_t b) { return keys[a] < keys[b]; });
  cell_keys_.resize(sorted_.size());
  for (size_t i = 0; i < sorted_.size(); ++i) cell_keys_[i] = keys[sorted_[i]];
  estimate(probe_normals, edge_length);
  compute_median(probe_areas);
}

uint64_t SurfaceCurvature::key_of(const glm::dvec3& p) const {
  const auto q = [&](double c) {
    const double cell = std::floor(c / cell_);
    const int64_t i = std::isfinite(cell) ? static_cast<int64_t>(std::clamp(cell, -1e15, 1e15)) : 0;
    return static_cast<uint64_t>(i + kKeyOffset) & 0x1fffffu;
  };
  return (q(p.x) << 42) | (q(p.y) << 21) | q(p.z);
}

template <class Visit>
void SurfaceCurvature::visit_near(const glm::dvec3& p, Visit&& visit) const {
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dz = -1; dz <= 1; ++dz) {
        const uint64_t key = key_of(p + cell_ * glm::dvec3(dx, dy, dz));
        const auto range = std::equal_range(cell_keys_.begin(), cell_keys_.end(), key);
        for (auto it = range.first; it != range.second; ++it) {
          visit(sorted_[static_cast<size_t>(it - cell_keys_.begin())]);
        }
      }
    }
  }
}

void SurfaceCurvature::estimate(const std::vector<glm::dvec3>& normals, double edge_length) {
  x_.assign(probes_.size(), -1.0);
  const double r = radius_, inner = kInnerRadius * radius_;
  for (size_t i = 0; i < probes_.size(); ++i) {
    double sum = 0, count = 0;
    visit_near(position_[i], [&](uint32_t j) {
      const glm::dvec3 d = position_[j] - position_[i];
      const double d2 = glm::dot(d, d);
      if (d2 > r * r || d2 < inner * inner) return;
      const glm::dvec3 dn = normals[j] - normals[i];
      sum += glm::dot(dn, dn) / d2;
      count += 1;
    });
    if (count > 0) x_[i] = sum / count * edge_length * edge_length;
  }
}

void SurfaceCurvature::compute_median(const std::vector<double>& areas) {
  std::vector<uint32_t> order;
  double total = 0;
  for (uint32_t i = 0; i < x_.size(); ++i) {
    if (x_[i] < 0) continue;
    order.push_back(i);
    total += areas[i];
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](uint32_t a, uint32_t b) { return x_[a] < x_[b]; });
  double seen = 0;
  for (uint32_t i : order) {
    seen += areas[i];
    if (seen >= total / 2) {
      median_ = x_[i];
      return;
    }
  }
}

double SurfaceCurvature::at(const glm::dvec3& p) const {
  double best = HUGE_VAL, nearest = -1, sum = 0, count = 0;
  const double r2 = cell_ * cell_;
  visit_near(p, [&](uint32_t j) {
    if (x_[j] < 0) return;
    const glm::dvec3 d = position_[j] - p;
    const double d2 = glm::dot(d, d);
    if (d2 < best) {
      best = d2;
      nearest = x_[j];
    }
    if (d2 <= r2) {
      sum += x_[j];
      count += 1;
    }
  });
  return count > 0 ? sum / count : nearest;
}

double median_surface_curvature(const IndexedMesh& mesh, double edge_length) {
  if (!(edge_length > 0)) return 0;
  const SurfaceCurvature c(mesh, mesh.num_vertices(), edge_length, edge_length);
  return c.median() > 0 ? std::sqrt(c.median()) / edge_length : 0;
}

}  // namespace sww::retiling
