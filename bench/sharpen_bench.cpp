// Decoding speed with and without the sharpener (geometry/sharpen.h): fandisk encoded at a few
// sizes, each file decoded whole with sharpening as flagged and off, best of several runs;
// prints output triangles per second and what the sharpener alone costs.
#include <algorithm>
#include <chrono>
#include <cstdio>

#include "bench_support.h"
#include "sww.h"

namespace {

using namespace sww;

// The best wall time of `runs` decodes of `file`, and the triangles it gives.
double best_decode_seconds(const std::vector<uint8_t>& file, const DecodeOptions& options, int runs,
                           size_t* triangles) {
  double best = 1e30;
  for (int r = 0; r < runs; ++r) {
    const auto start = std::chrono::steady_clock::now();
    Result<IndexedMesh> mesh = decode_swg(file, options);
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!mesh.is_ok()) return 0;
    *triangles = mesh->num_triangles();
    best = std::min(best, s);
  }
  return best;
}

}  // namespace

int main() {
  Result<IndexedMesh> mesh = load_mesh(bench::model_path("fandisk.obj"), {}, nullptr);
  if (!bench::usable(mesh)) return 0;
  std::printf("%8s %8s %10s %14s %14s %12s\n", "bytes", "flag", "triangles", "Mtri/s sharp",
              "Mtri/s plain", "sharpen ms");
  for (size_t size : {2000, 8000, 32000}) {
    TargetSizeOptions target;
    target.target_bytes = size;
    Result<TargetSizeResult> r = encode_to_size(*mesh, SwingWrapperEncodeSettings{}, target);
    if (!bench::usable(r)) continue;
    const std::vector<uint8_t>& file = r->best.file;
    size_t sharp_triangles = 0, plain_triangles = 0;
    DecodeOptions on;
    on.sharpen = SharpenMode::kOn;
    DecodeOptions off;
    off.sharpen = SharpenMode::kOff;
    const double sharp = best_decode_seconds(file, on, 7, &sharp_triangles);
    const double plain = best_decode_seconds(file, off, 7, &plain_triangles);
    std::printf("%8zu %8d %10zu %14.2f %14.2f %12.2f\n", file.size(), r->best.stats.sharpen,
                sharp_triangles, sharp > 0 ? sharp_triangles / sharp / 1e6 : 0.0,
                plain > 0 ? plain_triangles / plain / 1e6 : 0.0, (sharp - plain) * 1e3);
  }
  return 0;
}
