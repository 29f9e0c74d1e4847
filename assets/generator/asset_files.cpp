// The asset list and its serialization: OBJ text with round-trip coordinates, the broken files
// written by hand, and a binary PLY cut short (see asset_files.h).
#include "asset_files.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <system_error>

#include "asset_shapes.h"
#include "cad_shapes.h"

namespace sww::assets {
namespace {

constexpr double kPi = 3.14159265358979323846;

void append_number(std::string& out, double x) {
  std::array<char, 32> buffer;
  const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), x);
  if (error == std::errc()) out.append(buffer.data(), end);
}

IndexedMesh rounded(IndexedMesh mesh) {
  for (glm::dvec3& p : mesh.positions) {
    p = {round_coordinate(p.x), round_coordinate(p.y), round_coordinate(p.z)};
  }
  return mesh;
}

// Two triangles with a vertex and no edge in common.
IndexedMesh make_bowtie() {
  IndexedMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0.5, 0}, {1, -0.5, 0}, {-1, -0.5, 0}, {-1, 0.5, 0}};
  mesh.triangles = {{0, 2, 1}, {0, 4, 3}};
  return mesh;
}

// A closed tetrahedron with a fin: edge (0, 1) has three faces.
IndexedMesh make_nonmanifold_edge() {
  IndexedMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.5, -1, 0.5}};
  mesh.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}, {0, 1, 4}};
  return mesh;
}

const std::vector<glm::dvec3>& tetrahedron_positions() {
  static const std::vector<glm::dvec3> positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  return positions;
}

// A cube as binary little-endian PLY, cut in the middle of its face list.
std::string make_truncated_ply() {
  std::string out =
      "ply\nformat binary_little_endian 1.0\ncomment cut in the middle of the face list\n"
      "element vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 12\nproperty list uchar int vertex_indices\nend_header\n";
  auto put_u32 = [&](uint32_t bits) {
    for (int k = 0; k < 4; ++k) out.push_back(static_cast<char>((bits >> (8 * k)) & 0xffu));
  };
  for (uint32_t v = 0; v < 8; ++v) {
    for (uint32_t axis = 0; axis < 3; ++axis) {
      const float coordinate = ((v >> axis) & 1u) != 0 ? 1.0f : 0.0f;
      uint32_t bits = 0;
      std::memcpy(&bits, &coordinate, sizeof(bits));
      put_u32(bits);
    }
  }
  const std::array<std::array<uint32_t, 3>, 12> faces = {{{0, 2, 1},
                                                          {1, 2, 3},
                                                          {4, 5, 6},
                                                          {5, 7, 6},
                                                          {0, 1, 4},
                                                          {1, 5, 4},
                                                          {2, 6, 3},
                                                          {3, 6, 7},
                                                          {0, 4, 2},
                                                          {2, 4, 6},
                                                          {1, 3, 5},
                                                          {3, 7, 5}}};
  for (const auto& f : faces) {
    out.push_back(3);
    for (uint32_t v : f) put_u32(v);
  }
  const size_t face_bytes = 13;
  out.resize(out.size() - face_bytes * 6 - 7);  // five and a half faces short
  return out;
}

// "v x y z" with the coordinates as written in every asset.
void append_vertex_line(std::string& out, const glm::dvec3& p) {
  out += "v ";
  append_number(out, p.x);
  out += ' ';
  append_number(out, p.y);
  out += ' ';
  append_number(out, p.z);
  out += '\n';
}

std::string tetrahedron_with(const std::string& comment, const std::string& extra_vertex,
                             const std::string& faces) {
  std::string out = "# " + comment + "\n";
  for (const glm::dvec3& p : tetrahedron_positions()) {
    append_vertex_line(out, p);
  }
  return out + extra_vertex + faces;
}

}  // namespace

double round_coordinate(double x) {
  // Dividing by the exact power of ten gives the double nearest to the decimal, whose shortest
  // representation is that decimal; multiplying by 1e-5 would not.
  const double scale = std::pow(10.0, kCoordinateDecimals);
  const double r = std::round(x * scale) / scale;
  return r == 0.0 ? 0.0 : r;
}

std::string format_obj(const std::vector<glm::dvec3>& positions,
                       const std::vector<std::vector<uint32_t>>& faces,
                       const std::vector<std::string>& comment) {
  std::string out;
  for (const std::string& line : comment) out += "# " + line + "\n";
  for (const glm::dvec3& p : positions) {
    append_vertex_line(out, p);
  }
  for (const auto& f : faces) {
    out += 'f';
    for (uint32_t v : f) out += ' ' + std::to_string(v + 1);
    out += '\n';
  }
  return out;
}

std::string format_obj(const IndexedMesh& mesh, const std::vector<std::string>& comment) {
  std::vector<std::vector<uint32_t>> faces;
  faces.reserve(mesh.triangles.size());
  for (const Triangle& t : mesh.triangles) faces.push_back({t[0], t[1], t[2]});
  return format_obj(mesh.positions, faces, comment);
}

// `links` coarse tori (`around` x 6 quads, CAD-like long faces) linked like a chain: each in the
// plane perpendicular to the previous one's, through its hole.
IndexedMesh torus_chain(uint32_t links, uint32_t around = 96) {
  IndexedMesh chain;
  for (uint32_t k = 0; k < links; ++k) {
    IndexedMesh link = make_torus(1.0, 0.2, around, 6);
    for (glm::dvec3& p : link.positions) {
      if (k % 2 == 1) p = {p.x, p.z, p.y};  // into the xz plane (the mirror keeps it closed)
      p.x += 1.5 * k;
    }
    if (k % 2 == 1) {
      for (Triangle& t : link.triangles) std::swap(t[1], t[2]);  // the swap mirrored it
    }
    chain = merge(chain, link);
  }
  return chain;
}

std::vector<AssetMesh> asset_meshes() {
  const double hole = 25.0 * kPi / 180.0;
  const double s = 1.0 / std::sqrt(3.0);
  const std::vector<glm::dvec3> hole_directions = {{s, s, s}, {s, -s, -s}, {-s, s, -s}};
  const glm::dvec3 origin(0.0);
  return {
      {"torus_g1.obj", rounded(make_torus(1.0, 0.4, 64, 24))},
      {"torus_g2.obj", rounded(make_genus_surface(2, 3, 0.5))},
      {"torus_g3.obj", rounded(make_genus_surface(3, 3, 0.5))},
      {"sphere_3holes.obj",
       rounded(cut_holes(make_icosphere(4, 1.0, origin), origin, hole_directions, hole))},
      {"two_spheres.obj",
       rounded(merge(make_icosphere(3, 1.0, {-1.5, 0, 0}), make_icosphere(3, 0.7, {1.5, 0, 0})))},
      // CAD-like inputs (cad_shapes.h): handles, thin walls, slivers, large flat faces.
      {"cad/plate_g20.obj", rounded(make_holed_plate(5, 4, 16, 0.3, 0.15))},
      {"cad/thin_plate_g12.obj", rounded(make_holed_plate(4, 3, 32, 0.4, 0.04))},
      // The density of a CAD export of a part with 22 holes (64 segments per hole).
      {"cad/plate_g22.obj", rounded(make_holed_plate(11, 2, 64, 0.3, 0.25))},
      {"cad/fan_cylinder.obj", rounded(make_fan_cylinder(64, 2.0))},
      {"cad/chamfered_box.obj", rounded(make_chamfered_box(0.1))},
      {"cad/torus_chain.obj", rounded(torus_chain(3))},
      {"cad/torus_chain_g10.obj", rounded(torus_chain(10, 64))},
      {"cad/lattice_g16.obj", rounded(make_holed_plate(4, 4, 24, 0.3, 0.6))},
      {"cad/sliver_slab.obj", rounded(make_sliver_slab(96, 0.2))},
      {"cad/bracket_g4.obj", rounded(make_hole_bracket(0.25))},
      {"broken/nonmanifold_edge.obj", make_nonmanifold_edge()},
      {"broken/bowtie_vertex.obj", make_bowtie()},
      {"broken/moebius.obj", rounded(make_moebius(12, 0.3))},
  };
}

std::vector<AssetFile> asset_files() {
  const std::string origin = "written by sww_make_assets (assets/generator); do not edit";
  std::vector<AssetFile> files;
  for (const AssetMesh& m : asset_meshes()) {
    files.push_back({m.path, format_obj(m.mesh, {m.path + ": " + origin})});
  }
  files.push_back(
      {"broken/nan_coord.obj",
       tetrahedron_with("nan_coord.obj: vertex 5 has a NaN coordinate; " + origin,
                        "v nan 0.5 0.5\n", "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\nf 2 3 5\n")});
  files.push_back({"broken/index_out_of_range.obj",
                   tetrahedron_with("index_out_of_range.obj: face 4 uses vertex 7 of 4; " + origin,
                                    "", "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 7\n")});
  files.push_back({"broken/repeated_index.obj",
                   tetrahedron_with("repeated_index.obj: face 4 repeats vertex 2; " + origin, "",
                                    "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\nf 2 2 4\n")});
  files.push_back(
      {"broken/no_faces.obj", tetrahedron_with("no_faces.obj: vertices only; " + origin, "", "")});
  files.push_back({"broken/truncated.ply", make_truncated_ply()});
  // Valid: a pentagon with a quad on edge (1, 2) and a triangle on edge (2, 3); 6 triangles.
  files.push_back(
      {"broken/mixed_polygons.obj",
       format_obj({{0, 0, 0},
                   {1, 0, 0},
                   {1.3, 0.9, 0},
                   {0.5, 1.5, 0},
                   {-0.3, 0.9, 0},
                   {0, -1, 0},
                   {1, -1, 0},
                   {1.8, 0.2, 0}},
                  {{0, 1, 2, 3, 4}, {0, 5, 6, 1}, {1, 7, 2}},
                  {"mixed_polygons.obj: valid, a triangle, a quad and a pentagon; " + origin})});
  return files;
}

}  // namespace sww::assets
