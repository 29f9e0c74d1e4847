// Line and record walkers for OBJ, PLY (ASCII and binary), OFF and STL (ASCII and binary) that
// check structure, counts and coordinates without building the mesh.
#include "mesh/mesh_precheck.h"

#include <algorithm>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstring>
#include <string>
#include <string_view>

#include "mesh/mesh_checks.h"

namespace sww {
namespace {

std::string str(uint64_t n) {
  return std::to_string(n);
}

Status parse_error(const std::string& message) {
  return Status(StatusCode::kParseError, message);
}
Status invalid_mesh(const std::string& message) {
  return Status(StatusCode::kInvalidMesh, message);
}
Status unsupported(const std::string& message) {
  return Status(StatusCode::kUnsupported, message);
}

std::string at_line(size_t line) {
  return "line " + str(line) + ": ";
}

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

// Splits off the next whitespace-separated token of `rest`; empty at the end.
std::string_view next_token(std::string_view& rest) {
  size_t i = 0;
  while (i < rest.size() && (is_space(rest[i]) || rest[i] == '\n')) ++i;
  size_t j = i;
  while (j < rest.size() && !is_space(rest[j]) && rest[j] != '\n') ++j;
  const std::string_view token = rest.substr(i, j - i);
  rest.remove_prefix(j);
  return token;
}

// Iterates over the lines of a buffer, counting them from 1.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : rest_(text) {}
  bool next(std::string_view& line) {
    if (rest_.empty()) return false;
    const size_t end = rest_.find('\n');
    line = rest_.substr(0, end);
    rest_.remove_prefix(end == std::string_view::npos ? rest_.size() : end + 1);
    ++number_;
    return true;
  }
  size_t number() const { return number_; }

 private:
  std::string_view rest_;
  size_t number_ = 0;
};

bool parse_int(std::string_view token, int64_t& value) {
  if (!token.empty() && token[0] == '+') token.remove_prefix(1);
  const auto r = std::from_chars(token.data(), token.data() + token.size(), value);
  return r.ec == std::errc() && r.ptr == token.data() + token.size();
}

bool parse_double(std::string_view token, double& value) {
  if (!token.empty() && token[0] == '+') token.remove_prefix(1);
  const auto r = std::from_chars(token.data(), token.data() + token.size(), value);
  return r.ec == std::errc() && r.ptr == token.data() + token.size() && !token.empty();
}

// A vertex coordinate as OpenMesh will read it: a finite number within float range.
Status check_coordinate(std::string_view token, size_t vertex, const std::string& where) {
  double x = 0.0;
  if (!parse_double(token, x)) {
    return parse_error(where + "vertex " + str(vertex) + ": '" + std::string(token) +
                       "' is not a number");
  }
  if (std::isnan(x)) return invalid_mesh(where + "vertex " + str(vertex) + " has a NaN coordinate");
  if (std::isinf(x)) {
    return invalid_mesh(where + "vertex " + str(vertex) + " has an infinite coordinate");
  }
  if (std::fabs(x) > static_cast<double>(FLT_MAX)) {
    return unsupported(where + "vertex " + str(vertex) + ": coordinate " + std::string(token) +
                       " is outside single-precision range (OpenMesh reads floats)");
  }
  return Status::ok();
}

// A face's corner indices: in range and pairwise distinct (OpenMesh would drop repeats).
Status check_face_indices(const std::vector<int64_t>& face, size_t face_number, size_t num_vertices,
                          const std::string& where) {
  if (face.size() < 3) {
    return invalid_mesh(where + "face " + str(face_number) + " has " + str(face.size()) +
                        " corners, at least 3 needed");
  }
  for (int64_t v : face) {
    const Status index = check_vertex_index(face_number, v, num_vertices);
    if (!index.is_ok()) return invalid_mesh(where + index.message());
  }
  std::vector<int64_t> sorted = face;
  std::sort(sorted.begin(), sorted.end());
  const auto repeat = std::adjacent_find(sorted.begin(), sorted.end());
  if (repeat != sorted.end()) {
    return invalid_mesh(where + "face " + str(face_number) + " repeats vertex " +
                        std::to_string(*repeat));
  }
  return Status::ok();
}

std::string declares(uint64_t declared, uint64_t found, const std::string& element) {
  return "header declares " + str(declared) + " " + element + ", file ends after " + str(found);
}

// ---- OBJ: "v x y z" and "f a b c ..." lines; other statements are OpenMesh's business.

// Reads the vertex part of one "f" corner ("7", "7/2", "7//3", "-1") as a 0-based index.
Status obj_corner(std::string_view token, size_t vertices_so_far, size_t face,
                  const std::string& where, int64_t& index) {
  const std::string_view number = token.substr(0, token.find('/'));
  int64_t value = 0;
  if (!parse_int(number, value)) {
    return parse_error(where + "face " + str(face) + ": cannot read vertex index '" +
                       std::string(token) + "'");
  }
  if (value == 0) {
    return invalid_mesh(where + "face " + str(face) + " uses vertex index 0 (OBJ counts from 1)");
  }
  index = value > 0 ? value - 1 : static_cast<int64_t>(vertices_so_far) + value;
  if (index < 0) {
    return invalid_mesh(where + "face " + str(face) + " uses relative index " +
                        std::to_string(value) + " with only " + str(vertices_so_far) +
                        " vertices before it");
  }
  return Status::ok();
}

Result<DeclaredCounts> precheck_obj(std::string_view text) {
  DeclaredCounts counts;
  LineReader lines(text);
  std::string_view line;
  std::vector<int64_t> face;
  // The face with the largest index, checked against the vertex count at the end.
  int64_t forward_index = -1;
  std::string forward_where;
  size_t forward_face = 0;
  while (lines.next(line)) {
    const std::string where = at_line(lines.number());
    const std::string_view keyword = next_token(line);
    if (keyword == "v") {
      for (int k = 0; k < 3; ++k) {
        const std::string_view token = next_token(line);
        if (token.empty()) {
          return parse_error(where + "vertex " + str(counts.vertices) +
                             " has fewer than three coordinates");
        }
        SWW_RETURN_IF_ERROR(check_coordinate(token, counts.vertices, where));
      }
      ++counts.vertices;
    } else if (keyword == "f") {
      face.clear();
      for (std::string_view token = next_token(line); !token.empty() && token[0] != '#';
           token = next_token(line)) {
        int64_t index = 0;
        SWW_RETURN_IF_ERROR(obj_corner(token, counts.vertices, counts.faces, where, index));
        face.push_back(index);
      }
      SWW_RETURN_IF_ERROR(check_face_indices(face, counts.faces, SIZE_MAX, where));
      const int64_t largest = *std::max_element(face.begin(), face.end());
      if (largest > forward_index) {
        forward_index = largest;
        forward_where = where;
        forward_face = counts.faces;
      }
      ++counts.faces;
    }
  }
  if (forward_index >= 0) {
    const Status index = check_vertex_index(forward_face, forward_index, counts.vertices);
    if (!index.is_ok()) return invalid_mesh(forward_where + index.message());
  }
  return counts;
}

// ---- PLY: header, then a walk over the records of every element up to and including "face",
// the last one OpenMesh reads.

enum class PlyType { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64, kBad };

PlyType ply_type(std::string_view name) {
  if (name == "char" || name == "int8") return PlyType::kInt8;
  if (name == "uchar" || name == "uint8") return PlyType::kUint8;
  if (name == "short" || name == "int16") return PlyType::kInt16;
  if (name == "ushort" || name == "uint16") return PlyType::kUint16;
  if (name == "int" || name == "int32") return PlyType::kInt32;
  if (name == "uint" || name == "uint32") return PlyType::kUint32;
  if (name == "float" || name == "float32") return PlyType::kFloat32;
  if (name == "double" || name == "float64") return PlyType::kFloat64;
  return PlyType::kBad;
}

size_t ply_size(PlyType type) {
  switch (type) {
    case PlyType::kInt8:
    case PlyType::kUint8:
      return 1;
    case PlyType::kInt16:
    case PlyType::kUint16:
      return 2;
    case PlyType::kInt32:
    case PlyType::kUint32:
    case PlyType::kFloat32:
      return 4;
    case PlyType::kFloat64:
      return 8;
    case PlyType::kBad:
      break;
  }
  return 0;
}

bool is_float(PlyType type) {
  return type == PlyType::kFloat32 || type == PlyType::kFloat64;
}

struct PlyProperty {
  std::string name;
  bool is_list = false;
  PlyType count_type = PlyType::kBad;
  PlyType type = PlyType::kBad;
};

struct PlyElement {
  std::string name;
  uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

struct PlyHeader {
  enum class Encoding { kAscii, kLittleEndian, kBigEndian } encoding = Encoding::kAscii;
  std::vector<PlyElement> elements;
  size_t body_offset = 0;
  size_t body_first_line = 0;
};

std::string plural_name(const std::string& element) {
  if (element == "vertex") return "vertices";
  if (element == "face") return "faces";
  return "'" + element + "' records";
}

Status parse_ply_property(std::string_view line, const std::string& where, PlyHeader& header) {
  if (header.elements.empty()) return parse_error(where + "property before any element");
  PlyProperty property;
  std::string_view type = next_token(line);
  if (type == "list") {
    property.is_list = true;
    property.count_type = ply_type(next_token(line));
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

Result<PlyHeader> parse_ply_header(std::string_view text) {
  LineReader lines(text);
  std::string_view line;
  if (!lines.next(line) || next_token(line) != "ply") {
    return parse_error("not a PLY file (no 'ply' magic)");
  }
  PlyHeader header;
  size_t consumed = text.size();
  while (lines.next(line)) {
    const std::string where = at_line(lines.number());
    std::string_view probe = line;
    if (next_token(probe) == "end_header") {
      consumed = static_cast<size_t>(line.data() + line.size() - text.data());
      if (consumed < text.size()) ++consumed;  // the newline ending the header
      header.body_offset = consumed;
      header.body_first_line = lines.number() + 1;
      return header;
    }
    SWW_RETURN_IF_ERROR(parse_ply_header_line(line, where, header));
  }
  return parse_error("the PLY header has no end_header line");
}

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

uint64_t read_uint(const uint8_t* p, size_t size, bool big_endian) {
  uint64_t value = 0;
  for (size_t i = 0; i < size; ++i) {
    const size_t k = big_endian ? i : size - 1 - i;
    value = (value << 8) | p[k];
  }
  return value;
}

// Number of bytes of one record of `element` starting at `p`, or 0 when it runs past `end`.
size_t ply_record_size(const PlyElement& element, const uint8_t* p, const uint8_t* end,
                       bool big_endian) {
  size_t size = 0;
  for (const PlyProperty& property : element.properties) {
    const size_t left = static_cast<size_t>(end - p) - size;
    if (!property.is_list) {
      if (left < ply_size(property.type)) return 0;
      size += ply_size(property.type);
      continue;
    }
    const size_t count_size = ply_size(property.count_type);
    if (left < count_size) return 0;
    const uint64_t count = read_uint(p + size, count_size, big_endian);
    if ((left - count_size) / ply_size(property.type) < count) return 0;
    size += count_size + static_cast<size_t>(count) * ply_size(property.type);
  }
  return size;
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

// Tokens of the ASCII body, with the line each one is on.
class TokenReader {
 public:
  TokenReader(std::string_view text, size_t first_line) : rest_(text), line_(first_line) {}
  bool next(std::string_view& token) {
    while (!rest_.empty() && (is_space(rest_[0]) || rest_[0] == '\n')) {
      if (rest_[0] == '\n') ++line_;
      rest_.remove_prefix(1);
    }
    if (rest_.empty()) return false;
    size_t j = 0;
    while (j < rest_.size() && !is_space(rest_[j]) && rest_[j] != '\n') ++j;
    token = rest_.substr(0, j);
    rest_.remove_prefix(j);
    return true;
  }
  size_t line() const { return line_; }

 private:
  std::string_view rest_;
  size_t line_;
};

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

Result<DeclaredCounts> precheck_ply(const std::vector<uint8_t>& bytes) {
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  Result<PlyHeader> header = parse_ply_header(text);
  if (!header) return header.status();
  SWW_RETURN_IF_ERROR(check_ply_properties(*header));
  if (header->encoding == PlyHeader::Encoding::kAscii) return walk_ply_ascii(*header, text);
  return walk_ply_binary(*header, bytes);
}

// ---- OFF: "[ST][C][N]OFF", the counts "V F E", V vertex lines, F face lines "n i1 .. in".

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

// ---- STL: binary (80-byte header, uint32 count, 50 bytes per triangle) or ASCII facets.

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

Result<DeclaredCounts> precheck_mesh_file(MeshFormat format, const std::vector<uint8_t>& bytes) {
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  switch (format) {
    case MeshFormat::kObj:
      return precheck_obj(text);
    case MeshFormat::kPly:
      return precheck_ply(bytes);
    case MeshFormat::kOff:
      return precheck_off(text);
    case MeshFormat::kStl:
      return looks_like_ascii_stl(text) ? precheck_stl_ascii(text) : precheck_stl_binary(bytes);
  }
  return Status(StatusCode::kInternal, "unknown mesh format");
}

}  // namespace sww
