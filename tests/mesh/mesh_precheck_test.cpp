// The structural pre-checks run before OpenMesh reads a file: hand-made OBJ, PLY (ASCII and
// both binary byte orders), OFF and STL (ASCII and binary) bytes, valid ones with their declared
// counts, and truncated, NaN, out-of-range, huge-count and misreadable ones, each refused with
// its code and a message naming the problem and the line or record.
#include "mesh/mesh_precheck.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "mesh_test_util.h"
#include "support/heap_counter.h"

namespace sww {
namespace {

Result<DeclaredCounts> check(MeshFormat format, const std::string& text) {
  return precheck_mesh_file(format, std::vector<uint8_t>(text.begin(), text.end()));
}

// Expects `text` to be refused with `code` and exactly `message`.
void expect_refused(MeshFormat format, const std::string& text, StatusCode code,
                    const std::string& message) {
  Result<DeclaredCounts> counts = check(format, text);
  ASSERT_FALSE(counts.is_ok()) << "accepted: " << text;
  EXPECT_EQ(counts.status().code(), code) << counts.status().message();
  EXPECT_EQ(counts.status().message(), message);
}

void expect_counts(MeshFormat format, const std::string& text, size_t vertices, size_t faces) {
  Result<DeclaredCounts> counts = check(format, text);
  ASSERT_TRUE(counts.is_ok()) << counts.status().message();
  EXPECT_EQ(counts->vertices, vertices);
  EXPECT_EQ(counts->faces, faces);
  EXPECT_TRUE(counts->vertices_known);
}

template <typename T>
void put(std::string& out, T value) {
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  out.append(raw, sizeof(T));
}

// Appends `value` with its bytes reversed (big-endian on this little-endian machine).
template <typename T>
void put_swapped(std::string& out, T value) {
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  for (size_t i = sizeof(T); i > 0; --i) out.push_back(raw[i - 1]);
}

const std::string kObjTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

// ---- OBJ

TEST(MeshPrecheckObj, CountsVerticesAndFaces) {
  expect_counts(MeshFormat::kObj, kObjTriangle + "f 1 2 3\n", 3, 1);
  // Other statements, texture and normal indices, comments, CRLF and a polygon.
  expect_counts(MeshFormat::kObj,
                "# a quad\r\nmtllib x.mtl\r\nv 0 0 0\r\nv 1 0 0\r\nv 1 1 0\r\nv 0 1 0\r\n"
                "vt 0 0\r\nvn 0 0 1\r\nusemtl m\r\ns off\r\nf 1/1/1 2//1 3/1 4 # done\r\n",
                4, 1);
  // Relative indices, and faces before the vertices they name.
  expect_counts(MeshFormat::kObj, kObjTriangle + "f -3 -2 -1\n", 3, 1);
  expect_counts(MeshFormat::kObj, "f 1 2 3\n" + kObjTriangle, 3, 1);
  expect_counts(MeshFormat::kObj, "", 0, 0);
}

TEST(MeshPrecheckObj, RefusesBadCoordinates) {
  expect_refused(MeshFormat::kObj, "v 0 0 0\nv 1 nan 0\n", StatusCode::kInvalidMesh,
                 "line 2: vertex 1 has a NaN coordinate");
  expect_refused(MeshFormat::kObj, "v 0 0 -inf\n", StatusCode::kInvalidMesh,
                 "line 1: vertex 0 has an infinite coordinate");
  // OpenMesh reads floats: a finite double beyond FLT_MAX would become infinite.
  expect_refused(MeshFormat::kObj, "v 0 3.5e38 0\n", StatusCode::kUnsupported,
                 "line 1: vertex 0: coordinate 3.5e38 is outside single-precision range "
                 "(OpenMesh reads floats)");
  EXPECT_TRUE(check(MeshFormat::kObj, "v 0 3.4e38 -3.4e38\n").is_ok());
  expect_refused(MeshFormat::kObj, kObjTriangle + "v 1 2\n", StatusCode::kParseError,
                 "line 4: vertex 3 has fewer than three coordinates");
  // OpenMesh would drop this line and shift every later index.
  expect_refused(MeshFormat::kObj, "v 0 0 0\nv 1 0x 0\n", StatusCode::kParseError,
                 "line 2: vertex 1: '0x' is not a number");
}

TEST(MeshPrecheckObj, RefusesBadFaces) {
  expect_refused(MeshFormat::kObj, kObjTriangle + "f 1 2\n", StatusCode::kInvalidMesh,
                 "line 4: face 0 has 2 corners, at least 3 needed");
  expect_refused(MeshFormat::kObj, kObjTriangle + "f 1 2 3\nf 3 2 3\n", StatusCode::kInvalidMesh,
                 "line 5: face 1 repeats vertex 2");
  expect_refused(MeshFormat::kObj, kObjTriangle + "f 1 0 3\n", StatusCode::kInvalidMesh,
                 "line 4: face 0 uses vertex index 0 (OBJ counts from 1)");
  expect_refused(MeshFormat::kObj, kObjTriangle + "f -4 -2 -1\n", StatusCode::kInvalidMesh,
                 "line 4: face 0 uses relative index -4 with only 3 vertices before it");
  expect_refused(MeshFormat::kObj, kObjTriangle + "f 1 two 3\n", StatusCode::kParseError,
                 "line 4: face 0: cannot read vertex index 'two'");
  // A forward index is checked against the vertex count at the end, naming the face's line.
  expect_refused(MeshFormat::kObj, "f 1 2 7\n" + kObjTriangle + "f 1 2 3\n",
                 StatusCode::kInvalidMesh, "line 1: face 0 references vertex 6 of 3");
}

// ---- PLY

const std::string kPlyAsciiHeader =
    "ply\nformat ascii 1.0\ncomment made by hand\nelement vertex 3\nproperty float x\n"
    "property float y\nproperty float z\nelement face 1\n"
    "property list uchar int vertex_indices\nend_header\n";

TEST(MeshPrecheckPly, AsciiCountsAndExtras) {
  expect_counts(MeshFormat::kPly, kPlyAsciiHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", 3, 1);
  // Normals, a colour, an element after the faces (not read) and records spread over lines.
  expect_counts(MeshFormat::kPly,
                "ply\nformat ascii 1.0\nobj_info x\nelement vertex 3\nproperty double x\n"
                "property double y\nproperty double z\nproperty float nx\nproperty uchar red\n"
                "element face 2\nproperty list uchar uint vertex_index\nelement edge 5\n"
                "property int vertex1\nend_header\n"
                "0 0 0 0 255\n1 0 0 0 0\n0 1 0\n1 7\n3 0 1 2\n3\n2 1 0\n",
                3, 2);
}

TEST(MeshPrecheckPly, AsciiRefusals) {
  expect_refused(MeshFormat::kPly, kPlyAsciiHeader + "0 0 0\n1 0 0\n", StatusCode::kParseError,
                 "header declares 3 vertices, file ends after 2");
  expect_refused(MeshFormat::kPly, kPlyAsciiHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1\n",
                 StatusCode::kParseError, "header declares 1 faces, file ends after 0");
  expect_refused(MeshFormat::kPly, kPlyAsciiHeader + "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n",
                 StatusCode::kInvalidMesh, "line 12: vertex 1 has a NaN coordinate");
  expect_refused(MeshFormat::kPly, kPlyAsciiHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n",
                 StatusCode::kInvalidMesh, "line 14: face 0 references vertex 3 of 3");
  expect_refused(MeshFormat::kPly, kPlyAsciiHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1 1\n",
                 StatusCode::kInvalidMesh, "line 14: face 0 repeats vertex 1");
  expect_refused(MeshFormat::kPly, kPlyAsciiHeader + "0 0 0\n1 0 0\n0 1 0\n-3 0 1 2\n",
                 StatusCode::kParseError, "line 14: bad list length '-3' in face 0");
  expect_refused(MeshFormat::kPly, kPlyAsciiHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 one 2\n",
                 StatusCode::kParseError, "line 14: bad vertex index 'one' in face 0");
}

TEST(MeshPrecheckPly, WhatOpenMeshWouldMisreadGoesToOurReader) {
  // Integer coordinates, lists it cannot skip (triangle strips among them), a property before
  // the face list, a count type it does not take, the faces first: read_ply() reads them.
  const std::string v = "ply\nformat ascii 1.0\nelement vertex 0\n";
  const std::string xyz = "property float x\nproperty float y\nproperty float z\n";
  const std::string face = "element face 0\nproperty list uchar int vertex_indices\n";
  for (const std::string& header :
       {v + "property int x\nproperty int y\nproperty int z\n" + face,
        v + xyz + "property list uchar float tags\n" + face,
        v + xyz + "element tristrips 0\nproperty list int int vertex_indices\n",
        v + xyz + face + "property list uchar float texcoord\n",
        v + xyz + "element face 0\nproperty uchar flags\nproperty list uchar int vertex_indices\n",
        v + xyz + "element face 0\nproperty list int32 int vertex_indices\n",
        "ply\nformat ascii 1.0\n" + face + "element vertex 0\n" + xyz}) {
    Result<DeclaredCounts> counts = check(MeshFormat::kPly, header + "end_header\n");
    ASSERT_TRUE(counts.is_ok()) << header << counts.status().message();
    EXPECT_TRUE(counts->own_ply_reader) << header;
  }
  // What OpenMesh reads stays with OpenMesh.
  Result<DeclaredCounts> plain = check(MeshFormat::kPly, v + xyz + face + "end_header\n");
  ASSERT_TRUE(plain.is_ok()) << plain.status().message();
  EXPECT_FALSE(plain->own_ply_reader);
}

TEST(MeshPrecheckPly, HeaderRefusals) {
  expect_refused(MeshFormat::kPly, "plx\n", StatusCode::kParseError,
                 "not a PLY file (no 'ply' magic)");
  expect_refused(MeshFormat::kPly, "ply\nformat ascii 1.0\nelement vertex 3\n",
                 StatusCode::kParseError, "the PLY header has no end_header line");
  expect_refused(MeshFormat::kPly, "ply\nformat binary_middle_endian 1.0\nend_header\n",
                 StatusCode::kUnsupported, "line 2: unknown PLY format 'binary_middle_endian'");
  // OpenMesh's reader loops forever on this one (found by fuzz_mesh_readers).
  expect_refused(MeshFormat::kPly, "ply\nformat binary_little_endian &1.0\nend_header\n",
                 StatusCode::kUnsupported,
                 "line 2: unsupported PLY version '&1.0' (only 1.0 exists)");
  expect_refused(MeshFormat::kPly, "ply\nformat ascii 1.0\nelement vertex many\nend_header\n",
                 StatusCode::kParseError, "line 3: cannot read the element count");
  expect_refused(MeshFormat::kPly, "ply\nformat ascii 1.0\nproperty float x\nend_header\n",
                 StatusCode::kParseError, "line 3: property before any element");
  expect_refused(MeshFormat::kPly,
                 "ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n",
                 StatusCode::kParseError, "line 4: cannot read property type 'quad'");
  expect_refused(MeshFormat::kPly, "ply\nformat ascii 1.0\nwhatever 1\nend_header\n",
                 StatusCode::kParseError, "line 3: unknown PLY header keyword 'whatever'");
  const std::string v = "ply\nformat ascii 1.0\nelement vertex 0\n";
  expect_refused(MeshFormat::kPly,
                 v + "property float x\nelement face 0\nproperty int vertex_indices\nend_header\n",
                 StatusCode::kUnsupported,
                 "property 'vertex_indices' of element 'face' must be a list");
  expect_refused(MeshFormat::kPly,
                 v + "property float x\nelement face 0\nproperty list uchar float "
                     "vertex_indices\nend_header\n",
                 StatusCode::kParseError, "face vertex indices must be integers");
  expect_refused(MeshFormat::kPly,
                 v + "property float x\nelement face 0\nproperty list float int vertex_indices\n"
                     "end_header\n",
                 StatusCode::kParseError, "line 6: list property needs an integer count type");
  expect_refused(MeshFormat::kPly, v + "property float x\nend_header\n", StatusCode::kParseError,
                 "a PLY mesh needs a vertex and a face element");
  expect_refused(MeshFormat::kPly, "ply\nformat ascii 1.0\nelement vertex 2\nend_header\n",
                 StatusCode::kParseError, "element 'vertex' has records but no properties");
}

// A binary PLY triangle: float x, y, z; a face list of uchar count and int indices.
std::string binary_ply(bool big_endian, uint64_t faces_declared, int32_t third_index = 2) {
  std::string out =
      std::string("ply\nformat ") + (big_endian ? "binary_big_endian" : "binary_little_endian") +
      " 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face " +
      std::to_string(faces_declared) + "\nproperty list uchar int vertex_indices\nend_header\n";
  const float coordinates[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  for (float x : coordinates) big_endian ? put_swapped(out, x) : put(out, x);
  out.push_back(3);
  for (int32_t i : {0, 1, third_index}) big_endian ? put_swapped(out, i) : put(out, i);
  return out;
}

TEST(MeshPrecheckPly, BinaryBothByteOrders) {
  expect_counts(MeshFormat::kPly, binary_ply(false, 1), 3, 1);
  expect_counts(MeshFormat::kPly, binary_ply(true, 1), 3, 1);
  // A face list whose count runs past the end, in either byte order.
  std::string little = binary_ply(false, 1);
  little.resize(little.size() - 1);
  expect_refused(MeshFormat::kPly, little, StatusCode::kParseError,
                 "header declares 1 faces, file ends after 0");
  std::string big = binary_ply(true, 2);
  expect_refused(MeshFormat::kPly, big, StatusCode::kParseError,
                 "header declares 2 faces, file ends after 1");
  // Twenty bytes hold one vertex record of twelve.
  const std::string file = binary_ply(false, 1);
  const std::string header = file.substr(0, file.find("end_header\n") + 11);
  expect_refused(MeshFormat::kPly, header + std::string(20, '\0'), StatusCode::kParseError,
                 "header declares 3 vertices, file ends after 1");
}

TEST(MeshPrecheckPly, HugeCountsAreBoundedByTheFile) {
  // Four billion fixed-size records and two billion face lists, in a few hundred bytes: refused
  // from the bytes present, without allocating for the claim.
  std::string vertices = binary_ply(false, 1);
  vertices.replace(vertices.find("vertex 3"), 8, "vertex 4000000000");
  std::string faces = binary_ply(false, 2000000000);
  std::string ascii = kPlyAsciiHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  ascii.replace(ascii.find("face 1"), 6, "face 3000000000");
  const size_t base = heap::live.load();
  heap::peak.store(base);
  Result<DeclaredCounts> v = check(MeshFormat::kPly, vertices);
  Result<DeclaredCounts> f = check(MeshFormat::kPly, faces);
  Result<DeclaredCounts> a = check(MeshFormat::kPly, ascii);
  EXPECT_LT(heap::peak.load() - base, size_t{64} << 10);
  // The 49 bytes of body hold four vertex records of twelve.
  EXPECT_EQ(v.status().message(), "header declares 4000000000 vertices, file ends after 4");
  EXPECT_EQ(f.status().message(), "header declares 2000000000 faces, file ends after 1");
  EXPECT_EQ(a.status().message(), "header declares 3000000000 faces, file ends after 1");
}

// ---- OFF

TEST(MeshPrecheckOff, CountsAndVariants) {
  const std::string body = "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  expect_counts(MeshFormat::kOff, "OFF\n3 1 0\n" + body, 3, 1);
  // Counts on the magic line, comments, blank lines and a coloured variant.
  expect_counts(MeshFormat::kOff, "OFF 3 1 0\n" + body, 3, 1);
  expect_counts(MeshFormat::kOff, "# made by hand\n\nCOFF\n# counts\n3 1 0\n\n" + body, 3, 1);
  expect_counts(MeshFormat::kOff, "NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n",
                3, 1);
  expect_counts(MeshFormat::kOff, "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n", 3, 0);
}

TEST(MeshPrecheckOff, Refusals) {
  const std::string vertices = "0 0 0\n1 0 0\n0 1 0\n";
  expect_refused(MeshFormat::kOff, "", StatusCode::kParseError, "the OFF file has no header");
  expect_refused(MeshFormat::kOff, "OFX\n3 1 0\n", StatusCode::kParseError,
                 "not an OFF file (expected 'OFF', found 'OFX')");
  expect_refused(MeshFormat::kOff, "4OFF\n3 1 0\n", StatusCode::kUnsupported,
                 "OFF variant '4OFF' is not supported");
  expect_refused(MeshFormat::kOff, "nOFF\n3 1 0\n", StatusCode::kUnsupported,
                 "OFF variant 'nOFF' is not supported");
  expect_refused(MeshFormat::kOff, "OFF BINARY\n", StatusCode::kUnsupported,
                 "binary OFF is not supported");
  expect_refused(MeshFormat::kOff, "OFF\n# no counts\n", StatusCode::kParseError,
                 "the OFF header has no counts");
  expect_refused(MeshFormat::kOff, "OFF\nthree 1 0\n", StatusCode::kParseError,
                 "line 2: cannot read the vertex and face counts");
  expect_refused(MeshFormat::kOff, "OFF\n3 1 0\n0 0 0\n1 0 0\n", StatusCode::kParseError,
                 "header declares 3 vertices, file ends after 2");
  expect_refused(MeshFormat::kOff, "OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n", StatusCode::kParseError,
                 "line 4: vertex 1 has fewer than three coordinates");
  expect_refused(MeshFormat::kOff, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 nan 0\n3 0 1 2\n",
                 StatusCode::kInvalidMesh, "line 5: vertex 2 has a NaN coordinate");
  expect_refused(MeshFormat::kOff, "OFF\n3 2 0\n" + vertices + "3 0 1 2\n", StatusCode::kParseError,
                 "header declares 2 faces, file ends after 1");
  expect_refused(MeshFormat::kOff, "OFF\n3 1 0\n" + vertices + "4 0 1 2\n", StatusCode::kParseError,
                 "line 6: face 0 declares 4 corners, the line has 3");
  expect_refused(MeshFormat::kOff, "OFF\n3 1 0\n" + vertices + "three 0 1 2\n",
                 StatusCode::kParseError, "line 6: face 0: bad corner count 'three'");
  expect_refused(MeshFormat::kOff, "OFF\n3 1 0\n" + vertices + "3 0 1 x\n", StatusCode::kParseError,
                 "line 6: face 0: bad vertex index 'x'");
  expect_refused(MeshFormat::kOff, "OFF\n3 1 0\n" + vertices + "3 0 1 -1\n",
                 StatusCode::kInvalidMesh, "line 6: face 0 references vertex -1 of 3");
  expect_refused(MeshFormat::kOff, "OFF\n3 1 0\n" + vertices + "2 0 1\n", StatusCode::kInvalidMesh,
                 "line 6: face 0 has 2 corners, at least 3 needed");
}

// ---- STL

// A binary STL of `triangles` facets (normal, three corners, attribute count), declaring
// `declared` of them.
std::string binary_stl(uint32_t declared, uint32_t triangles, float corner = 1.0f) {
  std::string out(80, ' ');
  put(out, declared);
  for (uint32_t t = 0; t < triangles; ++t) {
    for (float x : {0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, corner, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f}) {
      put(out, x);
    }
    put(out, uint16_t{0});
  }
  return out;
}

TEST(MeshPrecheckStl, Binary) {
  Result<DeclaredCounts> two = check(MeshFormat::kStl, binary_stl(2, 2));
  ASSERT_TRUE(two.is_ok()) << two.status().message();
  EXPECT_EQ(two->faces, 2u);
  EXPECT_FALSE(two->vertices_known) << "OpenMesh merges STL corners by position";
  // A header that starts like an ASCII file is still binary without a facet keyword.
  std::string solid = binary_stl(1, 1);
  solid.replace(0, 5, "solid");
  EXPECT_TRUE(check(MeshFormat::kStl, solid).is_ok());

  expect_refused(MeshFormat::kStl, std::string(50, ' '), StatusCode::kParseError,
                 "binary STL needs an 84-byte header, the file has 50 bytes");
  expect_refused(MeshFormat::kStl, binary_stl(3, 2), StatusCode::kParseError,
                 "header declares 3 triangles, file ends after 2");
  expect_refused(MeshFormat::kStl, binary_stl(1, 2), StatusCode::kParseError,
                 "header declares 1 triangles (134 bytes), the file has 184 bytes");
  expect_refused(MeshFormat::kStl, binary_stl(0xffffffffu, 0), StatusCode::kParseError,
                 "header declares 4294967295 triangles, file ends after 0");
  expect_refused(MeshFormat::kStl, binary_stl(1, 1, std::numeric_limits<float>::quiet_NaN()),
                 StatusCode::kInvalidMesh, "triangle 0 has a NaN coordinate");
  expect_refused(MeshFormat::kStl, binary_stl(1, 1, -std::numeric_limits<float>::infinity()),
                 StatusCode::kInvalidMesh, "triangle 0 has an infinite coordinate");
}

const std::string kStlFacet =
    "facet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 0 1 0\n"
    " endloop\nendfacet\n";

TEST(MeshPrecheckStl, Ascii) {
  Result<DeclaredCounts> two =
      check(MeshFormat::kStl, "solid two\n" + kStlFacet + kStlFacet + "endsolid two\n");
  ASSERT_TRUE(two.is_ok()) << two.status().message();
  EXPECT_EQ(two->faces, 2u);
  EXPECT_FALSE(two->vertices_known);
  expect_refused(MeshFormat::kStl, "solid t\n" + kStlFacet, StatusCode::kParseError,
                 "file ends after 1 facets without 'endsolid'");
  expect_refused(MeshFormat::kStl,
                 "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\n"
                 "endfacet\nendsolid t\n",
                 StatusCode::kParseError, "line 7: facet 0 has 2 vertices, 3 expected");
  expect_refused(MeshFormat::kStl, "solid t\n" + kStlFacet + "facet\nvertex 0 inf 0\n",
                 StatusCode::kInvalidMesh, "line 10: vertex 3 has an infinite coordinate");
  expect_refused(MeshFormat::kStl, "solid t\nfacet\nvertex 0 0\n", StatusCode::kParseError,
                 "line 3: vertex 0 has fewer than three coordinates");
}

}  // namespace
}  // namespace sww
