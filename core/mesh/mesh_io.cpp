// load_mesh: extension -> our readers, checking as they read (OBJ, STL, PLY: one pass over the
// file in memory; OFF: the pre-check, then OpenMesh's reader and count comparison; glTF:
// tinygltf) -> triangulation -> validation.
// save_mesh (mesh_save.cpp): our own OBJ, PLY and OFF writers and tinygltf's, written atomically.
#include "mesh/mesh_io.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "common/file_io.h"
#include "mesh/file_scan.h"
#include "mesh/gltf_io.h"
#include "mesh/mesh_checks.h"
#include "mesh/mesh_precheck.h"
#include "mesh/openmesh_reader.h"
#include "mesh/ply_reader.h"
#include "mesh/triangulate.h"

namespace sww {
namespace {

std::string str(size_t n) {
  return std::to_string(n);
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

bool is_gltf(const std::string& ext) {
  return ext == ".glb" || ext == ".gltf";
}

// The pre-checked formats; glTF is read by tinygltf instead (gltf_io.h).
Result<MeshFormat> load_format(const std::string& ext) {
  if (ext == ".obj") return MeshFormat::kObj;
  if (ext == ".ply") return MeshFormat::kPly;
  if (ext == ".off") return MeshFormat::kOff;
  if (ext == ".stl") return MeshFormat::kStl;
  return Status(StatusCode::kUnsupported,
                "unknown extension '" + ext + "' (expected .obj, .ply, .off, .stl, .glb or .gltf)");
}

// OpenMesh's OFF reader must deliver what the pre-check counted; anything else is a silent
// partial read.
Status compare_counts(const DeclaredCounts& declared, const PolygonSoup& soup) {
  if (declared.vertices_known && soup.positions.size() != declared.vertices) {
    return Status(StatusCode::kParseError, "the file declares " + str(declared.vertices) +
                                               " vertices, OpenMesh read " +
                                               str(soup.positions.size()));
  }
  if (soup.num_polygons() != declared.faces) {
    return Status(StatusCode::kParseError, "the file declares " + str(declared.faces) +
                                               " faces, OpenMesh read " + str(soup.num_polygons()));
  }
  return Status::ok();
}

// Range-checks one polygon and converts it to unsigned indices. Returns false (without error)
// for an STL facet whose corners were merged into one vertex by OpenMesh: a degenerate facet.
Result<bool> polygon_indices(const PolygonSoup& soup, size_t p, bool is_stl,
                             std::vector<uint32_t>& polygon) {
  const size_t n = soup.positions.size();
  const size_t begin = soup.polygon_start[p];
  const size_t end = soup.polygon_start[p + 1];
  const auto invalid = [p](const std::string& what) {
    return Status(StatusCode::kInvalidMesh, "face " + str(p) + " " + what);
  };
  if (end - begin < 3) return invalid("has " + str(end - begin) + " corners, at least 3 needed");
  polygon.clear();
  for (size_t i = begin; i < end; ++i) {
    const int64_t v = soup.corners[i];
    SWW_RETURN_IF_ERROR(check_vertex_index(p, v, n));
    polygon.push_back(static_cast<uint32_t>(v));
  }
  std::vector<uint32_t> sorted = polygon;
  std::sort(sorted.begin(), sorted.end());
  const auto repeat = std::adjacent_find(sorted.begin(), sorted.end());
  if (repeat == sorted.end()) return true;
  if (is_stl) return false;
  return invalid("repeats vertex " + str(*repeat));
}

Result<IndexedMesh> triangulate_soup(PolygonSoup soup, bool is_stl, MeshReport& report) {
  IndexedMesh mesh;
  mesh.triangles.reserve(soup.corners.size() / 3);
  std::vector<uint32_t> polygon;
  size_t not_simple = 0;
  size_t merged_facets = 0;
  for (size_t p = 0; p < soup.num_polygons(); ++p) {
    Result<bool> usable = polygon_indices(soup, p, is_stl, polygon);
    if (!usable) return usable.status();
    if (!*usable) {
      ++merged_facets;
      continue;
    }
    if (polygon.size() > 3) ++report.polygons_triangulated;
    if (!triangulate_polygon(soup.positions, polygon, mesh.triangles)) ++not_simple;
  }
  if (not_simple > 0) {
    report.warnings.push_back(str(not_simple) +
                              " polygons are not simple (self-intersecting or collinear) and "
                              "were fanned");
  }
  if (merged_facets > 0) {
    report.degenerate_faces_removed += merged_facets;
    report.warnings.push_back("removed " + str(merged_facets) +
                              " STL facets with coinciding corners");
  }
  mesh.positions = std::move(soup.positions);
  report.input_triangles = mesh.triangles.size();
  return mesh;
}

// `text` with every line ending (CR LF, or a CR alone) made LF, as OpenMesh's OFF reader splits
// lines.
std::string lf_line_ends(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\r') {
      out.push_back(text[i]);
    } else if (i + 1 == text.size() || text[i + 1] != '\n') {
      out.push_back('\n');
    }
  }
  return out;
}

// An OFF file's polygons: pre-checked, then from OpenMesh's reader, which must deliver what the
// pre-check counted.
Result<PolygonSoup> read_off_soup(const std::string& path, const std::vector<uint8_t>& bytes) {
  Result<DeclaredCounts> checked = precheck_mesh_file(MeshFormat::kOff, bytes);
  if (!checked) return checked.status();
  // Nothing to read: OpenMesh's OFF reader misreads some such headers and allocates without
  // bound (found by fuzz_mesh_readers), so it is not asked.
  if (checked->faces == 0) return PolygonSoup{};
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  Result<PolygonSoup> soup = scan::has_lone_cr(text)
                                 ? read_text_with_openmesh(path, lf_line_ends(text))
                                 : read_with_openmesh(path);
  if (!soup) return soup.status();
  SWW_RETURN_IF_ERROR(compare_counts(*checked, *soup));
  return soup;
}

// A PLY file's polygons: the header and (for the files OpenMesh's reader used to read) the
// body's records checked with the pre-check's messages, then read by read_ply(). The binary
// check steps over fixed-size records without reading them.
Result<PolygonSoup> read_ply_soup(const std::vector<uint8_t>& bytes) {
  Result<DeclaredCounts> checked = precheck_mesh_file(MeshFormat::kPly, bytes);
  if (!checked) return checked.status();
  if (checked->own_ply_reader) return scan::read_ply(bytes);
  if (checked->faces == 0) return PolygonSoup{};
  return scan::read_ply(bytes, /*check_binary_coordinates=*/false);
}

// The file's polygons in one pass of our own readers (OBJ, STL, PLY), which check as they read
// with the pre-check's messages; OFF still goes through OpenMesh's reader.
Result<PolygonSoup> read_soup(const std::string& path, const std::vector<uint8_t>& bytes,
                              MeshFormat format) {
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  Result<PolygonSoup> soup = Status(StatusCode::kInternal, "unknown mesh format");
  switch (format) {
    case MeshFormat::kOff:
      return read_off_soup(path, bytes);
    case MeshFormat::kPly:
      return read_ply_soup(bytes);
    case MeshFormat::kObj:
      soup = scan::read_obj(text);
      break;
    case MeshFormat::kStl:
      soup = scan::read_stl(bytes);
      break;
  }
  // No faces: the vertices are not counted either, as when the pre-check stopped the load.
  if (soup && soup->num_polygons() == 0) return PolygonSoup{};
  return soup;
}

Result<IndexedMesh> load_mesh_in_context(const std::string& path, const LoadOptions& options,
                                         MeshReport& report) {
  const std::string ext = lower_extension(path);
  Result<MeshFormat> format = load_format(ext);
  if (!format && !is_gltf(ext)) return format.status();
  Result<std::vector<uint8_t>> bytes = read_file(path);
  if (!bytes) return bytes.status();
  if (bytes->empty()) return Status(StatusCode::kParseError, "the file is empty");
  Result<PolygonSoup> soup = format ? read_soup(path, *bytes, *format)
                                    : read_gltf(path, *bytes, ext == ".glb", report.warnings);
  if (!soup) return soup.status();
  report.input_vertices = soup->positions.size();
  report.input_faces = soup->num_polygons();
  if (report.input_faces == 0) return Status(StatusCode::kInvalidMesh, "the file has no faces");
  Result<IndexedMesh> mesh =
      triangulate_soup(std::move(soup).value(), format && *format == MeshFormat::kStl, report);
  if (!mesh) return mesh.status();
  if (mesh->triangles.empty()) {
    return Status(StatusCode::kInvalidMesh, "all faces are degenerate (zero area)");
  }
  ValidateOptions validate_options;
  validate_options.repair = options.repair;
  validate_options.weld = options.weld;
  return validate_mesh(std::move(mesh).value(), validate_options, &report);
}

}  // namespace

Result<IndexedMesh> load_mesh(const std::string& path, const LoadOptions& options,
                              MeshReport* report) {
  MeshReport scratch;
  MeshReport& out = report != nullptr ? *report : scratch;
  out = MeshReport();
  Result<IndexedMesh> mesh = load_mesh_in_context(path, options, out);
  if (!mesh) {
    // read_file() already names the path.
    if (mesh.status().code() == StatusCode::kIoError) return mesh.status();
    return mesh.status().with_context(path);
  }
  return mesh;
}

}  // namespace sww
