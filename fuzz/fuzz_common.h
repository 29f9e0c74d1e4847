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

}  // namespace sww::fuzz
