// RangeEncoder / RangeDecoder: round trips, efficiency against the Shannon entropy, golden
// bytes, truncation sweeps, garbage input, and the streaming bounds kMaxBytesPerDecision and
// max_bytes_for_direct_bits().
#include "entropy/range_coder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <type_traits>
#include <vector>

namespace sww {
namespace {

static_assert(std::is_trivially_copyable_v<BitModel> && sizeof(BitModel) == 4);

std::vector<int> random_bits(double p_one, size_t count, uint32_t seed) {
  std::mt19937 rng(seed);
  std::bernoulli_distribution one(p_one);
  std::vector<int> bits(count);
  for (int& b : bits) b = one(rng) ? 1 : 0;
  return bits;
}

// Bits of the empirical (order-0) entropy of a bit sequence.
double entropy_bits(const std::vector<int>& bits) {
  double ones = 0;
  for (int b : bits) ones += b;
  const double n = static_cast<double>(bits.size());
  const double p = ones / n;
  if (p <= 0 || p >= 1) return 0;
  return -n * (p * std::log2(p) + (1 - p) * std::log2(1 - p));
}

std::vector<uint8_t> encode_bits(const std::vector<int>& bits) {
  RangeEncoder enc;
  BitModel model;
  for (int b : bits) enc.encode(model, b);
  return enc.finish();
}

TEST(BitModel, ProbabilityStaysInsideTheOpenInterval) {
  for (int symbol : {0, 1}) {
    BitModel model;
    EXPECT_EQ(model.p0(), kProbOne / 2);
    for (int i = 0; i < 100000; ++i) {
      model.update(symbol);
      ASSERT_GE(model.p0(), 1u);
      ASSERT_LE(model.p0(), kProbOne - 1);
    }
    // Saturated, but the other symbol still has a nonzero share.
    EXPECT_EQ(symbol == 0 ? model.p0() > kProbOne - 256 : model.p0() < 256, true);
  }
}

TEST(RangeCoder, RoundTripSkewedAndUniform) {
  const double probabilities[] = {0.5, 0.2, 0.05, 0.001, 0.999, 0.0, 1.0};
  uint32_t seed = 1;
  for (double p : probabilities) {
    const std::vector<int> bits = random_bits(p, 100000, seed++);
    // Eight contexts chosen by position, so that models interleave.
    RangeEncoder enc;
    BitModel enc_models[8];
    for (size_t i = 0; i < bits.size(); ++i) enc.encode(enc_models[i % 8], bits[i]);
    const size_t predicted = enc.size();
    const std::vector<uint8_t> stream = enc.finish();
    EXPECT_EQ(stream.size(), predicted);

    RangeDecoder dec(stream.data(), stream.size());
    BitModel dec_models[8];
    for (size_t i = 0; i < bits.size(); ++i) {
      ASSERT_EQ(dec.decode(dec_models[i % 8]), bits[i]) << "p " << p << " bit " << i;
    }
    EXPECT_FALSE(dec.overrun());
    EXPECT_EQ(dec.position(), stream.size());  // reads exactly what was written
    EXPECT_TRUE(dec.check("bits").is_ok());
  }
}

TEST(RangeCoder, DirectBitsOfEveryWidth) {
  std::mt19937 rng(11);
  RangeEncoder enc;
  BitModel enc_model;
  std::vector<std::pair<uint32_t, int>> values;
  for (int round = 0; round < 50; ++round) {
    for (int nbits = 0; nbits <= 32; ++nbits) {
      const uint32_t mask = nbits == 32 ? 0xFFFFFFFFu : (1u << nbits) - 1u;
      const uint32_t value = round == 0 ? mask : round == 1 ? 0 : rng() & mask;
      values.emplace_back(value, nbits);
      // Garbage above nbits must be ignored.
      enc.encode_direct(value | ~mask, nbits);
      enc.encode(enc_model, static_cast<int>(rng() % 7 == 0));
    }
  }
  const std::vector<uint8_t> stream = enc.finish();

  std::mt19937 replay(11);
  RangeDecoder dec(stream.data(), stream.size());
  BitModel dec_model;
  size_t k = 0;
  for (int round = 0; round < 50; ++round) {
    for (int nbits = 0; nbits <= 32; ++nbits, ++k) {
      if (round >= 2) replay();
      const size_t before = dec.position();
      ASSERT_EQ(dec.decode_direct(nbits), values[k].first) << "width " << nbits;
      EXPECT_LE(dec.position() - before, max_bytes_for_direct_bits(nbits));
      ASSERT_EQ(dec.decode(dec_model), static_cast<int>(replay() % 7 == 0));
    }
  }
  EXPECT_FALSE(dec.overrun());
  EXPECT_FALSE(dec.corrupt());
  EXPECT_EQ(dec.position(), stream.size());
}

TEST(RangeCoder, SkewedBitsCodeWithinThreePercentOfEntropy) {
  for (double p : {0.05, 0.2, 0.5}) {
    const std::vector<int> bits = random_bits(p, 100000, 42);
    const double entropy = entropy_bits(bits);
    const double coded = 8.0 * static_cast<double>(encode_bits(bits).size());
    EXPECT_LT(coded, entropy * 1.03) << "p " << p;
    std::printf("bits p=%.2f: coded %.0f bits, empirical entropy %.0f (+%.2f%%)\n", p, coded,
                entropy, 100 * (coded / entropy - 1));
  }
}

TEST(RangeCoder, EmptyStream) {
  RangeEncoder enc;
  EXPECT_EQ(enc.size(), 4u);
  const std::vector<uint8_t> stream = enc.finish();
  EXPECT_EQ(stream.size(), 4u);
  RangeDecoder dec(stream.data(), stream.size());
  EXPECT_FALSE(dec.overrun());
  RangeDecoder none(nullptr, 0);
  EXPECT_TRUE(none.overrun());
  EXPECT_EQ(none.check("x").code(), StatusCode::kTruncated);
}

// Pins the stream format: a change here is a format change (bump kFormatVersion).
TEST(RangeCoder, GoldenBytes) {
  RangeEncoder enc;
  BitModel a;
  BitModel b;
  const int bits[] = {0, 0, 1, 0, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 1, 0};
  for (int i = 0; i < 16; ++i) enc.encode(i % 3 == 0 ? a : b, bits[i]);
  enc.encode_direct(0xABCDE, 20);
  enc.encode_direct(5, 3);
  for (int i = 0; i < 40; ++i) enc.encode(a, 0);
  enc.encode(a, 1);
  const std::vector<uint8_t> stream = enc.finish();
  const std::vector<uint8_t> golden = {0x3B, 0x54, 0x86, 0xDD, 0x81, 0xD9, 0xA4, 0xDA, 0x58, 0x00};
  EXPECT_EQ(stream, golden);

  RangeDecoder dec(golden.data(), golden.size());
  BitModel da;
  BitModel db;
  for (int i = 0; i < 16; ++i) EXPECT_EQ(dec.decode(i % 3 == 0 ? da : db), bits[i]);
  EXPECT_EQ(dec.decode_direct(20), 0xABCDEu);
  EXPECT_EQ(dec.decode_direct(3), 5u);
  for (int i = 0; i < 40; ++i) EXPECT_EQ(dec.decode(da), 0);
  EXPECT_EQ(dec.decode(da), 1);
  EXPECT_TRUE(dec.check("golden").is_ok());
  EXPECT_EQ(dec.position(), golden.size());
}

// A mixed stream with its symbols, for truncation and bound checks.
struct MixedStream {
  std::vector<int> bits;  // -1 marks a direct-bits symbol
  std::vector<uint32_t> directs;
  std::vector<uint8_t> bytes;
};

MixedStream make_mixed_stream(size_t count, uint32_t seed) {
  MixedStream s;
  std::mt19937 rng(seed);
  RangeEncoder enc;
  BitModel models[4];
  for (size_t i = 0; i < count; ++i) {
    if (rng() % 10 == 0) {
      const uint32_t v = rng() & 0x1FFFu;
      enc.encode_direct(v, 13);
      s.bits.push_back(-1);
      s.directs.push_back(v);
    } else {
      const int bit = rng() % 8 == 0 ? 1 : 0;
      enc.encode(models[i % 4], bit);
      s.bits.push_back(bit);
    }
  }
  s.bytes = enc.finish();
  return s;
}

TEST(RangeCoder, EveryPrefixDecodesSafelyAndReportsOverrun) {
  const MixedStream s = make_mixed_stream(400, 5);
  for (size_t n = 0; n <= s.bytes.size(); ++n) {
    // An exact-size copy, so that ASan flags any read beyond the prefix.
    const std::vector<uint8_t> prefix(s.bytes.begin(), s.bytes.begin() + static_cast<long>(n));
    RangeDecoder dec(prefix.data(), prefix.size());
    BitModel models[4];
    size_t d = 0;
    bool all_match = true;
    for (size_t i = 0; i < s.bits.size(); ++i) {
      if (s.bits[i] < 0) {
        all_match &= dec.decode_direct(13) == s.directs[d++];
      } else {
        all_match &= dec.decode(models[i % 4]) == s.bits[i];
      }
    }
    if (n < s.bytes.size()) {
      EXPECT_TRUE(dec.overrun()) << "prefix " << n;
      EXPECT_EQ(dec.check("mixed").code(), StatusCode::kTruncated);
    } else {
      EXPECT_FALSE(dec.overrun());
      EXPECT_TRUE(all_match);
    }
  }
}

TEST(RangeCoder, GarbageInputNeverMisbehaves) {
  std::mt19937 rng(9);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<uint8_t> garbage(rng() % 64);
    for (auto& byte : garbage) byte = static_cast<uint8_t>(rng());
    RangeDecoder dec(garbage.data(), garbage.size());
    BitModel model;
    for (int i = 0; i < 300; ++i) {
      const int width = static_cast<int>(rng() % 33);
      const uint32_t v = dec.decode_direct(width);
      if (width < 32) {
        ASSERT_LT(v, 1u << width);
      }
      const int bit = dec.decode(model);
      ASSERT_TRUE(bit == 0 || bit == 1);
    }
  }
}

// Drives models to their most skewed states with long runs of one symbol, then codes the
// unlikely one, over and over; the decoder's consumption per decision must stay within the bound,
// and the bound must be reached (it is tight). Fresh models matter: the fast early updates push
// p0 below the steady-state floor of 2^-8, to where one decision needs two bytes.
TEST(RangeCoder, BytesPerDecisionNeverExceedTheBound) {
  std::mt19937 rng(17);
  std::vector<int> bits;
  std::vector<size_t> contexts;
  for (size_t round = 0; round < 2000; ++round) {
    const int likely = static_cast<int>(round % 2);
    const int run = 20 + static_cast<int>(rng() % 2000);
    const int rare = 1 + static_cast<int>(rng() % 3);
    for (int i = 0; i < run + rare; ++i) {
      bits.push_back(i < run ? likely : 1 - likely);
      contexts.push_back(round);
    }
  }
  for (int b : random_bits(0.5, 20000, 3)) {
    bits.push_back(b);
    contexts.push_back(0);
  }

  RangeEncoder enc;
  std::vector<BitModel> enc_models(2000);
  for (size_t i = 0; i < bits.size(); ++i) enc.encode(enc_models[contexts[i]], bits[i]);
  const std::vector<uint8_t> stream = enc.finish();

  RangeDecoder dec(stream.data(), stream.size());
  EXPECT_EQ(dec.position(), kRangeDecoderInitBytes);
  std::vector<BitModel> dec_models(2000);
  size_t max_step = 0;
  for (size_t i = 0; i < bits.size(); ++i) {
    const size_t before = dec.position();
    ASSERT_EQ(dec.decode(dec_models[contexts[i]]), bits[i]);
    const size_t step = dec.position() - before;
    max_step = step > max_step ? step : max_step;
    // The streaming guarantee: i + 1 decisions fit in init + 2 (i + 1) bytes.
    ASSERT_LE(dec.position(), kRangeDecoderInitBytes + kMaxBytesPerDecision * (i + 1));
  }
  EXPECT_LE(max_step, kMaxBytesPerDecision);
  EXPECT_EQ(max_step, kMaxBytesPerDecision);
  EXPECT_FALSE(dec.overrun());
}

TEST(RangeCoder, EncoderIsReusableAfterFinish) {
  const std::vector<int> bits = random_bits(0.3, 1000, 8);
  RangeEncoder enc;
  BitModel m1;
  for (int b : bits) enc.encode(m1, b);
  const std::vector<uint8_t> first = enc.finish();
  BitModel m2;
  for (int b : bits) enc.encode(m2, b);
  EXPECT_EQ(enc.finish(), first);
}

}  // namespace
}  // namespace sww
