// Helpers for tests that take .swg files apart and put them together again.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <utility>
#include <vector>

#include "bitstream/container.h"
#include "bitstream/crc32.h"
#include "codec/lossless_codec.h"
#include "codec/swingwrapper_codec.h"
#include "retile/retiler.h"

namespace sww::test {

// The payload of a .swg file (empty, with a test failure, when the container does not parse).
inline std::vector<uint8_t> payload_of(const std::vector<uint8_t>& file) {
  Result<ContainerView> view = parse_container(file.data(), file.size());
  EXPECT_TRUE(view.is_ok()) << view.status().message();
  if (!view.is_ok()) return {};
  return std::vector<uint8_t>(view->payload, view->payload + view->payload_size);
}

// The file with its CRC field (bytes 12..15, little-endian, over bytes 4..11 and the payload)
// made to match the bytes present, so that a changed header or payload byte reaches the
// decoders; files shorter than a container header are returned as they are.
inline std::vector<uint8_t> with_valid_crc(std::vector<uint8_t> file) {
  if (file.size() < kContainerHeaderSize) return file;
  const uint32_t crc = crc32_update(crc32(file.data() + 4, 8), file.data() + kContainerHeaderSize,
                                    file.size() - kContainerHeaderSize);
  for (size_t i = 0; i < 4; ++i) file[12 + i] = static_cast<uint8_t>(crc >> (8 * i));
  return file;
}

// A file of `mode` holding `payload` in a container of format `version`.
inline std::vector<uint8_t> rewrap(ContainerMode mode, const std::vector<uint8_t>& payload,
                                   uint8_t version) {
  std::vector<uint8_t> file = wrap_container(mode, payload);
  file[4] = version;
  return with_valid_crc(std::move(file));
}

// A lossless file of `mesh` (empty, with a test failure, on error).
inline std::vector<uint8_t> lossless_file(const IndexedMesh& mesh,
                                          const LosslessEncodeOptions& options = {}) {
  Result<std::vector<uint8_t>> file = encode_lossless(mesh, options);
  EXPECT_TRUE(file.is_ok()) << file.status().message();
  return file.is_ok() ? *file : std::vector<uint8_t>{};
}

// A SwingWrapper file of `mesh` retiled to about `triangles` triangles (empty, with a test
// failure, on error).
inline std::vector<uint8_t> swingwrapper_file(const IndexedMesh& mesh, double triangles,
                                              HoleMode holes = HoleMode::kAuto) {
  RetileOptions options;
  options.edge_length = edge_length_for_triangles(mesh, triangles);
  options.holes = holes;
  Result<RetileResult> r = retile(mesh, options);
  EXPECT_TRUE(r.is_ok()) << r.status().message();
  if (!r.is_ok()) return {};
  SwingWrapperEncodeOptions encode;
  encode.angle_bits = options.angle_bits;
  Result<std::vector<uint8_t>> file = encode_swingwrapper(*r, encode);
  EXPECT_TRUE(file.is_ok()) << file.status().message();
  return file.is_ok() ? *file : std::vector<uint8_t>{};
}

}  // namespace sww::test
