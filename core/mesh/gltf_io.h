// glTF 2.0 output and input of triangle meshes (internal to mesh/; save_mesh() and load_mesh()
// in mesh_io.h dispatch here on .glb and .gltf). Only gltf_*.cpp include tiny_gltf.h, so that
// the rest of the project does not pay for the heavy header.
//
// Writing: one buffer, one mesh with one TRIANGLES primitive, one node, one scene. POSITION is a
// FLOAT VEC3 accessor with min/max (the positions rounded to float: glTF has no double
// attribute, so the output is lossy); indices are UNSIGNED_SHORT below 65536 vertices and
// UNSIGNED_INT otherwise (the largest value of each type is reserved for primitive restart).
// .glb carries the buffer in its BIN chunk, .gltf as a base64 data URI: one self-contained file.
//
// Reading (gltf_scene.cpp, gltf_accessors.cpp, gltf_draco.cpp): the default scene (or every
// root node when there is none; every mesh once when there are no nodes) down the node tree,
// each node's mesh placed by its transforms (each placement a component of its own; a mirroring
// one keeps the faces outward), every TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN primitive;
// POINTS and LINES primitives are skipped with a warning. POSITION may be FLOAT or, as
// KHR_mesh_quantization allows, an integer type, normalized or not; sparse accessors are read;
// KHR_draco_mesh_compression primitives are decoded by Draco and EXT_meshopt_compression
// buffer views by meshoptimizer. Required extensions that change no position (materials,
// textures, lights) are ignored with a warning; any other is refused with kUnsupported naming
// it. External URIs must stay in the file's folder: absolute paths, ".." climbing out and
// symbolic links leading out are refused with kUnsupported; images are never read. Malformed
// files fail with kParseError naming the element.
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

namespace gltf {

// When `bytes` (a .gltf, or a .glb when `binary`) has primitives with KHR_draco_mesh_compression
// and indices, writes to `out` the file without those primitives' "indices" (tinygltf refuses
// their accessors, which have no bufferView) and returns true; false leaves `out` alone.
bool without_draco_indices(const std::vector<uint8_t>& bytes, bool binary,
                           std::vector<uint8_t>& out);

}  // namespace gltf

}  // namespace sww
