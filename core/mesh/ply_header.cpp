// PLY header parsing: "ply", then format, element, property, comment and obj_info lines up to
// end_header.
#include "mesh/ply_header.h"

namespace sww::scan {
namespace {

Status parse_ply_property(std::string_view line, const std::string& where, PlyHeader& header) {
  if (header.elements.empty()) return parse_error(where + "property before any element");
  PlyProperty property;
  std::string_view type = next_token(line);
  if (type == "list") {
    property.is_list = true;
    property.count_type_name = std::string(next_token(line));
    property.count_type = ply_type(property.count_type_name);
    type = next_token(line);
    if (property.count_type == PlyType::kBad || is_float(property.count_type)) {
      return parse_error(where + "list property needs an integer count type");
    }
  }
  property.type = ply_type(type);
  property.name = std::string(next_token(line));
  if (property.type == PlyType::kBad || property.name.empty()) {
    return parse_error(where + "cannot read property type '" + std::string(type) + "'");
  }
  header.elements.back().properties.push_back(property);
  return Status::ok();
}

Status parse_ply_header_line(std::string_view line, const std::string& where, PlyHeader& header) {
  const std::string_view keyword = next_token(line);
  if (keyword.empty() || keyword == "comment" || keyword == "obj_info") return Status::ok();
  if (keyword == "format") {
    const std::string_view encoding = next_token(line);
    if (encoding == "ascii")
      header.encoding = PlyHeader::Encoding::kAscii;
    else if (encoding == "binary_little_endian")
      header.encoding = PlyHeader::Encoding::kLittleEndian;
    else if (encoding == "binary_big_endian")
      header.encoding = PlyHeader::Encoding::kBigEndian;
    else
      return unsupported(where + "unknown PLY format '" + std::string(encoding) + "'");
    // Only version 1.0 exists; OpenMesh's reader loops forever on some other version strings.
    const std::string_view version = next_token(line);
    if (version != "1.0" && version != "1") {
      return unsupported(where + "unsupported PLY version '" + std::string(version) +
                         "' (only 1.0 exists)");
    }
    return Status::ok();
  }
  if (keyword == "element") {
    PlyElement element;
    element.name = std::string(next_token(line));
    int64_t count = -1;
    if (element.name.empty() || !parse_int(next_token(line), count) || count < 0) {
      return parse_error(where + "cannot read the element count");
    }
    element.count = static_cast<uint64_t>(count);
    header.elements.push_back(element);
    return Status::ok();
  }
  if (keyword == "property") return parse_ply_property(line, where, header);
  return parse_error(where + "unknown PLY header keyword '" + std::string(keyword) + "'");
}

}  // namespace

Result<PlyHeader> parse_ply_header(std::string_view text) {
  LineReader lines(text);
  std::string_view line;
  if (!lines.next(line) || next_token(line) != "ply") {
    return parse_error("not a PLY file (no 'ply' magic)");
  }
  PlyHeader header;
  // The magic line's terminator is the header's: a CR alone there means that end_header's CR
  // is not followed by an LF of the header, whatever the first byte of a binary body is.
  header.cr_line_ends = text[lines.offset() - 1] == '\r';
  while (lines.next(line)) {
    const std::string where = at_line(lines.number());
    std::string_view probe = line;
    if (next_token(probe) == "end_header") {
      const auto end = static_cast<size_t>(line.data() + line.size() - text.data());
      header.body_offset = end + (header.cr_line_ends ? std::min<size_t>(1, text.size() - end)
                                                      : line_end_length(text.substr(end)));
      header.body_first_line = lines.number() + 1;
      return header;
    }
    SWW_RETURN_IF_ERROR(parse_ply_header_line(line, where, header));
  }
  return parse_error("the PLY header has no end_header line");
}

size_t last_mesh_element(const PlyHeader& header) {
  size_t last = 0;
  for (size_t e = 0; e < header.elements.size(); ++e) {
    if (header.elements[e].name == "vertex" || is_face_element(header.elements[e])) last = e;
  }
  return last;
}

Status check_ply_elements(const PlyHeader& header) {
  bool has_vertex = false, has_face = false;
  const size_t last = last_mesh_element(header);
  for (size_t e = 0; e < header.elements.size() && e <= last; ++e) {
    const PlyElement& element = header.elements[e];
    if (element.count > 0 && element.properties.empty()) {
      return parse_error("element '" + element.name + "' has records but no properties");
    }
    for (const PlyProperty& p : element.properties) {
      if (!is_face_element(element) || !is_index_property(p)) continue;
      if (!p.is_list) {
        return unsupported("property '" + p.name + "' of element '" + element.name +
                           "' must be a list");
      }
      if (is_float(p.type)) return parse_error(element.name + " vertex indices must be integers");
    }
    has_vertex = has_vertex || element.name == "vertex";
    has_face = has_face || is_face_element(element);
  }
  if (!has_vertex || !has_face) return parse_error("a PLY mesh needs a vertex and a face element");
  return Status::ok();
}

}  // namespace sww::scan
