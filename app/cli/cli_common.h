// Helpers shared by the subcommands: loading input meshes with their warnings, timing.
#pragma once

#include <CLI/CLI.hpp>
#include <chrono>
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "sww.h"

namespace sww::cli {

// Loads a mesh (with --repair when asked; welded unless `weld` is false, --no-weld); prints the
// loader's warnings to stderr unless `quiet`, and records them for --json (add_load_note()).
// The report, when given, receives the counts.
Result<IndexedMesh> load_input(const std::string& path, bool repair, bool weld, bool quiet,
                               MeshReport* report = nullptr);

// --no-weld for the commands that load meshes: `*no_weld` is set when given.
void add_no_weld_flag(CLI::App* cmd, bool* no_weld);

// --adapt STRENGTH, --adapt-range R and --adapt-grading G (RetileOptions::adapt) for the
// commands that retile; the reference curvature is left to retile().
void add_adapt_options(CLI::App* cmd, SizingOptions* adapt);

// The sizing field of a retiling for --json: its parameters (sizing_json(), report/reports.h) and
// L_g (min, max, median over the C vertices), in model units and as a ratio to L.
nlohmann::json adapt_json(const RetileResult& result);

// The process's peak resident set so far (getrusage's ru_maxrss), in bytes, for --json:
// {"peak_rss_bytes": N}. Taken when called, so call it as the command's report is printed.
nlohmann::json memory_json();

class Stopwatch {
 public:
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace sww::cli
