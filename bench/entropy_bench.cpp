// Range coder and model throughput: adaptive decisions per second (encode and decode) and bits
// per decision for skewed and uniform bits, Laplacian residuals through AdaptiveSIntCoder,
// direct bits, and CRC-32 bytes per second.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "bitstream/crc32.h"
#include "entropy/models.h"
#include "entropy/range_coder.h"

namespace sww {
namespace {

constexpr size_t kNumDecisions = 1 << 20;
constexpr size_t kNumContexts = 8;

// p_one in thousandths, so that it can be a benchmark argument.
std::vector<int> make_bits(int64_t p_one_permille) {
  std::mt19937 rng(1);
  std::bernoulli_distribution one(static_cast<double>(p_one_permille) / 1000.0);
  std::vector<int> bits(kNumDecisions);
  for (int& b : bits) b = one(rng) ? 1 : 0;
  return bits;
}

std::vector<uint8_t> encode_bits(const std::vector<int>& bits) {
  RangeEncoder enc;
  enc.reserve(bits.size() / 4);
  BitModel models[kNumContexts];
  for (size_t i = 0; i < bits.size(); ++i) enc.encode(models[i % kNumContexts], bits[i]);
  return enc.finish();
}

void set_decision_counters(benchmark::State& state, size_t stream_bytes) {
  state.counters["decisions/s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * kNumDecisions, benchmark::Counter::kIsRate);
  state.counters["bits/decision"] = 8.0 * static_cast<double>(stream_bytes) / kNumDecisions;
}

void BM_EncodeBits(benchmark::State& state) {
  const std::vector<int> bits = make_bits(state.range(0));
  size_t bytes = 0;
  for (auto _ : state) {
    const std::vector<uint8_t> stream = encode_bits(bits);
    bytes = stream.size();
    benchmark::DoNotOptimize(stream.data());
  }
  set_decision_counters(state, bytes);
}
BENCHMARK(BM_EncodeBits)->Arg(50)->Arg(200)->Arg(500)->Unit(benchmark::kMillisecond);

void BM_DecodeBits(benchmark::State& state) {
  const std::vector<int> bits = make_bits(state.range(0));
  const std::vector<uint8_t> stream = encode_bits(bits);
  for (auto _ : state) {
    RangeDecoder dec(stream.data(), stream.size());
    BitModel models[kNumContexts];
    uint32_t ones = 0;
    for (size_t i = 0; i < kNumDecisions; ++i) {
      ones += static_cast<uint32_t>(dec.decode(models[i % kNumContexts]));
    }
    benchmark::DoNotOptimize(ones);
    if (dec.overrun()) state.SkipWithError("overrun");
  }
  set_decision_counters(state, stream.size());
}
BENCHMARK(BM_DecodeBits)->Arg(50)->Arg(200)->Arg(500)->Unit(benchmark::kMillisecond);

void BM_DecodeDirect16(benchmark::State& state) {
  std::mt19937 rng(2);
  RangeEncoder enc;
  constexpr size_t kCount = kNumDecisions / 16;
  for (size_t i = 0; i < kCount; ++i) enc.encode_direct(rng(), 16);
  const std::vector<uint8_t> stream = enc.finish();
  for (auto _ : state) {
    RangeDecoder dec(stream.data(), stream.size());
    uint32_t sum = 0;
    for (size_t i = 0; i < kCount; ++i) sum += dec.decode_direct(16);
    benchmark::DoNotOptimize(sum);
  }
  state.counters["bits/s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * kCount * 16, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DecodeDirect16)->Unit(benchmark::kMillisecond);

std::vector<int32_t> make_laplacian(double scale) {
  std::mt19937 rng(3);
  std::exponential_distribution<double> magnitude(1.0 / scale);
  std::vector<int32_t> values(kNumDecisions / 8);
  for (size_t i = 0; i < values.size(); ++i) {
    const auto m = static_cast<int32_t>(std::round(magnitude(rng)));
    values[i] = (rng() & 1u) != 0 ? -m : m;
  }
  return values;
}

void BM_EncodeLaplacian(benchmark::State& state) {
  const std::vector<int32_t> values = make_laplacian(static_cast<double>(state.range(0)));
  size_t bytes = 0;
  for (auto _ : state) {
    RangeEncoder enc;
    AdaptiveSIntCoder model;
    for (int32_t v : values) model.encode(enc, v);
    bytes = enc.finish().size();
  }
  state.counters["values/s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * values.size()), benchmark::Counter::kIsRate);
  state.counters["bits/value"] = 8.0 * static_cast<double>(bytes) / values.size();
}
BENCHMARK(BM_EncodeLaplacian)->Arg(3)->Arg(30)->Unit(benchmark::kMillisecond);

void BM_DecodeLaplacian(benchmark::State& state) {
  const std::vector<int32_t> values = make_laplacian(static_cast<double>(state.range(0)));
  RangeEncoder enc;
  AdaptiveSIntCoder enc_model;
  for (int32_t v : values) enc_model.encode(enc, v);
  const std::vector<uint8_t> stream = enc.finish();
  for (auto _ : state) {
    RangeDecoder dec(stream.data(), stream.size());
    AdaptiveSIntCoder model;
    int64_t sum = 0;
    for (size_t i = 0; i < values.size(); ++i) sum += model.decode(dec);
    benchmark::DoNotOptimize(sum);
  }
  state.counters["values/s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * values.size()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DecodeLaplacian)->Arg(3)->Arg(30)->Unit(benchmark::kMillisecond);

void BM_Crc32(benchmark::State& state) {
  std::vector<uint8_t> bytes(1 << 20);
  for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<uint8_t>(i * 131);
  for (auto _ : state) benchmark::DoNotOptimize(crc32(bytes.data(), bytes.size()));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes.size()));
}
BENCHMARK(BM_Crc32)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace sww

BENCHMARK_MAIN();
