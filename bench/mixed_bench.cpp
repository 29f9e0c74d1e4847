// The mixed encoder against quadric decimation + Draco at equal bytes: for each model (the
// shared ones and assets/cad, or the paths given) at 0.1, 0.4, 1, 2, 4 and 8 bits per input
// triangle, the auto file's bytes, modes and symmetric L2, both candidates' L2 (one part), and
// the reference's bytes and L2 (compare.h: decimation + Draco, quantization 6..14); the ratio is
// auto's L2 over the reference's. Budgets below 64 bytes are left out (no file that small holds
// a mesh). Usage: sww_mixed_bench [MODEL...] [--rates 0.1,0.4,...]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "bench_support.h"
#include "compare/compare.h"
#include "mixed/mixed_encoder.h"
#include "sww.h"

namespace sww {
namespace {

constexpr size_t kMinBudget = 64;

std::vector<std::string> default_models() {
  std::vector<std::string> out;
  for (const char* name :
       {"glmark2-bunny.obj", "stanford-bunny.obj", "fandisk.obj", "spot.obj", "rocker-arm.obj",
        "alligator.obj", "beetle-alt.obj", "suzanne.obj", "teapot.obj"}) {
    out.push_back(bench::model_path(name));
  }
  std::vector<std::string> cad;
  for (const auto& entry : std::filesystem::directory_iterator(SWW_ASSETS_DIR "/cad")) {
    if (entry.path().extension() == ".obj") cad.push_back(entry.path().string());
  }
  std::sort(cad.begin(), cad.end());
  out.insert(out.end(), cad.begin(), cad.end());
  return out;
}

std::string modes_of(const MixedEncoding& e) {
  std::string out;
  for (const PartReport& p : e.parts) {
    if (!out.empty()) out += "+";
    out += p.chosen == EncodeMode::kRetile ? "R" : "S";
  }
  return out;
}

void run(const std::string& path, const std::vector<double>& rates) {
  LoadOptions load;
  load.repair = true;
  Result<IndexedMesh> mesh = load_mesh(path, load, nullptr);
  if (!bench::usable(mesh)) return;
  const std::string name = std::filesystem::path(path).stem().string();
  for (double rate : rates) {
    const size_t budget =
        static_cast<size_t>(rate * static_cast<double>(mesh->triangles.size()) / 8.0 + 0.5);
    if (budget < kMinBudget) continue;
    MixedEncodeSettings settings;
    settings.size.target_bytes = budget;
    const auto start = std::chrono::steady_clock::now();
    Result<MixedEncoding> mixed = encode_mixed(*mesh, settings);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    Result<BaselineResult> reference = baseline_at_budget(*mesh, budget, 6, 14);
    std::printf("| %s | %zu | %.1f | %zu |", name.c_str(), mesh->triangles.size(), rate, budget);
    double l2 = 0;
    if (mixed.is_ok()) {
      Result<SurfaceDistance> d = measure_surface_distance(*mesh, mixed->decoded);
      l2 = d.is_ok() ? d->symmetric.rms_pct : 0;
      const PartReport& p = mixed->parts.front();
      auto cell = [](const ModeCandidate& c) {
        char text[48];
        if (c.ok) {
          std::snprintf(text, sizeof text, "%.4f (%.1f s)", c.l2_pct, c.seconds);
        } else {
          std::snprintf(text, sizeof text, "-");
        }
        return std::string(text);
      };
      std::printf(" %zu | %s | %.4f | %s | %s | %.1f |", mixed->file.size(),
                  modes_of(*mixed).c_str(), l2,
                  mixed->parts.size() == 1 ? cell(p.retile).c_str() : "",
                  mixed->parts.size() == 1 ? cell(p.simplify).c_str() : "", seconds);
    } else {
      std::printf(" failed: %s | | | | | |", mixed.status().message().c_str());
    }
    if (reference.is_ok()) {
      std::printf(" %zu | %.4f |", reference->measured.bytes, reference->measured.l2_pct);
      if (mixed.is_ok()) std::printf(" %.2f |", l2 / reference->measured.l2_pct);
    } else {
      std::printf(" nothing fits | |");
    }
    std::printf("\n");
    std::fflush(stdout);
  }
}

}  // namespace
}  // namespace sww

int main(int argc, char** argv) {
  std::vector<std::string> models;
  std::vector<double> rates = {0.1, 0.4, 1, 2, 4, 8};
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--rates" && i + 1 < argc) {
      rates.clear();
      std::stringstream list(argv[++i]);
      std::string item;
      while (std::getline(list, item, ',')) rates.push_back(std::atof(item.c_str()));
    } else {
      models.push_back(arg);
    }
  }
  if (models.empty()) models = sww::default_models();
  std::printf(
      "| model | triangles | b/t | budget | auto bytes | modes | auto L2 %% | retiled L2 %% | "
      "simplified L2 %% | auto s | reference bytes | reference L2 %% | ratio |\n");
  std::printf("|---|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const std::string& m : models) sww::run(m, rates);
  return 0;
}
