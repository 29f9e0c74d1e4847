// Pre-check and reader of STL files in one walk: binary (80-byte header, uint32 count, 50 bytes
// per triangle) or ASCII facets. Checked alone (precheck_stl()) or checked and read as it goes
// (read_stl()), corners merged by position as OpenMesh's STL reader merges them.
#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/file_scan.h"
#include "mesh/mesh_precheck.h"

namespace sww::scan {
namespace {

constexpr size_t kStlHeaderBytes = 84;
constexpr size_t kStlTriangleBytes = 50;

// The vertices of an STL soup: a corner at the position of an earlier one is that vertex.
// Positions compare as OpenMesh's reader compares them (its CmpVec, with its default epsilon
// FLT_MIN): equal within FLT_MIN per coordinate, so +0 and -0 are one position.
class StlVertices {
 public:
  explicit StlVertices(PolygonSoup& soup) : soup_(soup) {}

  void add_corner(const float p[3]) {
    const auto [it, added] =
        index_.try_emplace({p[0], p[1], p[2]}, static_cast<int64_t>(soup_.positions.size()));
    if (added) soup_.positions.emplace_back(p[0], p[1], p[2]);
    soup_.corners.push_back(it->second);
    if (soup_.corners.size() % 3 == 0) soup_.polygon_start.push_back(soup_.corners.size());
  }

 private:
  struct Point {
    float x, y, z;
  };
  struct Compare {
    bool operator()(const Point& a, const Point& b) const {
      if (std::fabs(a.x - b.x) > FLT_MIN) return a.x < b.x - FLT_MIN;
      if (std::fabs(a.y - b.y) > FLT_MIN) return a.y < b.y - FLT_MIN;
      return a.z < b.z - FLT_MIN;
    }
  };

  PolygonSoup& soup_;
  std::map<Point, int64_t, Compare> index_;
};

bool looks_like_ascii_stl(std::string_view text) {
  std::string_view probe = text.substr(0, 1024);
  if (next_token(probe) != "solid") return false;
  const std::string_view head = text.substr(0, 1024);
  return head.find("facet") != std::string_view::npos ||
         head.find("endsolid") != std::string_view::npos;
}

Result<DeclaredCounts> walk_stl_binary(const std::vector<uint8_t>& bytes, StlVertices* vertices) {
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
    float corners[9];
    for (size_t k = 0; k < 9; ++k) {
      const uint8_t* at = bytes.data() + kStlHeaderBytes + t * kStlTriangleBytes + 12 + 4 * k;
      const auto bits = static_cast<uint32_t>(read_uint(at, 4, false));
      float& x = corners[k];
      std::memcpy(&x, &bits, 4);
      if (!std::isfinite(x)) {
        return invalid_mesh("triangle " + str(t) + " has " +
                            (std::isnan(x) ? "a NaN" : "an infinite") + " coordinate");
      }
    }
    if (vertices != nullptr) {
      for (size_t c = 0; c < 3; ++c) vertices->add_corner(corners + 3 * c);
    }
  }
  DeclaredCounts counts;
  counts.faces = declared;
  counts.vertices_known = false;
  return counts;
}

Result<DeclaredCounts> walk_stl_ascii(std::string_view text, StlVertices* vertices) {
  LineReader lines(text);
  std::string_view line;
  DeclaredCounts counts;
  counts.vertices_known = false;
  size_t corners = 0;
  std::array<float, 3> facet[3];
  while (lines.next(line)) {
    const std::string where = at_line(lines.number());
    const std::string_view keyword = next_token(line);
    if (keyword == "vertex") {
      const size_t vertex = 3 * counts.faces + corners;
      float corner[3];
      for (int k = 0; k < 3; ++k) {
        const std::string_view token = next_token(line);
        if (token.empty()) {
          return parse_error(where + "vertex " + str(vertex) + " has fewer than three coordinates");
        }
        SWW_RETURN_IF_ERROR(check_coordinate(token, vertex, where));
        if (vertices != nullptr) corner[k] = parse_float_coordinate(token);
      }
      // A facet with more than three corners is refused at its end: none of its corners count.
      if (vertices != nullptr && corners < 3) facet[corners] = {corner[0], corner[1], corner[2]};
      ++corners;
    } else if (keyword == "endfacet") {
      if (corners != 3) {
        return parse_error(where + "facet " + str(counts.faces) + " has " + str(corners) +
                           " vertices, 3 expected");
      }
      if (vertices != nullptr) {
        for (const auto& c : facet) vertices->add_corner(c.data());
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
  return looks_like_ascii_stl(text) ? walk_stl_ascii(text, nullptr)
                                    : walk_stl_binary(bytes, nullptr);
}

Result<PolygonSoup> read_stl(const std::vector<uint8_t>& bytes) {
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  PolygonSoup soup;
  StlVertices vertices(soup);
  Result<DeclaredCounts> counts = looks_like_ascii_stl(text) ? walk_stl_ascii(text, &vertices)
                                                             : walk_stl_binary(bytes, &vertices);
  if (!counts) return counts.status();
  return soup;
}

}  // namespace sww::scan
