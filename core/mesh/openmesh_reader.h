// Reading a mesh file with OpenMesh's readers into a raw polygon soup, bypassing OpenMesh's
// topology: its add_face() refuses non-manifold faces quietly, and we want to see and report
// them ourselves. Internal to mesh/: callers use load_mesh() in mesh_io.h.
#pragma once

#include <string>

#include "common/status.h"
#include "mesh/polygon_soup.h"

namespace sww {

// Runs OpenMesh's reader for `path` (chosen by extension). kParseError when OpenMesh reports a
// failure. Serialised by a mutex: OpenMesh's readers are singletons holding per-file state.
// OpenMesh's own error output is muted during the read.
Result<PolygonSoup> read_with_openmesh(const std::string& path);

// The same for the text of a file (OBJ or OFF) given in memory, its format from `path`'s
// extension: how files whose lines end in a CR alone are read once their line ends are LF.
Result<PolygonSoup> read_text_with_openmesh(const std::string& path, const std::string& text);

}  // namespace sww
