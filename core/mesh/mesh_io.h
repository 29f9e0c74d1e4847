// Loading meshes from OBJ, PLY (ASCII and binary), OFF, STL (ASCII and binary) and glTF (.glb,
// .gltf) into a validated IndexedMesh, and saving OBJ, PLY, OFF and glTF.
//
// Loading: OBJ, STL and PLY are read by our own readers (mesh_precheck.h, ply_reader.h) in one
// pass over the file in memory, checking its structure as they go, into a raw polygon soup (no
// OpenMesh topology, so that non-manifold input reaches our validation); OFF is pre-checked,
// then read by OpenMesh's reader. Then triangulation of polygons and validate_mesh()
// (mesh_validate.h). Coordinates are rounded to single precision, as OpenMesh's readers read
// them (and so as every earlier version loaded them): floats widened to double. glTF goes
// through tinygltf (gltf_io.h: the scene's triangle primitives placed by their node transforms).
// Saving uses our own writers, and tinygltf's for glTF.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "common/status.h"
#include "mesh/indexed_mesh.h"
#include "mesh/mesh_validate.h"

namespace sww {

struct LoadOptions {
  // See ValidateOptions::repair: split non-manifold vertices and drop the faces that cannot be
  // kept instead of refusing the file.
  bool repair = false;
  // See ValidateOptions::weld: vertices at exactly the same position become one (the seams of
  // per-vertex normals and UVs), except where that would spoil an edge. Off keeps the file's
  // vertices (`--no-weld`; `encode --lossless` keeps them unless given `--weld`).
  bool weld = true;
};

// Loads the mesh at `path`; the format comes from the extension (.obj, .ply, .off, .stl, .glb,
// .gltf, any case). Every message starts with `path: `. Fails with
//   kUnsupported   unknown extension, binary OFF, coordinates beyond single-precision range,
//                  glTF requiring an extension that changes positions and is not read, or
//                  referring to a file outside its folder;
//   kIoError       missing or unreadable file;
//   kParseError    empty, malformed or truncated file ("header declares 34835 vertices, file ends
//                  after 1200"), OpenMesh reading fewer elements than an OFF file declares, a glTF
//                  accessor running past its buffer ("mesh 0 primitive 1: accessor 3 ...");
//   kInvalidMesh   no faces, NaN or infinite coordinates, bad indices, and what validate_mesh()
//                  refuses (non-manifold input without `options.repair`, non-orientable parts).
// Face numbers in the loader's own messages count the file's polygons; those from validation
// count triangles after triangulation. `report` may be null; it is filled as far as loading got.
// OFF files: not reentrant with other users of OpenMesh's readers in the process (they are
// serialised among load_mesh() calls).
Result<IndexedMesh> load_mesh(const std::string& path, const LoadOptions& options,
                              MeshReport* report);

enum class PlyEncoding { kBinaryLittleEndian, kAscii };
enum class PlyPrecision { kDouble, kFloat };

struct SaveOptions {
  PlyEncoding ply_encoding = PlyEncoding::kBinaryLittleEndian;
  // Coordinates in binary PLY. kDouble round-trips every double exactly; kFloat halves the
  // size and rounds to the nearest float. Text formats always write the shortest decimal that
  // reads back as the same double.
  PlyPrecision ply_precision = PlyPrecision::kDouble;
  // Optional, one entry per triangle, PLY only: written as the int32 face property
  // "triangloid" and as the uchar face properties red, green and blue.
  std::vector<int32_t> face_ids;
  std::vector<std::array<uint8_t, 3>> face_colors;
};

// Writes `mesh` to `path` as OBJ, PLY, OFF, binary glTF (.glb) or JSON glTF with the buffer
// embedded as a base64 data URI (.gltf) by extension, through write_file_atomic(), so a failed
// save leaves an existing file untouched. glTF stores positions as floats: rounded, unlike the
// other formats (see gltf_io.h for the layout). Fails with kUnsupported for another extension,
// kInvalidArgument for a bad mesh (index out of range, non-finite coordinate, no triangle for
// glTF) or options (face ids or colours of the wrong length, or given for a format other than
// PLY), kIoError when writing fails.
Status save_mesh(const std::string& path, const IndexedMesh& mesh, const SaveOptions& options = {});

}  // namespace sww
