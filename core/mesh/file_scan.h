// What the pre-check of mesh files (mesh_precheck.h) and our own readers share (internal to
// mesh/): tokens, lines and numbers of text files, little- and big-endian integers of binary
// ones (and the little-endian values the binary writers append), and the checks of coordinates and
// face indices with their messages, which name the line ("line 12: vertex 7 has a NaN coordinate").
// Header-only: these run per token.
#pragma once

#include <algorithm>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "common/status.h"
#include "mesh/mesh_checks.h"

namespace sww::scan {

inline std::string str(uint64_t n) {
  return std::to_string(n);
}

inline Status parse_error(const std::string& message) {
  return Status(StatusCode::kParseError, message);
}
inline Status invalid_mesh(const std::string& message) {
  return Status(StatusCode::kInvalidMesh, message);
}
inline Status unsupported(const std::string& message) {
  return Status(StatusCode::kUnsupported, message);
}

inline std::string at_line(size_t line) {
  return "line " + str(line) + ": ";
}

inline bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

// Splits off the next whitespace-separated token of `rest`; empty at the end.
inline std::string_view next_token(std::string_view& rest) {
  size_t i = 0;
  while (i < rest.size() && (is_space(rest[i]) || rest[i] == '\n')) ++i;
  size_t j = i;
  while (j < rest.size() && !is_space(rest[j]) && rest[j] != '\n') ++j;
  const std::string_view token = rest.substr(i, j - i);
  rest.remove_prefix(j);
  return token;
}

// The length of the line terminator at the start of `rest`: 2 for CR LF, 1 for LF or a CR alone
// (some CAD packages end lines with CR alone), 0 elsewhere.
inline size_t line_end_length(std::string_view rest) {
  if (rest.empty()) return 0;
  if (rest[0] == '\n') return 1;
  if (rest[0] != '\r') return 0;
  return rest.size() > 1 && rest[1] == '\n' ? 2 : 1;
}

// Whether `text` ends a line with a CR that no LF follows (neither OpenMesh's readers nor a
// plain split on LF take such files).
inline bool has_lone_cr(std::string_view text) {
  for (size_t i = text.find('\r'); i != std::string_view::npos; i = text.find('\r', i + 1)) {
    if (i + 1 == text.size() || text[i + 1] != '\n') return true;
  }
  return false;
}

// Iterates over the lines of a buffer, counting them from 1. Lines end in LF, CR LF or a CR
// alone; the terminator is not part of the line.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text), rest_(text) {}
  bool next(std::string_view& line) {
    if (rest_.empty()) return false;
    // One scan to the first terminator: two find()s would each run to the end of a file whose
    // lines have no CR, making a large file quadratic.
    const size_t end = rest_.find_first_of("\r\n");
    line = rest_.substr(0, end);
    rest_.remove_prefix(end == std::string_view::npos ? rest_.size() : end);
    rest_.remove_prefix(line_end_length(rest_));
    ++number_;
    return true;
  }
  size_t number() const { return number_; }
  // The offset in the text just past the last line read and its terminator.
  size_t offset() const { return text_.size() - rest_.size(); }

 private:
  std::string_view text_;
  std::string_view rest_;
  size_t number_ = 0;
};

inline bool parse_int(std::string_view token, int64_t& value) {
  if (!token.empty() && token[0] == '+') token.remove_prefix(1);
  const auto r = std::from_chars(token.data(), token.data() + token.size(), value);
  return r.ec == std::errc() && r.ptr == token.data() + token.size();
}

inline bool parse_double(std::string_view token, double& value) {
  if (!token.empty() && token[0] == '+') token.remove_prefix(1);
  const auto r = std::from_chars(token.data(), token.data() + token.size(), value);
  return r.ec == std::errc() && r.ptr == token.data() + token.size() && !token.empty();
}

// Why check_coordinate() refuses `token`. Out of line and cold: the check runs per coordinate.
__attribute__((noinline, cold)) inline Status coordinate_error(std::string_view token,
                                                               size_t vertex,
                                                               const std::string& where,
                                                               std::string_view reader) {
  double x = 0.0;
  if (!parse_double(token, x)) {
    return parse_error(where + "vertex " + str(vertex) + ": '" + std::string(token) +
                       "' is not a number");
  }
  if (std::isnan(x)) return invalid_mesh(where + "vertex " + str(vertex) + " has a NaN coordinate");
  if (std::isinf(x)) {
    return invalid_mesh(where + "vertex " + str(vertex) + " has an infinite coordinate");
  }
  return unsupported(where + "vertex " + str(vertex) + ": coordinate " + std::string(token) +
                     " is outside single-precision range (" + std::string(reader) + ")");
}

// parse_float_coordinate() for what from_chars refuses. Out of line and cold.
__attribute__((noinline, cold)) inline float parse_float_coordinate_slowly(std::string_view token) {
  const std::string digits(token);
  return std::strtof(digits.c_str(), nullptr);
}

// A vertex coordinate as it will be read: a finite number within float range. `reader` says
// who reads it in single precision, for the message.
inline Status check_coordinate(std::string_view token, size_t vertex, const std::string& where,
                               std::string_view reader = "OpenMesh reads floats") {
  double x = 0.0;
  if (parse_double(token, x) && std::fabs(x) <= static_cast<double>(FLT_MAX)) return Status::ok();
  return coordinate_error(token, vertex, where, reader);
}

// A coordinate token that check_coordinate() accepted, as a stream extraction into a float
// reads it (what OpenMesh's text readers did, and so the positions every earlier load gave):
// rounded once, straight to the nearest float. from_chars refuses what rounds below float range
// or to its edge; strtof (which the stream extraction calls) reads those.
inline float parse_float_coordinate(std::string_view token) {
  if (token[0] == '+') token.remove_prefix(1);
  float f = 0.0f;
  const auto r = std::from_chars(token.data(), token.data() + token.size(), f);
  if (r.ec == std::errc() && r.ptr == token.data() + token.size()) return f;
  return parse_float_coordinate_slowly(token);
}

// Whether check_face_indices() accepts `face`, without allocating: the per-face fast path.
inline bool face_indices_ok(const std::vector<int64_t>& face, size_t num_vertices) {
  if (face.size() < 3 || face.size() > 16) return false;  // long polygons: the sorting check
  for (size_t i = 0; i < face.size(); ++i) {
    if (face[i] < 0 || static_cast<uint64_t>(face[i]) >= num_vertices) return false;
    for (size_t j = 0; j < i; ++j) {
      if (face[j] == face[i]) return false;
    }
  }
  return true;
}

// A face's corner indices: in range and pairwise distinct (OpenMesh would drop repeats).
inline Status check_face_indices(const std::vector<int64_t>& face, size_t face_number,
                                 size_t num_vertices, const std::string& where) {
  if (face_indices_ok(face, num_vertices)) return Status::ok();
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

inline std::string declares(uint64_t declared, uint64_t found, const std::string& element) {
  return "header declares " + str(declared) + " " + element + ", file ends after " + str(found);
}

// Tokens of the ASCII body, with the line each one is on.
class TokenReader {
 public:
  TokenReader(std::string_view text, size_t first_line) : rest_(text), line_(first_line) {}
  bool next(std::string_view& token) {
    while (!rest_.empty() && (is_space(rest_[0]) || rest_[0] == '\n')) {
      // A line ends at LF, CR LF (counted once, at its LF) or a CR alone.
      const bool lone_cr = rest_[0] == '\r' && line_end_length(rest_) == 1;
      if (rest_[0] == '\n' || lone_cr) ++line_;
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
  size_t bytes_left() const { return rest_.size(); }

 private:
  std::string_view rest_;
  size_t line_;
};

inline uint64_t read_uint(const uint8_t* p, size_t size, bool big_endian) {
  uint64_t value = 0;
  for (size_t i = 0; i < size; ++i) {
    const size_t k = big_endian ? i : size - 1 - i;
    value = (value << 8) | p[k];
  }
  return value;
}

// Appends `value`'s bytes (an integer or an IEEE float) least significant first, on any host.
template <typename T>
void append_little_endian(std::vector<uint8_t>& out, T value) {
  static_assert(sizeof(T) <= sizeof(uint64_t));
  uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof(T));
  for (size_t i = 0; i < sizeof(T); ++i) out.push_back(static_cast<uint8_t>(bits >> (8 * i)));
}

}  // namespace sww::scan
