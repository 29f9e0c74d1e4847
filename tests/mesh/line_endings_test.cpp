// OBJ, OFF and PLY files whose lines end in LF, CR LF or a CR alone (as one CAD package writes
// PLY headers) load alike, and messages name the same lines whatever the line ends.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <utility>

#include "mesh/mesh_io.h"
#include "mesh_test_util.h"

namespace sww {
namespace {

using test::TempDir;

// `lf_text` with each LF replaced by `eol`.
std::string with_line_ends(const std::string& lf_text, const std::string& eol) {
  std::string out;
  for (char c : lf_text) {
    if (c == '\n') {
      out += eol;
    } else {
      out.push_back(c);
    }
  }
  return out;
}

const char* const kObj =
    "# tetrahedron\n"
    "v 0 0 0\nv 1.5 0 0\nv 0 1.25 0\nv 0 0 0.375\n"
    "f 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n";

const char* const kAsciiPly =
    "ply\nformat ascii 1.0\ncomment written with CR line ends\n"
    "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
    "0 0 0\n1.5 0 0\n0 1.25 0\n0 0 0.375\n"
    "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";

const char* const kOff =
    "OFF\n4 4 0\n0 0 0\n1.5 0 0\n0 1.25 0\n0 0 0.375\n"
    "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";

// A binary little-endian PLY of the tetrahedron with the header's lines ended by `eol`; its
// first body byte is 0x0a (the first vertex's x is a float whose low byte is an LF).
std::string binary_ply(const std::string& eol) {
  std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex 4\n"
      "property float x\nproperty float y\nproperty float z\n"
      "element face 4\nproperty list uchar int vertex_indices\nend_header\n";
  std::string body;
  const auto put = [&body](const void* p, size_t n) {
    body.append(static_cast<const char*>(p), n);
  };
  uint32_t lf_bits = 0x3c23d70a;  // 0.01f, least significant byte 0x0a
  float x0 = 0.0f;
  std::memcpy(&x0, &lf_bits, 4);
  const float positions[4][3] = {{x0, 0, 0}, {1.5f, 0, 0}, {0, 1.25f, 0}, {0, 0, 0.375f}};
  for (const auto& p : positions) put(p, 12);
  const int32_t faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  for (const auto& f : faces) {
    const uint8_t three = 3;
    put(&three, 1);
    put(f, 12);
  }
  return with_line_ends(header, eol) + body;
}

class LineEndings : public ::testing::TestWithParam<const char*> {};

TEST_P(LineEndings, TextFormatsLoadTheTetrahedron) {
  const TempDir dir;
  for (const auto& [name, text] : {std::pair<const char*, const char*>{"t.obj", kObj},
                                   {"t.ply", kAsciiPly},
                                   {"t.off", kOff}}) {
    const std::string path = dir.write(name, with_line_ends(text, GetParam()));
    Result<IndexedMesh> mesh = load_mesh(path, {}, nullptr);
    ASSERT_TRUE(mesh.is_ok()) << name << ": " << mesh.status().message();
    EXPECT_EQ(mesh->num_vertices(), 4u) << name;
    EXPECT_EQ(mesh->num_triangles(), 4u) << name;
    EXPECT_EQ(mesh->positions[1].x, 1.5) << name;
    EXPECT_EQ(mesh->positions[3].z, 0.375) << name;
  }
}

TEST_P(LineEndings, BinaryPlyBodyStartsRightAfterTheHeader) {
  const TempDir dir;
  const std::string path = dir.write("b.ply", binary_ply(GetParam()));
  Result<IndexedMesh> mesh = load_mesh(path, {}, nullptr);
  ASSERT_TRUE(mesh.is_ok()) << mesh.status().message();
  EXPECT_EQ(mesh->num_triangles(), 4u);
  EXPECT_EQ(static_cast<float>(mesh->positions[0].x), 0.01f);
}

TEST_P(LineEndings, MessagesNameTheSameLine) {
  const TempDir dir;
  // Line 7 of each file holds the bad value.
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\n# c\n\nf 1 2 3\nv 0 0 nan\n";
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
      "property float y\nproperty float z\nbogus header line\nend_header\n";
  Result<IndexedMesh> a =
      load_mesh(dir.write("m.obj", with_line_ends(obj, GetParam())), {}, nullptr);
  ASSERT_FALSE(a.is_ok());
  EXPECT_HAS_SUBSTR(a.status().message(), "line 7: ");
  Result<IndexedMesh> b =
      load_mesh(dir.write("m.ply", with_line_ends(ply, GetParam())), {}, nullptr);
  ASSERT_FALSE(b.is_ok());
  EXPECT_HAS_SUBSTR(b.status().message(), "line 7: unknown PLY header keyword 'bogus'");
  // A body line after a CR-only header: the fourth vertex is on line 14.
  std::string body_error = kAsciiPly;
  body_error.replace(body_error.find("0 0 0.375"), 9, "0 0 x");
  Result<IndexedMesh> c =
      load_mesh(dir.write("n.ply", with_line_ends(body_error, GetParam())), {}, nullptr);
  ASSERT_FALSE(c.is_ok());
  EXPECT_HAS_SUBSTR(c.status().message(), "line 14: ");
}

INSTANTIATE_TEST_SUITE_P(MeshIo, LineEndings, ::testing::Values("\n", "\r\n", "\r"),
                         [](const ::testing::TestParamInfo<const char*>& param_info) {
                           const std::string eol = param_info.param;
                           return eol == "\n"     ? std::string("lf")
                                  : eol == "\r\n" ? std::string("crlf")
                                                  : std::string("cr");
                         });

}  // namespace
}  // namespace sww
