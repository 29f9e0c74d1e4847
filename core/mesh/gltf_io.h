// glTF 2.0 output and input of triangle meshes (internal to mesh/; save_mesh() and load_mesh()
// in mesh_io.h dispatch here on .glb and .gltf). The only file that includes tiny_gltf.h, so that
// the rest of the project does not pay for the heavy header.
//
// Writing: one buffer, one mesh with one TRIANGLES primitive, one node, one scene. POSITION is a
// FLOAT VEC3 accessor with min/max (the positions rounded to float: glTF has no double
// attribute, so the output is lossy); indices are UNSIGNED_SHORT below 65536 vertices and
// UNSIGNED_INT otherwise (the largest value of each type is reserved for primitive restart).
// .glb carries the buffer in its BIN chunk, .gltf as a base64 data URI: one self-contained file.
//
// Reading: every primitive of every mesh whose mode is TRIANGLES, TRIANGLE_STRIP or
// TRIANGLE_FAN, in file order, with any index type (or none); POINTS and LINES primitives are
// skipped with a warning. Nodes and their transforms are ignored: vertices are taken as the mesh
// stores them, and a mesh used by two nodes is read once. Files requiring an extension (Draco,
// mesh quantization, ...), sparse accessors and attributes other than FLOAT VEC3 POSITION data are
// refused with kUnsupported; malformed files with kParseError naming the element.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/status.h"
#include "mesh/indexed_mesh.h"
#include "mesh/polygon_soup.h"

namespace sww {

// The bytes of a .glb (`binary`) or .gltf file holding `mesh`, which must be saveable (indices
// in range, finite coordinates, fewer than 2^31 vertices) and have a triangle. Fails with
// kInvalidArgument for an empty mesh or one whose buffer exceeds glTF's 32-bit sizes.
Result<std::vector<uint8_t>> encode_gltf(const IndexedMesh& mesh, bool binary);

// The triangles of the glTF file `bytes` (.glb when `binary`), read from `path`: external buffer
// URIs of a .gltf resolve against the file's folder. Positions are the file's floats widened to
// double; indices are checked against each primitive's vertex count. `warnings` receives one
// sentence per skipped primitive or loader warning. Messages do not name `path`.
Result<PolygonSoup> read_gltf(const std::string& path, const std::vector<uint8_t>& bytes,
                              bool binary, std::vector<std::string>& warnings);

}  // namespace sww
