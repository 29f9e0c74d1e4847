// BitTreeModel, AdaptiveUIntCoder, AdaptiveSIntCoder: round trips over the full ranges,
// efficiency against the empirical entropy of geometric and Laplacian residuals, truncation
// and garbage robustness.
#include "entropy/models.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <random>
#include <type_traits>
#include <vector>

namespace sww {
namespace {

static_assert(std::is_trivially_copyable_v<AdaptiveSIntCoder>);
static_assert(std::is_trivially_copyable_v<BitTreeModel<8>>);

// Bits of the empirical (order-0) entropy of a symbol sequence.
template <typename T>
double entropy_bits(const std::vector<T>& symbols) {
  std::map<T, double> counts;
  for (const T& s : symbols) counts[s] += 1;
  const double n = static_cast<double>(symbols.size());
  double bits = 0;
  for (const auto& [symbol, count] : counts) bits -= count * std::log2(count / n);
  return bits;
}

// Rounded Laplacian with scale b.
std::vector<int32_t> laplacian(double b, size_t count, uint32_t seed) {
  std::mt19937 rng(seed);
  std::exponential_distribution<double> magnitude(1.0 / b);
  std::bernoulli_distribution negative(0.5);
  std::vector<int32_t> values(count);
  for (auto& v : values) {
    const double m = std::round(magnitude(rng));
    v = static_cast<int32_t>(negative(rng) ? -m : m);
  }
  return values;
}

template <int kBits>
void check_bit_tree_round_trip(uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<uint32_t> symbols(5000);
  // Skewed: small symbols more likely.
  for (auto& s : symbols) s = (rng() % BitTreeModel<kBits>::kNumSymbols) & (rng() | rng());
  RangeEncoder enc;
  BitTreeModel<kBits> enc_model;
  for (uint32_t s : symbols) enc_model.encode(enc, s);
  const std::vector<uint8_t> stream = enc.finish();
  RangeDecoder dec(stream.data(), stream.size());
  BitTreeModel<kBits> dec_model;
  for (uint32_t s : symbols) ASSERT_EQ(dec_model.decode(dec), s);
  EXPECT_TRUE(dec.check("tree").is_ok());
  EXPECT_EQ(dec.position(), stream.size());
}

TEST(BitTreeModel, RoundTrip) {
  check_bit_tree_round_trip<1>(1);
  check_bit_tree_round_trip<3>(2);
  check_bit_tree_round_trip<8>(3);
  check_bit_tree_round_trip<12>(4);
}

TEST(BitTreeModel, CodesSkewedSymbolsNearEntropy) {
  std::mt19937 rng(5);
  std::geometric_distribution<uint32_t> geometric(0.3);
  std::vector<uint32_t> symbols(100000);
  for (auto& s : symbols) s = std::min<uint32_t>(geometric(rng), 15);
  RangeEncoder enc;
  BitTreeModel<4> model;
  for (uint32_t s : symbols) model.encode(enc, s);
  const double coded = 8.0 * static_cast<double>(enc.finish().size());
  EXPECT_LT(coded, entropy_bits(symbols) * 1.03);
}

std::vector<uint32_t> uint_edge_cases() {
  std::vector<uint32_t> values = {0, 1, 2, 3, std::numeric_limits<uint32_t>::max()};
  for (int k = 1; k < 32; ++k) {
    const uint32_t p = 1u << k;
    values.insert(values.end(), {p - 1, p, p + 1});
  }
  return values;
}

TEST(AdaptiveUIntCoder, RoundTripEdgesAndWideRange) {
  std::vector<uint32_t> values = uint_edge_cases();
  std::mt19937 rng(6);
  for (int i = 0; i < 50000; ++i) values.push_back(rng() >> (rng() % 32));
  for (uint32_t v : uint_edge_cases()) values.push_back(v);

  RangeEncoder enc;
  AdaptiveUIntCoder enc_ctx[3];
  for (size_t i = 0; i < values.size(); ++i) enc_ctx[i % 3].encode(enc, values[i]);
  const std::vector<uint8_t> stream = enc.finish();
  RangeDecoder dec(stream.data(), stream.size());
  AdaptiveUIntCoder dec_ctx[3];
  for (size_t i = 0; i < values.size(); ++i) {
    ASSERT_EQ(dec_ctx[i % 3].decode(dec), values[i]) << i;
  }
  EXPECT_TRUE(dec.check("uint").is_ok());
  EXPECT_EQ(dec.position(), stream.size());
}

TEST(AdaptiveSIntCoder, RoundTripEdgesAndWideRange) {
  const int32_t lo = std::numeric_limits<int32_t>::min();
  const int32_t hi = std::numeric_limits<int32_t>::max();
  std::vector<int32_t> values = {0, 1, -1, 2, -2, lo, lo + 1, hi, hi - 1, lo, hi, 0};
  std::mt19937 rng(7);
  for (int i = 0; i < 50000; ++i) {
    const auto v = static_cast<int32_t>(rng());
    values.push_back(v >> (rng() % 32));
  }
  RangeEncoder enc;
  AdaptiveSIntCoder enc_model;
  for (int32_t v : values) enc_model.encode(enc, v);
  const std::vector<uint8_t> stream = enc.finish();
  RangeDecoder dec(stream.data(), stream.size());
  AdaptiveSIntCoder dec_model;
  for (size_t i = 0; i < values.size(); ++i) ASSERT_EQ(dec_model.decode(dec), values[i]) << i;
  EXPECT_TRUE(dec.check("sint").is_ok());
  EXPECT_EQ(dec.position(), stream.size());
}

// Entropy in bits per value of the rounded Laplacian of scale b (the source, not a sample).
double laplacian_entropy(double b) {
  double bits = 0;
  const double p0 = 1 - std::exp(-0.5 / b);
  bits -= p0 * std::log2(p0);
  for (double k = 1; k < 60 * b + 10; ++k) {
    const double pk = (std::exp(-(k - 0.5) / b) - std::exp(-(k + 0.5) / b)) / 2;  // per sign
    if (pk > 0) bits -= 2 * pk * std::log2(pk);
  }
  return bits;
}

TEST(AdaptiveSIntCoder, LaplacianWithinFivePercentOfEntropy) {
  constexpr size_t kCount = 100000;
  for (double scale : {0.7, 3.0, 20.0, 300.0, 20000.0}) {
    const std::vector<int32_t> values = laplacian(scale, kCount, 8);
    RangeEncoder enc;
    AdaptiveSIntCoder model;
    for (int32_t v : values) model.encode(enc, v);
    const double coded = 8.0 * static_cast<double>(enc.finish().size()) / kCount;
    const double empirical = entropy_bits(values) / kCount;
    const double source = laplacian_entropy(scale);
    // A sample's empirical entropy is only meaningful while it covers the support well
    // (log2(kCount) ~ 16.6 bits is its ceiling); beyond that compare with the source entropy.
    const double reference = scale <= 300 ? empirical : source;
    EXPECT_LT(coded, reference * 1.05) << "scale " << scale;
    std::printf("laplacian b=%-7g coded %.4f bits/value, empirical entropy %.4f, source %.4f\n",
                scale, coded, empirical, source);
  }
}

TEST(AdaptiveUIntCoder, GeometricWithinFivePercentOfEntropy) {
  for (double p : {0.5, 0.1, 0.01}) {
    std::mt19937 rng(9);
    std::geometric_distribution<uint32_t> geometric(p);
    std::vector<uint32_t> values(100000);
    for (auto& v : values) v = geometric(rng);
    RangeEncoder enc;
    AdaptiveUIntCoder model;
    for (uint32_t v : values) model.encode(enc, v);
    const double coded = 8.0 * static_cast<double>(enc.finish().size());
    EXPECT_LT(coded, entropy_bits(values) * 1.05) << "p " << p;
    std::printf("geometric p=%-5g coded %.4f bits/value, empirical entropy %.4f\n", p, coded / 1e5,
                entropy_bits(values) / 1e5);
  }
}

TEST(AdaptiveSIntCoder, EveryPrefixFailsCleanly) {
  const std::vector<int32_t> values = laplacian(50.0, 300, 10);
  RangeEncoder enc;
  AdaptiveSIntCoder enc_model;
  for (int32_t v : values) enc_model.encode(enc, v);
  const std::vector<uint8_t> stream = enc.finish();
  for (size_t n = 0; n < stream.size(); ++n) {
    const std::vector<uint8_t> prefix(stream.begin(), stream.begin() + static_cast<long>(n));
    RangeDecoder dec(prefix.data(), prefix.size());
    AdaptiveSIntCoder model;
    for (size_t i = 0; i < values.size(); ++i) (void)model.decode(dec);
    EXPECT_EQ(dec.check("residuals").code(), StatusCode::kTruncated) << n;
  }
}

TEST(AdaptiveSIntCoder, GarbageDecodesWithinRange) {
  std::mt19937 rng(11);
  bool saw_corrupt = false;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<uint8_t> garbage(4 + rng() % 200);
    for (auto& byte : garbage) byte = static_cast<uint8_t>(rng());
    RangeDecoder dec(garbage.data(), garbage.size());
    AdaptiveSIntCoder sint;
    AdaptiveUIntCoder uint;
    for (int i = 0; i < 200; ++i) {
      (void)sint.decode(dec);
      (void)uint.decode(dec);
    }
    saw_corrupt |= dec.corrupt();
    // Garbage may happen to decode as valid symbols; then check() passes and the container
    // CRC is what rejects it.
    if (dec.corrupt() && !dec.overrun()) {
      EXPECT_EQ(dec.check("garbage").code(), StatusCode::kCorruptData);
    }
  }
  EXPECT_TRUE(saw_corrupt);
}

}  // namespace
}  // namespace sww
