// Benchmarks of the surface metric: BVH build, closest-point queries per second and a whole
// measure_surface_distance() on the 70k-triangle bunny against a perturbed copy of itself.
//
// The bunny comes from SWW_MODELS_DIR (environment first, then the CMake option); a benchmark
// reports an error and skips when the file is missing.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <glm/geometric.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bench_support.h"
#include "mesh/mesh_io.h"
#include "metrics/surface_distance.h"
#include "metrics/triangle_bvh.h"

namespace {

// A deterministic value in [-1, 1) from an index (splitmix64's output function).
double noise(uint64_t i) {
  uint64_t z = (i + 1) * 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-52 - 1.0;
}

struct BunnyPair {
  sww::IndexedMesh original;
  sww::IndexedMesh perturbed;  // every vertex moved by up to 0.1% of the diagonal per axis
};

const BunnyPair* bunny_pair() {
  static const std::optional<BunnyPair> pair = []() -> std::optional<BunnyPair> {
    sww::Result<sww::IndexedMesh> mesh =
        sww::load_mesh(sww::bench::model_path("glmark2-bunny.obj"), sww::LoadOptions{}, nullptr);
    if (!mesh) return std::nullopt;
    BunnyPair p{*mesh, *mesh};
    glm::dvec3 lo = p.original.positions[0], hi = lo;
    for (const glm::dvec3& q : p.original.positions) {
      lo = glm::min(lo, q);
      hi = glm::max(hi, q);
    }
    const double amplitude = 1e-3 * glm::distance(lo, hi);
    for (size_t v = 0; v < p.perturbed.positions.size(); ++v) {
      p.perturbed.positions[v] +=
          amplitude * glm::dvec3(noise(3 * v), noise(3 * v + 1), noise(3 * v + 2));
    }
    return p;
  }();
  return pair ? &*pair : nullptr;
}

void BM_BvhBuild(benchmark::State& state) {
  const BunnyPair* pair = bunny_pair();
  if (pair == nullptr) return state.SkipWithError("glmark2-bunny.obj not found in SWW_MODELS_DIR");
  for (auto _ : state) benchmark::DoNotOptimize(sww::TriangleBvh::build(pair->original));
  state.counters["triangles"] = static_cast<double>(pair->original.num_triangles());
}
BENCHMARK(BM_BvhBuild)->Unit(benchmark::kMillisecond);

// Queries near the surface (vertices of the perturbed copy against the original), in random
// order (no hint) or in mesh order with the previous face as hint, as measure does.
void BM_ClosestPoint(benchmark::State& state) {
  const BunnyPair* pair = bunny_pair();
  if (pair == nullptr) return state.SkipWithError("glmark2-bunny.obj not found in SWW_MODELS_DIR");
  const bool hinted = state.range(0) != 0;
  sww::Result<sww::TriangleBvh> bvh = sww::TriangleBvh::build(pair->original);
  const std::vector<glm::dvec3>& points = pair->perturbed.positions;
  std::vector<size_t> order(points.size());
  for (size_t i = 0; i < order.size(); ++i) {
    order[i] = hinted ? i : static_cast<size_t>((noise(i) + 1.0) * 0.5 * (points.size() - 1));
  }
  for (auto _ : state) {
    uint32_t hint = sww::kInvalidIndex;
    double sum = 0.0;
    for (size_t i : order) {
      const sww::ClosestPoint cp =
          hinted ? bvh->closest_point(points[i], hint) : bvh->closest_point(points[i]);
      hint = cp.face;
      sum += cp.distance;
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * order.size()));
}
BENCHMARK(BM_ClosestPoint)->Arg(0)->Arg(1)->ArgName("hinted")->Unit(benchmark::kMillisecond);

// The whole measure with the default sample count, on 1 and 2 threads.
void BM_MeasureBunny(benchmark::State& state) {
  const BunnyPair* pair = bunny_pair();
  if (pair == nullptr) return state.SkipWithError("glmark2-bunny.obj not found in SWW_MODELS_DIR");
  sww::MeasureOptions options;
  options.num_threads = static_cast<uint32_t>(state.range(0));
  uint64_t samples = 0;
  for (auto _ : state) {
    sww::Result<sww::SurfaceDistance> d =
        sww::measure_surface_distance(pair->original, pair->perturbed, options);
    samples = d->symmetric.samples;
    state.counters["rms_pct"] = d->symmetric.rms_pct;
  }
  state.counters["samples"] = static_cast<double>(samples);
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * samples));
}
BENCHMARK(BM_MeasureBunny)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("threads")
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
