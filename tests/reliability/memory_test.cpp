// Memory bounds, measured by replacing operator new / delete for this test program: hostile
// headers cannot make a decoder allocate beyond what the bytes can hold (a 40-byte file cannot
// ask for gigabytes, whether it arrives whole or streamed behind a header that promises 4 GiB),
// PLY triangle-strip files claiming billions of records load nothing of that size, encoding
// stays under 300 bytes per input triangle, and repeated encodes do not grow the heap.
#include <gtest/gtest.h>
#include <malloc.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <new>
#include <string>
#include <vector>

#include "bitstream/byte_io.h"
#include "bitstream/container.h"
#include "codec/stream_decoder.h"
#include "mesh/mesh_io.h"
#include "reliability_util.h"
#include "support/heap_counter.h"

namespace sww {
namespace {

constexpr size_t kHostileLimitBytes = 16u << 20;

// Runs f() and returns the heap peak it reached above the heap in use before.
template <typename F>
size_t peak_of(F&& f) {
  const size_t base = sww::heap::live.load();
  sww::heap::peak.store(base);
  f();
  return sww::heap::peak.load() - base;
}

// Feeds `file` to a StreamDecoder one byte at a time (it must not finish) and returns the
// heap peak that reached.
size_t streamed_peak(const std::vector<uint8_t>& file) {
  return peak_of([&] {
    StreamDecoder stream;
    Status status;
    for (size_t i = 0; i < file.size() && status.is_ok(); ++i) status = stream.feed(&file[i], 1);
    EXPECT_FALSE(stream.done());
  });
}

// A lossless payload header claiming `faces` faces (and as many vertices as they allow),
// padded to `size` bytes.
std::vector<uint8_t> lossless_payload_claiming(uint64_t faces, size_t size) {
  ByteWriter w;
  w.put_varint(faces / 2 + 2);  // vertices
  w.put_varint(faces);
  w.put_varint(1);  // components
  w.put_varint(0);  // holes
  w.put_u8(12);
  for (int i = 0; i < 3; ++i) w.put_f64(0.0);
  w.put_f64(1.0);
  std::vector<uint8_t> payload = w.take();
  payload.resize(size, 0x5A);
  return payload;
}

// A container header promising `payload_size` bytes, followed by `payload`.
std::vector<uint8_t> file_claiming(ContainerMode mode, uint32_t payload_size,
                                   const std::vector<uint8_t>& payload) {
  std::vector<uint8_t> file = wrap_container(mode, payload);
  for (size_t i = 0; i < 4; ++i) file[8 + i] = static_cast<uint8_t>(payload_size >> (8 * i));
  return file;
}

TEST(MemoryBounds, FortyByteLosslessFileWithHugeCounts) {
  for (uint64_t faces : {uint64_t{1} << 20, uint64_t{1} << 30, uint64_t{1} << 40}) {
    const std::vector<uint8_t> file =
        wrap_container(ContainerMode::kLossless, lossless_payload_claiming(faces, 40));
    Result<IndexedMesh> decoded = Status::ok();
    const size_t peak = peak_of([&] { decoded = decode_swg(file); });
    EXPECT_FALSE(decoded.is_ok());
    EXPECT_LT(peak, kHostileLimitBytes) << faces << " faces: " << decoded.status().message();
  }
}

// The header promises 4 GiB of payload; only 40 bytes ever arrive.
TEST(MemoryBounds, StreamedLosslessHeaderPromisingGigabytes) {
  const std::vector<uint8_t> file = file_claiming(ContainerMode::kLossless, 0xFFFFFFF0u,
                                                  lossless_payload_claiming(1'000'000'000, 40));
  EXPECT_LT(streamed_peak(file), kHostileLimitBytes);
}

TEST(MemoryBounds, StreamedSwingWrapperHeaderPromisingGigabytes) {
  std::vector<uint8_t> valid = test::small_swingwrapper_file();
  ASSERT_GT(valid.size(), 40u);
  Result<SwingWrapperHeader> header = parse_swingwrapper_header(
      valid.data() + kContainerHeaderSize, valid.size() - kContainerHeaderSize,
      valid.size() - kContainerHeaderSize);
  ASSERT_TRUE(header.is_ok()) << header.status().message();
  // Same format bytes, counts blown up to a billion faces.
  ByteWriter w;
  w.put_u8(valid[kContainerHeaderSize]);
  w.put_u8(valid[kContainerHeaderSize + 1]);
  w.put_varint(500'000'002);
  w.put_varint(1'000'000'000);
  w.put_varint(1);
  std::vector<uint8_t> payload = w.take();
  payload.resize(40, 0x5A);
  const std::vector<uint8_t> file =
      file_claiming(ContainerMode::kSwingWrapper, 0xFFFFFFF0u, payload);
  EXPECT_LT(streamed_peak(file), kHostileLimitBytes);
}

// PLY files for our own reader (triangle strips): billions of vertices, strips or strip
// entries claimed in a few bytes. It reserves for what the bytes can hold, not for the claims.
TEST(MemoryBounds, TriangleStripFilesWithHugeCounts) {
  const std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex %V\nproperty float x\n"
      "property float y\nproperty float z\nelement tristrips %S\n"
      "property list int int vertex_indices\nend_header\n";
  const auto file = [&](const std::string& vertices, const std::string& strips, uint32_t entries) {
    std::string text = header;
    text.replace(text.find("%V"), 2, vertices);
    text.replace(text.find("%S"), 2, strips);
    std::string body(36, '\0');  // three vertices at the origin
    for (uint32_t value : {entries, 0u, 1u, 2u}) {
      for (int i = 0; i < 4; ++i) body.push_back(static_cast<char>(value >> (8 * i)));
    }
    return text + body;
  };
  const std::filesystem::path dir = test::scratch_dir("strip_counts");
  const std::string cases[] = {file("4000000000", "1", 3), file("3", "3000000000", 3),
                               file("3", "1", 2000000000u)};
  for (const std::string& bytes : cases) {
    const std::filesystem::path path = dir / "huge.ply";
    std::ofstream(path, std::ios::binary) << bytes;
    Result<IndexedMesh> mesh = Status::ok();
    const size_t peak = peak_of([&] { mesh = load_mesh(path.string(), {}, nullptr); });
    EXPECT_FALSE(mesh.is_ok());
    EXPECT_LT(peak, size_t{64} << 10) << mesh.status().message();
  }
}

TEST(MemoryBounds, EncodeStaysUnder300BytesPerTriangle) {
  Result<IndexedMesh> mesh =
      load_mesh((test::assets_dir() / "torus_g2.obj").string(), LoadOptions{}, nullptr);
  ASSERT_TRUE(mesh.is_ok()) << mesh.status().message();
  Result<std::vector<uint8_t>> file = Status::ok();
  const size_t peak = peak_of([&] { file = encode_lossless(*mesh, {}); });
  ASSERT_TRUE(file.is_ok());
  EXPECT_LE(static_cast<double>(peak) / static_cast<double>(mesh->num_triangles()), 300.0);
}

TEST(MemoryBounds, RepeatedEncodesDoNotGrow) {
  const IndexedMesh mesh = test::torus(40, 20);
  { Result<std::vector<uint8_t>> warm = encode_lossless(mesh, {}); }
  const size_t before = sww::heap::live.load();
  for (int i = 0; i < 10; ++i) {
    Result<std::vector<uint8_t>> file = encode_lossless(mesh, {});
    ASSERT_TRUE(file.is_ok());
  }
  EXPECT_EQ(sww::heap::live.load(), before);
}

}  // namespace
}  // namespace sww
