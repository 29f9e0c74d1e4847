// Helpers shared by the subcommands: loading input meshes with their warnings, timing.
#pragma once

#include <chrono>
#include <string>

#include "sww.h"

namespace sww::cli {

// Loads a mesh (with --repair when asked); prints the loader's warnings to stderr unless
// `quiet`. The report, when given, receives the counts.
Result<IndexedMesh> load_input(const std::string& path, bool repair, bool quiet,
                               MeshReport* report = nullptr);

class Stopwatch {
 public:
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace sww::cli
