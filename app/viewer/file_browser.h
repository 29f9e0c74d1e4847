// The file dialog's model: a directory listing filtered to mesh files, folders first. The ImGui
// drawing lives in the viewer; this part is plain and testable.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sww.h"

namespace sww::viewer {

// True for the extensions load_mesh() reads: .obj, .ply, .off, .stl, .glb, .gltf (any case).
bool is_mesh_file(const std::string& path);

struct BrowserEntry {
  std::string name;  // file name only; ".." for the parent
  bool is_directory = false;
  uintmax_t size_bytes = 0;
};

// Lists `directory`: "..", then sub-folders, then mesh files (others are left out unless
// `show_all`), each group sorted by name; hidden entries (leading dot) are left out.
// kIoError when the folder cannot be read.
Result<std::vector<BrowserEntry>> list_directory(const std::string& directory, bool show_all);

}  // namespace sww::viewer
