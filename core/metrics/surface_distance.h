// Surface distance between two triangle meshes: mean, RMS (the L2 distance) and max (Hausdorff)
// in both directions, as the SwingWrapper paper reports it with the Metro tool.
//
// Based on P. Cignoni, C. Rocchini, R. Scopigno, "Metro: measuring error on simplified
// surfaces" (1998), and on the definition in Attene et al., "SwingWrapper" (2003), section 2:
//   d(M, M') = sqrt( 1/area(M) * integral over x in M of d(x, M')^2 ),
//   D = max(d(M, M'), d(M', M)), in % of the bounding box diagonal.
//
// Sampling. Each direction samples the surface it starts from with jittered stratified samples
// along the cumulative triangle area: sample k falls at area (k + u_k) / n of the whole (u_k
// random), which picks its triangle and, from where in the triangle's share it falls, its first
// coordinate; a randomly shifted Kronecker (golden ratio) sequence gives the second. Every
// sample is uniformly distributed over the area (so the estimates are unbiased), and the
// samples inside one triangle form a jittered lattice, which makes mean and RMS stable to about
// 1e-4 relative at the default count (far better than independent samples). All random numbers
// come from splitmix64 keyed by (seed, direction, sample index): results are bit-identical on
// every platform and for every thread count.
// Every vertex used by a triangle is measured too, but only for the max: the area samples all
// weigh area / n, the vertices weigh 0, so mean and RMS estimate the surface integrals without
// bias while the max still sees the corners, where the Hausdorff distance is often reached.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "common/status.h"
#include "mesh/indexed_mesh.h"

namespace sww {

class TriangleBvh;  // metrics/triangle_bvh.h

constexpr uint64_t kDefaultMeasureSeed = 0x5357'5753'4d45'5452ULL;
// The automatic sample count per direction: max(kMinAutoSamples, kAutoSamplesPerFace * faces
// of the sampled mesh), which keeps mean and RMS stable to about 3 digits.
constexpr uint64_t kMinAutoSamples = 200'000;
constexpr uint64_t kAutoSamplesPerFace = 10;
constexpr uint64_t kMaxSamples = 1'000'000'000;

struct MeasureOptions {
  uint64_t samples_per_direction = 0;  // area samples in each direction; 0 = automatic
  uint64_t seed = kDefaultMeasureSeed;
  bool include_vertices = true;  // also measure each used vertex (counts for the max only)
  uint32_t num_threads = 0;      // 0 = std::thread::hardware_concurrency(); same result for any
};

// Distance statistics of one direction, in mesh units and in % of the reference diagonal.
struct DistanceStats {
  double mean = 0.0;
  double rms = 0.0;  // the paper's L2 distance
  double max = 0.0;  // the one-sided Hausdorff distance, as far as the samples see
  double mean_pct = 0.0;
  double rms_pct = 0.0;
  double max_pct = 0.0;
  uint64_t samples = 0;  // points measured: area samples plus vertices
};

struct MeasureTimings {
  double build_seconds = 0.0;  // both BVHs
  double forward_seconds = 0.0;
  double backward_seconds = 0.0;
};

struct SurfaceDistance {
  DistanceStats forward;    // samples on the reference, measured against the test mesh
  DistanceStats backward;   // samples on the test mesh, measured against the reference
  DistanceStats symmetric;  // per statistic the larger direction; samples = the sum
  double diagonal = 0.0;    // of the bounding box of the reference's used vertices
  MeasureTimings timings;   // wall clock, the only part that differs between runs
};

// Measures how far `ref` and `test` are apart. Both meshes must have triangles with a positive
// total area, indices in range and finite coordinates (unused vertices are ignored); otherwise
// kInvalidMesh names the mesh ("reference mesh: ..." or "test mesh: ...") and the element.
// kInvalidArgument when more than kMaxSamples samples are asked for.
Result<SurfaceDistance> measure_surface_distance(const IndexedMesh& ref, const IndexedMesh& test,
                                                 const MeasureOptions& options = {});

// A surface prepared for many closest-point queries (a bounding volume hierarchy over its
// triangles), for error maps against one reference: build it once, then measure each new mesh
// with vertex_distances(). It copies what it needs and keeps no reference to the mesh; it is
// immutable once built, so several threads may query it at once. Move-only.
class SurfaceIndex {
 public:
  // kInvalidMesh when `mesh` has no triangles, an index out of range or a non-finite position.
  static Result<SurfaceIndex> build(const IndexedMesh& mesh);
  SurfaceIndex(SurfaceIndex&&) noexcept;
  SurfaceIndex& operator=(SurfaceIndex&&) noexcept;
  ~SurfaceIndex();

  const TriangleBvh& bvh() const { return *bvh_; }

 private:
  explicit SurfaceIndex(std::unique_ptr<const TriangleBvh> bvh);
  std::unique_ptr<const TriangleBvh> bvh_;
};

// The distance from each vertex of `from` to the surface in `to` (one entry per position, used
// or not), for error maps. A non-finite position gets NaN.
std::vector<double> vertex_distances(const IndexedMesh& from, const SurfaceIndex& to);
std::vector<double> vertex_distances(const IndexedMesh& from, const TriangleBvh& to);

}  // namespace sww
