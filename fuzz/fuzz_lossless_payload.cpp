// Fuzzes LosslessPayloadDecoder directly on payload bytes (no container, so no CRC in the way):
// fed whole, and fed in two parts split where the first byte says (the split must not change
// the outcome).
#include <cstddef>
#include <cstdint>

#include "codec/lossless_codec.h"
#include "fuzz_common.h"

namespace {

struct Outcome {
  bool ok = false;
  std::vector<glm::dvec3> positions;
  std::vector<sww::Triangle> triangles;
};

Outcome decode(const uint8_t* data, size_t size, size_t split) {
  sww::LosslessPayloadDecoder decoder(size);
  sww::Status status = decoder.feed(data, split);
  if (status.is_ok()) status = decoder.feed(data + split, size - split);
  sww::fuzz::check_mesh(decoder.positions(), decoder.triangles(), false);
  if (!status.is_ok() && status.message().empty()) sww::fuzz::fail("an error without a message");
  Outcome out;
  out.ok = status.is_ok() && decoder.done();
  if (out.ok) {
    if (decoder.triangles().size() != decoder.expected_triangles()) {
      sww::fuzz::fail("a finished decode has fewer triangles than announced");
    }
    out.positions = decoder.positions();
    out.triangles = decoder.triangles();
    sww::fuzz::check_mesh(out.positions, out.triangles, true);
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const size_t split = size > 1 ? data[0] * (size - 1) / 255 : 0;
  const Outcome whole = decode(data + 1, size - 1, size - 1);
  const Outcome parts = decode(data + 1, size - 1, split);
  if (whole.ok != parts.ok) sww::fuzz::fail("the split changed the outcome");
  if (whole.ok && (whole.positions != parts.positions || whole.triangles != parts.triangles)) {
    sww::fuzz::fail("the split changed the mesh");
  }
  return 0;
}
