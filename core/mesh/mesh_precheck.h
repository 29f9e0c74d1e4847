// Structural checks of mesh files, and the OBJ and STL readers built on them. The checks were
// written for OpenMesh's readers, which trust header counts, loop up to them on a failed stream,
// read single precision, drop unparsable OBJ vertex lines (shifting every later index) and merge
// repeated face indices, all without an error; they refuse what those readers would misread,
// naming the line. OpenMesh now reads only OFF files; OBJ and STL are read by the checks' own
// walks (read_obj(), read_stl()) and PLY by read_ply() (ply_reader.h), with the same messages.
// Internal to mesh/: callers use load_mesh() in mesh_io.h.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "common/status.h"
#include "mesh/polygon_soup.h"

namespace sww {

enum class MeshFormat { kObj, kPly, kOff, kStl };

// What the file promises, to compare with what OpenMesh delivers.
struct DeclaredCounts {
  size_t vertices = 0;
  size_t faces = 0;
  bool vertices_known = true;  // false for STL, whose reader merges corners by position
  // A PLY file that OpenMesh's reader would refuse or misread (triangle strips, list properties
  // other than the face's vertex indices, ...): read it with read_ply() (ply_reader.h), which
  // checks its body as it reads. Only the header is checked here then, and `faces` is the face
  // element's count (0 for triangle strips alone).
  bool own_ply_reader = false;
};

// Checks `bytes` (the whole file) as `format`. Errors, naming the line or record:
// kParseError for malformed or truncated files ("header declares 34835 vertices, file ends
// after 1200"), kInvalidMesh for NaN or infinite coordinates and bad OBJ/OFF/PLY-ASCII face
// indices, kUnsupported for variants OpenMesh would misread (binary OFF, coordinates outside
// single-precision range). Bounded by the file size whatever the header claims; allocates
// nothing proportional to it.
Result<DeclaredCounts> precheck_mesh_file(MeshFormat format, const std::vector<uint8_t>& bytes);

namespace scan {

// The walkers precheck_mesh_file() dispatches to, one file each (precheck_obj.cpp, ...).
Result<DeclaredCounts> precheck_obj(std::string_view text);
Result<DeclaredCounts> precheck_ply(const std::vector<uint8_t>& bytes);
Result<DeclaredCounts> precheck_off(std::string_view text);
// ASCII or binary, told apart as OpenMesh does.
Result<DeclaredCounts> precheck_stl(const std::vector<uint8_t>& bytes);

// The OBJ and STL readers: the pre-check's walk, which also keeps the vertices and polygons as
// it goes (one pass), with the pre-check's errors. Coordinates are read as OpenMesh's readers
// read them, rounded once to float. STL corners at the same position (as OpenMesh compares
// them: within FLT_MIN, so +0 and -0 alike) become one vertex, in order of first use; a facet
// whose corners so merge keeps its repeated indices (load_mesh() drops it).
Result<PolygonSoup> read_obj(std::string_view text);
Result<PolygonSoup> read_stl(const std::vector<uint8_t>& bytes);

}  // namespace scan

}  // namespace sww
