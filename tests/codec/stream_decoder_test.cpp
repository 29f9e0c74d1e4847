// StreamDecoder: real .swg files of both modes fed whole, in chunks of many sizes and byte by
// byte give the one-shot decoder's mesh; the header fields appear once the header is in;
// prefixes are pending, not errors; damage, trailing bytes and bad headers fail with a sticky
// Status; the fuzzers' corpus files and a fixed bug's input end alike whole and streamed.
#include "codec/stream_decoder.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <random>
#include <set>
#include <utility>

#include "bitstream/container.h"
#include "codec/lossless_codec.h"
#include "codec/swingwrapper_codec.h"
#include "mesh/mesh_io.h"
#include "retile/retiler.h"
#include "support/swg_files.h"
#include "support/synthetic_meshes.h"
#include "support/test_support.h"

namespace sww {
namespace {

IndexedMesh load_asset(const char* name) {
  Result<IndexedMesh> mesh = load_mesh((test::assets_dir() / name).string(), {}, nullptr);
  EXPECT_TRUE(mesh.is_ok()) << name << ": " << mesh.status().message();
  return mesh.is_ok() ? *mesh : IndexedMesh{};
}

struct Sample {
  const char* name;
  std::vector<uint8_t> file;
  ContainerMode mode;
  bool hole_faces = false;  // SwingWrapper faces that close holes, not delivered
};

// Real files of both modes, closed and with holes, encoded once; one lossless file with a
// compact grid (format version 4).
const std::vector<Sample>& samples() {
  static const std::vector<Sample> all = [] {
    const IndexedMesh holes = load_asset("sphere_3holes.obj");
    LosslessEncodeOptions compact;
    compact.compact_grid = true;
    return std::vector<Sample>{
        {"lossless torus", test::lossless_file(load_asset("torus_g1.obj")),
         ContainerMode::kLossless},
        {"lossless with holes", test::lossless_file(holes), ContainerMode::kLossless},
        {"lossless two components",
         test::lossless_file(test::merged(test::sphere(2), test::torus(10, 7), {3, 0, 0})),
         ContainerMode::kLossless},
        {"swingwrapper sphere", test::swingwrapper_file(test::sphere(4), 2000, HoleMode::kAuto),
         ContainerMode::kSwingWrapper},
        {"swingwrapper with dummy holes",
         test::swingwrapper_file(holes, 1500, HoleMode::kDummyFans), ContainerMode::kSwingWrapper,
         true},
        {"lossless compact grid with holes", test::lossless_file(holes, compact),
         ContainerMode::kLossless},
    };
  }();
  return all;
}

TEST(StreamDecoder, CompactGridSampleIsAVersionFourFile) {
  EXPECT_EQ(samples().back().file[4], kFirstCompactGridVersion);
}

void expect_same_mesh(const IndexedMesh& got, const IndexedMesh& expected) {
  ASSERT_EQ(got.triangles, expected.triangles);
  ASSERT_EQ(got.positions.size(), expected.positions.size());
  EXPECT_EQ(std::memcmp(got.positions.data(), expected.positions.data(),
                        got.positions.size() * sizeof(glm::dvec3)),
            0)
      << "positions differ in some bit";
}

// Feeds `file` in chunks whose sizes `next_chunk` gives, checking after every feed that the
// call succeeds, the triangles never decrease, and done() holds only once all bytes are in.
StreamDecoder stream(const std::vector<uint8_t>& file, const std::function<size_t()>& next_chunk) {
  StreamDecoder decoder;
  size_t offset = 0, triangles = 0;
  while (offset < file.size()) {
    const size_t size = std::min(next_chunk(), file.size() - offset);
    const Status status = decoder.feed(file.data() + offset, size);
    offset += size;
    EXPECT_TRUE(status.is_ok()) << "after " << offset << " bytes: " << status.message();
    if (!status.is_ok()) break;
    EXPECT_GE(decoder.triangles().size(), triangles);
    triangles = decoder.triangles().size();
    EXPECT_EQ(decoder.bytes_received(), offset);
    EXPECT_EQ(decoder.done(), offset == file.size()) << "after " << offset << " bytes";
  }
  return decoder;
}

TEST(StreamDecoder, ChunkSizesDoNotMatter) {
  for (const Sample& s : samples()) {
    SCOPED_TRACE(s.name);
    ASSERT_FALSE(s.file.empty());
    Result<IndexedMesh> whole = decode_swg(s.file);
    ASSERT_TRUE(whole.is_ok()) << whole.status().message();
    for (size_t chunk : {size_t{1}, size_t{2}, size_t{7}, size_t{15}, size_t{16}, size_t{17},
                         size_t{64}, size_t{1000}, s.file.size()}) {
      SCOPED_TRACE(testing::Message() << "chunks of " << chunk);
      const StreamDecoder d = stream(s.file, [chunk] { return chunk; });
      ASSERT_TRUE(d.done());
      expect_same_mesh(d.mesh(), *whole);
      EXPECT_EQ(d.expected_triangles(), d.triangles().size());
    }
    std::mt19937 rng(11);
    std::uniform_int_distribution<size_t> size(0, 40);  // empty feeds too
    const StreamDecoder d = stream(s.file, [&] { return size(rng); });
    ASSERT_TRUE(d.done());
    expect_same_mesh(d.mesh(), *whole);
  }
}

// For progress displays: half-way, an announced count that bounds what has arrived (the exact
// count where it is known, the header's estimate with holes); once done, the exact count.
TEST(StreamDecoder, AnnouncedTrianglesHalfWayAndAtTheEnd) {
  for (const Sample& s : samples()) {
    SCOPED_TRACE(s.name);
    StreamDecoder d;
    EXPECT_EQ(d.announced_triangles(), 0u);
    const size_t half = s.file.size() / 2;
    ASSERT_TRUE(d.feed(s.file.data(), half).is_ok());
    EXPECT_GT(d.announced_triangles(), 0u);
    EXPECT_GE(d.announced_triangles(), d.triangles().size());
    if (d.expected_triangles() != 0) {
      EXPECT_EQ(d.announced_triangles(), d.expected_triangles());
    }
    ASSERT_TRUE(d.feed(s.file.data() + half, s.file.size() - half).is_ok());
    ASSERT_TRUE(d.done());
    EXPECT_EQ(d.announced_triangles(), d.triangles().size());
  }
}

TEST(StreamDecoder, HeaderFieldsOnceTheHeaderIsIn) {
  for (const Sample& s : samples()) {
    SCOPED_TRACE(s.name);
    StreamDecoder d;
    EXPECT_EQ(d.total_bytes(), 0u);
    EXPECT_EQ(d.expected_triangles(), 0u);
    EXPECT_TRUE(d.positions().empty());
    EXPECT_TRUE(d.triangles().empty());
    ASSERT_TRUE(d.feed(nullptr, 0).is_ok());
    ASSERT_TRUE(d.feed(s.file.data(), kContainerHeaderSize - 1).is_ok());
    EXPECT_EQ(d.total_bytes(), 0u) << "one header byte is missing";
    ASSERT_TRUE(d.feed(s.file.data() + kContainerHeaderSize - 1, 1).is_ok());
    EXPECT_EQ(d.total_bytes(), s.file.size());
    EXPECT_EQ(d.mode(), s.mode);
    EXPECT_FALSE(d.done());
    EXPECT_TRUE(d.triangles().empty());
    ASSERT_TRUE(
        d.feed(s.file.data() + kContainerHeaderSize, s.file.size() - kContainerHeaderSize).is_ok());
    EXPECT_TRUE(d.done());
    // Nothing more may come, but an empty feed is fine.
    EXPECT_TRUE(d.feed(nullptr, 0).is_ok());
    EXPECT_TRUE(d.done());
  }
}

TEST(StreamDecoder, MeshDropsTheVerticesOfHoleFaces) {
  const Sample& s = samples()[4];
  ASSERT_TRUE(s.hole_faces);
  const StreamDecoder d = stream(s.file, [] { return size_t{333}; });
  ASSERT_TRUE(d.done());
  const IndexedMesh mesh = d.mesh();
  // positions() has the dummy vertices of the hole fans, which no delivered face uses.
  EXPECT_LT(mesh.positions.size(), d.positions().size());
  std::vector<uint8_t> used(mesh.positions.size(), 0);
  for (const Triangle& t : mesh.triangles) {
    for (uint32_t v : t) {
      ASSERT_LT(v, mesh.positions.size());
      used[v] = 1;
    }
  }
  EXPECT_EQ(std::count(used.begin(), used.end(), 0), 0) << "every kept vertex is used";
  ASSERT_EQ(mesh.triangles.size(), d.triangles().size());
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    for (size_t k = 0; k < 3; ++k) {
      ASSERT_EQ(mesh.positions[mesh.triangles[f][k]], d.positions()[d.triangles()[f][k]]);
    }
  }
}

TEST(StreamDecoder, EveryPrefixIsPendingNotAnError) {
  for (const Sample& s : samples()) {
    SCOPED_TRACE(s.name);
    const size_t step = std::max<size_t>(1, s.file.size() / 150);
    for (size_t n = 0; n < s.file.size(); n += step) {
      StreamDecoder d;
      const Status status = d.feed(s.file.data(), n);
      ASSERT_TRUE(status.is_ok()) << "prefix " << n << ": " << status.message();
      ASSERT_FALSE(d.done()) << "prefix " << n;
      Result<IndexedMesh> cut = decode_swg(s.file.data(), n);
      ASSERT_FALSE(cut.is_ok()) << "prefix " << n;
      EXPECT_EQ(cut.status().code(), StatusCode::kTruncated) << cut.status().message();
    }
  }
}

TEST(StreamDecoder, PartialTrianglesArePrefixesOfTheFinalOnes) {
  for (const Sample& s : samples()) {
    SCOPED_TRACE(s.name);
    StreamDecoder whole;
    ASSERT_TRUE(whole.feed(s.file.data(), s.file.size()).is_ok());
    StreamDecoder d;
    ASSERT_TRUE(d.feed(s.file.data(), s.file.size() * 3 / 4).is_ok());
    const std::vector<Triangle> partial = d.triangles();
    EXPECT_GT(partial.size(), 0u) << "three quarters of a file give some triangles";
    // Known from the header, or for SwingWrapper's holes once the last face is in.
    EXPECT_EQ(d.expected_triangles(), s.hole_faces ? 0u : whole.triangles().size());
    ASSERT_LE(partial.size(), whole.triangles().size());
    EXPECT_TRUE(std::equal(partial.begin(), partial.end(), whole.triangles().begin()));
  }
}

// expected_triangles() is 0 or the finished mesh's count, never another figure: on an open
// surface (a sphere with three holes, as dummy-vertex fans and as patches), whose faces that
// close holes are flagged one by one, it is 0 until the last face is in; on a closed one from
// the payload header on, unless the decoder sharpens (a cube), which appends faces at the end.
TEST(StreamDecoder, ExpectedTrianglesIsTheFinishedCountOnceKnown) {
  const IndexedMesh open = test::sphere_with_holes(4);
  struct Case {
    const char* name;
    std::vector<uint8_t> file;
    SharpenMode sharpen;
    bool known_from_header;
  };
  const std::vector<Case> cases = {
      {"open, dummy-vertex fans", test::swingwrapper_file(open, 1500, HoleMode::kDummyFans),
       SharpenMode::kAuto, false},
      {"open, patches", test::swingwrapper_file(open, 1500, HoleMode::kPatches), SharpenMode::kAuto,
       false},
      {"closed", test::swingwrapper_file(test::sphere(4), 1500, HoleMode::kAuto), SharpenMode::kOff,
       true},
      {"closed, sharpened", test::swingwrapper_file(test::grid_cube(4), 800, HoleMode::kAuto),
       SharpenMode::kOn, false},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    ASSERT_FALSE(c.file.empty());
    StreamDecoder whole({c.sharpen});
    ASSERT_TRUE(whole.feed(c.file.data(), c.file.size()).is_ok());
    ASSERT_TRUE(whole.done());
    const size_t finished = whole.triangles().size();
    EXPECT_EQ(whole.expected_triangles(), finished);
    if (c.sharpen == SharpenMode::kOn) {
      EXPECT_GT(std::count(whole.labels().begin(), whole.labels().end(), kSplitFaceLabel), 0)
          << "the count has the parts the sharpener appended";
    }
    StreamDecoder d({c.sharpen});
    size_t known_at = 0;
    for (size_t offset = 0; offset < c.file.size(); offset += 7) {
      const size_t size = std::min<size_t>(7, c.file.size() - offset);
      ASSERT_TRUE(d.feed(c.file.data() + offset, size).is_ok());
      const size_t expected = d.expected_triangles();
      if (expected != 0 && known_at == 0) known_at = offset + size;
      if (known_at != 0) {
        ASSERT_EQ(expected, finished) << "after " << offset + size << " bytes";
      }
    }
    ASSERT_TRUE(d.done());
    EXPECT_EQ(d.expected_triangles(), d.triangles().size());
    if (c.known_from_header) {
      EXPECT_LT(known_at, c.file.size() / 4) << "known once the payload header is in";
    } else {
      EXPECT_EQ(known_at, c.file.size()) << "known once the last face is in";
    }
  }
}

TEST(StreamDecoder, LabelsAreTheRetilersClersLabels) {
  RetileOptions options;
  options.edge_length = edge_length_for_triangles(test::sphere(4), 2000);
  Result<RetileResult> r =
      retile(test::merged(test::sphere(4), test::sphere(2), {3, 0, 0}), options);
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  SwingWrapperEncodeOptions encode;
  encode.angle_bits = options.angle_bits;
  Result<std::vector<uint8_t>> file = encode_swingwrapper(*r, encode);
  ASSERT_TRUE(file.is_ok()) << file.status().message();
  std::vector<uint8_t> expected;
  for (size_t f = 0; f < r->face_labels.size(); ++f) {
    expected.push_back(r->starts_component[f] ? kFirstFaceLabel
                                              : static_cast<uint8_t>(r->face_labels[f]));
  }
  EXPECT_EQ(std::count(expected.begin(), expected.end(), kFirstFaceLabel), 2);
  StreamDecoder d;
  for (size_t offset = 0; offset < file->size(); offset += 97) {
    ASSERT_TRUE(d.feed(file->data() + offset, std::min<size_t>(97, file->size() - offset)).is_ok());
    ASSERT_EQ(d.labels().size(), d.triangles().size()) << "after " << offset << " bytes";
    EXPECT_TRUE(std::equal(d.labels().begin(), d.labels().end(), expected.begin()));
  }
  ASSERT_TRUE(d.done());
  EXPECT_EQ(d.labels(), expected);
  StreamDecoder lossless_decoder;
  const std::vector<uint8_t> lossless_file = test::lossless_file(test::sphere(2));
  ASSERT_TRUE(lossless_decoder.feed(lossless_file.data(), lossless_file.size()).is_ok());
  EXPECT_TRUE(lossless_decoder.labels().empty()) << "lossless files keep no labels";
}

TEST(StreamDecoder, ErrorsAreSticky) {
  const std::vector<uint8_t>& file = samples()[0].file;
  // Bytes after the end of the file.
  StreamDecoder d;
  std::vector<uint8_t> longer = file;
  longer.push_back(0);
  Status status = d.feed(longer.data(), longer.size());
  EXPECT_EQ(status.code(), StatusCode::kCorruptData);
  ASSERT_TRUE(d.feed(nullptr, 0).code() == status.code());
  EXPECT_EQ(d.feed(file.data(), 1).message(), status.message()) << "sticky";
  StreamDecoder after;
  ASSERT_TRUE(after.feed(file.data(), file.size()).is_ok());
  ASSERT_TRUE(after.done());
  const uint8_t extra = 0;
  status = after.feed(&extra, 1);
  EXPECT_EQ(status.code(), StatusCode::kCorruptData);
  EXPECT_EQ(status.message(), "bytes after the end of the file");
  EXPECT_EQ(after.feed(nullptr, 0).message(), "bytes after the end of the file");
  // Not a .swg file at all: refused from the first byte.
  StreamDecoder text;
  const char* obj = "v 0 0 0\n";
  status = text.feed(reinterpret_cast<const uint8_t*>(obj), 1);
  EXPECT_EQ(status.code(), StatusCode::kUnsupported);
  EXPECT_EQ(text.feed(file.data(), file.size()).code(), StatusCode::kUnsupported);
  EXPECT_FALSE(text.done());
}

TEST(StreamDecoder, BadHeadersAreRefusedOnceComplete) {
  const std::vector<uint8_t>& file = samples()[0].file;
  std::vector<uint8_t> future = file;
  future[4] = kFormatVersion + 1;
  StreamDecoder d;
  ASSERT_TRUE(d.feed(future.data(), 10).is_ok()) << "the version is judged with the header";
  const Status status = d.feed(future.data() + 10, future.size() - 10);
  EXPECT_EQ(status.code(), StatusCode::kUnsupported);
  EXPECT_EQ(status.message(), "format version " + std::to_string(kFormatVersion + 1) +
                                  " is newer than this decoder (" + std::to_string(kFormatVersion) +
                                  ")");
  std::vector<uint8_t> mode = file;
  mode[5] = 7;
  StreamDecoder m;
  EXPECT_EQ(m.feed(mode.data(), mode.size()).message(),
            "unknown mode 7 (0 lossless, 1 swingwrapper, 2 parts)");
}

// A lossless file of an earlier version (its geometry coded another way) is refused by name,
// not misread; SwingWrapper files of that version still decode.
TEST(StreamDecoder, EarlierLosslessVersionIsRefused) {
  for (const Sample& s : samples()) {
    std::vector<uint8_t> old = s.file;
    old[4] = kFirstLosslessVersion - 1;
    old = test::with_valid_crc(std::move(old));
    Result<IndexedMesh> decoded = decode_swg(old);
    if (s.mode == ContainerMode::kLossless) {
      ASSERT_FALSE(decoded.is_ok()) << s.name;
      EXPECT_EQ(decoded.status().code(), StatusCode::kUnsupported);
      EXPECT_NE(decoded.status().message().find("re-encode"), std::string::npos)
          << decoded.status().message();
    } else {
      EXPECT_TRUE(decoded.is_ok()) << s.name << ": " << decoded.status().message();
    }
  }
}

// A damaged CRC field: the payload decodes, and the stream learns of the damage only at the
// end, where decode_swg() refuses the file before decoding.
TEST(StreamDecoder, CrcIsCheckedWhenTheLastByteIsIn) {
  for (const Sample& s : samples()) {
    SCOPED_TRACE(s.name);
    std::vector<uint8_t> file = s.file;
    file[12] ^= 0x01;
    StreamDecoder d;
    ASSERT_TRUE(d.feed(file.data(), file.size() - 1).is_ok());
    EXPECT_GT(d.triangles().size(), 0u);
    const Status status = d.feed(file.data() + file.size() - 1, 1);
    EXPECT_EQ(status.code(), StatusCode::kCorruptData);
    EXPECT_EQ(status.message().rfind("payload CRC mismatch (stored 0x", 0), 0u) << status.message();
    EXPECT_FALSE(d.done());
    Result<IndexedMesh> whole = decode_swg(file);
    EXPECT_EQ(whole.status().code(), StatusCode::kCorruptData);
    EXPECT_NE(whole.status().message().find("CRC mismatch"), std::string::npos);
  }
}

// A payload whose header field is out of range, with a valid container around it.
TEST(StreamDecoder, PayloadHeaderFieldsAreCheckedByName) {
  const std::vector<uint8_t>& file = samples()[0].file;
  std::vector<uint8_t> payload(file.begin() + kContainerHeaderSize, file.end());
  // Four varints (vertices, faces, components, holes), then the quantization bits.
  size_t at = 0;
  for (int field = 0; field < 4; ++field) {
    while (payload[at] & 0x80) ++at;
    ++at;
  }
  ASSERT_EQ(payload[at], kDefaultQuantizationBits);
  payload[at] = 30;
  const std::vector<uint8_t> bad = wrap_container(ContainerMode::kLossless, payload);
  StreamDecoder d;
  const Status status = d.feed(bad.data(), bad.size());
  EXPECT_EQ(status.code(), StatusCode::kCorruptData);
  EXPECT_EQ(status.message(), "lossless header: quantization bits must be in 1..24, got 30");
}

TEST(StreamDecoder, MovedMidStreamCarriesOn) {
  const Sample& s = samples()[3];
  Result<IndexedMesh> whole = decode_swg(s.file);
  ASSERT_TRUE(whole.is_ok());
  StreamDecoder first;
  const size_t half = s.file.size() / 2;
  ASSERT_TRUE(first.feed(s.file.data(), half).is_ok());
  StreamDecoder second = std::move(first);
  ASSERT_TRUE(second.feed(s.file.data() + half, s.file.size() - half).is_ok());
  ASSERT_TRUE(second.done());
  expect_same_mesh(second.mesh(), *whole);
}

std::vector<uint8_t> read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), {});
}

// The file with its CRC field made to match the bytes present, as the stream fuzzer does.
using test::with_valid_crc;

// Streamed in chunks of 3, `file` ends as decode_swg() does: the same mesh, or a failure (a
// Status with a message, or a stream still waiting for bytes).
void expect_streams_like_whole(const std::vector<uint8_t>& file) {
  Result<IndexedMesh> whole = decode_swg(file);
  StreamDecoder d;
  Status status;
  for (size_t offset = 0; offset < file.size() && status.is_ok(); offset += 3) {
    status = d.feed(file.data() + offset, std::min<size_t>(3, file.size() - offset));
  }
  ASSERT_EQ(status.is_ok() && d.done(), whole.is_ok()) << status.message();
  if (whole.is_ok()) {
    expect_same_mesh(d.mesh(), *whole);
  } else {
    EXPECT_FALSE(whole.status().message().empty());
    if (!status.is_ok()) {
      EXPECT_FALSE(status.message().empty());
    }
  }
}

// The fuzzers' corpora of whole files: the valid files of fuzz_decode_swg, and those of
// fuzz_stream_chunks (4 bytes of chunk seed first, then a file whose CRC the fuzzer fixes),
// among them the input of a fixed bug (a header promising gigabytes that never come). One seed
// was written with the retired combined sizing signal: both decoders refuse it by its header.
TEST(StreamDecoder, FuzzCorpusDecodesAlikeWholeAndStreamed) {
  const std::filesystem::path corpus = test::assets_dir().parent_path() / "tests" / "fuzz_corpus";
  size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(corpus / "fuzz_decode_swg")) {
    SCOPED_TRACE(entry.path().string());
    const std::vector<uint8_t> file = read_file(entry.path());
    Result<IndexedMesh> whole = decode_swg(file);
    if (entry.path().filename() == "ellipsoid_L02_combined_matched.swg") {
      ASSERT_FALSE(whole.is_ok());
      EXPECT_EQ(whole.status().code(), StatusCode::kUnsupported);
      EXPECT_EQ(whole.status().message(),
                "swingwrapper: header: sizing signal 'combined' (2) is no longer supported");
      StreamDecoder d;
      EXPECT_EQ(d.feed(file.data(), file.size()).message(), whole.status().message());
    } else {
      ASSERT_TRUE(whole.is_ok()) << whole.status().message();
    }
    expect_streams_like_whole(file);
    ++files;
  }
  for (const auto& entry : std::filesystem::directory_iterator(corpus / "fuzz_stream_chunks")) {
    SCOPED_TRACE(entry.path().string());
    const std::vector<uint8_t> input = read_file(entry.path());
    ASSERT_GE(input.size(), 4u);
    expect_streams_like_whole(with_valid_crc(std::vector<uint8_t>(input.begin() + 4, input.end())));
    ++files;
  }
  EXPECT_GE(files, 17u);
}

}  // namespace
}  // namespace sww
