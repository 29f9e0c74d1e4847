// swingwrapper measure REF TEST: the surface distance between two meshes (mean, RMS = the
// paper's L2, max = Hausdorff), absolute and in % of REF's bounding box diagonal, in both
// directions and symmetric. Follows the Metro measurement the SwingWrapper paper reports
// (core/metrics/surface_distance.h).
#include <chrono>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_common.h"
#include "command.h"
#include "sww.h"

namespace sww::cli {
namespace {

struct MeasureArgs {
  std::string ref_path;
  std::string test_path;
  bool json = false;
  bool repair = false;
  bool no_weld = false;
  uint64_t samples = 0;
  uint64_t seed = kDefaultMeasureSeed;
  uint32_t threads = 0;
};

void print_table(const MeasureArgs& args, const IndexedMesh& ref, const IndexedMesh& test,
                 const SurfaceDistance& d, double load_seconds) {
  std::printf("reference  %s (%zu triangles)\n", args.ref_path.c_str(), ref.num_triangles());
  std::printf("test       %s (%zu triangles)\n", args.test_path.c_str(), test.num_triangles());
  std::printf("diagonal   %.6g (reference bounding box)\n\n", d.diagonal);
  std::printf("%-10s %12s %12s %12s %10s %10s %10s %10s\n", "direction", "mean", "RMS (L2)",
              "max (H)", "mean %", "RMS %", "max %", "samples");
  const std::pair<const char*, const DistanceStats*> rows[] = {
      {"forward", &d.forward}, {"backward", &d.backward}, {"symmetric", &d.symmetric}};
  for (const auto& [name, s] : rows) {
    std::printf("%-10s %12.6g %12.6g %12.6g %10.5f %10.5f %10.5f %10llu\n", name, s->mean, s->rms,
                s->max, s->mean_pct, s->rms_pct, s->max_pct,
                static_cast<unsigned long long>(s->samples));
  }
  std::printf(
      "\nforward: samples on the reference measured against the test mesh; backward: "
      "the reverse\n");
  std::printf("time: load %.3f s, BVH %.3f s, forward %.3f s, backward %.3f s\n", load_seconds,
              d.timings.build_seconds, d.timings.forward_seconds, d.timings.backward_seconds);
}

void run_measure(const MeasureArgs& args) {
  // Load both meshes.
  const auto start = std::chrono::steady_clock::now();
  LoadOptions load_options;
  load_options.repair = args.repair;
  load_options.weld = !args.no_weld;
  Result<IndexedMesh> ref = load_mesh(args.ref_path, load_options, nullptr);
  if (!ref) return fail(ref.status().message());
  Result<IndexedMesh> test = load_mesh(args.test_path, load_options, nullptr);
  if (!test) return fail(test.status().message());
  const double load_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // Measure.
  MeasureOptions options;
  options.samples_per_direction = args.samples;
  options.seed = args.seed;
  options.num_threads = args.threads;
  Result<SurfaceDistance> d = measure_surface_distance(*ref, *test, options);
  if (!d) {
    const std::string& message = d.status().message();
    if (message.rfind("reference mesh", 0) == 0) return fail(args.ref_path + ": " + message);
    if (message.rfind("test mesh", 0) == 0) return fail(args.test_path + ": " + message);
    return fail(message);
  }

  // Report.
  if (!args.json) return print_table(args, *ref, *test, *d, load_seconds);
  nlohmann::json j = distance_json(*d);
  j["timings"]["load_seconds"] = load_seconds;
  print_json(j);
}

void setup_measure(CLI::App& app) {
  auto args = std::make_shared<MeasureArgs>();
  CLI::App* cmd = app.add_subcommand(
      "measure", "Surface distance between two meshes: mean, RMS (L2) and max (Hausdorff)");
  cmd->add_option("REF", args->ref_path, "Reference mesh (OBJ, PLY, OFF, STL, glTF)")->required();
  cmd->add_option("TEST", args->test_path, "Mesh to compare with the reference")->required();
  cmd->add_flag("--json", args->json, "Print one JSON object instead of a table");
  cmd->add_option("--samples", args->samples,
                  "Area samples per direction (default: max(200000, 10 x triangles))")
      ->check(CLI::Range(uint64_t{1}, kMaxSamples));
  cmd->add_option("--seed", args->seed, "Seed of the sampling (same seed, same result)");
  cmd->add_option("--threads", args->threads, "Worker threads (default: all cores)");
  cmd->add_flag("--repair", args->repair,
                "Load non-manifold meshes by splitting vertices and dropping faces");
  add_no_weld_flag(cmd, &args->no_weld);
  cmd->callback([args]() { run_measure(*args); });
}

}  // namespace

SWW_REGISTER_COMMAND("measure", setup_measure);

}  // namespace sww::cli
