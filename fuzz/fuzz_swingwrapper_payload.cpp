// Fuzzes SwingWrapperPayloadDecoder directly on payload bytes (no container, so no CRC in the
// way): fed whole, and fed in two parts split where the first byte says.
#include <cstddef>
#include <cstdint>

#include "codec/swingwrapper_codec.h"
#include "fuzz_common.h"

namespace {

bool decode(const uint8_t* data, size_t size, size_t split, sww::IndexedMesh* mesh) {
  sww::SwingWrapperPayloadDecoder decoder(size);
  sww::Status status = decoder.feed(data, split);
  if (status.is_ok()) status = decoder.feed(data + split, size - split);
  sww::fuzz::check_mesh(decoder.positions(), decoder.triangles(), false);
  if (!status.is_ok() && status.message().empty()) sww::fuzz::fail("an error without a message");
  if (!status.is_ok() || !decoder.done()) return false;
  mesh->positions = decoder.positions();
  mesh->triangles = decoder.triangles();
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const size_t split = size > 1 ? data[0] * (size - 1) / 255 : 0;
  sww::IndexedMesh whole, parts;
  const bool whole_ok = decode(data + 1, size - 1, size - 1, &whole);
  const bool parts_ok = decode(data + 1, size - 1, split, &parts);
  if (whole_ok != parts_ok) sww::fuzz::fail("the split changed the outcome");
  if (whole_ok && (whole.positions != parts.positions || whole.triangles != parts.triangles)) {
    sww::fuzz::fail("the split changed the mesh");
  }
  return 0;
}
