// Fuzzes SwingWrapperPayloadDecoder directly on payload bytes (no container, so no CRC in the
// way): fed whole, and fed in two parts split where the first byte says.
#include <cstddef>
#include <cstdint>

#include "codec/swingwrapper_codec.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  sww::fuzz::fuzz_payload<sww::SwingWrapperPayloadDecoder>(
      data, size, [](size_t n) { return sww::SwingWrapperPayloadDecoder(n); }, true);
  return 0;
}
