// Lossless coder on the Stanford bunny (Debian's glmark2 copy): encode and decode throughput in
// triangles per second, bits per triangle for connectivity and geometry, the file size, and,
// side by side, Draco's size for the same mesh at `draco_encoder -qp 12 -cl 10` (libdraco's
// encoder with the same settings, positions only); then a table of the same sizes on CAD-like
// inputs (fandisk, rocker-arm and the generated assets/cad/ parts: creases, fans, slivers, large
// flat faces), where constrained multi-parallelogram prediction matters most.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "bench_support.h"
#include "codec/lossless_codec.h"
#include "codec/stream_decoder.h"
#include "compare/compare.h"
#include "mesh/mesh_io.h"

namespace {

using namespace sww;

std::string model_path() {
  return bench::model_path("glmark2-bunny.obj");
}

struct Setup {
  IndexedMesh mesh;
  std::vector<uint8_t> file;
  LosslessEncodeStats stats;
  bool ok = false;
};

Setup& setup() {
  static Setup s = [] {
    Setup r;
    Result<IndexedMesh> mesh = load_mesh(model_path(), {}, nullptr);
    if (!bench::usable(mesh)) return r;
    r.mesh = *mesh;
    Result<std::vector<uint8_t>> file = encode_lossless(r.mesh, {}, &r.stats);
    if (!bench::usable(file)) return r;
    r.file = *file;
    r.ok = true;
    return r;
  }();
  return s;
}

void print_summary() {
  Setup& s = setup();
  if (!s.ok) return;
  const double t = static_cast<double>(s.stats.triangles);
  std::printf("\nlossless coder, %s: %zu triangles, %zu vertices, 12 bits per coordinate\n",
              model_path().c_str(), s.stats.triangles, s.stats.vertices);
  std::printf(
      "  this coder: %zu bytes; bits per triangle: connectivity %.3f, geometry %.3f, "
      "total %.3f\n",
      s.stats.total_bytes, 8.0 * static_cast<double>(s.stats.connectivity_bytes) / t,
      8.0 * static_cast<double>(s.stats.geometry_bytes) / t,
      8.0 * static_cast<double>(s.stats.total_bytes) / t);
  Result<DracoEncoding> draco = draco_encode(s.mesh, 12, 10);
  if (draco.is_ok()) {
    std::printf(
        "  Draco -qp 12 -cl 10 (libdraco, positions only): %zu bytes, %.3f bits per "
        "triangle (ours is %.1f%% of it)\n\n",
        draco->bytes.size(), 8.0 * static_cast<double>(draco->bytes.size()) / t,
        100.0 * static_cast<double>(s.stats.total_bytes) /
            static_cast<double>(draco->bytes.size()));
  } else {
    std::printf("  Draco: %s\n\n", draco.status().message().c_str());
  }
}

// One row of the CAD table: our bytes (connectivity, geometry, total) and Draco's.
void print_cad_row(const std::string& label, const std::string& path) {
  Result<IndexedMesh> mesh = load_mesh(path, {}, nullptr);
  if (!mesh.is_ok()) {
    std::printf("  %-24s skipped: %s\n", label.c_str(), mesh.status().message().c_str());
    return;
  }
  LosslessEncodeStats stats;
  Result<std::vector<uint8_t>> file = encode_lossless(*mesh, {}, &stats);
  Result<DracoEncoding> draco = draco_encode(*mesh, 12, 10);
  if (!file.is_ok() || !draco.is_ok()) {
    std::printf("  %-24s skipped: %s\n", label.c_str(),
                (file.is_ok() ? draco.status() : file.status()).message().c_str());
    return;
  }
  std::printf("  %-24s %8zu %8zu %8zu %8zu %7.3f\n", label.c_str(), stats.connectivity_bytes,
              stats.geometry_bytes, stats.total_bytes, draco->bytes.size(),
              static_cast<double>(stats.total_bytes) / static_cast<double>(draco->bytes.size()));
}

void print_cad_table() {
  std::printf("lossless coder on CAD-like inputs, 12 bits, bytes (Draco -qp 12 -cl 10)\n");
  std::printf("  %-24s %8s %8s %8s %8s %7s\n", "model", "conn", "geom", "total", "draco", "ratio");
  for (const char* name : {"fandisk.obj", "rocker-arm.obj"}) {
    print_cad_row(name, bench::model_path(name));
  }
  const std::filesystem::path dir = std::filesystem::path(SWW_ASSETS_DIR) / "cad";
  std::vector<std::filesystem::path> assets;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
    if (entry.path().extension() == ".obj") assets.push_back(entry.path());
  }
  std::sort(assets.begin(), assets.end());
  for (const std::filesystem::path& path : assets) {
    print_cad_row("cad/" + path.filename().string(), path.string());
  }
  std::printf("\n");
}

void BM_LosslessEncode(benchmark::State& state) {
  Setup& s = setup();
  if (!s.ok) return state.SkipWithError("no bunny");
  for (auto _ : state) {
    Result<std::vector<uint8_t>> file = encode_lossless(s.mesh, {});
    benchmark::DoNotOptimize(file);
  }
  state.counters["triangles/s"] = benchmark::Counter(static_cast<double>(s.mesh.num_triangles()),
                                                     benchmark::Counter::kIsIterationInvariantRate);
  state.counters["bytes"] = static_cast<double>(s.file.size());
}
BENCHMARK(BM_LosslessEncode)->Unit(benchmark::kMillisecond);

void BM_LosslessDecode(benchmark::State& state) {
  Setup& s = setup();
  if (!s.ok) return state.SkipWithError("no bunny");
  for (auto _ : state) {
    Result<IndexedMesh> mesh = decode_swg(s.file);
    benchmark::DoNotOptimize(mesh);
  }
  state.counters["triangles/s"] = benchmark::Counter(static_cast<double>(s.mesh.num_triangles()),
                                                     benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_LosslessDecode)->Unit(benchmark::kMillisecond);

void BM_DracoEncode(benchmark::State& state) {
  Setup& s = setup();
  if (!s.ok) return state.SkipWithError("no bunny");
  for (auto _ : state) {
    Result<DracoEncoding> d = draco_encode(s.mesh, 12, 10);
    benchmark::DoNotOptimize(d);
  }
  state.counters["triangles/s"] = benchmark::Counter(static_cast<double>(s.mesh.num_triangles()),
                                                     benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_DracoEncode)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  print_summary();
  print_cad_table();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
