// Shared subcommand helpers (see cli_common.h).
#include "cli_common.h"

#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <glm/geometric.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <vector>

#include "command.h"
#include "sww.h"

namespace sww::cli {

Result<IndexedMesh> load_input(const std::string& path, bool repair, bool weld, bool quiet,
                               MeshReport* report) {
  LoadOptions options;
  options.repair = repair;
  options.weld = weld;
  MeshReport local;
  MeshReport* r = report != nullptr ? report : &local;
  Result<IndexedMesh> mesh = load_mesh(path, options, r);
  if (!mesh.is_ok()) return mesh;
  for (const std::string& warning : r->warnings) {
    add_load_note(warning);
    if (!quiet) {
      std::fprintf(stderr, "swingwrapper: warning: %s: %s\n", path.c_str(), warning.c_str());
    }
  }
  return mesh;
}

void add_no_weld_flag(CLI::App* cmd, bool* no_weld) {
  cmd->add_flag("--no-weld", *no_weld,
                "Keep the file's vertices: do not join vertices at the same position (the seams "
                "of per-vertex normals and texture coordinates)");
}

namespace {

// Every sizing signal by its name (geometry/sizing.h).
std::vector<std::string> signal_names() {
  std::vector<std::string> names;
  for (SizingSignal s :
       {SizingSignal::kDerived, SizingSignal::kCodes, SizingSignal::kDerivedSteps}) {
    names.push_back(sizing_signal_name(s));
  }
  return names;
}

}  // namespace

void add_adapt_options(CLI::App* cmd, SizingOptions* adapt) {
  cmd->add_option("--adapt", adapt->strength,
                  "Adaptive edge length: strength 0 (uniform L, default) to 1 (L_g follows the "
                  "decoded curvature as k^(-1/3), graded and clamped)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--adapt-range", adapt->range, "With --adapt: L_g max / min (around L)")
      ->check(CLI::Range(1.1, 8.0))
      ->capture_default_str();
  cmd->add_option("--adapt-grading", adapt->grading,
                  "With --adapt: the largest factor between L_g and its gate's lengths")
      ->check(CLI::Range(1.016, 2.0))
      ->capture_default_str();
  // By name: the signal's values are single bytes, which CLI11 would print raw in its help and
  // its errors.
  cmd->add_option_function<std::string>(
         "--adapt-signal",
         [adapt](const std::string& name) { sizing_signal_from_name(name, &adapt->signal); },
         "With --adapt: where L_g comes from: derived (from the decoded curvature, no side "
         "information) or codes (the encoder sends one code per vertex, -1, 0 or +1 grading "
         "steps, chosen from the input's own curvature) or steps (derived, in whole grading "
         "steps)")
      ->transform(CLI::IsMember(signal_names(), CLI::ignore_case))
      ->default_str(sizing_signal_name(SizingSignal::kDerived));
  cmd->add_option("--adapt-angles", adapt->match_angle_step,
                  "With --adapt: each angle's step fixed (k bits) or matched to L_g (k + 1 bits "
                  "where L_g >= 1.19 L, k - 1 where L_g <= 0.84 L)")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, bool>{{"fixed", false}, {"matched", true}}, CLI::ignore_case))
      ->default_str("fixed");
}

nlohmann::json adapt_json(const RetileResult& r) {
  std::vector<double> l = r.c_lengths;
  if (l.empty()) l.push_back(r.edge_length);
  std::sort(l.begin(), l.end());
  const double median = l[l.size() / 2];
  const double unit = r.edge_length > 0 ? r.edge_length : 1;
  nlohmann::json j = sizing_json(r.sizing);
  j["reference_curvature"] = r.reference_curvature;
  j["length_min"] = l.front();
  j["length_max"] = l.back();
  j["length_median"] = median;
  j["ratio_min"] = l.front() / unit;
  j["ratio_max"] = l.back() / unit;
  j["ratio_median"] = median / unit;
  return j;
}

nlohmann::json memory_json() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  // Linux reports ru_maxrss in kilobytes.
  return {{"peak_rss_bytes", static_cast<int64_t>(usage.ru_maxrss) * 1024}};
}

}  // namespace sww::cli
