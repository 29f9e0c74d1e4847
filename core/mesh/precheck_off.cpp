// Pre-check of OFF files: "[ST][C][N]OFF", the counts "V F E", V vertex lines, F face lines
// "n i1 .. in".
#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/file_scan.h"
#include "mesh/mesh_precheck.h"

namespace sww::scan {
namespace {

// Next line that is neither blank nor a comment; false at the end of the file.
bool next_content_line(LineReader& lines, std::string_view& line) {
  while (lines.next(line)) {
    std::string_view probe = line;
    const std::string_view first = next_token(probe);
    if (!first.empty() && first[0] != '#') return true;
  }
  return false;
}

Status read_off_header(LineReader& lines, uint64_t& num_vertices, uint64_t& num_faces) {
  std::string_view line;
  if (!next_content_line(lines, line)) return parse_error("the OFF file has no header");
  const std::string_view magic = next_token(line);
  const size_t off = magic.rfind("OFF");
  if (off == std::string_view::npos || off + 3 != magic.size()) {
    return parse_error("not an OFF file (expected 'OFF', found '" + std::string(magic) + "')");
  }
  const std::string_view prefix = magic.substr(0, off);
  if (prefix.find('4') != std::string_view::npos || prefix.find('n') != std::string_view::npos) {
    return unsupported("OFF variant '" + std::string(magic) + "' is not supported");
  }
  std::string_view counts = line;
  std::string_view probe = line;
  if (next_token(probe) == "BINARY") return unsupported("binary OFF is not supported");
  if (next_token(counts).empty()) {
    if (!next_content_line(lines, line)) return parse_error("the OFF header has no counts");
    counts = line;
  } else {
    counts = line;
  }
  int64_t v = -1, f = -1;
  if (!parse_int(next_token(counts), v) || !parse_int(next_token(counts), f) || v < 0 || f < 0) {
    return parse_error(at_line(lines.number()) + "cannot read the vertex and face counts");
  }
  num_vertices = static_cast<uint64_t>(v);
  num_faces = static_cast<uint64_t>(f);
  return Status::ok();
}

Status read_off_face(std::string_view line, uint64_t face_number, uint64_t num_vertices,
                     const std::string& where) {
  int64_t count = 0;
  const std::string_view first = next_token(line);
  if (!parse_int(first, count) || count < 0) {
    return parse_error(where + "face " + str(face_number) + ": bad corner count '" +
                       std::string(first) + "'");
  }
  std::vector<int64_t> face;
  for (int64_t k = 0; k < count; ++k) {
    int64_t index = 0;
    const std::string_view token = next_token(line);
    if (token.empty()) {
      return parse_error(where + "face " + str(face_number) + " declares " +
                         str(static_cast<uint64_t>(count)) + " corners, the line has " +
                         str(static_cast<uint64_t>(k)));
    }
    if (!parse_int(token, index)) {
      return parse_error(where + "face " + str(face_number) + ": bad vertex index '" +
                         std::string(token) + "'");
    }
    face.push_back(index);
  }
  return check_face_indices(face, face_number, num_vertices, where);
}

}  // namespace

Result<DeclaredCounts> precheck_off(std::string_view text) {
  LineReader lines(text);
  uint64_t num_vertices = 0, num_faces = 0;
  SWW_RETURN_IF_ERROR(read_off_header(lines, num_vertices, num_faces));
  std::string_view line;
  for (uint64_t v = 0; v < num_vertices; ++v) {
    if (!next_content_line(lines, line)) {
      return parse_error(declares(num_vertices, v, "vertices"));
    }
    for (int k = 0; k < 3; ++k) {
      const std::string_view token = next_token(line);
      if (token.empty()) {
        return parse_error(at_line(lines.number()) + "vertex " + str(v) +
                           " has fewer than three coordinates");
      }
      SWW_RETURN_IF_ERROR(check_coordinate(token, v, at_line(lines.number())));
    }
  }
  for (uint64_t f = 0; f < num_faces; ++f) {
    if (!next_content_line(lines, line)) return parse_error(declares(num_faces, f, "faces"));
    SWW_RETURN_IF_ERROR(read_off_face(line, f, num_vertices, at_line(lines.number())));
  }
  DeclaredCounts counts;
  counts.vertices = num_vertices;
  counts.faces = num_faces;
  return counts;
}

}  // namespace sww::scan
