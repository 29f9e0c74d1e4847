// Damaged .swg files: every truncation and every single-bit flip of a small valid file of each
// mode ends in a clear error or a well-formed mesh, never a crash (the suite runs under ASan and
// UBSan in CI) or a hang. Flips are tried twice: as they are (the CRC catches them) and with the
// CRC field recomputed, so that the payload decoders themselves meet every damaged byte.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bitstream/container.h"
#include "codec/stream_decoder.h"
#include "reliability_util.h"
#include "support/swg_files.h"

namespace sww {
namespace {

using test::with_valid_crc;

// A decode either fails with a message or returns a well-formed mesh.
void expect_clean(const std::vector<uint8_t>& file, const std::string& what) {
  Result<IndexedMesh> decoded = decode_swg(file);
  if (decoded.is_ok()) {
    EXPECT_TRUE(test::well_formed(*decoded)) << what;
  } else {
    EXPECT_FALSE(decoded.status().message().empty()) << what;
  }
}

void expect_every_truncation_fails(const std::vector<uint8_t>& file) {
  ASSERT_FALSE(file.empty());
  for (size_t n = 0; n < file.size(); ++n) {
    // An exact-size copy, so that ASan sees any read past the prefix.
    const std::vector<uint8_t> prefix(file.begin(), file.begin() + static_cast<long>(n));
    Result<IndexedMesh> decoded = decode_swg(prefix);
    ASSERT_FALSE(decoded.is_ok()) << "prefix of " << n << " bytes decoded";
    EXPECT_FALSE(decoded.status().message().empty());
    // The same prefix streamed byte by byte: no error yet, or a clear one; never done.
    StreamDecoder stream;
    Status status;
    for (size_t i = 0; i < n && status.is_ok(); ++i) status = stream.feed(prefix.data() + i, 1);
    EXPECT_FALSE(stream.done()) << n;
    if (!status.is_ok()) {
      EXPECT_FALSE(status.message().empty());
    }
  }
}

void expect_every_flip_is_clean(const std::vector<uint8_t>& file) {
  ASSERT_FALSE(file.empty());
  for (size_t bit = 0; bit < file.size() * 8; ++bit) {
    std::vector<uint8_t> damaged = file;
    damaged[bit / 8] = static_cast<uint8_t>(damaged[bit / 8] ^ (1u << (bit % 8)));
    // The CRC covers everything but itself: an unrepaired flip always fails.
    Result<IndexedMesh> raw = decode_swg(damaged);
    EXPECT_FALSE(raw.is_ok()) << "bit " << bit;
    if (bit / 8 >= 12 && bit / 8 < 16) continue;  // the CRC field itself
    expect_clean(with_valid_crc(damaged), "bit " + std::to_string(bit) + " with the CRC fixed");
  }
}

TEST(DecoderDamage, LosslessEveryTruncationFails) {
  expect_every_truncation_fails(test::small_lossless_file());
}

TEST(DecoderDamage, LosslessEveryBitFlipIsClean) {
  expect_every_flip_is_clean(test::small_lossless_file());
}

TEST(DecoderDamage, SwingWrapperEveryTruncationFails) {
  expect_every_truncation_fails(test::small_swingwrapper_file());
}

TEST(DecoderDamage, SwingWrapperEveryBitFlipIsClean) {
  expect_every_flip_is_clean(test::small_swingwrapper_file());
}

// Byte-level damage a bit flip does not make: every payload byte set to 0x00 and 0xFF, CRC
// fixed.
void expect_every_byte_extreme_is_clean(const std::vector<uint8_t>& file) {
  ASSERT_FALSE(file.empty());
  for (size_t i = kContainerHeaderSize; i < file.size(); ++i) {
    for (uint8_t value : {uint8_t{0}, uint8_t{0xFF}}) {
      std::vector<uint8_t> damaged = file;
      damaged[i] = value;
      expect_clean(with_valid_crc(damaged), "byte " + std::to_string(i));
    }
  }
}

TEST(DecoderDamage, LosslessEveryByteZeroedOrSaturated) {
  expect_every_byte_extreme_is_clean(test::small_lossless_file());
}

TEST(DecoderDamage, SwingWrapperEveryByteZeroedOrSaturated) {
  expect_every_byte_extreme_is_clean(test::small_swingwrapper_file());
}

}  // namespace
}  // namespace sww
