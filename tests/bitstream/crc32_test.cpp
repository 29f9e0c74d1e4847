// CRC-32 against published check values (same as zlib's crc32) and incremental use.
#include "bitstream/crc32.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

namespace sww {
namespace {

uint32_t crc_of(const char* text) {
  return crc32(reinterpret_cast<const uint8_t*>(text), std::strlen(text));
}

// Bit-at-a-time reference, straight from the definition.
uint32_t reference_crc(const std::vector<uint8_t>& bytes) {
  uint32_t c = 0xFFFFFFFFu;
  for (uint8_t b : bytes) {
    c ^= b;
    for (int i = 0; i < 8; ++i) c = (c & 1u) != 0 ? (c >> 1) ^ 0xEDB88320u : c >> 1;
  }
  return ~c;
}

TEST(Crc32, KnownVectors) {
  EXPECT_EQ(crc_of("123456789"), 0xCBF43926u);
  EXPECT_EQ(crc32(nullptr, 0), 0u);
  EXPECT_EQ(crc_of("a"), 0xE8B7BE43u);
  EXPECT_EQ(crc_of("abc"), 0x352441C2u);
  EXPECT_EQ(crc_of("The quick brown fox jumps over the lazy dog"), 0x414FA339u);
  const std::vector<uint8_t> zeros(32, 0);
  EXPECT_EQ(crc32(zeros.data(), zeros.size()), 0x190A55ADu);
  const std::vector<uint8_t> ones(32, 0xFF);
  EXPECT_EQ(crc32(ones.data(), ones.size()), 0xFF6CAB0Bu);
}

TEST(Crc32, MatchesReferenceAtEveryLengthAndSplit) {
  std::mt19937 rng(3);
  std::vector<uint8_t> bytes(300);
  for (auto& b : bytes) b = static_cast<uint8_t>(rng());
  for (size_t n = 0; n <= bytes.size(); ++n) {
    const std::vector<uint8_t> prefix(bytes.begin(), bytes.begin() + static_cast<long>(n));
    const uint32_t expected = reference_crc(prefix);
    ASSERT_EQ(crc32(bytes.data(), n), expected) << n;
    const size_t split = n / 3;
    ASSERT_EQ(crc32_update(crc32(bytes.data(), split), bytes.data() + split, n - split), expected);
  }
}

}  // namespace
}  // namespace sww
