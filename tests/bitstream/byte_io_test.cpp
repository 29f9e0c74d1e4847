// ByteWriter / ByteReader: exact round trips, little-endian layout, LEB128 edge cases and
// bounds-checked failures with informative messages.
#include "bitstream/byte_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <iterator>
#include <limits>
#include <random>

namespace sww {
namespace {

TEST(ByteIo, FixedWidthIsLittleEndian) {
  ByteWriter w;
  w.put_u8(0x01);
  w.put_u16(0x0302);
  w.put_u32(0x07060504u);
  w.put_u64(0x0F0E0D0C0B0A0908ull);
  const std::vector<uint8_t> expected = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15};
  EXPECT_EQ(w.bytes(), expected);

  ByteReader r(w.bytes().data(), w.size());
  EXPECT_EQ(*r.get_u8(), 0x01);
  EXPECT_EQ(*r.get_u16(), 0x0302);
  EXPECT_EQ(*r.get_u32(), 0x07060504u);
  EXPECT_EQ(*r.get_u64(), 0x0F0E0D0C0B0A0908ull);
  EXPECT_TRUE(r.at_end());
}

TEST(ByteIo, DoublesRoundTripBitForBit) {
  const double values[] = {0.0,
                           -0.0,
                           1.0 / 3.0,
                           -1e308,
                           std::numeric_limits<double>::denorm_min(),
                           std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN()};
  ByteWriter w;
  for (double v : values) w.put_f64(v);
  ByteReader r(w.bytes().data(), w.size());
  for (double v : values) {
    Result<double> got = r.get_f64();
    ASSERT_TRUE(got.is_ok());
    EXPECT_EQ(std::memcmp(&v, &*got, sizeof v), 0) << v;
  }
  // 1.0 is 0x3FF0000000000000.
  ByteWriter one;
  one.put_f64(1.0);
  EXPECT_EQ(one.bytes(), (std::vector<uint8_t>{0, 0, 0, 0, 0, 0, 0xF0, 0x3F}));
}

TEST(ByteIo, FloatsRoundTripBitForBit) {
  const float values[] = {0.0f,
                          -0.0f,
                          1.0f / 3.0f,
                          -3e38f,
                          std::numeric_limits<float>::denorm_min(),
                          std::numeric_limits<float>::infinity(),
                          std::numeric_limits<float>::quiet_NaN()};
  ByteWriter w;
  for (float v : values) w.put_f32(v);
  EXPECT_EQ(w.size(), 4 * std::size(values));
  ByteReader r(w.bytes().data(), w.size());
  for (float v : values) {
    Result<float> got = r.get_f32();
    ASSERT_TRUE(got.is_ok());
    EXPECT_EQ(std::memcmp(&v, &*got, sizeof v), 0) << v;
  }
  EXPECT_EQ(r.get_f32("step").status().message(),
            "step (f32) at offset 28 needs 4 bytes, 0 remain");
  // 1.0f is 0x3F800000.
  ByteWriter one;
  one.put_f32(1.0f);
  EXPECT_EQ(one.bytes(), (std::vector<uint8_t>{0, 0, 0x80, 0x3F}));
}

TEST(ByteIo, VarintRoundTripAndLengths) {
  const uint64_t max = std::numeric_limits<uint64_t>::max();
  const std::pair<uint64_t, size_t> cases[] = {
      {0, 1},   {1, 1}, {127, 1}, {128, 2}, {16383, 2}, {16384, 3}, {uint64_t{1} << 63, 10},
      {max, 10}};
  for (const auto& [value, length] : cases) {
    ByteWriter w;
    w.put_varint(value);
    EXPECT_EQ(w.size(), length) << value;
    ByteReader r(w.bytes().data(), w.size());
    Result<uint64_t> got = r.get_varint();
    ASSERT_TRUE(got.is_ok()) << got.status().message();
    EXPECT_EQ(*got, value);
    EXPECT_TRUE(r.at_end());
  }
  std::mt19937_64 rng(7);
  ByteWriter w;
  std::vector<uint64_t> values;
  for (int i = 0; i < 1000; ++i) values.push_back(rng() >> (rng() % 64));
  for (uint64_t v : values) w.put_varint(v);
  ByteReader r(w.bytes().data(), w.size());
  for (uint64_t v : values) EXPECT_EQ(*r.get_varint(), v);
  EXPECT_TRUE(r.at_end());
}

TEST(ByteIo, VarintTooLongOrOverflowingIsCorrupt) {
  // Eleven continuation bytes.
  std::vector<uint8_t> long_form(11, 0x80);
  long_form.push_back(0);
  ByteReader r1(long_form.data(), long_form.size());
  Result<uint64_t> a = r1.get_varint();
  EXPECT_EQ(a.status().code(), StatusCode::kCorruptData);
  EXPECT_NE(a.status().message().find("longer than 10 bytes"), std::string::npos);

  // Ten bytes whose last group carries more than bit 63.
  std::vector<uint8_t> overflow(9, 0xFF);
  overflow.push_back(0x02);
  ByteReader r2(overflow.data(), overflow.size());
  Result<uint64_t> b = r2.get_varint();
  EXPECT_EQ(b.status().code(), StatusCode::kCorruptData);
  EXPECT_NE(b.status().message().find("overflows"), std::string::npos);
  EXPECT_EQ(r2.position(), 0u);  // a failed read consumes nothing
}

TEST(ByteIo, TruncatedVarintNamesOffsetAndRemainder) {
  std::vector<uint8_t> bytes(17, 0);
  bytes.push_back(0x80);
  bytes.push_back(0x80);
  ByteReader r(bytes.data(), bytes.size());
  ASSERT_TRUE(r.skip(17).is_ok());
  Result<uint64_t> v = r.get_varint();
  EXPECT_EQ(v.status().code(), StatusCode::kTruncated);
  EXPECT_EQ(v.status().message(), "varint at offset 17 runs past the end (2 bytes remain)");
}

TEST(ByteIo, EveryReadChecksBounds) {
  const uint8_t bytes[3] = {1, 2, 3};
  ByteReader r(bytes, sizeof bytes);
  EXPECT_EQ(r.get_u32("vertex count").status().message(),
            "vertex count (u32) at offset 0 needs 4 bytes, 3 remain");
  EXPECT_EQ(r.get_u64().status().code(), StatusCode::kTruncated);
  EXPECT_EQ(r.get_f64().status().code(), StatusCode::kTruncated);
  EXPECT_EQ(r.position(), 0u);
  EXPECT_EQ(*r.get_u16(), 0x0201);
  EXPECT_EQ(r.get_u16().status().code(), StatusCode::kTruncated);
  uint8_t out[2];
  EXPECT_EQ(r.get_bytes(out, 2).code(), StatusCode::kTruncated);
  EXPECT_EQ(r.get_span(2).status().code(), StatusCode::kTruncated);
  EXPECT_EQ(r.skip(std::numeric_limits<size_t>::max()).code(), StatusCode::kTruncated);
  EXPECT_EQ(r.remaining(), 1u);
  EXPECT_EQ(*r.get_u8(), 3);
  EXPECT_EQ(r.get_u8().status().code(), StatusCode::kTruncated);
  EXPECT_TRUE(r.at_end());

  ByteReader empty(nullptr, 5);  // a null buffer holds nothing
  EXPECT_EQ(empty.remaining(), 0u);
  EXPECT_EQ(empty.get_varint().status().code(), StatusCode::kTruncated);
  EXPECT_TRUE(empty.get_span(0).is_ok());
}

TEST(ByteIo, BytesAndTake) {
  ByteWriter w;
  const std::vector<uint8_t> blob = {9, 8, 7};
  w.put_bytes(blob);
  w.put_bytes(nullptr, 0);
  ByteReader r(w.bytes().data(), w.size());
  Result<const uint8_t*> span = r.get_span(3);
  ASSERT_TRUE(span.is_ok());
  EXPECT_EQ((*span)[2], 7);
  std::vector<uint8_t> taken = w.take();
  EXPECT_EQ(taken, blob);
  EXPECT_EQ(w.size(), 0u);
}

}  // namespace
}  // namespace sww
