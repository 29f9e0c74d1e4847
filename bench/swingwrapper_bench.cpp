// SwingWrapper codec on the Debian bunny at about 7,000 triangles: the bit budget (connectivity
// and geometry per triangle) for each lever (clers contexts, angle prediction, angle bits with
// the error they cost), then encode and decode throughput.
//
// Goals (issue 6): at most 2.5 bits per retiled triangle in all, connectivity at most 0.5.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <glm/geometric.hpp>
#include <string>

#include "bench_support.h"
#include "codec/stream_decoder.h"
#include "codec/swingwrapper_codec.h"
#include "mesh/mesh_io.h"
#include "mesh/mesh_measures.h"
#include "metrics/surface_distance.h"
#include "retile/retiler.h"

namespace {

using namespace sww;

constexpr double kTargetTriangles = 7000;

std::string model_path() {
  return bench::model_path("glmark2-bunny.obj");
}

struct Setup {
  IndexedMesh input;
  RetileResult retiled;
  std::vector<uint8_t> file;
  bool ok = false;
};

Result<RetileResult> retile_bunny(const IndexedMesh& mesh, int angle_bits) {
  RetileOptions options;
  options.angle_bits = angle_bits;
  options.edge_length = edge_length_for_triangles(mesh, kTargetTriangles);
  return retile(mesh, options);
}

Setup& setup() {
  static Setup s = [] {
    Setup r;
    Result<IndexedMesh> mesh = load_mesh(model_path(), {}, nullptr);
    if (!bench::usable(mesh)) return r;
    r.input = *mesh;
    Result<RetileResult> retiled = retile_bunny(r.input, 8);
    if (!bench::usable(retiled)) return r;
    r.retiled = *retiled;
    Result<std::vector<uint8_t>> file = encode_swingwrapper(r.retiled, {});
    if (!bench::usable(file)) return r;
    r.file = *file;
    r.ok = true;
    return r;
  }();
  return s;
}

const char* context_name(SwClersContext c) {
  return c == SwClersContext::kOrder2 ? "order-2 symbols" : "geometric (tip vs L/R)";
}
const char* prediction_name(SwAnglePrediction p) {
  switch (p) {
    case SwAnglePrediction::kZero:
      return "180 degrees (paper)";
    case SwAnglePrediction::kPrevious:
      return "previous C angle";
    case SwAnglePrediction::kNeighbours:
      return "neighbour dihedrals";
  }
  return "?";
}

void print_row(const char* a, const char* b, int bits, const SwingWrapperEncodeStats& s) {
  const double t = static_cast<double>(s.triangles);
  const double conn = 8.0 * static_cast<double>(s.connectivity_bytes) / t;
  const double geom = 8.0 * static_cast<double>(s.geometry_bytes) / t;
  const double all = 8.0 * static_cast<double>(s.total_bytes) / t;
  std::printf("%-24s %-22s %4d %7zu %8.3f %8.3f %8.3f %8zu %6.1f%%\n", a, b, bits, s.triangles,
              conn, geom, all, s.total_bytes,
              100.0 * static_cast<double>(s.zero_residuals) / static_cast<double>(s.labels[0]));
}

void print_levers() {
  Setup& s = setup();
  if (!s.ok) return;
  std::printf("\nSwingWrapper bit budget, %s retiled to %zu triangles (L = %.5g)\n",
              model_path().c_str(), s.retiled.mesh.num_triangles(), s.retiled.edge_length);
  std::printf("goal: <= 2.5 bits per triangle in all, connectivity <= 0.5\n\n");
  std::printf("%-24s %-22s %4s %7s %8s %8s %8s %8s %7s\n", "clers contexts", "angle prediction",
              "k", "tris", "conn b/t", "geom b/t", "all b/t", "bytes", "exact");
  for (uint8_t c = 0; c < kNumSwClersContexts; ++c) {
    for (uint8_t p = 0; p < kNumSwAnglePredictions; ++p) {
      SwingWrapperEncodeOptions options;
      options.clers_context = static_cast<SwClersContext>(c);
      options.angle_prediction = static_cast<SwAnglePrediction>(p);
      SwingWrapperEncodeStats stats;
      if (encode_swingwrapper(s.retiled, options, &stats).is_ok()) {
        print_row(context_name(options.clers_context), prediction_name(options.angle_prediction), 8,
                  stats);
      }
    }
  }
  // Angle bits: fewer bits per angle, more error; the retiling changes with k.
  std::printf(
      "\nangle bits at the same L (default contexts and prediction), L2 and Hausdorff "
      "in %% of the diagonal\n");
  std::printf("%4s %7s %8s %8s %8s %8s %9s %9s\n", "k", "tris", "conn b/t", "geom b/t", "all b/t",
              "bytes", "L2 %", "Hausdorff %");
  for (int k = 5; k <= 10; ++k) {
    Result<RetileResult> r = retile_bunny(s.input, k);
    if (!r.is_ok()) {
      std::printf("%4d retiling failed: %s\n", k, r.status().message().c_str());
      continue;
    }
    SwingWrapperEncodeOptions options;
    options.angle_bits = k;
    SwingWrapperEncodeStats st;
    if (!encode_swingwrapper(*r, options, &st).is_ok()) continue;
    Result<SurfaceDistance> d = measure_surface_distance(s.input, r->mesh);
    const double t = static_cast<double>(st.triangles);
    std::printf("%4d %7zu %8.3f %8.3f %8.3f %8zu %9.4f %9.4f\n", k, st.triangles,
                8.0 * static_cast<double>(st.connectivity_bytes) / t,
                8.0 * static_cast<double>(st.geometry_bytes) / t,
                8.0 * static_cast<double>(st.total_bytes) / t, st.total_bytes,
                d.is_ok() ? d->symmetric.rms_pct : -1, d.is_ok() ? d->symmetric.max_pct : -1);
  }
  std::printf("\n");
}

void BM_SwingWrapperEncode(benchmark::State& state) {
  Setup& s = setup();
  if (!s.ok) return state.SkipWithError("no bunny");
  for (auto _ : state) {
    Result<std::vector<uint8_t>> file = encode_swingwrapper(s.retiled, {});
    benchmark::DoNotOptimize(file);
  }
  state.counters["triangles/s"] =
      benchmark::Counter(static_cast<double>(s.retiled.mesh.num_triangles()),
                         benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_SwingWrapperEncode)->Unit(benchmark::kMillisecond);

void BM_SwingWrapperDecode(benchmark::State& state) {
  Setup& s = setup();
  if (!s.ok) return state.SkipWithError("no bunny");
  for (auto _ : state) {
    Result<IndexedMesh> mesh = decode_swg(s.file);
    benchmark::DoNotOptimize(mesh);
  }
  state.counters["triangles/s"] =
      benchmark::Counter(static_cast<double>(s.retiled.mesh.num_triangles()),
                         benchmark::Counter::kIsIterationInvariantRate);
  state.counters["bytes"] = static_cast<double>(s.file.size());
}
BENCHMARK(BM_SwingWrapperDecode)->Unit(benchmark::kMillisecond);

void BM_Retile(benchmark::State& state) {
  Setup& s = setup();
  if (!s.ok) return state.SkipWithError("no bunny");
  for (auto _ : state) {
    Result<RetileResult> r = retile_bunny(s.input, 8);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_Retile)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

int main(int argc, char** argv) {
  print_levers();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
