// Fuzzes the incremental decoder: the first 4 input bytes seed the chunk sizes (1 to 64 bytes,
// now and then a few KB), the rest is a .swg file whose CRC field is made to match. After every
// feed() the partial mesh must be consistent and never lose triangles; at the end the result
// must equal decode_swg() on the same bytes (same success, same mesh).
#include <cstddef>
#include <cstdint>

#include "codec/stream_decoder.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 4) return 0;
  uint32_t seed = uint32_t{data[0]} | uint32_t{data[1]} << 8 | uint32_t{data[2]} << 16 |
                  uint32_t{data[3]} << 24;
  const std::vector<uint8_t> file = sww::fuzz::with_valid_crc(data + 4, size - 4);

  sww::StreamDecoder stream;
  sww::Status status;
  size_t offset = 0, previous = 0;
  while (offset < file.size() && status.is_ok()) {
    seed = seed * 1664525u + 1013904223u;  // LCG: reproducible chunking from the input alone
    size_t chunk = 1 + ((seed >> 8) & 63u);
    if ((seed >> 28) == 0) chunk = 1 + ((seed >> 8) & 4095u);
    if (chunk > file.size() - offset) chunk = file.size() - offset;
    status = stream.feed(file.data() + offset, chunk);
    offset += chunk;
    if (stream.triangles().size() < previous) sww::fuzz::fail("the triangle count decreased");
    previous = stream.triangles().size();
    sww::fuzz::check_mesh(stream.positions(), stream.triangles(), false);
  }
  const bool stream_ok = status.is_ok() && stream.done();
  sww::Result<sww::IndexedMesh> whole = sww::decode_swg(file);
  if (stream_ok != whole.is_ok()) sww::fuzz::fail("streaming and whole-file decoding disagree");
  if (stream_ok) {
    const sww::IndexedMesh mesh = stream.mesh();
    if (mesh.triangles != whole->triangles || mesh.positions != whole->positions) {
      sww::fuzz::fail("streaming and whole-file decoding give different meshes");
    }
    sww::fuzz::check_mesh(mesh.positions, mesh.triangles, true);
  }
  return 0;
}
