// The sharpener (sharpen/sharpen.h): first its decoding speed (fandisk encoded at a few sizes,
// each file decoded whole with sharpening as flagged and off, best of several runs: output
// triangles per second and what the sharpener alone costs), then its effect on generated
// CAD-like parts (assets/cad, written by sww_make_assets) and fandisk: the symmetric L2 of the
// same retiling with the lift fitted alone (no sharpening), the file after its sharpening and
// after its denoising (the file as decoded), the last against the first, and the L2 of decimation +
// Draco at the same byte budget (compare/compare.h), as a Markdown table.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#include "bench_support.h"
#include "compare/compare.h"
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

// The symmetric L2 (% of the diagonal) of `decoded` against `mesh`; < 0 on failure.
double l2_pct(const IndexedMesh& mesh, const IndexedMesh& decoded) {
  Result<SurfaceDistance> d = measure_surface_distance(mesh, decoded);
  return d.is_ok() ? d->symmetric.rms_pct : -1;
}

// One row per size of the CAD table for `name`.
void cad_rows(const std::string& name, const std::string& path) {
  Result<IndexedMesh> mesh = load_mesh(path, {}, nullptr);
  if (!bench::usable(mesh)) return;
  for (size_t size : {2000, 4000, 8000}) {
    TargetSizeOptions target;
    target.target_bytes = size;
    Result<TargetSizeResult> r = encode_to_size(*mesh, SwingWrapperEncodeSettings{}, target);
    if (!r.is_ok()) {
      std::printf("| %s | %zu | retiling failed: %s | | | | |\n", name.c_str(), size,
                  r.status().message().c_str());
      continue;
    }
    const std::vector<uint8_t>& file = r->best.file;
    const SwingWrapperEncodeStats& st = r->best.stats;
    // Unsharpened: the same retiling with the lift the encoder fits when it neither sharpens
    // nor denoises (a file that sharpens may drop the lift); then the file's own steps,
    // sharpened and denoised (the file as decoded).
    SwingWrapperEncodeSettings lift_only;
    lift_only.auto_sharpen = false;
    lift_only.auto_denoise = false;
    SwingWrapperEncodeOptions codec;
    SharpenFit no_sharpen;
    DenoiseFit no_denoise;
    if (!fit_last_steps(*mesh, lift_only, r->best.retiled, codec, &no_sharpen, &no_denoise).is_ok())
      continue;
    const IndexedMesh lifted = decoded_mesh(r->best.retiled, codec.lift, 0, 0);
    const IndexedMesh sharpened = decoded_mesh(r->best.retiled, st.lift, st.sharpen, 0);
    Result<IndexedMesh> delivered = decode_swg(file);
    if (!delivered.is_ok()) continue;
    const double plain = l2_pct(*mesh, lifted), sharp = l2_pct(*mesh, sharpened);
    const double last = l2_pct(*mesh, *delivered);
    Result<BaselineResult> base = baseline_at_budget(*mesh, file.size());
    char base_text[64] = "(no fit)";
    if (base.is_ok()) {
      std::snprintf(base_text, sizeof base_text, "%.4f (%zu tri)", base->measured.l2_pct,
                    base->measured.triangles);
    }
    std::printf("| %s | %zu | %d / %d | %zu -> %zu | %.4f | %.4f | %.4f | %.2fx | %s |\n",
                name.c_str(), file.size(), st.sharpen, st.denoise, lifted.num_triangles(),
                sharpened.num_triangles(), plain, sharp, last, plain > 0 ? last / plain : 0.0,
                base_text);
  }
}

void cad_table() {
  std::printf("\nsymmetric L2 in %% of the diagonal, against the input\n");
  std::printf(
      "| part | bytes | flags | triangles | unsharpened | sharpened | denoised | ratio | "
      "decimation + Draco |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  const std::string cad = std::string(SWW_ASSETS_DIR) + "/cad/";
  for (const char* name :
       {"chamfered_box", "fan_cylinder", "plate_g20", "bracket_g4", "sliver_slab"}) {
    cad_rows(name, cad + name + ".obj");
  }
  cad_rows("fandisk", bench::model_path("fandisk.obj"));
}

}  // namespace

int main() {
  Result<IndexedMesh> mesh = load_mesh(bench::model_path("fandisk.obj"), {}, nullptr);
  if (!bench::usable(mesh)) {
    cad_table();
    return 0;
  }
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
  cad_table();
  return 0;
}
