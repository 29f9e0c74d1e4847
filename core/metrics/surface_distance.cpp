// Surface distance (Metro-style): stratified area sampling, closest-point queries on a BVH,
// deterministic chunked reduction on a few threads. See surface_distance.h for the method.
#include "metrics/surface_distance.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <glm/geometric.hpp>
#include <limits>
#include <string>
#include <thread>
#include <utility>

#include "metrics/triangle_bvh.h"

#include "mesh/mesh_checks.h"

namespace sww {
namespace {

// Samples per work item. Partial sums are kept per chunk and added in chunk order, so the
// result does not depend on which thread ran which chunk.
constexpr uint64_t kChunkSamples = 8192;
constexpr uint64_t kGolden = 0x9e3779b97f4a7c15ULL;
constexpr uint64_t kBackwardStream = 0x6261636b77617264ULL;

// The splitmix64 output function (Steele, Lea, Flood 2014).
uint64_t mix64(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Number `index` of the splitmix64 stream keyed by `key`, as a double in [0, 1).
double stream_uniform(uint64_t key, uint64_t index) {
  return static_cast<double>(mix64(key + (index + 1) * kGolden) >> 11) * 0x1.0p-53;
}

// A validated surface: the cumulative triangle areas to sample from, and its used vertices.
struct Surface {
  const IndexedMesh* mesh = nullptr;
  std::vector<double> cumulative_area;  // inclusive prefix sums, one per triangle
  std::vector<uint32_t> used_vertices;  // increasing
  double area = 0.0;
  glm::dvec3 lo{0.0};
  glm::dvec3 hi{0.0};
};

Result<Surface> prepare_surface(const IndexedMesh& mesh) {
  if (mesh.triangles.empty()) return Status(StatusCode::kInvalidMesh, "mesh has no triangles");
  Surface s;
  s.mesh = &mesh;
  std::vector<bool> used(mesh.positions.size(), false);
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    for (uint32_t v : mesh.triangles[f]) {
      if (v >= mesh.positions.size()) return vertex_index_error(f, v, mesh.positions.size());
      used[v] = true;
    }
  }
  s.lo = glm::dvec3(std::numeric_limits<double>::infinity());
  s.hi = -s.lo;
  for (uint32_t v = 0; v < used.size(); ++v) {
    if (!used[v]) continue;
    const glm::dvec3& p = mesh.positions[v];
    if (!is_finite(p)) return non_finite_vertex_error(v);
    s.used_vertices.push_back(v);
    s.lo = glm::min(s.lo, p);
    s.hi = glm::max(s.hi, p);
  }
  s.cumulative_area.resize(mesh.triangles.size());
  double total = 0.0;
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const Triangle& t = mesh.triangles[f];
    const glm::dvec3& a = mesh.positions[t[0]];
    total += 0.5 * glm::length(glm::cross(mesh.positions[t[1]] - a, mesh.positions[t[2]] - a));
    s.cumulative_area[f] = total;
  }
  if (!(total > 0.0) || !std::isfinite(total)) {
    return Status(StatusCode::kInvalidMesh,
                  "surface area is " + std::to_string(total) + ", expected a positive finite area");
  }
  s.area = total;
  return s;
}

// Runs work(chunk) for every chunk on up to `num_threads` threads (the caller's included).
void run_chunks(uint64_t num_chunks, uint32_t num_threads,
                const std::function<void(uint64_t)>& work) {
  std::atomic<uint64_t> next{0};
  auto worker = [&]() {
    for (uint64_t c = next.fetch_add(1); c < num_chunks; c = next.fetch_add(1)) work(c);
  };
  std::vector<std::thread> threads;
  const uint64_t extra = std::min<uint64_t>(num_threads, num_chunks);
  for (uint64_t i = 1; i < extra; ++i) {
    try {
      threads.emplace_back(worker);
    } catch (...) {
      break;  // no more threads: the ones running (and this one) finish the work
    }
  }
  worker();
  for (std::thread& t : threads) t.join();
}

uint32_t resolve_threads(uint32_t requested) {
  if (requested > 0) return requested;
  const unsigned hardware = std::thread::hardware_concurrency();
  return hardware == 0 ? 1 : hardware;
}

struct Partial {
  double sum = 0.0;
  double sum_sq = 0.0;
  double max = 0.0;
};

// Samples `from` (area samples, then used vertices) and measures each against `to`.
DistanceStats measure_direction(const Surface& from, const TriangleBvh& to, uint64_t num_samples,
                                uint64_t key, const MeasureOptions& options) {
  const IndexedMesh& mesh = *from.mesh;
  const uint64_t area_chunks = (num_samples + kChunkSamples - 1) / kChunkSamples;
  const uint64_t num_vertices = options.include_vertices ? from.used_vertices.size() : 0;
  const uint64_t vertex_chunks = (num_vertices + kChunkSamples - 1) / kChunkSamples;
  std::vector<Partial> partials(area_chunks + vertex_chunks);
  const double step = from.area / static_cast<double>(num_samples);
  const auto& cum = from.cumulative_area;
  const uint64_t shift = mix64(key ^ kGolden);  // the Kronecker sequence's random start

  run_chunks(area_chunks + vertex_chunks, resolve_threads(options.num_threads), [&](uint64_t c) {
    Partial part;
    uint32_t hint = kInvalidIndex;
    auto add = [&](const glm::dvec3& p) {
      const ClosestPoint cp = to.closest_point(p, hint);
      hint = cp.face;
      part.sum += cp.distance;
      part.sum_sq += cp.distance * cp.distance;
      part.max = std::max(part.max, cp.distance);
    };
    if (c < area_chunks) {
      const uint64_t end = std::min(num_samples, (c + 1) * kChunkSamples);
      for (uint64_t k = c * kChunkSamples; k < end; ++k) {
        // Stratum k of the cumulative area gives the triangle and, from where in the triangle's
        // share the stratum falls, the first coordinate; a shifted Kronecker sequence gives the
        // second. Consecutive samples in one triangle form a jittered rank-1 lattice.
        const double u = (static_cast<double>(k) + stream_uniform(key, k)) * step;
        auto it = std::upper_bound(cum.begin(), cum.end(), u);
        if (it == cum.end()) it = std::lower_bound(cum.begin(), cum.end(), cum.back());
        const auto f = static_cast<size_t>(it - cum.begin());
        const double before = f == 0 ? 0.0 : cum[f - 1];
        const double t = std::clamp((u - before) / (cum[f] - before), 0.0, 1.0);
        const double r = static_cast<double>((k * kGolden + shift) >> 11) * 0x1.0p-53;
        // (t, r) -> triangle: area-preserving, so uniform in the square is uniform in area.
        const Triangle& tri = mesh.triangles[f];
        const double s = std::sqrt(t);
        add((1.0 - s) * mesh.positions[tri[0]] + (s * (1.0 - r)) * mesh.positions[tri[1]] +
            (s * r) * mesh.positions[tri[2]]);
      }
      part.sum *= step;  // each area sample stands for `step` of the surface
      part.sum_sq *= step;
    } else {
      // Vertices weigh nothing in mean and RMS: they only reach the max.
      const uint64_t first = (c - area_chunks) * kChunkSamples;
      const uint64_t end = std::min(num_vertices, first + kChunkSamples);
      for (uint64_t i = first; i < end; ++i) add(mesh.positions[from.used_vertices[i]]);
      part.sum = 0.0;
      part.sum_sq = 0.0;
    }
    partials[c] = part;
  });

  Partial total;
  for (const Partial& part : partials) {
    total.sum += part.sum;
    total.sum_sq += part.sum_sq;
    total.max = std::max(total.max, part.max);
  }
  DistanceStats stats;
  stats.mean = total.sum / from.area;
  stats.rms = std::sqrt(total.sum_sq / from.area);
  stats.max = total.max;
  stats.samples = num_samples + num_vertices;
  return stats;
}

void set_percentages(double diagonal, DistanceStats* stats) {
  const double scale = diagonal > 0.0 ? 100.0 / diagonal : 0.0;
  stats->mean_pct = stats->mean * scale;
  stats->rms_pct = stats->rms * scale;
  stats->max_pct = stats->max * scale;
}

uint64_t sample_count(const MeasureOptions& options, const IndexedMesh& mesh) {
  if (options.samples_per_direction > 0) return options.samples_per_direction;
  return std::max<uint64_t>(kMinAutoSamples, kAutoSamplesPerFace * mesh.triangles.size());
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

Result<SurfaceDistance> measure_surface_distance(const IndexedMesh& ref, const IndexedMesh& test,
                                                 const MeasureOptions& options) {
  if (options.samples_per_direction > kMaxSamples) {
    return Status(StatusCode::kInvalidArgument,
                  "measure: " + std::to_string(options.samples_per_direction) +
                      " samples per direction asked, at most " + std::to_string(kMaxSamples));
  }
  // Validate both surfaces and build their hierarchies.
  const auto start = std::chrono::steady_clock::now();
  Result<Surface> ref_surface = prepare_surface(ref);
  if (!ref_surface) return ref_surface.status().with_context("reference mesh");
  Result<Surface> test_surface = prepare_surface(test);
  if (!test_surface) return test_surface.status().with_context("test mesh");
  Result<TriangleBvh> ref_bvh = TriangleBvh::build(ref);
  if (!ref_bvh) return ref_bvh.status().with_context("reference mesh");
  Result<TriangleBvh> test_bvh = TriangleBvh::build(test);
  if (!test_bvh) return test_bvh.status().with_context("test mesh");
  SurfaceDistance result;
  result.timings.build_seconds = seconds_since(start);
  result.diagonal = glm::length(ref_surface->hi - ref_surface->lo);

  // Forward: the reference's samples against the test mesh; backward: the reverse.
  auto lap = std::chrono::steady_clock::now();
  result.forward = measure_direction(*ref_surface, *test_bvh, sample_count(options, ref),
                                     mix64(options.seed), options);
  result.timings.forward_seconds = seconds_since(lap);
  lap = std::chrono::steady_clock::now();
  result.backward = measure_direction(*test_surface, *ref_bvh, sample_count(options, test),
                                      mix64(options.seed ^ kBackwardStream), options);
  result.timings.backward_seconds = seconds_since(lap);

  // Symmetric: per statistic the larger direction.
  result.symmetric.mean = std::max(result.forward.mean, result.backward.mean);
  result.symmetric.rms = std::max(result.forward.rms, result.backward.rms);
  result.symmetric.max = std::max(result.forward.max, result.backward.max);
  result.symmetric.samples = result.forward.samples + result.backward.samples;
  set_percentages(result.diagonal, &result.forward);
  set_percentages(result.diagonal, &result.backward);
  set_percentages(result.diagonal, &result.symmetric);
  return result;
}

Result<SurfaceIndex> SurfaceIndex::build(const IndexedMesh& mesh) {
  Result<TriangleBvh> bvh = TriangleBvh::build(mesh);
  if (!bvh) return bvh.status();
  return SurfaceIndex(std::make_unique<const TriangleBvh>(std::move(*bvh)));
}

SurfaceIndex::SurfaceIndex(std::unique_ptr<const TriangleBvh> bvh) : bvh_(std::move(bvh)) {}
SurfaceIndex::SurfaceIndex(SurfaceIndex&&) noexcept = default;
SurfaceIndex& SurfaceIndex::operator=(SurfaceIndex&&) noexcept = default;
SurfaceIndex::~SurfaceIndex() = default;

std::vector<double> vertex_distances(const IndexedMesh& from, const SurfaceIndex& to) {
  return vertex_distances(from, to.bvh());
}

std::vector<double> vertex_distances(const IndexedMesh& from, const TriangleBvh& to) {
  std::vector<double> distances(from.positions.size());
  const uint64_t num_chunks = (distances.size() + kChunkSamples - 1) / kChunkSamples;
  run_chunks(num_chunks, resolve_threads(0), [&](uint64_t c) {
    const uint64_t end = std::min<uint64_t>(distances.size(), (c + 1) * kChunkSamples);
    uint32_t hint = kInvalidIndex;
    for (uint64_t v = c * kChunkSamples; v < end; ++v) {
      const ClosestPoint cp = to.closest_point(from.positions[v], hint);
      hint = cp.face;
      distances[v] = cp.distance;
    }
  });
  return distances;
}

}  // namespace sww
