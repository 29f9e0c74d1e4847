// Pre-check of PLY files (ASCII and binary): the header, then a walk over the records of every
// element up to and including "face", the last one OpenMesh reads.
#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/file_scan.h"
#include "mesh/mesh_precheck.h"
#include "mesh/ply_header.h"

namespace sww::scan {
namespace {

// Refuses what OpenMesh's PLY reader would silently misread.
Status check_ply_properties(const PlyHeader& header) {
  static const char* const kFloatOnly[] = {"x", "y", "z", "nx", "ny", "nz", "u", "v", "s", "t"};
  bool has_vertex = false, has_face = false;
  for (const PlyElement& element : header.elements) {
    if (element.count > 0 && element.properties.empty()) {
      return parse_error("element '" + element.name + "' has records but no properties");
    }
    for (const PlyProperty& p : element.properties) {
      const bool indices =
          element.name == "face" && (p.name == "vertex_indices" || p.name == "vertex_index");
      if (p.is_list != indices) {
        return unsupported(
            "property '" + p.name + "' of element '" + element.name +
            (p.is_list ? "' is a list, which OpenMesh's reader cannot skip" : "' must be a list"));
      }
      if (element.name == "vertex" &&
          std::find(std::begin(kFloatOnly), std::end(kFloatOnly), p.name) != std::end(kFloatOnly) &&
          !is_float(p.type)) {
        return unsupported("vertex property '" + p.name + "' must be float or double");
      }
      if (indices && is_float(p.type)) return parse_error("face vertex indices must be integers");
    }
    has_vertex = has_vertex || element.name == "vertex";
    has_face = has_face || element.name == "face";
    if (element.name == "face") break;
  }
  if (!has_vertex || !has_face) return parse_error("a PLY mesh needs a vertex and a face element");
  return Status::ok();
}

// Records the count `element` declares; true for "face", the last element OpenMesh reads.
bool count_ply_element(const PlyElement& element, DeclaredCounts& counts) {
  if (element.name == "vertex") counts.vertices = element.count;
  if (element.name != "face") return false;
  counts.faces = element.count;
  return true;
}

Result<DeclaredCounts> walk_ply_binary(const PlyHeader& header, const std::vector<uint8_t>& bytes) {
  DeclaredCounts counts;
  const bool big_endian = header.encoding == PlyHeader::Encoding::kBigEndian;
  const uint8_t* p = bytes.data() + header.body_offset;
  const uint8_t* end = bytes.data() + bytes.size();
  for (const PlyElement& element : header.elements) {
    const bool fixed = std::none_of(element.properties.begin(), element.properties.end(),
                                    [](const PlyProperty& q) { return q.is_list; });
    uint64_t complete = 0;
    if (fixed) {
      const size_t record = ply_record_size(element, p, end, big_endian);
      const uint64_t room = record == 0 ? 0 : static_cast<uint64_t>(end - p) / record;
      complete = std::min<uint64_t>(room, element.count);
      p += static_cast<size_t>(complete) * record;
    } else {
      for (; complete < element.count; ++complete) {
        const size_t record = ply_record_size(element, p, end, big_endian);
        if (record == 0) break;
        p += record;
      }
    }
    if (complete < element.count) {
      return parse_error(declares(element.count, complete, plural_name(element.name)));
    }
    if (count_ply_element(element, counts)) break;
  }
  return counts;
}

// One ASCII record. Every value must be a number OpenMesh's stream extraction can read: a
// failed extraction would leave its stream failed and zero all later values.
Status read_ply_ascii_record(const PlyElement& element, uint64_t record, uint64_t num_vertices,
                             TokenReader& tokens, bool& truncated) {
  std::string_view token;
  std::vector<int64_t> face;
  for (const PlyProperty& property : element.properties) {
    if (!tokens.next(token)) {
      truncated = true;
      return Status::ok();
    }
    const std::string where = at_line(tokens.line());
    const bool coordinate = element.name == "vertex" &&
                            (property.name == "x" || property.name == "y" || property.name == "z");
    if (coordinate) SWW_RETURN_IF_ERROR(check_coordinate(token, record, where));
    double value = 0.0;
    int64_t count = 0;
    if (!property.is_list) {
      if (!parse_double(token, value) || !std::isfinite(value)) {
        return parse_error(where + "'" + std::string(token) + "' is not a finite number (" +
                           element.name + " " + str(record) + ", property " + property.name + ")");
      }
      continue;
    }
    if (!parse_int(token, count) || count < 0) {
      return parse_error(where + "bad list length '" + std::string(token) + "' in " + element.name +
                         " " + str(record));
    }
    face.clear();
    for (int64_t k = 0; k < count; ++k) {
      int64_t index = 0;
      if (!tokens.next(token)) {
        truncated = true;
        return Status::ok();
      }
      if (!parse_int(token, index)) {
        return parse_error(at_line(tokens.line()) + "bad vertex index '" + std::string(token) +
                           "' in face " + str(record));
      }
      face.push_back(index);
    }
    SWW_RETURN_IF_ERROR(check_face_indices(face, record, num_vertices, where));
  }
  return Status::ok();
}

Result<DeclaredCounts> walk_ply_ascii(const PlyHeader& header, std::string_view text) {
  DeclaredCounts counts;
  TokenReader tokens(text.substr(header.body_offset), header.body_first_line);
  for (const PlyElement& element : header.elements) {
    for (uint64_t record = 0; record < element.count; ++record) {
      bool truncated = false;
      SWW_RETURN_IF_ERROR(
          read_ply_ascii_record(element, record, counts.vertices, tokens, truncated));
      if (truncated) {
        return parse_error(declares(element.count, record, plural_name(element.name)));
      }
    }
    if (count_ply_element(element, counts)) break;
  }
  return counts;
}

}  // namespace

Result<DeclaredCounts> precheck_ply(const std::vector<uint8_t>& bytes) {
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  Result<PlyHeader> header = parse_ply_header(text);
  if (!header) return header.status();
  SWW_RETURN_IF_ERROR(check_ply_properties(*header));
  if (header->encoding == PlyHeader::Encoding::kAscii) return walk_ply_ascii(*header, text);
  return walk_ply_binary(*header, bytes);
}

}  // namespace sww::scan
