// Retiling speed and memory: the Debian bunny to about 7,000 triangles, and a one-million
// triangle input (the bunny after two Loop subdivisions) to the same density of output.
// Prints seconds, input triangles per second and peak memory per input triangle. The viewer's
// step back replays from the start: the time to set up and replay 10,000 steps on the bunny.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <glm/geometric.hpp>
#include <string>

#include "bench_support.h"
#include "mesh/mesh_io.h"
#include "mesh/mesh_measures.h"
#include "retile/retiler.h"
#include "subdivision.h"

namespace {

using sww::bench::subdivided;

long peak_rss_kib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

// The Debian bunny, loaded once for all the benchmarks.
const sww::Result<sww::IndexedMesh>& bunny() {
  static const sww::Result<sww::IndexedMesh> mesh =
      sww::load_mesh(sww::bench::model_path("glmark2-bunny.obj"), {}, nullptr);
  return mesh;
}

void retile_to(benchmark::State& state, const sww::IndexedMesh& mesh, double triangles) {
  sww::RetileOptions options;
  options.edge_length = sww::edge_length_for_triangles(mesh, triangles);
  size_t out = 0;
  for (auto _ : state) {
    sww::Result<sww::RetileResult> r = sww::retile(mesh, options);
    if (!r.is_ok()) {
      state.SkipWithError(r.status().message().c_str());
      return;
    }
    out = r->mesh.num_triangles();
  }
  state.counters["input_triangles"] = static_cast<double>(mesh.num_triangles());
  state.counters["output_triangles"] = static_cast<double>(out);
  state.counters["input_tri_per_s"] = benchmark::Counter(
      static_cast<double>(mesh.num_triangles()), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["peak_bytes_per_input_tri"] =
      static_cast<double>(peak_rss_kib()) * 1024.0 / static_cast<double>(mesh.num_triangles());
}

void BM_RetileBunny7000(benchmark::State& state) {
  const sww::Result<sww::IndexedMesh>& mesh = bunny();
  if (!mesh.is_ok()) {
    state.SkipWithError(mesh.status().message().c_str());
    return;
  }
  retile_to(state, *mesh, 7000);
}
BENCHMARK(BM_RetileBunny7000)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_RetileMillionTriangles(benchmark::State& state) {
  const sww::Result<sww::IndexedMesh>& mesh = bunny();
  if (!mesh.is_ok()) {
    state.SkipWithError(mesh.status().message().c_str());
    return;
  }
  const sww::IndexedMesh big = subdivided(*mesh, 2);
  retile_to(state, big, 7000);
}
BENCHMARK(BM_RetileMillionTriangles)->Unit(benchmark::kMillisecond)->Iterations(1);

// What the viewer's step back costs: a new retiler (setup) and 10,000 steps with their reports.
void BM_ReplayTenThousandSteps(benchmark::State& state) {
  const sww::Result<sww::IndexedMesh>& mesh = bunny();
  if (!mesh.is_ok()) {
    state.SkipWithError(mesh.status().message().c_str());
    return;
  }
  constexpr size_t kSteps = 10000;
  sww::RetileOptions options;
  // Enough triangles that the run does not end before kSteps.
  options.edge_length = sww::edge_length_for_triangles(*mesh, 12000);
  using Clock = std::chrono::steady_clock;
  double setup_seconds = 0, step_seconds = 0;
  size_t steps = 0;
  for (auto _ : state) {
    const Clock::time_point t0 = Clock::now();
    sww::Result<std::unique_ptr<sww::Retiler>> retiler = sww::Retiler::create(*mesh, options);
    if (!retiler.is_ok()) {
      state.SkipWithError(retiler.status().message().c_str());
      return;
    }
    const Clock::time_point t1 = Clock::now();
    sww::RetileStep info;
    for (steps = 0; steps < kSteps && !(*retiler)->finished(); ++steps) {
      info = sww::RetileStep();
      if (!(*retiler)->step(&info).is_ok()) {
        state.SkipWithError("the replay failed");
        return;
      }
    }
    const Clock::time_point t2 = Clock::now();
    setup_seconds += std::chrono::duration<double>(t1 - t0).count();
    step_seconds += std::chrono::duration<double>(t2 - t1).count();
  }
  const auto n = static_cast<double>(state.iterations());
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["setup_ms"] = 1e3 * setup_seconds / n;
  state.counters["steps_ms"] = 1e3 * step_seconds / n;
}
BENCHMARK(BM_ReplayTenThousandSteps)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
