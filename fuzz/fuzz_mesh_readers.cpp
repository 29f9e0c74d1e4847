// Fuzzes load_mesh(), the mesh readers with their pre-checks: OBJ, PLY (ASCII, binary, faces or
// triangle strips), OFF and STL, and glTF through tinygltf. The first byte picks the format (the
// file's extension: bit 3 set for glTF, bit 0 then .glb or .gltf; else bits 0-1) and bit 2 the
// repairing path; the rest is the file, written to a scratch file because the readers take a
// path. Any result is
// fine except a crash, a hang, a sanitizer report, an error without a message, or a loaded
// mesh that indexes missing vertices or holds a non-finite coordinate.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "fuzz_common.h"
#include "mesh/mesh_io.h"

namespace {

const std::string& scratch_stem() {
  static const std::string stem = [] {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir != nullptr && *dir != '\0' ? dir : "/tmp") + "/sww_fuzz_mesh_" +
           std::to_string(getpid());
  }();
  return stem;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  static const char* const kExtensions[] = {".obj", ".ply", ".off", ".stl"};
  const char* extension =
      (data[0] & 8) != 0 ? ((data[0] & 1) != 0 ? ".glb" : ".gltf") : kExtensions[data[0] % 4];
  const std::string path = scratch_stem() + extension;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return 0;
  const size_t written = std::fwrite(data + 1, 1, size - 1, f);
  std::fclose(f);
  if (written != size - 1) return 0;
  sww::LoadOptions options;
  options.repair = (data[0] & 4) != 0;  // both the strict and the repairing path
  sww::Result<sww::IndexedMesh> mesh = sww::load_mesh(path, options, nullptr);
  std::remove(path.c_str());
  if (mesh.is_ok()) {
    sww::fuzz::check_mesh(mesh->positions, mesh->triangles, true);
  } else if (mesh.status().message().empty()) {
    sww::fuzz::fail("an error without a message");
  }
  return 0;
}
