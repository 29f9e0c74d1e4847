// Pre-check of STL files: binary (80-byte header, uint32 count, 50 bytes per triangle) or
// ASCII facets.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/file_scan.h"
#include "mesh/mesh_precheck.h"

namespace sww::scan {
namespace {

constexpr size_t kStlHeaderBytes = 84;
constexpr size_t kStlTriangleBytes = 50;

bool looks_like_ascii_stl(std::string_view text) {
  std::string_view probe = text.substr(0, 1024);
  if (next_token(probe) != "solid") return false;
  const std::string_view head = text.substr(0, 1024);
  return head.find("facet") != std::string_view::npos ||
         head.find("endsolid") != std::string_view::npos;
}

Result<DeclaredCounts> precheck_stl_binary(const std::vector<uint8_t>& bytes) {
  if (bytes.size() < kStlHeaderBytes) {
    return parse_error("binary STL needs an 84-byte header, the file has " + str(bytes.size()) +
                       " bytes");
  }
  const uint64_t declared = read_uint(bytes.data() + 80, 4, false);
  const uint64_t room = (bytes.size() - kStlHeaderBytes) / kStlTriangleBytes;
  if (room < declared) return parse_error(declares(declared, room, "triangles"));
  if (bytes.size() != kStlHeaderBytes + declared * kStlTriangleBytes) {
    // OpenMesh tells binary from ASCII by this size and would misread the file.
    return parse_error("header declares " + str(declared) + " triangles (" +
                       str(kStlHeaderBytes + declared * kStlTriangleBytes) +
                       " bytes), the file has " + str(bytes.size()) + " bytes");
  }
  for (uint64_t t = 0; t < declared; ++t) {
    for (size_t k = 0; k < 9; ++k) {
      float x = 0.0f;
      std::memcpy(&x, bytes.data() + kStlHeaderBytes + t * kStlTriangleBytes + 12 + 4 * k, 4);
      if (!std::isfinite(x)) {
        return invalid_mesh("triangle " + str(t) + " has " +
                            (std::isnan(x) ? "a NaN" : "an infinite") + " coordinate");
      }
    }
  }
  DeclaredCounts counts;
  counts.faces = declared;
  counts.vertices_known = false;
  return counts;
}

Result<DeclaredCounts> precheck_stl_ascii(std::string_view text) {
  LineReader lines(text);
  std::string_view line;
  DeclaredCounts counts;
  counts.vertices_known = false;
  size_t corners = 0;
  while (lines.next(line)) {
    const std::string where = at_line(lines.number());
    const std::string_view keyword = next_token(line);
    if (keyword == "vertex") {
      const size_t vertex = 3 * counts.faces + corners;
      for (int k = 0; k < 3; ++k) {
        const std::string_view token = next_token(line);
        if (token.empty()) {
          return parse_error(where + "vertex " + str(vertex) + " has fewer than three coordinates");
        }
        SWW_RETURN_IF_ERROR(check_coordinate(token, vertex, where));
      }
      ++corners;
    } else if (keyword == "endfacet") {
      if (corners != 3) {
        return parse_error(where + "facet " + str(counts.faces) + " has " + str(corners) +
                           " vertices, 3 expected");
      }
      corners = 0;
      ++counts.faces;
    } else if (keyword == "endsolid") {
      return counts;
    }
  }
  return parse_error("file ends after " + str(counts.faces) + " facets without 'endsolid'");
}

}  // namespace

Result<DeclaredCounts> precheck_stl(const std::vector<uint8_t>& bytes) {
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  return looks_like_ascii_stl(text) ? precheck_stl_ascii(text) : precheck_stl_binary(bytes);
}

}  // namespace sww::scan
