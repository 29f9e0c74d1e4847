// read_ply(): one walk over the records of a PLY body (see ply_reader.h), the same code for
// ASCII and binary through two value sources with one interface (AsciiBody, BinaryBody), and
// triangle strips turned into triangles as their entries arrive (StripAssembler).
#include "mesh/ply_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>

#include "mesh/file_scan.h"
#include "mesh/ply_header.h"

namespace sww::scan {
namespace {

constexpr std::string_view kSinglePrecision = "loaded coordinates are floats";

// What a source delivers for one value.
enum class Next { kValue, kEnd, kError };

// `where` and then the message of `status`.
Status prefixed(const std::string& where, const Status& status) {
  return Status(status.code(), where + status.message());
}

// The shortest decimal that reads back as `x`.
std::string decimal(double x) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, r.ptr);
}

// A finite coordinate within float range, rounded to float; the message when it is not.
Status round_coordinate(double x, uint64_t vertex, double& value) {
  if (std::isnan(x)) return invalid_mesh("vertex " + str(vertex) + " has a NaN coordinate");
  if (std::isinf(x)) return invalid_mesh("vertex " + str(vertex) + " has an infinite coordinate");
  if (std::fabs(x) > static_cast<double>(FLT_MAX)) {
    return unsupported("vertex " + str(vertex) + ": coordinate " + decimal(x) +
                       " is outside single-precision range (" + std::string(kSinglePrecision) +
                       ")");
  }
  value = static_cast<double>(static_cast<float>(x));
  return Status::ok();
}

// `x` rounded to float without a check, as OpenMesh's binary PLY reader stored it: NaN stays
// NaN and what lies beyond float range becomes infinite, for validation to name.
double round_unchecked(double x) {
  if (std::fabs(x) > static_cast<double>(FLT_MAX)) {
    return std::copysign(std::numeric_limits<double>::infinity(), x);
  }
  return static_cast<double>(static_cast<float>(x));
}

// The values of a binary body, in the file's byte order.
class BinaryBody {
 public:
  BinaryBody(const std::vector<uint8_t>& bytes, size_t offset, bool big_endian,
             bool check_coordinates)
      : p_(bytes.data() + offset),
        end_(bytes.data() + bytes.size()),
        big_endian_(big_endian),
        check_coordinates_(check_coordinates) {}

  size_t bytes_left() const { return static_cast<size_t>(end_ - p_); }
  // Where the last value was, for messages: binary records are named by number alone.
  std::string where() const { return std::string(); }
  // A mark of where the body is, and the where() of a mark, for messages built only on error.
  size_t mark() const { return 0; }
  std::string where_at(size_t /*mark*/) const { return std::string(); }
  // The last integer as text, for messages.
  std::string text() const { return std::to_string(last_integer_); }
  // Whether `count` values of `size` bytes remain.
  bool has(uint64_t count, size_t size) const { return size == 0 || bytes_left() / size >= count; }
  // At most how many records of `element` the bytes left can hold.
  uint64_t max_records(const PlyElement& element) const {
    size_t min_record = 0;
    for (const PlyProperty& p : element.properties) {
      min_record += ply_size(p.is_list ? p.count_type : p.type);
    }
    return min_record == 0 ? 0 : bytes_left() / min_record;
  }

  Next integer(PlyType type, int64_t& value) {
    const size_t size = ply_size(type);
    if (bytes_left() < size) return Next::kEnd;
    const uint64_t bits = read_uint(p_, size, big_endian_);
    p_ += size;
    switch (type) {
      case PlyType::kInt8:
        value = static_cast<int8_t>(bits);
        break;
      case PlyType::kInt16:
        value = static_cast<int16_t>(bits);
        break;
      case PlyType::kInt32:
        value = static_cast<int32_t>(bits);
        break;
      default:
        value = static_cast<int64_t>(bits);
        break;
    }
    last_integer_ = value;
    return Next::kValue;
  }

  Next number(PlyType type, double& value) {
    if (!is_float(type)) {
      int64_t whole = 0;
      const Next next = integer(type, whole);
      value = static_cast<double>(whole);
      return next;
    }
    const size_t size = ply_size(type);
    if (bytes_left() < size) return Next::kEnd;
    const uint64_t bits = read_uint(p_, size, big_endian_);
    p_ += size;
    if (type == PlyType::kFloat32) {
      float f = 0.0f;
      const auto bits32 = static_cast<uint32_t>(bits);
      std::memcpy(&f, &bits32, sizeof f);
      value = static_cast<double>(f);
    } else {
      std::memcpy(&value, &bits, sizeof value);
    }
    return Next::kValue;
  }

  Next coordinate(PlyType type, uint64_t vertex, double& value, Status& error) {
    double x = 0.0;
    const Next next = number(type, x);
    if (next != Next::kValue) return next;
    if (!check_coordinates_) {
      value = round_unchecked(x);
      return Next::kValue;
    }
    error = round_coordinate(x, vertex, value);
    return error.is_ok() ? Next::kValue : Next::kError;
  }

  // Skips `count` values of `size` bytes (checked with has()).
  void skip(uint64_t count, size_t size) { p_ += static_cast<size_t>(count) * size; }

 private:
  const uint8_t* p_;
  const uint8_t* end_;
  bool big_endian_;
  bool check_coordinates_;
  int64_t last_integer_ = 0;
};

// The values of an ASCII body: whitespace-separated tokens, records spread over lines as they
// like.
class AsciiBody {
 public:
  AsciiBody(std::string_view text, const PlyHeader& header)
      : tokens_(text.substr(header.body_offset), header.body_first_line) {}

  size_t bytes_left() const { return tokens_.bytes_left(); }
  std::string where() const { return at_line(tokens_.line()); }
  size_t mark() const { return tokens_.line(); }
  std::string where_at(size_t line) const { return at_line(line); }
  std::string text() const { return "'" + std::string(token_) + "'"; }
  // At most how many records of `element` the bytes left can hold: each value takes a
  // character and a separator (but the last one).
  uint64_t max_records(const PlyElement& element) const {
    return (bytes_left() + 1) / (2 * std::max<size_t>(1, element.properties.size()));
  }

  Next integer(PlyType /*type*/, int64_t& value) {
    if (!tokens_.next(token_)) return Next::kEnd;
    return parse_int(token_, value) ? Next::kValue : Next::kError;
  }

  Next number(PlyType /*type*/, double& value) {
    if (!tokens_.next(token_)) return Next::kEnd;
    return parse_double(token_, value) ? Next::kValue : Next::kError;
  }

  // Parsed straight to float, as OpenMesh's stream extraction does (no double rounding); a
  // value below float range (from_chars refuses it) rounds through double instead.
  Next coordinate(PlyType /*type*/, uint64_t vertex, double& value, Status& error) {
    if (!tokens_.next(token_)) return Next::kEnd;
    error = check_coordinate(token_, vertex, where(), kSinglePrecision);
    if (!error.is_ok()) return Next::kError;
    std::string_view digits = token_;
    if (digits[0] == '+') digits.remove_prefix(1);
    float f = 0.0f;
    const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), f);
    if (r.ec != std::errc() || r.ptr != digits.data() + digits.size()) {
      double x = 0.0;
      parse_double(token_, x);
      f = static_cast<float>(x);
    }
    value = static_cast<double>(f);
    return Next::kValue;
  }

 private:
  TokenReader tokens_;
  std::string_view token_;
};

// Turns the entries of triangle strips into triangles. Triangle k of a strip, on the entries
// a, b, c, is (a, b, c) for even k and (b, a, c) for odd k, so that every triangle keeps the
// orientation of the first:
//
//     v0 ---- v2 ---- v4         triangle 0: (v0, v1, v2)
//       \    /  \    /  \        triangle 1: (v2, v1, v3)
//        \  /    \  /    \       triangle 2: (v2, v3, v4)
//         v1 ---- v3 ---- v5     triangle 3: (v4, v3, v5)
//
// A triangle that repeats a vertex is dropped: writers join strips into one by repeating
// entries. It still counts for the parity, which only a restart (-1) resets.
class StripAssembler {
 public:
  void restart() { entries_ = 0; }

  void add(int64_t c, PolygonSoup& soup) {
    if (entries_ >= 2) {
      const bool odd = (entries_ - 2) % 2 == 1;
      const int64_t a = odd ? b_ : a_;
      const int64_t b = odd ? a_ : b_;
      if (a != b && b != c && a != c) {
        soup.corners.insert(soup.corners.end(), {a, b, c});
        soup.polygon_start.push_back(soup.corners.size());
      }
    }
    a_ = b_;
    b_ = c;
    ++entries_;
  }

 private:
  uint64_t entries_ = 0;
  int64_t a_ = 0, b_ = 0;  // the two previous entries
};

// The restart entry of a strip: -1, or its bit pattern in an unsigned 32-bit list.
bool is_restart(int64_t entry, PlyType type) {
  return entry == -1 || (type == PlyType::kUint32 && entry == int64_t{0xFFFFFFFF});
}

// Reads the body of one PLY file from a source (AsciiBody or BinaryBody).
template <class Body>
class PlyBodyReader {
 public:
  PlyBodyReader(const PlyHeader& header, Body& body) : header_(header), body_(body) {}

  Result<PolygonSoup> read() {
    SWW_RETURN_IF_ERROR(find_elements());
    for (size_t e = 0; e <= last_element_; ++e) {
      SWW_RETURN_IF_ERROR(read_element(header_.elements[e], e == vertex_element_));
    }
    return std::move(soup_);
  }

 private:
  enum class Role { kVertex, kFace, kStrips, kSkip };

  // The vertex element (which must have x, y and z) and the last element to read.
  Status find_elements() {
    SWW_RETURN_IF_ERROR(check_ply_elements(header_));
    last_element_ = last_mesh_element(header_);
    for (size_t e = 0; e < header_.elements.size() && vertex_element_ == kNone; ++e) {
      if (header_.elements[e].name == "vertex") vertex_element_ = e;
    }
    const PlyElement& vertex = header_.elements[vertex_element_];
    const char* const axis[3] = {"x", "y", "z"};
    for (size_t k = 0; k < 3; ++k) {
      const auto found =
          std::find_if(vertex.properties.begin(), vertex.properties.end(),
                       [&](const PlyProperty& p) { return !p.is_list && p.name == axis[k]; });
      if (found == vertex.properties.end()) {
        return parse_error("the vertex element has no property '" + std::string(axis[k]) + "'");
      }
      axis_property_[k] = static_cast<size_t>(found - vertex.properties.begin());
    }
    num_vertices_ = vertex.count;
    return Status::ok();
  }

  Role role(const PlyElement& element, bool is_vertex_element) const {
    if (is_vertex_element) return Role::kVertex;
    if (element.name == "face") return Role::kFace;
    if (element.name == "tristrips") return Role::kStrips;
    return Role::kSkip;
  }

  Status read_element(const PlyElement& element, bool is_vertex_element) {
    const Role r = role(element, is_vertex_element);
    if (r == Role::kSkip && skip_fixed_records(element)) return Status::ok();
    if (r == Role::kVertex) reserve_positions(element);
    if (r == Role::kFace) reserve_triangles(element);
    for (uint64_t record = 0; record < element.count; ++record) {
      bool ended = false;
      if (r == Role::kVertex) soup_.positions.emplace_back(0.0);
      for (size_t k = 0; k < element.properties.size() && !ended; ++k) {
        const PlyProperty& property = element.properties[k];
        if (r == Role::kVertex && is_axis(k)) {
          SWW_RETURN_IF_ERROR(read_coordinate(property, k, record, ended));
        } else if ((r == Role::kFace || r == Role::kStrips) && property.is_list &&
                   is_index_property(property)) {
          SWW_RETURN_IF_ERROR(r == Role::kFace ? read_face(element, property, record, ended)
                                               : read_strip(element, property, record, ended));
        } else {
          SWW_RETURN_IF_ERROR(skip_property(element, property, record, ended));
        }
      }
      if (ended) return parse_error(declares(element.count, record, plural_name(element.name)));
    }
    return Status::ok();
  }

  bool is_axis(size_t k) const {
    return k == axis_property_[0] || k == axis_property_[1] || k == axis_property_[2];
  }

  // Reserves for the vertex records the bytes left can hold, not for the declared count.
  void reserve_positions(const PlyElement& element) {
    soup_.positions.reserve(
        static_cast<size_t>(std::min<uint64_t>(element.count, body_.max_records(element))));
  }

  // Reserves for as many triangles as the face records the bytes left can hold (each at least
  // three indices, as a face of fewer is refused): a triangle mesh, the common file, fills its
  // vectors without growing them, and a header's claim reserves no more than the file holds.
  void reserve_triangles(const PlyElement& element) {
    uint64_t min_bytes = 0;
    for (const PlyProperty& p : element.properties) {
      const bool indices = p.is_list && is_index_property(p);
      if constexpr (std::is_same_v<Body, AsciiBody>) {
        min_bytes += indices ? 8 : 2;  // a value and its separator; a count and three indices
      } else {
        min_bytes += p.is_list ? ply_size(p.count_type) + (indices ? 3 * ply_size(p.type) : 0)
                               : ply_size(p.type);
      }
    }
    const auto records = static_cast<size_t>(
        std::min<uint64_t>(element.count, body_.bytes_left() / std::max<uint64_t>(1, min_bytes)));
    soup_.corners.reserve(soup_.corners.size() + 3 * records);
    soup_.polygon_start.reserve(soup_.polygon_start.size() + records);
  }

  // Skips a binary element without lists in one step; false when it has lists or is ASCII.
  bool skip_fixed_records(const PlyElement& element) {
    if constexpr (std::is_same_v<Body, AsciiBody>) {
      return false;
    } else {
      size_t record = 0;
      for (const PlyProperty& p : element.properties) {
        if (p.is_list) return false;
        record += ply_size(p.type);
      }
      if (!body_.has(element.count, record)) return false;  // the record loop names the end
      body_.skip(element.count, record);
      return true;
    }
  }

  Status read_coordinate(const PlyProperty& property, size_t k, uint64_t record, bool& ended) {
    Status error;
    const int axis = k == axis_property_[0] ? 0 : k == axis_property_[1] ? 1 : 2;
    const Next next = body_.coordinate(property.type, record, soup_.positions.back()[axis], error);
    ended = next == Next::kEnd;
    return next == Next::kError ? error : Status::ok();
  }

  Status not_a_number(const std::string& element, uint64_t record,
                      const PlyProperty& property) const {
    return parse_error(body_.text() + " is not a number (" + element + " " + str(record) +
                       ", property " + property.name + ")");
  }

  // The length of a list; ended at the end of the file.
  Status read_count(const PlyElement& element, const PlyProperty& property, uint64_t record,
                    uint64_t& count, bool& ended) {
    int64_t value = 0;
    const Next next = body_.integer(property.count_type, value);
    ended = next == Next::kEnd;
    if (next == Next::kValue && value >= 0) {
      count = static_cast<uint64_t>(value);
      return Status::ok();
    }
    if (ended) return Status::ok();
    return parse_error(body_.where() + "bad list length " + body_.text() + " in " + element.name +
                       " " + str(record));
  }

  // A list's entries must be in the file: binary sizes are checked up front (a claimed count
  // allocates nothing either way), ASCII lists when they run out (list_ended()).
  Status check_list_room(const PlyElement& element, const PlyProperty& property, uint64_t record,
                         uint64_t count) const {
    if constexpr (std::is_same_v<Body, AsciiBody>) {
      return Status::ok();
    } else {
      if (body_.has(count, ply_size(property.type))) return Status::ok();
      return parse_error(element.name + " " + str(record) + " declares " + str(count) +
                         " entries of " + str(ply_size(property.type)) + " bytes, " +
                         str(body_.bytes_left()) + " bytes remain");
    }
  }

  // `where` is where the list starts.
  static Status list_ended(const std::string& where, const PlyElement& element, uint64_t record,
                           uint64_t count, uint64_t read) {
    return parse_error(where + element.name + " " + str(record) + " declares " + str(count) +
                       " entries, the file ends after " + str(read));
  }

  Status read_face(const PlyElement& element, const PlyProperty& property, uint64_t record,
                   bool& ended) {
    uint64_t count = 0;
    SWW_RETURN_IF_ERROR(read_count(element, property, record, count, ended));
    if (ended) return Status::ok();
    const size_t mark = body_.mark();  // where the list starts, for messages
    SWW_RETURN_IF_ERROR(check_list_room(element, property, record, count));
    face_.clear();
    for (uint64_t k = 0; k < count; ++k) {
      int64_t index = 0;
      const Next next = body_.integer(property.type, index);
      if (next == Next::kEnd) return list_ended(body_.where_at(mark), element, record, count, k);
      if (next == Next::kError) {
        return parse_error(body_.where() + "bad vertex index " + body_.text() + " in face " +
                           str(record));
      }
      face_.push_back(index);
    }
    if (!face_indices_ok(face_, num_vertices_)) {
      SWW_RETURN_IF_ERROR(check_face_indices(face_, record, num_vertices_, body_.where_at(mark)));
    }
    soup_.corners.insert(soup_.corners.end(), face_.begin(), face_.end());
    soup_.polygon_start.push_back(soup_.corners.size());
    return Status::ok();
  }

  Status read_strip(const PlyElement& element, const PlyProperty& property, uint64_t record,
                    bool& ended) {
    uint64_t count = 0;
    SWW_RETURN_IF_ERROR(read_count(element, property, record, count, ended));
    if (ended) return Status::ok();
    const std::string where = body_.where();
    SWW_RETURN_IF_ERROR(check_list_room(element, property, record, count));
    strips_.restart();
    for (uint64_t k = 0; k < count; ++k) {
      int64_t entry = 0;
      const Next next = body_.integer(property.type, entry);
      if (next == Next::kEnd) return list_ended(where, element, record, count, k);
      if (next == Next::kError) {
        return parse_error(body_.where() + "bad vertex index " + body_.text() + " in " +
                           element.name + " " + str(record));
      }
      if (is_restart(entry, property.type)) {
        strips_.restart();
        continue;
      }
      if (entry < 0 || static_cast<uint64_t>(entry) >= num_vertices_) {
        return invalid_mesh(body_.where() + element.name + " " + str(record) + ": entry " + str(k) +
                            " references vertex " + std::to_string(entry) + " of " +
                            str(num_vertices_) + " (only -1, a restart, may lie outside)");
      }
      strips_.add(entry, soup_);
    }
    return Status::ok();
  }

  // Skips `count` values of the property's type; `skipped` says how many the file held.
  Status skip_values(const PlyElement& element, const PlyProperty& property, uint64_t record,
                     uint64_t count, uint64_t& skipped) {
    if constexpr (std::is_same_v<Body, AsciiBody>) {
      for (skipped = 0; skipped < count; ++skipped) {
        double value = 0.0;
        const Next next = body_.number(property.type, value);
        if (next == Next::kEnd) return Status::ok();
        if (next == Next::kError) {
          return prefixed(body_.where(), not_a_number(element.name, record, property));
        }
      }
    } else {
      skipped = body_.has(count, ply_size(property.type)) ? count : 0;
      body_.skip(skipped, ply_size(property.type));
    }
    return Status::ok();
  }

  Status skip_property(const PlyElement& element, const PlyProperty& property, uint64_t record,
                       bool& ended) {
    uint64_t skipped = 0;
    if (!property.is_list) {
      SWW_RETURN_IF_ERROR(skip_values(element, property, record, 1, skipped));
      ended = skipped == 0;
      return Status::ok();
    }
    uint64_t count = 0;
    SWW_RETURN_IF_ERROR(read_count(element, property, record, count, ended));
    if (ended) return Status::ok();
    const std::string where = body_.where();
    SWW_RETURN_IF_ERROR(check_list_room(element, property, record, count));
    SWW_RETURN_IF_ERROR(skip_values(element, property, record, count, skipped));
    return skipped < count ? list_ended(where, element, record, count, skipped) : Status::ok();
  }

  static constexpr size_t kNone = static_cast<size_t>(-1);

  const PlyHeader& header_;
  Body& body_;
  size_t vertex_element_ = kNone;
  size_t last_element_ = 0;
  size_t axis_property_[3] = {0, 0, 0};
  uint64_t num_vertices_ = 0;
  PolygonSoup soup_;
  std::vector<int64_t> face_;
  StripAssembler strips_;
};

}  // namespace

Result<PolygonSoup> read_ply(const std::vector<uint8_t>& bytes, bool check_binary_coordinates) {
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  Result<PlyHeader> header = parse_ply_header(text);
  if (!header) return header.status();
  if (header->encoding == PlyHeader::Encoding::kAscii) {
    AsciiBody body(text, *header);
    return PlyBodyReader<AsciiBody>(*header, body).read();
  }
  BinaryBody body(bytes, header->body_offset, header->encoding == PlyHeader::Encoding::kBigEndian,
                  check_binary_coordinates);
  return PlyBodyReader<BinaryBody>(*header, body).read();
}

}  // namespace sww::scan
