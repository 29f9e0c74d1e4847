// Our own PLY reader (mesh/ply_reader.h), on hand-made files: triangle strips (restarts, the
// orientation of odd triangles, degenerate joins; ASCII, little- and big-endian) load as
// consistently oriented manifolds, the other variants OpenMesh's reader misses (per-face lists,
// properties before the face list, count types, integer coordinates, the face element first)
// load like the plain file, and truncated, huge-count and bad files are refused with the problem
// and where it is.
#include "mesh/ply_reader.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "mesh/corner_table.h"
#include "mesh/mesh_io.h"
#include "mesh/mesh_precheck.h"
#include "mesh_test_util.h"
#include "support/face_sets.h"

namespace sww {
namespace {

using test::face_set;
using test::TempDir;
using test::tetrahedron;

// The bytes of a PLY file: header lines, then an ASCII or binary body.
class PlyFile {
 public:
  // `format` is "ascii", "binary_little_endian" or "binary_big_endian".
  explicit PlyFile(const std::string& format)
      : header_("ply\nformat " + format + " 1.0\n"), big_endian_(format == "binary_big_endian") {}

  PlyFile& line(const std::string& text) {
    header_ += text + "\n";
    return *this;
  }
  PlyFile& text(const std::string& body) {
    body_ += body;
    return *this;
  }
  // One binary value in the file's byte order.
  template <typename T>
  PlyFile& value(T v) {
    char raw[sizeof(T)];
    std::memcpy(raw, &v, sizeof(T));
    for (size_t i = 0; i < sizeof(T); ++i)
      body_.push_back(raw[big_endian_ ? sizeof(T) - 1 - i : i]);
    return *this;
  }
  std::string bytes() const { return header_ + "end_header\n" + body_; }

 private:
  std::string header_;
  std::string body_;
  bool big_endian_;
};

// The shortest decimal that reads back as the float `x`.
std::string decimal(double x) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, static_cast<float>(x));
  return std::string(buffer, r.ptr);
}

// Float vertices x, y, z and one tristrips record per strip (int count, int entries).
std::string strip_file(const std::string& format, const IndexedMesh& mesh,
                       const std::vector<std::vector<int32_t>>& strips) {
  PlyFile ply(format);
  ply.line("element vertex " + std::to_string(mesh.num_vertices()))
      .line("property float x")
      .line("property float y")
      .line("property float z")
      .line("element tristrips " + std::to_string(strips.size()))
      .line("property list int int vertex_indices");
  for (const glm::dvec3& p : mesh.positions) {
    if (format == "ascii") {
      ply.text(decimal(p.x) + " " + decimal(p.y) + " " + decimal(p.z) + "\n");
    } else {
      for (int k = 0; k < 3; ++k) ply.value(static_cast<float>(p[k]));
    }
  }
  for (const std::vector<int32_t>& strip : strips) {
    if (format == "ascii") {
      std::string row = std::to_string(strip.size());
      for (int32_t entry : strip) row += " " + std::to_string(entry);
      ply.text(row + "\n");
    } else {
      ply.value(static_cast<int32_t>(strip.size()));
      for (int32_t entry : strip) ply.value(entry);
    }
  }
  return ply.bytes();
}

std::vector<uint8_t> as_bytes(const std::string& s) {
  return std::vector<uint8_t>(s.begin(), s.end());
}

// Faces of the soup, which must all be triangles.
std::vector<Triangle> soup_triangles(const PolygonSoup& soup) {
  std::vector<Triangle> out;
  for (size_t p = 0; p < soup.num_polygons(); ++p) {
    EXPECT_EQ(soup.polygon_start[p + 1] - soup.polygon_start[p], 3u);
    const size_t c = soup.polygon_start[p];
    out.push_back({static_cast<uint32_t>(soup.corners[c]),
                   static_cast<uint32_t>(soup.corners[c + 1]),
                   static_cast<uint32_t>(soup.corners[c + 2])});
  }
  return out;
}

Result<IndexedMesh> load(const std::string& path, MeshReport* report = nullptr) {
  return load_mesh(path, {}, report);
}

// Expects read_ply() to refuse `file` with `code` and exactly `message`.
void expect_refused(const std::string& file, StatusCode code, const std::string& message) {
  Result<PolygonSoup> soup = scan::read_ply(as_bytes(file));
  ASSERT_FALSE(soup.is_ok()) << "accepted: " << message;
  EXPECT_EQ(soup.status().code(), code) << soup.status().message();
  EXPECT_EQ(soup.status().message(), message);
}

// The tetrahedron of mesh_test_util.h, faces {0,2,1}, {0,1,3}, {1,2,3}, {0,3,2}, as one strip:
// (0 2 1), (1 2 3) swapped from (2 1 3), (1 3 0), (0 3 2) swapped from (3 0 2).
const std::vector<int32_t> kTetraStrip = {0, 2, 1, 3, 0, 2};

// ---- Triangle strips

TEST(PlyReaderStrips, OddTrianglesAreSwapped) {
  // An open quad strip: triangle 0 is (0 1 2), triangle 1 (1 2 3) is read as (2 1 3).
  Result<PolygonSoup> soup =
      scan::read_ply(as_bytes(strip_file("ascii", tetrahedron(), {{0, 1, 2, 3}})));
  ASSERT_TRUE(soup.is_ok()) << soup.status().message();
  EXPECT_EQ(soup_triangles(*soup), (std::vector<Triangle>{{0, 1, 2}, {2, 1, 3}}));
}

TEST(PlyReaderStrips, OneStripMakesTheClosedTetrahedron) {
  TempDir dir;
  for (const char* format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
    MeshReport report;
    Result<IndexedMesh> mesh = load(
        dir.write(std::string(format) + ".ply", strip_file(format, tetrahedron(), {kTetraStrip})),
        &report);
    ASSERT_TRUE(mesh) << format << ": " << mesh.status().message();
    EXPECT_EQ(face_set(mesh->triangles), face_set(tetrahedron().triangles)) << format;
    EXPECT_EQ(mesh->positions, tetrahedron().positions) << format;
    EXPECT_EQ(report.faces_flipped, 0u) << format;
    EXPECT_TRUE(report.warnings.empty()) << format << ": " << report.warnings[0];
  }
}

TEST(PlyReaderStrips, RestartsBeginAnEvenTriangle) {
  // Two strips in one list, and the same two as two records: a restart resets the parity.
  const std::vector<int32_t> two = {0, 2, 1, 3, -1, 1, 3, 0, 2};
  for (const auto& strips : {std::vector<std::vector<int32_t>>{two},
                             std::vector<std::vector<int32_t>>{{0, 2, 1, 3}, {1, 3, 0, 2}}}) {
    Result<PolygonSoup> soup = scan::read_ply(as_bytes(strip_file("ascii", tetrahedron(), strips)));
    ASSERT_TRUE(soup.is_ok()) << soup.status().message();
    EXPECT_EQ(soup_triangles(*soup),
              (std::vector<Triangle>{{0, 2, 1}, {1, 2, 3}, {1, 3, 0}, {0, 3, 2}}));
  }
  // A restart at the start, at the end, twice in a row, and strips too short for a triangle.
  Result<PolygonSoup> soup = scan::read_ply(as_bytes(
      strip_file("ascii", tetrahedron(), {{-1, 0, 2, 1, -1, -1, 3, -1, 2, 1, 3, -1}, {0, 1}, {}})));
  ASSERT_TRUE(soup.is_ok()) << soup.status().message();
  EXPECT_EQ(soup_triangles(*soup), (std::vector<Triangle>{{0, 2, 1}, {2, 1, 3}}));
}

TEST(PlyReaderStrips, DegenerateJoinsAreDroppedAndKeepTheParity) {
  // (0 2 1) (1 2 3), then the join 3 3 1 1 (four triangles that repeat a vertex), then the
  // second strip from triangle 6, even: (1 3 0) and (0 3 2) swapped from (3 0 2).
  Result<PolygonSoup> soup = scan::read_ply(as_bytes(
      strip_file("binary_little_endian", tetrahedron(), {{0, 2, 1, 3, 3, 1, 1, 3, 0, 2}})));
  ASSERT_TRUE(soup.is_ok()) << soup.status().message();
  EXPECT_EQ(soup_triangles(*soup),
            (std::vector<Triangle>{{0, 2, 1}, {1, 2, 3}, {1, 3, 0}, {0, 3, 2}}));
  // Strips (0 2 1), (1 3 0 2) and (1 2 3) joined: the first has three entries, so its join
  // repeats 1 once more to start the second at triangle 6, not 5.
  soup = scan::read_ply(as_bytes(
      strip_file("ascii", tetrahedron(), {{0, 2, 1, 1, 1, 1, 1, 3, 0, 2, 2, 1, 1, 2, 3}})));
  ASSERT_TRUE(soup.is_ok()) << soup.status().message();
  EXPECT_EQ(soup_triangles(*soup),
            (std::vector<Triangle>{{0, 2, 1}, {1, 3, 0}, {0, 3, 2}, {1, 2, 3}}));
}

// A torus grid of nu x nv quads as nu strips around v: strip i runs (i, 0) (i + 1, 0) (i, 1)
// (i + 1, 1) ... back to (i, 0) (i + 1, 0), 2 nv triangles. `faces` receives the triangles the
// strips must give, oriented like test::torus() (edge (i, j) -> (i + 1, j)).
std::vector<std::vector<int32_t>> torus_strips(uint32_t nu, uint32_t nv, IndexedMesh& mesh) {
  const double pi = 3.14159265358979323846;
  mesh = IndexedMesh();
  for (uint32_t i = 0; i < nu; ++i) {
    for (uint32_t j = 0; j < nv; ++j) {
      const double u = 2 * pi * i / nu, v = 2 * pi * j / nv;
      const glm::dvec3 p((1 + 0.35 * std::cos(v)) * std::cos(u),
                         (1 + 0.35 * std::cos(v)) * std::sin(u), 0.35 * std::sin(v));
      mesh.positions.push_back(glm::dvec3(glm::vec3(p)));  // exact in float
    }
  }
  const auto id = [&](uint32_t i, uint32_t j) { return (i % nu) * nv + (j % nv); };
  std::vector<std::vector<int32_t>> strips(nu);
  for (uint32_t i = 0; i < nu; ++i) {
    for (uint32_t j = 0; j <= nv; ++j) {
      strips[i].push_back(static_cast<int32_t>(id(i, j)));
      strips[i].push_back(static_cast<int32_t>(id(i + 1, j)));
    }
    for (uint32_t j = 0; j < nv; ++j) {
      mesh.triangles.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
      mesh.triangles.push_back({id(i, j + 1), id(i + 1, j), id(i + 1, j + 1)});
    }
  }
  return strips;
}

// The strips as one list: each joined to the next by repeating its last entry and the next
// one's first, plus one more repeat when the next strip would start at an odd triangle.
std::vector<int32_t> joined(const std::vector<std::vector<int32_t>>& strips) {
  std::vector<int32_t> out;
  for (const std::vector<int32_t>& strip : strips) {
    if (!out.empty()) {
      out.push_back(out.back());
      if (out.size() % 2 == 0) out.push_back(out.back());
      out.push_back(strip[0]);
    }
    out.insert(out.end(), strip.begin(), strip.end());
  }
  return out;
}

std::vector<int32_t> with_restarts(const std::vector<std::vector<int32_t>>& strips) {
  std::vector<int32_t> out;
  for (const std::vector<int32_t>& strip : strips) {
    out.insert(out.end(), strip.begin(), strip.end());
    out.push_back(-1);
  }
  return out;
}

TEST(PlyReaderStrips, TorusStripsLoadAsAConsistentClosedManifold) {
  TempDir dir;
  IndexedMesh expected;
  const std::vector<std::vector<int32_t>> rows = torus_strips(12, 7, expected);
  const std::vector<std::vector<std::vector<int32_t>>> layouts = {
      rows, {with_restarts(rows)}, {joined(rows)}};
  for (const char* format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
    for (size_t layout = 0; layout < layouts.size(); ++layout) {
      const std::string name = std::string(format) + "_" + std::to_string(layout);
      MeshReport report;
      Result<IndexedMesh> mesh =
          load(dir.write(name + ".ply", strip_file(format, expected, layouts[layout])), &report);
      ASSERT_TRUE(mesh) << name << ": " << mesh.status().message();
      EXPECT_EQ(face_set(mesh->triangles), face_set(expected.triangles)) << name;
      EXPECT_EQ(report.faces_flipped, 0u) << name;
      Result<CornerTable> table =
          CornerTable::build(mesh->triangles, static_cast<uint32_t>(mesh->num_vertices()));
      ASSERT_TRUE(table.is_ok()) << name << ": " << table.status().message();
      EXPECT_FALSE(table->has_boundary()) << name;
      EXPECT_TRUE(table->non_manifold_vertices().empty()) << name;
      // V - E + F = 0: genus 1.
      EXPECT_EQ(2 * mesh->num_vertices(), mesh->num_triangles()) << name;
    }
  }
}

TEST(PlyReaderStrips, BinaryBigEndianMatchesAscii) {
  IndexedMesh expected;
  const std::vector<int32_t> strip = joined(torus_strips(5, 4, expected));
  Result<PolygonSoup> ascii = scan::read_ply(as_bytes(strip_file("ascii", expected, {strip})));
  Result<PolygonSoup> big =
      scan::read_ply(as_bytes(strip_file("binary_big_endian", expected, {strip})));
  ASSERT_TRUE(ascii.is_ok()) << ascii.status().message();
  ASSERT_TRUE(big.is_ok()) << big.status().message();
  EXPECT_EQ(big->corners, ascii->corners);
  EXPECT_EQ(big->positions, expected.positions);
}

TEST(PlyReaderStrips, UnsignedListsRestartAtTheBitPatternOfMinusOne) {
  PlyFile ply("binary_little_endian");
  ply.line("element vertex 4").line("property float x").line("property float y");
  ply.line("property float z").line("element tristrips 1");
  ply.line("property list uchar uint vertex_indices");
  for (const glm::dvec3& p : tetrahedron().positions) {
    for (int k = 0; k < 3; ++k) ply.value(static_cast<float>(p[k]));
  }
  ply.value(uint8_t{9});
  for (uint32_t entry : {0u, 2u, 1u, 3u, 0xFFFFFFFFu, 1u, 3u, 0u, 2u}) ply.value(entry);
  Result<PolygonSoup> soup = scan::read_ply(as_bytes(ply.bytes()));
  ASSERT_TRUE(soup.is_ok()) << soup.status().message();
  EXPECT_EQ(soup_triangles(*soup),
            (std::vector<Triangle>{{0, 2, 1}, {1, 2, 3}, {1, 3, 0}, {0, 3, 2}}));
}

// ---- Refusals

const std::string kAsciiStripHeader =
    "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
    "property float z\nelement tristrips 1\nproperty list int int vertex_indices\nend_header\n";
const std::string kAsciiVertices = "0 0 0\n1.5 0 0\n0 1.25 0\n0 0 0.375\n";

TEST(PlyReaderRefusals, BadStripEntriesNameTheLine) {
  const std::string body = kAsciiStripHeader + kAsciiVertices;
  expect_refused(body + "6 0 2 1 7 0 2\n", StatusCode::kInvalidMesh,
                 "line 14: tristrips 0: entry 3 references vertex 7 of 4 (only -1, a restart, "
                 "may lie outside)");
  expect_refused(body + "6 0 2 1\n-2 0 2\n", StatusCode::kInvalidMesh,
                 "line 15: tristrips 0: entry 3 references vertex -2 of 4 (only -1, a restart, "
                 "may lie outside)");
  expect_refused(body + "6 0 2 one 3 0 2\n", StatusCode::kParseError,
                 "line 14: bad vertex index 'one' in tristrips 0");
  expect_refused(body + "-6 0 2 1 3 0 2\n", StatusCode::kParseError,
                 "line 14: bad list length '-6' in tristrips 0");
  expect_refused(kAsciiStripHeader + "0 0 0\n1.5 nan 0\n0 1.25 0\n0 0 0.375\n6 0 2 1 3 0 2\n",
                 StatusCode::kInvalidMesh, "line 11: vertex 1 has a NaN coordinate");
  expect_refused(kAsciiStripHeader + "0 0 0\n1.5 1e39 0\n0 1.25 0\n0 0 0.375\n6 0 2 1 3 0 2\n",
                 StatusCode::kUnsupported,
                 "line 11: vertex 1: coordinate 1e39 is outside single-precision range (loaded "
                 "coordinates are floats)");
}

TEST(PlyReaderRefusals, TruncatedFilesSayWhereTheyEnd) {
  expect_refused(kAsciiStripHeader + "0 0 0\n1.5 0 0\n0 1.25", StatusCode::kParseError,
                 "header declares 4 vertices, file ends after 2");
  expect_refused(kAsciiStripHeader + kAsciiVertices + "6 0 2 1 3\n", StatusCode::kParseError,
                 "line 14: tristrips 0 declares 6 entries, the file ends after 4");
  expect_refused(kAsciiStripHeader + kAsciiVertices, StatusCode::kParseError,
                 "header declares 1 triangle strips, file ends after 0");
  // Binary: the second of two strips is missing; a list whose entries are cut short.
  std::string two = strip_file("binary_little_endian", tetrahedron(), {kTetraStrip, kTetraStrip});
  expect_refused(two.substr(0, two.size() - 28), StatusCode::kParseError,
                 "header declares 2 triangle strips, file ends after 1");
  const std::string one = strip_file("binary_big_endian", tetrahedron(), {kTetraStrip});
  expect_refused(one.substr(0, one.size() - 1), StatusCode::kParseError,
                 "tristrips 0 declares 6 entries of 4 bytes, 23 bytes remain");
}

TEST(PlyReaderRefusals, HugeCountsFailFromTheBytesPresent) {
  // Four billion vertices in 76 bytes of body (four vertices and a strip of 28 bytes): six
  // records of 12 bytes.
  std::string vertices = strip_file("binary_little_endian", tetrahedron(), {kTetraStrip});
  vertices.replace(vertices.find("vertex 4"), 8, "vertex 4000000000");
  expect_refused(vertices, StatusCode::kParseError,
                 "header declares 4000000000 vertices, file ends after 6");
  std::string strips = strip_file("binary_big_endian", tetrahedron(), {kTetraStrip});
  strips.replace(strips.find("tristrips 1"), 11, "tristrips 3000000000");
  expect_refused(strips, StatusCode::kParseError,
                 "header declares 3000000000 triangle strips, file ends after 1");
  // A list claiming two billion entries (8 GB) with 24 bytes left.
  PlyFile ply("binary_big_endian");
  ply.line("element vertex 1").line("property float x").line("property float y");
  ply.line("property float z").line("element tristrips 1");
  ply.line("property list int int vertex_indices");
  ply.value(0.0f).value(0.0f).value(0.0f).value(int32_t{2000000000});
  for (int32_t k = 0; k < 6; ++k) ply.value(k);
  expect_refused(ply.bytes(), StatusCode::kParseError,
                 "tristrips 0 declares 2000000000 entries of 4 bytes, 24 bytes remain");
  expect_refused(kAsciiStripHeader + kAsciiVertices + "4000000000 0 2 1 3 0 2\n",
                 StatusCode::kParseError,
                 "line 14: tristrips 0 declares 4000000000 entries, the file ends after 6");
}

TEST(PlyReaderRefusals, HeaderProblems) {
  const std::string v =
      "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\n";
  expect_refused(v + "element tristrips 0\nproperty list int int vertex_indices\nend_header\n",
                 StatusCode::kParseError, "the vertex element has no property 'z'");
  expect_refused(v + "property float z\nelement tristrips 0\n"
                     "property list int float vertex_indices\nend_header\n",
                 StatusCode::kParseError, "tristrips vertex indices must be integers");
  expect_refused(v + "property float z\nelement tristrips 0\nproperty int vertex_indices\n"
                     "end_header\n",
                 StatusCode::kUnsupported,
                 "property 'vertex_indices' of element 'tristrips' must be a list");
  expect_refused(v + "property float z\nelement strips 0\nproperty list int int vertex_indices\n"
                     "end_header\n",
                 StatusCode::kParseError, "a PLY mesh needs a vertex and a face element");
}

// ---- Other variants OpenMesh's reader refuses or misreads, read like the plain file

// The tetrahedron with float x, y, z and the face lines `faces` (after the vertex element, or
// before it with `faces_first`), ASCII.
std::string ascii_variant(const std::string& vertex_properties, const std::string& vertex_rows,
                          const std::string& face_properties, const std::string& face_rows,
                          bool faces_first = false) {
  const std::string vertex = "element vertex 4\n" + vertex_properties;
  const std::string face = "element face 4\n" + face_properties;
  return "ply\nformat ascii 1.0\n" + (faces_first ? face + vertex : vertex + face) +
         "end_header\n" + (faces_first ? face_rows + vertex_rows : vertex_rows + face_rows);
}

const std::string kXyz = "property float x\nproperty float y\nproperty float z\n";
const std::string kFaceRows = "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";

TEST(PlyReaderVariants, AsciiVariantsLoadTheTetrahedron) {
  TempDir dir;
  const std::string with_texcoords =
      "3 0 2 1 6 0 0 1 0 0 1\n3 0 1 3 6 0 0 1 0 0 1\n3 1 2 3 0\n3 0 3 2 2 0.5 0.5\n";
  const std::string flags_first = "7 3 0 2 1\n0 3 0 1 3\n3 3 1 2 3\n255 3 0 3 2\n";
  const std::string list = "property list uchar int vertex_indices\n";
  const std::vector<std::pair<std::string, std::string>> variants = {
      {"texcoord list after the indices",
       ascii_variant(kXyz, kAsciiVertices, list + "property list uchar float texcoord\n",
                     with_texcoords)},
      {"scalar before the indices",
       ascii_variant(kXyz, kAsciiVertices, "property uchar flags\n" + list, flags_first)},
      {"int32 counts", ascii_variant(kXyz, kAsciiVertices,
                                     "property list int32 uint32 vertex_indices\n", kFaceRows)},
      {"ushort counts",
       ascii_variant(kXyz, kAsciiVertices, "property list ushort short vertex_index\n", kFaceRows)},
      {"char counts",
       ascii_variant(kXyz, kAsciiVertices, "property list char uchar vertex_indices\n", kFaceRows)},
      {"integer coordinates", ascii_variant("property int x\nproperty int y\nproperty int z\n",
                                            "0 0 0\n3 0 0\n0 2 0\n0 0 1\n", list, kFaceRows)},
      {"vertex list property",
       ascii_variant(kXyz + "property list uchar int tags\n",
                     "0 0 0 0\n1.5 0 0 1 7\n0 1.25 0 0\n0 0 0.375 0\n", list, kFaceRows)},
      {"faces before vertices", ascii_variant(kXyz, kAsciiVertices, list, kFaceRows, true)},
  };
  for (const auto& [what, file] : variants) {
    Result<DeclaredCounts> declared = precheck_mesh_file(MeshFormat::kPly, as_bytes(file));
    ASSERT_TRUE(declared.is_ok()) << what << ": " << declared.status().message();
    EXPECT_TRUE(declared->own_ply_reader) << what;
    MeshReport report;
    Result<IndexedMesh> mesh = load(dir.write("variant.ply", file), &report);
    ASSERT_TRUE(mesh) << what << ": " << mesh.status().message();
    EXPECT_EQ(mesh->triangles, tetrahedron().triangles) << what;
    if (what != "integer coordinates") {
      EXPECT_EQ(mesh->positions, tetrahedron().positions) << what;
    }
    EXPECT_TRUE(report.warnings.empty()) << what;
  }
}

TEST(PlyReaderVariants, BinaryFaceListsOfOtherPropertiesAreSkipped) {
  TempDir dir;
  for (const char* format : {"binary_little_endian", "binary_big_endian"}) {
    PlyFile ply(format);
    ply.line("element vertex 4").line("property uchar quality");
    ply.line("property float x").line("property float y").line("property float z");
    ply.line("property list uchar float normals");
    ply.line("element face 4").line("property int flags");
    ply.line("property list uint int vertex_indices").line("property list uchar float texcoord");
    ply.line("element edge 1").line("property int vertex1");  // after the faces: not read
    for (const glm::dvec3& p : tetrahedron().positions) {
      ply.value(uint8_t{200}).value(static_cast<float>(p.x)).value(static_cast<float>(p.y));
      ply.value(static_cast<float>(p.z)).value(uint8_t{3}).value(0.0f).value(0.0f).value(1.0f);
    }
    for (const Triangle& f : tetrahedron().triangles) {
      ply.value(int32_t{-7}).value(uint32_t{3});
      for (uint32_t v : f) ply.value(static_cast<int32_t>(v));
      ply.value(uint8_t{2}).value(0.25f).value(0.75f);
    }
    Result<IndexedMesh> mesh = load(dir.write("binary.ply", ply.bytes()));
    ASSERT_TRUE(mesh) << format << ": " << mesh.status().message();
    EXPECT_EQ(mesh->triangles, tetrahedron().triangles) << format;
    EXPECT_EQ(mesh->positions, tetrahedron().positions) << format;
  }
}

TEST(PlyReaderVariants, RefusalsNameTheRecord) {
  const std::string list = "property list uchar int vertex_indices\n";
  const std::string texcoord = "property list uchar float texcoord\n";
  expect_refused(ascii_variant(kXyz, kAsciiVertices, list + texcoord, "3 0 2 1 2 0\n"),
                 StatusCode::kParseError,
                 "line 15: face 0 declares 2 entries, the file ends after 1");
  expect_refused(ascii_variant(kXyz, kAsciiVertices, list + texcoord, "3 0 2 1 1 zero\n"),
                 StatusCode::kParseError,
                 "line 15: 'zero' is not a number (face 0, property texcoord)");
  expect_refused(ascii_variant(kXyz, kAsciiVertices, "property uchar flags\n" + list,
                               "0 3 0 2 1\n0 3 0 1 9\n"),
                 StatusCode::kInvalidMesh, "line 16: face 1 references vertex 9 of 4");
  expect_refused(
      ascii_variant(kXyz, kAsciiVertices, "property uchar flags\n" + list, "0 3 0 2 2\n"),
      StatusCode::kInvalidMesh, "line 15: face 0 repeats vertex 2");
}

}  // namespace
}  // namespace sww
