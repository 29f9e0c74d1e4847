// sww_make_assets: writes the project's test meshes into assets/ (or the folder given), the
// same bytes on every run, and prints what each file holds.
//
// Usage: sww_make_assets [OUTPUT_DIR]   (default: the source tree's assets/)
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "asset_files.h"
#include "asset_topology.h"
#include "common/file_io.h"

int main(int argc, char** argv) {
  if (argc > 2) {
    std::fprintf(stderr, "usage: %s [OUTPUT_DIR]\n", argv[0]);
    return 2;
  }
  const std::filesystem::path out_dir = argc == 2 ? argv[1] : SWW_ASSETS_SOURCE_DIR;
  // Write every file.
  for (const sww::assets::AssetFile& file : sww::assets::asset_files()) {
    const std::filesystem::path path = out_dir / file.path;
    std::error_code error;
    std::filesystem::create_directories(path.parent_path(), error);
    const std::vector<uint8_t> bytes(file.contents.begin(), file.contents.end());
    const sww::Status status = sww::write_file_atomic(path.string(), bytes);
    if (!status.is_ok()) {
      std::fprintf(stderr, "sww_make_assets: error: %s: %s\n", path.string().c_str(),
                   status.message().c_str());
      return 1;
    }
    std::printf("%-32s %8zu bytes\n", file.path.c_str(), file.contents.size());
  }
  // Report the topology of the meshes.
  std::printf("\n%-32s %9s %6s %6s %6s %6s\n", "mesh", "triangles", "genus", "loops", "comps",
              "nm-v");
  for (const sww::assets::AssetMesh& m : sww::assets::asset_meshes()) {
    const sww::Result<sww::assets::TopologySummary> t = sww::assets::summarize_topology(m.mesh);
    if (!t) {
      std::printf("%-32s %9zu  (%s)\n", m.path.c_str(), m.mesh.triangles.size(),
                  t.status().message().c_str());
      continue;
    }
    std::printf("%-32s %9u %6lld %6u %6u %6u\n", m.path.c_str(), t->faces,
                static_cast<long long>(t->genus), t->boundary_loops, t->components,
                t->non_manifold_vertices);
  }
  return 0;
}
