// save_mesh: OBJ, PLY (binary little-endian or ASCII, with optional per-face ids and colours)
// and OFF writers (glTF is written by gltf_io.h). Text coordinates use the shortest decimal that
// parses back to the same double (std::to_chars); binary PLY writes IEEE doubles or floats,
// little-endian on any host.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "common/file_io.h"
#include "mesh/file_scan.h"
#include "mesh/gltf_io.h"
#include "mesh/mesh_checks.h"
#include "mesh/mesh_io.h"

namespace sww {
namespace {

std::string str(size_t n) {
  return std::to_string(n);
}

void append(std::vector<uint8_t>& out, const std::string& text) {
  out.insert(out.end(), text.begin(), text.end());
}

void append_number(std::vector<uint8_t>& out, double x) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof(buffer), x);
  out.insert(out.end(), buffer, r.ptr);
}

void append_number(std::vector<uint8_t>& out, int64_t x) {
  char buffer[24];
  const auto r = std::to_chars(buffer, buffer + sizeof(buffer), x);
  out.insert(out.end(), buffer, r.ptr);
}

using scan::append_little_endian;

void append_vertex_line(std::vector<uint8_t>& out, const char* prefix, const glm::dvec3& p) {
  append(out, prefix);
  for (int k = 0; k < 3; ++k) {
    if (k > 0) out.push_back(' ');
    append_number(out, p[k]);
  }
  out.push_back('\n');
}

std::vector<uint8_t> encode_obj(const IndexedMesh& mesh) {
  std::vector<uint8_t> out;
  append(out, "# SwingWrapper\n");
  for (const glm::dvec3& p : mesh.positions) append_vertex_line(out, "v ", p);
  for (const Triangle& t : mesh.triangles) {
    append(out, "f");
    for (uint32_t v : t) {
      out.push_back(' ');
      append_number(out, static_cast<int64_t>(v) + 1);
    }
    out.push_back('\n');
  }
  return out;
}

std::vector<uint8_t> encode_off(const IndexedMesh& mesh) {
  std::vector<uint8_t> out;
  append(out, "OFF\n" + str(mesh.num_vertices()) + " " + str(mesh.num_triangles()) + " 0\n");
  for (const glm::dvec3& p : mesh.positions) append_vertex_line(out, "", p);
  for (const Triangle& t : mesh.triangles) {
    append(out, "3");
    for (uint32_t v : t) {
      out.push_back(' ');
      append_number(out, static_cast<int64_t>(v));
    }
    out.push_back('\n');
  }
  return out;
}

std::string ply_header(const IndexedMesh& mesh, const SaveOptions& options) {
  const bool ascii = options.ply_encoding == PlyEncoding::kAscii;
  const std::string scalar =
      !ascii && options.ply_precision == PlyPrecision::kFloat ? "float" : "double";
  std::string header = "ply\nformat ";
  header += ascii ? "ascii 1.0\n" : "binary_little_endian 1.0\n";
  header += "comment SwingWrapper\nelement vertex " + str(mesh.num_vertices()) + "\n";
  for (const char* axis : {"x", "y", "z"}) header += "property " + scalar + " " + axis + "\n";
  header += "element face " + str(mesh.num_triangles()) + "\n";
  header += "property list uchar int vertex_indices\n";
  if (!options.face_ids.empty()) header += "property int triangloid\n";
  if (!options.face_colors.empty()) {
    header += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  }
  return header + "end_header\n";
}

void append_ply_face_ascii(std::vector<uint8_t>& out, const IndexedMesh& mesh,
                           const SaveOptions& options, size_t f) {
  append(out, "3");
  for (uint32_t v : mesh.triangles[f]) {
    out.push_back(' ');
    append_number(out, static_cast<int64_t>(v));
  }
  if (!options.face_ids.empty()) {
    out.push_back(' ');
    append_number(out, static_cast<int64_t>(options.face_ids[f]));
  }
  if (!options.face_colors.empty()) {
    for (uint8_t c : options.face_colors[f]) {
      out.push_back(' ');
      append_number(out, static_cast<int64_t>(c));
    }
  }
  out.push_back('\n');
}

void append_ply_face_binary(std::vector<uint8_t>& out, const IndexedMesh& mesh,
                            const SaveOptions& options, size_t f) {
  out.push_back(3);
  for (uint32_t v : mesh.triangles[f]) append_little_endian(out, static_cast<int32_t>(v));
  if (!options.face_ids.empty()) append_little_endian(out, options.face_ids[f]);
  if (!options.face_colors.empty()) {
    for (uint8_t c : options.face_colors[f]) out.push_back(c);
  }
}

std::vector<uint8_t> encode_ply(const IndexedMesh& mesh, const SaveOptions& options) {
  std::vector<uint8_t> out;
  append(out, ply_header(mesh, options));
  const bool ascii = options.ply_encoding == PlyEncoding::kAscii;
  for (const glm::dvec3& p : mesh.positions) {
    if (ascii) {
      append_vertex_line(out, "", p);
    } else if (options.ply_precision == PlyPrecision::kFloat) {
      for (int k = 0; k < 3; ++k) append_little_endian(out, static_cast<float>(p[k]));
    } else {
      for (int k = 0; k < 3; ++k) append_little_endian(out, p[k]);
    }
  }
  for (size_t f = 0; f < mesh.num_triangles(); ++f) {
    if (ascii)
      append_ply_face_ascii(out, mesh, options, f);
    else
      append_ply_face_binary(out, mesh, options, f);
  }
  return out;
}

Status check_saveable(const IndexedMesh& mesh, const SaveOptions& options, bool is_ply) {
  const auto bad = [](const std::string& what) {
    return Status(StatusCode::kInvalidArgument, what);
  };
  const size_t n = mesh.num_vertices();
  if (n > static_cast<size_t>(INT32_MAX)) return bad("too many vertices for 32-bit indices");
  SWW_RETURN_IF_ERROR(check_finite_positions(mesh.positions, StatusCode::kInvalidArgument));
  for (size_t f = 0; f < mesh.num_triangles(); ++f) {
    for (uint32_t v : mesh.triangles[f]) {
      if (v >= n) return vertex_index_error(f, v, n, StatusCode::kInvalidArgument);
    }
  }
  const bool extras = !options.face_ids.empty() || !options.face_colors.empty();
  if (extras && !is_ply) return bad("face ids and colours can only be written to PLY");
  if (!options.face_ids.empty() && options.face_ids.size() != mesh.num_triangles()) {
    return bad(str(options.face_ids.size()) + " face ids for " + str(mesh.num_triangles()) +
               " faces");
  }
  if (!options.face_colors.empty() && options.face_colors.size() != mesh.num_triangles()) {
    return bad(str(options.face_colors.size()) + " face colours for " + str(mesh.num_triangles()) +
               " faces");
  }
  return Status::ok();
}

}  // namespace

Status save_mesh(const std::string& path, const IndexedMesh& mesh, const SaveOptions& options) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const bool gltf = ext == ".glb" || ext == ".gltf";
  if (ext != ".obj" && ext != ".ply" && ext != ".off" && !gltf) {
    return Status(
        StatusCode::kUnsupported,
        path + ": cannot save '" + ext + "' files (expected .obj, .ply, .off, .glb or .gltf)");
  }
  SWW_RETURN_IF_ERROR(check_saveable(mesh, options, ext == ".ply").with_context(path));
  if (gltf) {
    Result<std::vector<uint8_t>> bytes = encode_gltf(mesh, ext == ".glb");
    if (!bytes) return bytes.status().with_context(path);
    return write_file_atomic(path, *bytes);
  }
  const std::vector<uint8_t> bytes = ext == ".obj"   ? encode_obj(mesh)
                                     : ext == ".off" ? encode_off(mesh)
                                                     : encode_ply(mesh, options);
  return write_file_atomic(path, bytes);
}

}  // namespace sww
