// Pre-check and reader of OBJ files in one walk: "v x y z" and "f a b c ..." lines; every other
// statement (vt, vn, g, usemtl, ...) is skipped. Checked alone (precheck_obj()) or checked and
// read into a polygon soup as it goes (read_obj()), with the same messages either way.
#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/file_scan.h"
#include "mesh/mesh_precheck.h"

namespace sww::scan {
namespace {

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

// The walk over `text`; the vertices and faces go to `soup` when it is given.
Result<DeclaredCounts> walk_obj(std::string_view text, PolygonSoup* soup) {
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
      glm::dvec3 position(0.0);
      for (int k = 0; k < 3; ++k) {
        const std::string_view token = next_token(line);
        if (token.empty()) {
          return parse_error(where + "vertex " + str(counts.vertices) +
                             " has fewer than three coordinates");
        }
        SWW_RETURN_IF_ERROR(check_coordinate(token, counts.vertices, where));
        if (soup != nullptr) position[k] = static_cast<double>(parse_float_coordinate(token));
      }
      if (soup != nullptr) soup->positions.push_back(position);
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
      if (soup != nullptr) {
        soup->corners.insert(soup->corners.end(), face.begin(), face.end());
        soup->polygon_start.push_back(soup->corners.size());
      }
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

}  // namespace

Result<DeclaredCounts> precheck_obj(std::string_view text) {
  return walk_obj(text, nullptr);
}

Result<PolygonSoup> read_obj(std::string_view text) {
  PolygonSoup soup;
  Result<DeclaredCounts> counts = walk_obj(text, &soup);
  if (!counts) return counts.status();
  return soup;
}

}  // namespace sww::scan
