// The simplification path (core/simplify) against the decimation baseline (compare/compare.h),
// as two Markdown tables over the bunny, fandisk, rocker-arm, spot and the generated CAD parts
// (assets/cad):
//   (a) at equal triangle count (the count decimate_quadric reaches at 1/4, 1/16 and 1/64 of the
//       vertices): symmetric L2 of simplify_quadric and of decimate_quadric, and the CPU time of
//       each (both single-threaded);
//   (b) at budgets of 0.1, 0.4, 1, 2, 4 and 8 bits per input triangle: bytes, triangles,
//       quantization and L2 of encode_sequence_to_size (qp 6..16, one simplification per model)
//       and of baseline_at_budget (decimation + Draco, qp 8..14), and the L2 ratio.
// L2 is in % of the input's bounding-box diagonal, measured by measure_surface_distance with
// its defaults, as compare measures.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "bench_support.h"
#include "compare/compare.h"
#include "simplify/encode_simplified.h"
#include "simplify/simplify_quadric.h"
#include "sww.h"

namespace {

using namespace sww;

struct Model {
  std::string name;
  IndexedMesh mesh;
};

double cpu_seconds() {
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

double l2_pct(const IndexedMesh& ref, const IndexedMesh& test) {
  Result<SurfaceDistance> d = measure_surface_distance(ref, test);
  return d.is_ok() ? d->symmetric.rms_pct : -1;
}

std::vector<Model> load_models() {
  std::vector<Model> models;
  auto add = [&](const std::string& name, const std::string& path) {
    Result<IndexedMesh> mesh = load_mesh(path, {}, nullptr);
    if (!mesh.is_ok()) {
      std::printf("skipping %s: %s\n", name.c_str(), mesh.status().message().c_str());
      return;
    }
    models.push_back({name, std::move(*mesh)});
  };
  const std::string bunny = "/usr/share/glmark2/models/bunny.obj";
  add("bunny", std::filesystem::exists(bunny) ? bunny : bench::model_path("glmark2-bunny.obj"));
  for (const char* name : {"fandisk", "rocker-arm", "spot"}) {
    add(name, bench::model_path((std::string(name) + ".obj").c_str()));
  }
  std::vector<std::filesystem::path> parts;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(SWW_ASSETS_DIR) + "/cad")) {
    if (entry.path().extension() == ".obj") parts.push_back(entry.path());
  }
  std::sort(parts.begin(), parts.end());
  for (const auto& p : parts) add(p.stem().string(), p.string());
  return models;
}

void equal_count_table(const std::vector<Model>& models) {
  std::printf(
      "\n(a) equal triangle count: symmetric L2 %% of the diagonal, CPU ms\n"
      "| model | input | share | triangles | simplify_quadric | decimate_quadric | ratio | "
      "ms | ms decimation |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const Model& m : models) {
    for (size_t divisor : {4, 16, 64}) {
      double start = cpu_seconds();
      Result<IndexedMesh> reference = decimate_quadric(m.mesh, m.mesh.num_vertices() / divisor);
      const double reference_s = cpu_seconds() - start;
      if (!bench::usable(reference)) continue;
      SimplifyOptions options;
      options.target_triangles = reference->num_triangles();
      start = cpu_seconds();
      Result<IndexedMesh> ours = simplify_quadric(m.mesh, options);
      const double ours_s = cpu_seconds() - start;
      if (!bench::usable(ours)) continue;
      const double l2_ours = l2_pct(m.mesh, *ours), l2_ref = l2_pct(m.mesh, *reference);
      char count[48];
      if (ours->num_triangles() == reference->num_triangles()) {
        std::snprintf(count, sizeof count, "%zu", ours->num_triangles());
      } else {
        std::snprintf(count, sizeof count, "%zu / %zu", ours->num_triangles(),
                      reference->num_triangles());
      }
      std::printf("| %s | %zu | 1/%zu | %s | %.5f | %.5f | %.3f | %.1f | %.1f |\n", m.name.c_str(),
                  m.mesh.num_triangles(), divisor, count, l2_ours, l2_ref,
                  l2_ref > 0 ? l2_ours / l2_ref : 0.0, ours_s * 1e3, reference_s * 1e3);
    }
  }
}

void budget_table(const std::vector<Model>& models) {
  std::printf(
      "\n(b) at a byte budget: simplification + lossless coder (qp 6..16) vs decimation + Draco "
      "(qp 8..14); L2 %% of the diagonal\n"
      "| model | bits/tri | budget | bytes | triangles | q | L2 | Draco bytes | triangles | q | L2 "
      "| L2 ratio |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const Model& m : models) {
    Result<SimplificationSequence> sequence = SimplificationSequence::build(m.mesh, {});
    if (!bench::usable(sequence)) continue;
    for (double bits : {0.1, 0.4, 1.0, 2.0, 4.0, 8.0}) {
      const auto budget =
          static_cast<size_t>(std::ceil(bits * static_cast<double>(m.mesh.num_triangles()) / 8));
      Result<SimplifiedEncoding> ours = encode_sequence_to_size(*sequence, budget);
      Result<BaselineResult> base = baseline_at_budget(m.mesh, budget);
      char ours_text[96] = "no fit | | |", base_text[96] = "no fit | | |";
      if (ours.is_ok()) {
        std::snprintf(ours_text, sizeof ours_text, "%zu | %zu | %d | %.5f", ours->file.size(),
                      ours->triangles, ours->quantization_bits, ours->l2_pct);
      }
      if (base.is_ok()) {
        std::snprintf(base_text, sizeof base_text, "%zu | %zu | %d | %.5f", base->measured.bytes,
                      base->measured.triangles, base->quantization_bits, base->measured.l2_pct);
      }
      char ratio[32] = "";
      if (ours.is_ok() && base.is_ok() && base->measured.l2_pct > 0) {
        std::snprintf(ratio, sizeof ratio, "%.3f", ours->l2_pct / base->measured.l2_pct);
      }
      std::printf("| %s | %.1f | %zu | %s | %s | %s |\n", m.name.c_str(), bits, budget, ours_text,
                  base_text, ratio);
      std::fflush(stdout);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  // "a" or "b" runs one table; both by default.
  const std::string only = argc > 1 ? argv[1] : "";
  const std::vector<Model> models = load_models();
  if (only.empty() || only == "a") equal_count_table(models);
  if (only.empty() || only == "b") budget_table(models);
  return 0;
}
