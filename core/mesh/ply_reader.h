// Our own PLY reader, for every PLY file (internal to mesh/: callers use load_mesh() in
// mesh_io.h), including the variants OpenMesh's PLY reader, which loaded the others before,
// refuses or misreads:
//   - faces stored as triangle strips: a `tristrips` element whose `vertex_indices` list holds
//     strips separated by -1, as in the scans of the Stanford 3D Scanning Repository;
//   - list properties other than the face's vertex indices (texture coordinates per face, ...);
//   - face properties before the index list, list counts of types other than uchar, uint8,
//     uint16 and int, integer coordinates, the face element before the vertex element.
// ASCII and binary in either byte order, after the PLY format of G. Turk (Stanford, 1994).
#pragma once

#include <cstdint>
#include <vector>

#include "common/status.h"
#include "mesh/polygon_soup.h"

namespace sww::scan {

// Reads the PLY file `bytes` (the whole file): the vertex element's x, y and z, rounded to
// single precision as OpenMesh's readers do (so that a mesh loads alike whichever reader reads
// it), each `face` record's index list as a polygon and each triangle strip as its triangles;
// every other element and property is skipped. Triangle k of a strip keeps the orientation of
// the first (odd ones are swapped), and triangles that repeat a vertex, which join strips, are
// dropped. Elements after the last vertex, face or tristrips element are not read.
//
// Errors name the line (ASCII) or record, as the pre-check's do: kParseError for a malformed or
// truncated file ("header declares 2 faces, file ends after 1", "tristrips 0 declares
// 4000000000 entries of 4 bytes, 12 bytes remain"); kInvalidMesh for a NaN or infinite
// coordinate, an index out of range or a face that repeats a vertex; kUnsupported for a
// coordinate beyond single-precision range. Bounded by the bytes present: nothing is allocated
// for counts the header or a list claims.
//
// With `check_binary_coordinates` false, a binary file's coordinates are rounded to float
// unchecked (NaN stays NaN, beyond float range becomes infinite), as OpenMesh's reader left them
// for validation to name: how load_mesh() reads the files that reader used to read.
Result<PolygonSoup> read_ply(const std::vector<uint8_t>& bytes,
                             bool check_binary_coordinates = true);

}  // namespace sww::scan
