// Peak heap memory of the codecs, per triangle: lossless encode (per input triangle), decode
// (per output triangle), and the live heap across repeated encodes in one process (the viewer
// re-encodes on every slider change: it must not grow). Issue 5 goals: at most 300 bytes per
// input triangle while encoding, no growth.
//
// Counts every operator new / delete of the process (replaced below), so the figures are exact
// heap bytes requested, not page-granular RSS; the RSS high-water mark is printed too.
//
//   sww_memory_bench [MESH ...]   (default: the bunny from SWW_MODELS_DIR)
#include <malloc.h>
#include <sys/resource.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include "bench_support.h"
#include "codec/lossless_codec.h"
#include "codec/stream_decoder.h"
#include "mesh/mesh_io.h"
#include "support/heap_counter.h"

namespace {

// Resets the peak to the current live size and returns that baseline.
size_t start_measure() {
  sww::heap::peak.store(sww::heap::live.load());
  return sww::heap::live.load();
}

long max_rss_kb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> paths;
  for (int i = 1; i < argc; ++i) paths.emplace_back(argv[i]);
  if (paths.empty()) {
    paths.push_back(sww::bench::model_path("glmark2-bunny.obj"));
  }
  constexpr int kRepeats = 20;
  for (const std::string& path : paths) {
    sww::Result<sww::IndexedMesh> mesh = sww::load_mesh(path, sww::LoadOptions{}, nullptr);
    if (!mesh.is_ok()) {
      std::fprintf(stderr, "sww_memory_bench: %s\n", mesh.status().message().c_str());
      return 1;
    }
    const auto triangles = static_cast<double>(mesh->num_triangles());

    // Encode: peak above what the caller holds (the input mesh), output included.
    size_t base = start_measure();
    sww::Result<std::vector<uint8_t>> file = sww::encode_lossless(*mesh, {});
    const size_t encode_peak = sww::heap::peak.load() - base;
    if (!file.is_ok()) {
      std::fprintf(stderr, "sww_memory_bench: %s\n", file.status().message().c_str());
      return 1;
    }

    // Decode: peak above the input file, the decoded mesh included.
    base = start_measure();
    sww::Result<sww::IndexedMesh> decoded = sww::decode_swg(*file);
    const size_t decode_peak = sww::heap::peak.load() - base;
    const auto out_triangles = static_cast<double>(decoded.is_ok() ? decoded->num_triangles() : 0);
    decoded = sww::Status(sww::StatusCode::kCancelled, "released");

    // Repeated encodes: the live heap after each must come back to where it started.
    file = sww::Status(sww::StatusCode::kCancelled, "released");
    const size_t live_before = sww::heap::live.load();
    size_t live_max = live_before;
    for (int r = 0; r < kRepeats; ++r) {
      sww::Result<std::vector<uint8_t>> again = sww::encode_lossless(*mesh, {});
      again = sww::Status(sww::StatusCode::kCancelled, "released");
      live_max = std::max(live_max, sww::heap::live.load());
    }
    const long growth = static_cast<long>(sww::heap::live.load()) - static_cast<long>(live_before);

    std::printf("%s: %.0f triangles\n", path.c_str(), triangles);
    std::printf("  encode peak  %8.1f KB  %6.1f bytes per input triangle   (goal <= 300)\n",
                static_cast<double>(encode_peak) / 1024,
                static_cast<double>(encode_peak) / triangles);
    std::printf("  decode peak  %8.1f KB  %6.1f bytes per output triangle\n",
                static_cast<double>(decode_peak) / 1024,
                out_triangles > 0 ? static_cast<double>(decode_peak) / out_triangles : 0.0);
    std::printf("  %d more encodes: live heap %+ld bytes, largest leftover %zu   (goal 0)\n",
                kRepeats, growth, live_max - live_before);
    std::printf("  process RSS high-water mark %ld KB\n", max_rss_kb());
  }
  return 0;
}
