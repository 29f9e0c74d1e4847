// Shared subcommand helpers (see cli_common.h).
#include "cli_common.h"

#include <cstdio>
#include <glm/geometric.hpp>

#include "sww.h"

namespace sww::cli {

Result<IndexedMesh> load_input(const std::string& path, bool repair, bool quiet,
                               MeshReport* report) {
  LoadOptions options;
  options.repair = repair;
  MeshReport local;
  MeshReport* r = report != nullptr ? report : &local;
  Result<IndexedMesh> mesh = load_mesh(path, options, r);
  if (mesh.is_ok() && !quiet) {
    for (const std::string& warning : r->warnings) {
      std::fprintf(stderr, "swingwrapper: warning: %s: %s\n", path.c_str(), warning.c_str());
    }
  }
  return mesh;
}

}  // namespace sww::cli
