// SurfaceProbe: what the encoder's fits of the decoder's last steps (the lift, the sharpening)
// measure candidates against: M, its closest-point hierarchy and a fixed set of area samples
// on it, built once per encode.
//
// symmetric_error() is the larger of the two directions' area-weighted mean squared distances
// between a candidate M' and M, on about kProbeSamples points of each side (four inner points
// per triangle of every n-th triangle): a cheap, deterministic stand-in for the Metro-style
// measure (metrics/surface_distance.h) that is close enough to rank candidates; the same M-side
// samples serve every candidate, so their comparison does not see sampling noise from M's side.
// The two directions run on two threads (one more is started per call, when it can be); each
// is a sequential sum either way, so the value does not depend on the threads.
#pragma once

#include <array>
#include <cstddef>
#include <glm/vec3.hpp>
#include <memory>
#include <vector>

#include "common/status.h"
#include "mesh/indexed_mesh.h"

namespace sww {

class TriangleBvh;

constexpr size_t kProbeSamples = 20'000;
// Barycentric weights of a triangle's samples, each standing for a quarter of its area.
constexpr std::array<std::array<double, 3>, 4> kProbeBarycentrics = {{{1.0 / 3, 1.0 / 3, 1.0 / 3},
                                                                      {2.0 / 3, 1.0 / 6, 1.0 / 6},
                                                                      {1.0 / 6, 2.0 / 3, 1.0 / 6},
                                                                      {1.0 / 6, 1.0 / 6, 2.0 / 3}}};

class SurfaceProbe {
 public:
  // kInvalidMesh when `original` has no triangles or a non-finite position. Keeps a reference
  // to `original`, which must outlive the probe.
  static Result<SurfaceProbe> build(const IndexedMesh& original);
  SurfaceProbe(SurfaceProbe&&) noexcept;
  SurfaceProbe& operator=(SurfaceProbe&&) noexcept;
  ~SurfaceProbe();

  const IndexedMesh& original() const { return *original_; }
  const TriangleBvh& bvh() const { return *bvh_; }
  // HUGE_VAL when `test` has no triangles or cannot be indexed.
  double symmetric_error(const IndexedMesh& test) const;

 private:
  SurfaceProbe() = default;
  struct Sample {
    glm::dvec3 point{0.0};
    double weight = 0;
  };
  const IndexedMesh* original_ = nullptr;
  std::unique_ptr<const TriangleBvh> bvh_;
  std::vector<Sample> samples_;  // on M
};

}  // namespace sww
