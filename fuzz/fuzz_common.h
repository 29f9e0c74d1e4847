// Shared by the fuzz targets: what every decoded mesh must satisfy, and a CRC fix-up so that
// the fuzzer's mutations reach the payload decoders instead of stopping at the CRC check.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "bitstream/container.h"
#include "bitstream/crc32.h"
#include "common/status.h"
#include "mesh/indexed_mesh.h"

namespace sww::fuzz {

// Stops the run (a finding) with a message.
[[noreturn]] inline void fail(const char* what) {
  std::fprintf(stderr, "fuzz invariant broken: %s\n", what);
  std::abort();
}

// Faces index existing vertices and coordinates are finite; `complete` meshes also have no
// repeated index within a face.
inline void check_mesh(const std::vector<glm::dvec3>& positions,
                       const std::vector<Triangle>& triangles, bool complete) {
  for (const Triangle& f : triangles) {
    for (uint32_t v : f) {
      if (v >= positions.size()) fail("a face indexes a vertex that does not exist");
    }
    if (complete && (f[0] == f[1] || f[1] == f[2] || f[0] == f[2])) {
      fail("a decoded face repeats a vertex");
    }
  }
  for (const glm::dvec3& p : positions) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      fail("a decoded coordinate is not finite");
    }
  }
}

// A copy of `file` whose CRC field matches its header bytes 4..11 and payload (when it is
// long enough to have them).
inline std::vector<uint8_t> with_valid_crc(const uint8_t* data, size_t size) {
  std::vector<uint8_t> file(data, data + size);
  if (size < kContainerHeaderSize) return file;
  const uint32_t crc = crc32_update(crc32(file.data() + 4, 8), file.data() + kContainerHeaderSize,
                                    size - kContainerHeaderSize);
  for (size_t i = 0; i < 4; ++i) file[12 + i] = static_cast<uint8_t>(crc >> (8 * i));
  return file;
}

// What a payload decoder made of `size` bytes fed in two parts, split at `split`.
struct PayloadOutcome {
  bool ok = false;
  std::vector<glm::dvec3> positions;
  std::vector<Triangle> triangles;
};

template <class Decoder, class Make>
PayloadOutcome decode_split(const uint8_t* data, size_t size, size_t split, const Make& make,
                            bool exact_count) {
  Decoder decoder = make(size);
  Status status = decoder.feed(data, split);
  if (status.is_ok()) status = decoder.feed(data + split, size - split);
  check_mesh(decoder.positions(), decoder.triangles(), false);
  if (!status.is_ok() && status.message().empty()) fail("an error without a message");
  PayloadOutcome out;
  out.ok = status.is_ok() && decoder.done();
  if (!out.ok) return out;
  if (exact_count && decoder.triangles().size() != decoder.expected_triangles()) {
    fail("a finished decode has other than the triangles announced");
  }
  out.positions = decoder.positions();
  out.triangles = decoder.triangles();
  check_mesh(out.positions, out.triangles, true);
  return out;
}

// The payload fuzzers' input: one byte that says where to split, then the payload. Fed whole
// and fed in two parts, the decoder must end alike.
template <class Decoder, class Make>
void fuzz_payload(const uint8_t* data, size_t size, const Make& make, bool exact_count) {
  if (size < 1) return;
  const size_t split = size > 1 ? data[0] * (size - 1) / 255 : 0;
  const PayloadOutcome whole =
      decode_split<Decoder>(data + 1, size - 1, size - 1, make, exact_count);
  const PayloadOutcome parts = decode_split<Decoder>(data + 1, size - 1, split, make, exact_count);
  if (whole.ok != parts.ok) fail("the split changed the outcome");
  if (whole.ok && (whole.positions != parts.positions || whole.triangles != parts.triangles)) {
    fail("the split changed the mesh");
  }
}

}  // namespace sww::fuzz
