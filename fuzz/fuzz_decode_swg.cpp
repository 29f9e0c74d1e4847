// Fuzzes decode_swg(), the whole-file decoder of both modes: each input as it is (which mostly
// exercises the container checks) and with its CRC field made to match (which reaches the
// payload decoders). Any result is fine except a crash, a hang, a sanitizer report or a
// "successful" mesh that indexes missing vertices.
#include <cstddef>
#include <cstdint>

#include "codec/stream_decoder.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  sww::Result<sww::IndexedMesh> raw = sww::decode_swg(data, size);
  if (raw.is_ok()) sww::fuzz::check_mesh(raw->positions, raw->triangles, true);
  const std::vector<uint8_t> file = sww::fuzz::with_valid_crc(data, size);
  sww::Result<sww::IndexedMesh> fixed = sww::decode_swg(file);
  if (fixed.is_ok()) {
    sww::fuzz::check_mesh(fixed->positions, fixed->triangles, true);
  } else if (fixed.status().message().empty()) {
    sww::fuzz::fail("an error without a message");
  }
  return 0;
}
