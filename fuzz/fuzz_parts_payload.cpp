// Fuzzes PartsPayloadDecoder directly on payload bytes (no container, so no CRC in the way):
// the parts table and the lossless and SwingWrapper parts behind it, fed whole and fed in two
// parts split where the first byte says (the split must not change the outcome). A finished
// decode has exactly the triangles its table announced.
#include <cstddef>
#include <cstdint>

#include "codec/parts_codec.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  sww::fuzz::fuzz_payload<sww::PartsPayloadDecoder>(
      data, size, [](size_t n) { return sww::PartsPayloadDecoder(n, {}, sww::kFirstPartsVersion); },
      true);
  return 0;
}
