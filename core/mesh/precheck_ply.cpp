// Pre-check of PLY files (ASCII and binary): the header, then, for the files OpenMesh's reader
// reads, a walk over the records of every element up to and including "face", the last one it
// reads. The other files are left to read_ply() (ply_reader.h), which checks as it reads.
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

// The list count types OpenMesh's PLY reader (9.0) takes, by name: it fails on the others,
// "int32" and "ushort" among them although it takes "int" and "uint16".
bool openmesh_count_type(const std::string& name) {
  return name == "uchar" || name == "uint8" || name == "uint16" || name == "int";
}

// Whether OpenMesh's PLY reader reads the file as its header describes it. It cannot skip list
// properties (so neither triangle strips nor per-face texture coordinates), expects the face's
// index list first and the vertex element before the face element, takes only some list count
// types, and misreads integer coordinates, normals and texture coordinates. read_ply() reads
// all of those.
bool openmesh_reads_ply(const PlyHeader& header) {
  static const char* const kFloatOnly[] = {"x", "y", "z", "nx", "ny", "nz", "u", "v", "s", "t"};
  bool has_vertex = false;
  for (const PlyElement& element : header.elements) {
    if (element.name == "face" && !has_vertex) return false;
    for (size_t k = 0; k < element.properties.size(); ++k) {
      const PlyProperty& p = element.properties[k];
      const bool indices = element.name == "face" && p.is_list && is_index_property(p);
      if (p.is_list && !indices) return false;
      if (indices && (k != 0 || !openmesh_count_type(p.count_type_name))) return false;
      if (element.name == "vertex" &&
          std::find(std::begin(kFloatOnly), std::end(kFloatOnly), p.name) != std::end(kFloatOnly) &&
          !is_float(p.type)) {
        return false;
      }
    }
    has_vertex = has_vertex || element.name == "vertex";
    if (element.name == "face") break;
  }
  return true;
}

// The declared counts of a file for read_ply(), which walks the body itself.
DeclaredCounts own_reader_counts(const PlyHeader& header) {
  DeclaredCounts counts;
  for (const PlyElement& element : header.elements) {
    if (element.name == "vertex") counts.vertices = element.count;
    if (element.name == "face") counts.faces = element.count;
  }
  counts.own_ply_reader = true;
  return counts;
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
  SWW_RETURN_IF_ERROR(check_ply_elements(*header));
  // OpenMesh's reader splits lines at LF only: lines ending in a CR alone go to read_ply().
  const bool ascii = header->encoding == PlyHeader::Encoding::kAscii;
  const bool lone_cr =
      header->cr_line_ends || (ascii && has_lone_cr(text.substr(header->body_offset)));
  if (lone_cr || !openmesh_reads_ply(*header)) return own_reader_counts(*header);
  if (ascii) return walk_ply_ascii(*header, text);
  return walk_ply_binary(*header, bytes);
}

}  // namespace sww::scan
