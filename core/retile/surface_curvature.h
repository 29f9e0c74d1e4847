// SurfaceCurvature: the curvature of M at the scale of the output triangles, as the encoder
// alone knows it, for the signalled sizing field (geometry/sizing.h, SizingSignal::kCodes).
//
// At each probe vertex v of M (every vertex, or an evenly spread subset of large meshes), with
// unit normal n_v (the sum of its faces' cross products), the estimate is
//   x_v = L² · mean over probes w with 0.3 r <= |p_w - p_v| <= r of |n_w - n_v|² / |p_w - p_v|²,
// the squared rate at which the normal turns over a ball of radius r (r = L by default), times
// L²: the same (κ L)² the decoded estimate measures, without its noise, because it sees M at
// every probe of a whole ball instead of a few decoded edges. The inner radius keeps the normals'
// small-scale noise (scans) from dominating. at() then averages x over 2 r, so that the
// field the codes follow is smooth. Probes are found through a uniform grid of cell r,
// (cell 2 r) stored sorted (no hashing), so the estimate is the same on every run.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "mesh/indexed_mesh.h"

namespace sww::retiling {

class SurfaceCurvature {
 public:
  // Probes among the first `vertices` vertices of `mesh` (the input's own: patches and splits
  // come after them); `radius` and `edge_length` in model units.
  SurfaceCurvature(const IndexedMesh& mesh, size_t vertices, double radius, double edge_length);

  // The mean x of the probes within 2 r of p (the nearest probe's when none is that close);
  // -1 when no probe with an estimate is near.
  double at(const glm::dvec3& p) const;
  // The area-weighted median of x over the probes (0 when no probe has an estimate).
  double median() const { return median_; }
  size_t num_probes() const { return probes_.size(); }

 private:
  uint64_t key_of(const glm::dvec3& p) const;
  template <class Visit>
  void visit_near(const glm::dvec3& p, Visit&& visit) const;
  void estimate(const std::vector<glm::dvec3>& normals, double edge_length);
  void compute_median(const std::vector<double>& areas);

  double radius_ = 1;                 // r
  double cell_ = 1;                   // of the grid: the smoothing radius of at()
  std::vector<glm::dvec3> position_;  // per probe
  std::vector<double> x_;             // per probe, -1 when unknown
  std::vector<uint32_t> probes_;      // input vertex of each probe
  // Probes sorted by grid cell: cell_keys_[i] is the key of probe sorted_[i].
  std::vector<uint64_t> cell_keys_;
  std::vector<uint32_t> sorted_;
  double median_ = 0;
};

// κ_ref for the signalled field: sqrt(median x) / L of M at L (0 on a flat M).
double median_surface_curvature(const IndexedMesh& mesh, double edge_length);

}  // namespace sww::retiling
