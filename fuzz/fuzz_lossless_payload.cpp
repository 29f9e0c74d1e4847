// Fuzzes LosslessPayloadDecoder directly on payload bytes (no container, so no CRC in the way):
// fed whole, and fed in two parts split where the first byte says (the split must not change
// the outcome). A finished decode has exactly the triangles it announced.
#include <cstddef>
#include <cstdint>

#include "codec/lossless_codec.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  sww::fuzz::fuzz_payload<sww::LosslessPayloadDecoder>(
      data, size, [](size_t n) { return sww::LosslessPayloadDecoder(n); }, true);
  return 0;
}
