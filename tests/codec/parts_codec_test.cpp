// Files of several parts: the union of lossless and SwingWrapper parts (one lossless part with a
// compact grid) decodes to the parts' own meshes side by side, whole, byte by byte and in random
// chunks; the table's damage, a wrong triangle count and every prefix fail with a message that
// names the part or the table.
#include "codec/parts_codec.h"

#include <random>
#include <string>

#include "codec/lossless_codec.h"
#include "codec/stream_decoder.h"
#include "codec/swingwrapper_codec.h"
#include "mesh/mesh_io.h"
#include "retile/retiler.h"
#include "sharpen/sharpen.h"
#include "support/swg_files.h"
#include "support/synthetic_meshes.h"
#include "support/test_support.h"

namespace sww {
namespace {

IndexedMesh decoded(const std::vector<uint8_t>& file) {
  Result<IndexedMesh> mesh = decode_swg(file);
  EXPECT_TRUE(mesh.is_ok()) << mesh.status().message();
  return mesh.is_ok() ? *mesh : IndexedMesh{};
}

PartPayload part(const std::vector<uint8_t>& file, bool simplified = false) {
  Result<PartPayload> p = part_from_file(file, decoded(file).triangles.size(), simplified);
  EXPECT_TRUE(p.is_ok()) << p.status().message();
  return p.is_ok() ? *p : PartPayload{};
}

// Three parts: a lossless torus, a retiled sphere and a lossless sphere with holes, flagged as
// simplified and with a compact grid, as the simplification writes them.
struct Sample {
  std::vector<std::vector<uint8_t>> files;
  std::vector<uint8_t> parts_file;
  IndexedMesh expected;  // the parts' meshes side by side
};

const Sample& sample() {
  static const Sample s = [] {
    Sample out;
    Result<IndexedMesh> holes =
        load_mesh((test::assets_dir() / "sphere_3holes.obj").string(), {}, nullptr);
    EXPECT_TRUE(holes.is_ok());
    LosslessEncodeOptions compact;
    compact.compact_grid = true;
    out.files = {test::lossless_file(test::torus(12, 8)),
                 test::swingwrapper_file(test::sphere(4), 1500),
                 test::lossless_file(holes.is_ok() ? *holes : IndexedMesh{}, compact)};
    std::vector<PartPayload> parts;
    for (size_t i = 0; i < out.files.size(); ++i) {
      parts.push_back(part(out.files[i], i == 2));
      const IndexedMesh m = decoded(out.files[i]);
      const uint32_t base = static_cast<uint32_t>(out.expected.positions.size());
      out.expected.positions.insert(out.expected.positions.end(), m.positions.begin(),
                                    m.positions.end());
      for (const Triangle& t : m.triangles) {
        out.expected.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
      }
    }
    out.parts_file = wrap_parts(parts);
    return out;
  }();
  return s;
}

void expect_same(const IndexedMesh& a, const IndexedMesh& b) {
  ASSERT_EQ(a.positions.size(), b.positions.size());
  ASSERT_EQ(a.triangles, b.triangles);
  for (size_t v = 0; v < a.positions.size(); ++v) ASSERT_EQ(a.positions[v], b.positions[v]) << v;
}

TEST(Parts, WholeFileIsThePartsSideBySide) {
  const Sample& s = sample();
  Result<ContainerView> view = parse_container(s.parts_file.data(), s.parts_file.size());
  ASSERT_TRUE(view.is_ok()) << view.status().message();
  EXPECT_EQ(view->mode(), ContainerMode::kParts);
  EXPECT_EQ(view->version(), kFirstPartsVersion);
  expect_same(decoded(s.parts_file), s.expected);

  Result<std::vector<PartEntry>> table =
      read_parts_table(view->payload, view->payload_size, view->payload_size);
  ASSERT_TRUE(table.is_ok()) << table.status().message();
  ASSERT_EQ(table->size(), 3u);
  EXPECT_EQ((*table)[0].mode, ContainerMode::kLossless);
  EXPECT_EQ((*table)[1].mode, ContainerMode::kSwingWrapper);
  EXPECT_FALSE((*table)[1].simplified);
  EXPECT_TRUE((*table)[2].simplified);
  size_t bytes = 0;
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ((*table)[i].payload_size, s.files[i].size() - kContainerHeaderSize);
    bytes += s.files[i].size() - kContainerHeaderSize;
  }
  // The table costs a few bytes per part.
  EXPECT_LE(s.parts_file.size(), kContainerHeaderSize + bytes + 1 + 3 * 6);
}

TEST(Parts, StreamsInChunksOfAnySize) {
  const Sample& s = sample();
  const size_t total = s.expected.triangles.size();
  std::mt19937 rng(5);
  for (size_t chunk : {size_t{1}, size_t{3}, size_t{64}, size_t{0}}) {
    SCOPED_TRACE(chunk);
    std::uniform_int_distribution<size_t> random_size(0, 50);
    StreamDecoder d;
    size_t offset = 0, triangles = 0;
    while (offset < s.parts_file.size()) {
      const size_t n = std::min(chunk ? chunk : random_size(rng), s.parts_file.size() - offset);
      ASSERT_TRUE(d.feed(s.parts_file.data() + offset, n).is_ok()) << offset;
      offset += n;
      EXPECT_GE(d.triangles().size(), triangles);
      triangles = d.triangles().size();
      EXPECT_EQ(d.labels().size(), triangles);
      if (d.expected_triangles() != 0) {
        EXPECT_EQ(d.expected_triangles(), total);
      }
      EXPECT_EQ(d.done(), offset == s.parts_file.size());
    }
    ASSERT_TRUE(d.done());
    expect_same(d.mesh(), s.expected);
    // The lossless parts' faces carry their label, the retiled part's its clers labels.
    const std::vector<uint8_t>& labels = d.labels();
    const size_t torus = decoded(s.files[0]).triangles.size();
    EXPECT_EQ(labels.front(), kLosslessFaceLabel);
    EXPECT_NE(labels[torus], kLosslessFaceLabel);
    EXPECT_EQ(labels.back(), kLosslessFaceLabel);
  }
}

TEST(Parts, DecodeWithTheSharpeningForcedOnOrOff) {
  // The table counts the default decode's triangles; a forced sharpening changes a retiled
  // part's, and the file still decodes.
  const IndexedMesh cube = test::grid_cube(4);
  RetileOptions options;
  options.edge_length = 0.3;
  Result<RetileResult> r = retile(cube, options);
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  SwingWrapperEncodeOptions encode;
  encode.angle_bits = options.angle_bits;
  encode.sharpen = sharpen_code(56, SharpenPlan::kTwoCreasesThenFaces);
  Result<std::vector<uint8_t>> sharpened = encode_swingwrapper(*r, encode);
  ASSERT_TRUE(sharpened.is_ok());
  const std::vector<uint8_t> file = wrap_parts({part(sample().files[0]), part(*sharpened)});
  for (SharpenMode mode : {SharpenMode::kAuto, SharpenMode::kOn, SharpenMode::kOff}) {
    DecodeOptions o;
    o.sharpen = mode;
    Result<IndexedMesh> whole = decode_swg(file, o);
    ASSERT_TRUE(whole.is_ok()) << whole.status().message();
    Result<IndexedMesh> alone = decode_swg(*sharpened, o);
    ASSERT_TRUE(alone.is_ok());
    EXPECT_EQ(whole->triangles.size(),
              decoded(sample().files[0]).triangles.size() + alone->triangles.size());
  }
  DecodeOptions off;
  off.sharpen = SharpenMode::kOff;
  EXPECT_NE(decode_swg(*sharpened, off)->triangles.size(), decoded(*sharpened).triangles.size())
      << "the sharpening must change the count for this test to mean something";
}

TEST(Parts, EveryPrefixFailsCleanly) {
  const Sample& s = sample();
  for (size_t n = 0; n < s.parts_file.size(); n += 1 + n / 64) {
    std::vector<uint8_t> prefix(s.parts_file.begin(),
                                s.parts_file.begin() + static_cast<std::ptrdiff_t>(n));
    EXPECT_FALSE(decode_swg(prefix).is_ok()) << n;
  }
}

// The file with its payload replaced (and its CRC made to match).
std::vector<uint8_t> with_payload(const std::vector<uint8_t>& payload) {
  return test::rewrap(ContainerMode::kParts, payload, kFirstPartsVersion);
}

std::string error_of(const std::vector<uint8_t>& file) {
  Result<IndexedMesh> mesh = decode_swg(file);
  EXPECT_FALSE(mesh.is_ok());
  return mesh.is_ok() ? std::string() : mesh.status().message();
}

TEST(Parts, DamagedTablesNameTheProblem) {
  const std::vector<uint8_t> payload = test::payload_of(sample().parts_file);
  ASSERT_GT(payload.size(), 10u);
  ASSERT_EQ(payload[0], 3u);
  std::vector<uint8_t> none = payload;
  none[0] = 0;
  EXPECT_EQ(error_of(with_payload(none)), "parts table: 0 parts (1 to 64)");
  std::vector<uint8_t> many = payload;
  many[0] = 65;
  EXPECT_EQ(error_of(with_payload(many)), "parts table: 65 parts (1 to 64)");
  std::vector<uint8_t> kind = payload;
  kind[1] = 0x22;
  EXPECT_EQ(error_of(with_payload(kind)),
            "parts table: part 1 has kind 34 (mode 0 lossless or 1 swingwrapper, flag 16 "
            "simplified)");
  // The last part one byte longer: the sizes no longer add up.
  std::vector<uint8_t> longer = payload;
  longer.push_back(0);
  EXPECT_NE(error_of(with_payload(longer)).find("parts table: the parts end at byte"),
            std::string::npos);
  // Every byte of the table changed in turn: an error or, for a changed triangle count or
  // a kind bit the parts do not depend on, a clean result; never a crash.
  for (size_t i = 0; i < 12; ++i) {
    for (uint8_t flip : {uint8_t{1}, uint8_t{0x80}, uint8_t{0xFF}}) {
      std::vector<uint8_t> damaged = payload;
      damaged[i] ^= flip;
      (void)decode_swg(with_payload(damaged));
    }
  }
}

TEST(Parts, WrongTriangleCountNamesThePart) {
  const Sample& s = sample();
  std::vector<PartPayload> parts = {part(s.files[0]), part(s.files[1])};
  parts[1].triangles += 1;
  const std::string message = error_of(wrap_parts(parts));
  EXPECT_EQ(message.rfind("part 2 of 2 (swingwrapper): ", 0), 0u) << message;
  EXPECT_NE(message.find("the table says"), std::string::npos) << message;
}

TEST(Parts, AreRefusedBeforeVersionFourAndCannotNest) {
  const std::vector<uint8_t> payload = test::payload_of(sample().parts_file);
  EXPECT_EQ(error_of(test::rewrap(ContainerMode::kParts, payload, 3)),
            "mode parts in a format version 3 file (parts exist from version 4)");
  EXPECT_EQ(part_from_file(sample().parts_file, 0, false).status().code(),
            StatusCode::kInvalidArgument);
  // Lossless and SwingWrapper files keep version 3, but for a compact grid.
  EXPECT_EQ(sample().files[0][4], 3u);
  EXPECT_EQ(sample().files[1][4], 3u);
  EXPECT_EQ(sample().files[2][4], kFirstCompactGridVersion);
}

}  // namespace
}  // namespace sww
