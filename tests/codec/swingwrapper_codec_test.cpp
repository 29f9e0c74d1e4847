// SwingWrapper codec: the decoder rebuilds the retiler's M' bit for bit (every shared model,
// every option), streams byte by byte, and fails cleanly on every prefix, corruption and bad
// header; golden bytes pin the format.
#include "codec/swingwrapper_codec.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <string>

#include "bitstream/container.h"
#include "codec/stream_decoder.h"
#include "geometry/dihedral.h"
#include "mesh/mesh_io.h"
#include "mesh/mesh_measures.h"
#include "metrics/surface_distance.h"
#include "retile/retiler.h"
#include "support/synthetic_meshes.h"
#include "support/test_support.h"

namespace sww {
namespace {

// Retiles at about `triangles` triangles, shrinking L a little when the shape refuses it.
Result<RetileResult> retile_about(const IndexedMesh& mesh, double triangles, int angle_bits = 8) {
  RetileOptions options;
  options.angle_bits = angle_bits;
  options.edge_length = edge_length_for_triangles(mesh, triangles);
  options.attempts = 2;
  Result<RetileResult> r = retile(mesh, options);
  for (int attempt = 0; attempt < 2 && !r.is_ok(); ++attempt) {
    if (r.status().code() != StatusCode::kRetileFailure) return r;
    options.edge_length *= 0.85;
    r = retile(mesh, options);
  }
  return r;
}

void expect_bitwise_equal(const IndexedMesh& decoded, const IndexedMesh& expected) {
  ASSERT_EQ(decoded.num_vertices(), expected.num_vertices());
  ASSERT_EQ(decoded.triangles, expected.triangles);
  size_t differing = 0;
  for (size_t v = 0; v < expected.num_vertices(); ++v) {
    if (std::memcmp(&decoded.positions[v], &expected.positions[v], sizeof(glm::dvec3)) != 0) {
      ++differing;
    }
  }
  EXPECT_EQ(differing, 0u) << "decoded coordinates differ from the encoder's M'";
}

std::vector<uint8_t> encode_or_die(const RetileResult& r, SwingWrapperEncodeOptions options = {},
                                   SwingWrapperEncodeStats* stats = nullptr) {
  Result<std::vector<uint8_t>> file = encode_swingwrapper(r, options, stats);
  EXPECT_TRUE(file.is_ok()) << file.status().message();
  return file.is_ok() ? *file : std::vector<uint8_t>{};
}

void expect_round_trip(const RetileResult& r, SwingWrapperEncodeOptions options = {}) {
  SwingWrapperEncodeStats stats;
  const std::vector<uint8_t> file = encode_or_die(r, options, &stats);
  ASSERT_FALSE(file.empty());
  EXPECT_EQ(stats.total_bytes, file.size());
  Result<IndexedMesh> decoded = decode_swg(file);
  ASSERT_TRUE(decoded.is_ok()) << decoded.status().message();
  expect_bitwise_equal(*decoded, without_holes(r));
  // Re-encoding gives the same bytes.
  EXPECT_EQ(encode_or_die(r, options), file);
}

// A tetrahedron as the retiler would report it: first triangle, then C, R, E.
RetileResult tetrahedron_retiling(uint32_t code) {
  RetileResult r;
  const std::array<glm::dvec3, 3> first = {glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0),
                                           glm::dvec3(0.5, 0.75, 0)};
  r.first_vertices.push_back(first);
  r.edge_length = 1.0;
  const AngleQuantizer quantizer(8);
  const glm::dvec3 tip = quantizer.place_tip(gate_frame(first[0], first[1], first[2]),
                                             1.0 * 1.7320508075688772935274463415059 / 2, code);
  r.mesh.positions = {first[0], first[1], first[2], tip};
  r.mesh.triangles = {{0, 1, 2}, {1, 0, 3}, {1, 3, 2}, {2, 3, 0}};
  r.clers.symbols = {Clers::kC, Clers::kR, Clers::kE};
  r.clers.component_starts = {0};
  r.angle_codes = {code};
  return r;
}

TEST(SwingWrapperCodec, TetrahedronRoundTrip) {
  expect_round_trip(tetrahedron_retiling(100));
}

TEST(SwingWrapperCodec, GoldenBytes) {
  SwingWrapperEncodeOptions options;
  const std::vector<uint8_t> file = encode_or_die(tetrahedron_retiling(100), options);
  const std::vector<uint8_t> golden = {
      0x53, 0x57, 0x47, 0x1a, 0x03, 0x01, 0x00, 0x00, 0x2f, 0x00, 0x00, 0x00, 0x12,
      0x11, 0x76, 0x3d, 0x01, 0x08, 0x04, 0x04, 0x01, 0x00, 0x00, 0x00, 0x00, 0x00,
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x3f, 0x7f, 0xc0, 0x80, 0x00, 0x00,
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x3e, 0xff, 0xc1, 0x00, 0x3f, 0x3f, 0xc0,
      0xc0, 0x00, 0x00, 0x00, 0x00, 0x00, 0xf1, 0x77, 0x93, 0x00, 0x00};
  EXPECT_EQ(file, golden) << "the SwingWrapper format changed: bump the version byte";
}

TEST(SwingWrapperCodec, OptionsOutOfRangeAreRefusedByName) {
  const RetileResult r = tetrahedron_retiling(100);
  SwingWrapperEncodeOptions bits;
  bits.angle_bits = kMaxAngleBits + 1;
  Result<std::vector<uint8_t>> file = encode_swingwrapper(r, bits);
  EXPECT_EQ(file.status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(file.status().message(), "swingwrapper encode: angle bits must be in 2..16, got 17");
  SwingWrapperEncodeOptions context;
  context.clers_context = static_cast<SwClersContext>(kNumSwClersContexts);
  EXPECT_EQ(encode_swingwrapper(r, context).status().message(),
            "swingwrapper encode: clers context must be in 0..1, got 2");
  SwingWrapperEncodeOptions prediction;
  prediction.angle_prediction = static_cast<SwAnglePrediction>(7);
  EXPECT_EQ(encode_swingwrapper(r, prediction).status().message(),
            "swingwrapper encode: angle prediction must be in 0..2, got 7");
}

TEST(SwingWrapperCodec, WrongAngleBitsFailTheReplay) {
  SwingWrapperEncodeOptions options;
  options.angle_bits = 7;
  Result<std::vector<uint8_t>> file = encode_swingwrapper(tetrahedron_retiling(100), options);
  ASSERT_FALSE(file.is_ok());
  EXPECT_EQ(file.status().code(), StatusCode::kInvalidArgument);
}

TEST(SwingWrapperCodec, SphereEveryOption) {
  Result<RetileResult> r = retile_about(test::sphere(4), 600);
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  for (uint8_t c = 0; c < kNumSwClersContexts; ++c) {
    for (uint8_t p = 0; p < kNumSwAnglePredictions; ++p) {
      SwingWrapperEncodeOptions options;
      options.clers_context = static_cast<SwClersContext>(c);
      options.angle_prediction = static_cast<SwAnglePrediction>(p);
      SCOPED_TRACE(testing::Message() << "context " << int{c} << " prediction " << int{p});
      expect_round_trip(*r, options);
    }
  }
}

TEST(SwingWrapperCodec, AngleBits) {
  for (int bits : {4, 6, 10, 12}) {
    Result<RetileResult> r = retile_about(test::sphere(4), 400, bits);
    ASSERT_TRUE(r.is_ok()) << r.status().message();
    SwingWrapperEncodeOptions options;
    options.angle_bits = bits;
    expect_round_trip(*r, options);
  }
}

TEST(SwingWrapperCodec, TorusHasAHandle) {
  Result<IndexedMesh> mesh = load_mesh((test::assets_dir() / "torus_g1.obj").string(), {}, nullptr);
  ASSERT_TRUE(mesh.is_ok()) << mesh.status().message();
  Result<RetileResult> r = retile_about(*mesh, 1500);
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  EXPECT_GE(r->clers.merges.size(), 1u);
  expect_round_trip(*r);
}

TEST(SwingWrapperCodec, TwoComponents) {
  Result<IndexedMesh> mesh =
      load_mesh((test::assets_dir() / "two_spheres.obj").string(), {}, nullptr);
  ASSERT_TRUE(mesh.is_ok()) << mesh.status().message();
  Result<RetileResult> r = retile_about(*mesh, 800);
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  EXPECT_EQ(r->clers.component_starts.size(), 2u);
  expect_round_trip(*r);
}

// Holes as dummy-vertex fans: boundary tips with height and lateral codes, hole faces without
// angles; bit for bit, also byte by byte through the stream decoder. Patches still round-trip.
TEST(SwingWrapperCodec, HolesAsDummyVertexFans) {
  Result<IndexedMesh> mesh =
      load_mesh((test::assets_dir() / "sphere_3holes.obj").string(), {}, nullptr);
  ASSERT_TRUE(mesh.is_ok()) << mesh.status().message();
  RetileOptions options;
  options.edge_length = edge_length_for_triangles(*mesh, 1500);
  options.holes = HoleMode::kDummyFans;
  Result<RetileResult> r = retile(*mesh, options);
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  ASSERT_FALSE(r->dummy_vertices.empty());
  ASSERT_FALSE(r->height_codes.empty());
  expect_round_trip(*r);
  const std::vector<uint8_t> file = encode_or_die(*r);
  StreamDecoder decoder;
  for (uint8_t byte : file) ASSERT_TRUE(decoder.feed(&byte, 1).is_ok());
  ASSERT_TRUE(decoder.done());
  expect_bitwise_equal(decoder.mesh(), without_holes(*r));

  options.holes = HoleMode::kPatches;
  Result<RetileResult> patched = retile(*mesh, options);
  ASSERT_TRUE(patched.is_ok()) << patched.status().message();
  EXPECT_TRUE(patched->dummy_vertices.empty());
  expect_round_trip(*patched);
}

// Every shared model the retiler can take, at about 3000 triangles.
class SharedModelRoundTrip : public testing::TestWithParam<const char*> {};

TEST_P(SharedModelRoundTrip, DecodesBitForBit) {
  SWW_REQUIRE_MODEL(path, GetParam());
  LoadOptions load;
  load.repair = true;
  Result<IndexedMesh> mesh = load_mesh(path.string(), load, nullptr);
  ASSERT_TRUE(mesh.is_ok()) << mesh.status().message();
  Result<RetileResult> r = retile_about(*mesh, 3000);
  if (!r.is_ok() && r.status().code() == StatusCode::kRetileFailure) {
    GTEST_SKIP() << GetParam() << ": the retiler cannot take it: " << r.status().message();
  }
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  expect_round_trip(*r);
}

INSTANTIATE_TEST_SUITE_P(Models, SharedModelRoundTrip,
                         testing::Values("glmark2-bunny.obj", "stanford-bunny.obj", "fandisk.obj",
                                         "spot.obj", "rocker-arm.obj", "alligator.obj",
                                         "beetle-alt.obj", "suzanne.obj", "teapot.obj"),
                         [](const testing::TestParamInfo<const char*>& param) {
                           std::string name = param.param;
                           name = name.substr(0, name.find('.'));
                           for (char& c : name) c = std::isalnum(c) ? c : '_';
                           return name;
                         });

// Fed one byte at a time, the decoder never loses triangles and ends where decode_swg() does.
void expect_streams_byte_by_byte(const std::vector<uint8_t>& file) {
  Result<IndexedMesh> whole = decode_swg(file);
  ASSERT_TRUE(whole.is_ok()) << whole.status().message();
  StreamDecoder decoder;
  size_t previous = 0, increases = 0;
  for (size_t i = 0; i < file.size(); ++i) {
    Status status = decoder.feed(&file[i], 1);
    ASSERT_TRUE(status.is_ok()) << "byte " << i << ": " << status.message();
    ASSERT_GE(decoder.triangles().size(), previous);
    increases += decoder.triangles().size() > previous ? 1 : 0;
    previous = decoder.triangles().size();
  }
  ASSERT_TRUE(decoder.done());
  EXPECT_GT(increases, 2u) << "triangles should arrive progressively";
  expect_bitwise_equal(decoder.mesh(), *whole);
}

TEST(SwingWrapperStreaming, SphereByteByByte) {
  Result<RetileResult> r = retile_about(test::sphere(4), 600);
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  expect_streams_byte_by_byte(encode_or_die(*r));
}

TEST(SwingWrapperStreaming, BunnyByteByByte) {
  SWW_REQUIRE_MODEL(path, "glmark2-bunny.obj");
  Result<IndexedMesh> mesh = load_mesh(path.string(), {}, nullptr);
  ASSERT_TRUE(mesh.is_ok()) << mesh.status().message();
  Result<RetileResult> r = retile_about(*mesh, 7000);
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  expect_streams_byte_by_byte(encode_or_die(*r));
}

TEST(SwingWrapperBadInput, EveryPrefixFailsCleanly) {
  Result<RetileResult> r = retile_about(test::sphere(3), 200);
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  const std::vector<uint8_t> file = encode_or_die(*r);
  for (size_t n = 0; n < file.size(); ++n) {
    Result<IndexedMesh> decoded = decode_swg(file.data(), n);
    EXPECT_FALSE(decoded.is_ok()) << "prefix of " << n << " bytes";
    // The payload alone, without the CRC's protection, must fail cleanly too.
    if (n > kContainerHeaderSize) {
      SwingWrapperPayloadDecoder payload(file.size() - kContainerHeaderSize);
      Status status = payload.feed(file.data() + kContainerHeaderSize, n - kContainerHeaderSize);
      EXPECT_FALSE(payload.done());
      (void)status;
    }
  }
}

// Rewraps a damaged payload with a valid CRC, so that the decoder's own checks are exercised.
std::vector<uint8_t> rewrap(const std::vector<uint8_t>& file, size_t at, uint8_t value) {
  std::vector<uint8_t> payload(file.begin() + kContainerHeaderSize, file.end());
  payload[at] = value;
  return wrap_container(ContainerMode::kSwingWrapper, payload);
}

TEST(SwingWrapperBadInput, CorruptBytesNeverCrash) {
  Result<RetileResult> r = retile_about(test::sphere(3), 200);
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  const std::vector<uint8_t> file = encode_or_die(*r);
  const size_t payload = file.size() - kContainerHeaderSize;
  size_t failures = 0;
  for (size_t at = 0; at < payload; ++at) {
    for (uint8_t flip : {uint8_t{0x01}, uint8_t{0x80}, uint8_t{0xff}}) {
      const std::vector<uint8_t> bad = rewrap(file, at, file[kContainerHeaderSize + at] ^ flip);
      Result<IndexedMesh> decoded = decode_swg(bad);
      failures += decoded.is_ok() ? 0 : 1;
    }
  }
  EXPECT_GT(failures, payload);  // most damage is detected; none may crash (ASan build)
  // The CRC catches damage in the unmodified container.
  std::vector<uint8_t> bad = file;
  bad.back() ^= 1;
  Result<IndexedMesh> decoded = decode_swg(bad);
  ASSERT_FALSE(decoded.is_ok());
  EXPECT_NE(decoded.status().message().find("CRC"), std::string::npos);
}

TEST(SwingWrapperBadInput, HeaderChecks) {
  const std::vector<uint8_t> file = encode_or_die(tetrahedron_retiling(100));
  // Unknown format byte, angle bits out of range, huge counts.
  const std::vector<std::pair<size_t, uint8_t>> edits = {{0, 0x7f}, {1, 1}, {1, 17}, {3, 0x7f}};
  const StatusCode expected[] = {StatusCode::kUnsupported, StatusCode::kCorruptData,
                                 StatusCode::kCorruptData, StatusCode::kCorruptData};
  for (size_t i = 0; i < edits.size(); ++i) {
    Result<IndexedMesh> decoded = decode_swg(rewrap(file, edits[i].first, edits[i].second));
    ASSERT_FALSE(decoded.is_ok()) << "edit " << i;
    EXPECT_EQ(decoded.status().code(), expected[i]) << decoded.status().message();
  }
  EXPECT_EQ(decode_swg(rewrap(file, 1, 17)).status().message(),
            "swingwrapper: header: angle bits must be in 2..16, got 17");
  // A header claiming billions of faces in a few bytes.
  std::vector<uint8_t> payload = {0x21, 8,    0x84, 0x80, 0x80, 0x80, 0x08,
                                  0x88, 0x80, 0x80, 0x80, 0x10, 1};
  payload.resize(payload.size() + 40, 0);
  Result<IndexedMesh> decoded = decode_swg(wrap_container(ContainerMode::kSwingWrapper, payload));
  ASSERT_FALSE(decoded.is_ok());
  EXPECT_EQ(decoded.status().code(), StatusCode::kCorruptData) << decoded.status().message();
  // A future container version.
  std::vector<uint8_t> future = file;
  future[4] = kFormatVersion + 1;
  decoded = decode_swg(future);
  ASSERT_FALSE(decoded.is_ok());
  EXPECT_EQ(decoded.status().code(), StatusCode::kUnsupported);
}

// The adaptive edge length (issue 12): the retiler and the decoder derive the same L_g at every
// gate, so adaptive retilings round-trip bit for bit (the encoder's replay checks each
// coordinate), whole and byte by byte, with dummy-vertex holes too; the header carries the
// field's parameters and rejects bad ones.
RetileOptions adaptive_options(const IndexedMesh& mesh, double triangles) {
  RetileOptions options;
  options.edge_length = edge_length_for_triangles(mesh, triangles);
  options.attempts = 2;
  options.adapt.strength = 1;
  options.adapt.range = 2;
  options.adapt.grading = 1.25;
  return options;
}

// A flattened sphere: its curvature varies, so that an adaptive field moves.
IndexedMesh ellipsoid() {
  return test::flattened_sphere(5, 0.3);
}

// The ellipsoid retiled to about 1,500 triangles with `signal` (and the other fields).
Result<RetileResult> retile_ellipsoid(SizingSignal signal, bool matched_angles = false,
                                      double range = 2) {
  const IndexedMesh mesh = ellipsoid();
  RetileOptions options = adaptive_options(mesh, 1500);
  options.adapt.signal = signal;
  options.adapt.match_angle_step = matched_angles;
  options.adapt.range = range;
  return retile(mesh, options);
}

TEST(SwingWrapperAdaptive, RoundTripsBitForBit) {
  for (const IndexedMesh& mesh : {test::sphere(4), test::torus(40, 20, 1.0, 0.2)}) {
    Result<RetileResult> r = retile(mesh, adaptive_options(mesh, 1500));
    ASSERT_TRUE(r.is_ok()) << r.status().message();
    ASSERT_TRUE(r->sizing.enabled());
    ASSERT_GT(r->reference_curvature, 0);
    double lo = HUGE_VAL, hi = 0;
    for (double l : r->c_lengths) {
      lo = std::min(lo, l);
      hi = std::max(hi, l);
    }
    EXPECT_GE(lo, r->edge_length / std::sqrt(2.0) * (1 - 1e-9));
    EXPECT_LE(hi, r->edge_length * std::sqrt(2.0) * (1 + 1e-9));
    EXPECT_LT(lo, hi);  // the field does vary
    expect_round_trip(*r);
    const std::vector<uint8_t> file = encode_or_die(*r);
    ASSERT_GT(file.size(), kContainerHeaderSize + 7);
    EXPECT_EQ(file[kContainerHeaderSize] & 0x08, 0x08);
    EXPECT_EQ(file[kContainerHeaderSize + 2], r->sizing.strength);
    expect_streams_byte_by_byte(file);
  }
}

TEST(SwingWrapperAdaptive, HolesAsDummyVertexFans) {
  Result<IndexedMesh> mesh =
      load_mesh((test::assets_dir() / "sphere_3holes.obj").string(), {}, nullptr);
  ASSERT_TRUE(mesh.is_ok()) << mesh.status().message();
  RetileOptions options = adaptive_options(*mesh, 1500);
  options.holes = HoleMode::kDummyFans;
  Result<RetileResult> r = retile(*mesh, options);
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  ASSERT_FALSE(r->dummy_vertices.empty());
  expect_round_trip(*r);
  expect_streams_byte_by_byte(encode_or_die(*r));
}

TEST(SwingWrapperAdaptive, StrengthZeroIsTodaysStream) {
  const IndexedMesh mesh = test::sphere(4);
  RetileOptions options = adaptive_options(mesh, 600);
  options.adapt.strength = 0;
  Result<RetileResult> off = retile(mesh, options);
  options.adapt = SizingOptions{};
  Result<RetileResult> plain = retile(mesh, options);
  ASSERT_TRUE(off.is_ok() && plain.is_ok());
  EXPECT_FALSE(off->sizing.enabled());
  EXPECT_EQ(encode_or_die(*off), encode_or_die(*plain));
}

// The signalled variant: one code per C vertex, chosen from M's curvature, read by the decoder.
TEST(SwingWrapperAdaptive, SignalledCodesRoundTripBitForBit) {
  // A torus's curvature hardly varies at this scale: no code moves the field there.
  struct Case {
    IndexedMesh mesh;
    bool varies;
  };
  for (const Case& c : {Case{ellipsoid(), true}, Case{test::torus(60, 30, 1.0, 0.25), false}}) {
    const IndexedMesh& mesh = c.mesh;
    RetileOptions options = adaptive_options(mesh, 1500);
    options.adapt.signal = SizingSignal::kCodes;
    Result<RetileResult> r = retile(mesh, options);
    ASSERT_TRUE(r.is_ok()) << r.status().message();
    ASSERT_TRUE(r->sizing.signalled());
    ASSERT_EQ(r->sizing_codes.size(), r->angle_codes.size());
    size_t moves = 0;
    for (int8_t code : r->sizing_codes) {
      EXPECT_GE(code, -1);
      EXPECT_LE(code, 1);
      moves += code != 0 ? 1 : 0;
    }
    if (c.varies) {
      EXPECT_GT(moves, 10u) << "the curvature varies: the field should move";
      EXPECT_LT(moves, r->sizing_codes.size() / 4) << "most codes keep the length";
    } else {
      EXPECT_EQ(moves, 0u);
    }
    expect_round_trip(*r);
    SwingWrapperEncodeStats stats;
    const std::vector<uint8_t> file = encode_or_die(*r, {}, &stats);
    EXPECT_GT(stats.sizing_bytes, 0u);
    EXPECT_LT(stats.sizing_bytes, stats.geometry_bytes / 2);
    expect_streams_byte_by_byte(file);
  }
}

// The derived field in whole grading steps: no side information, and the decoder takes the same
// steps.
TEST(SwingWrapperAdaptive, DerivedStepsRoundTripBitForBit) {
  Result<RetileResult> graded = retile_ellipsoid(SizingSignal::kDerived);
  Result<RetileResult> r = retile_ellipsoid(SizingSignal::kDerivedSteps);
  ASSERT_TRUE(graded.is_ok()) << graded.status().message();
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  ASSERT_TRUE(r->sizing.derived_steps());
  EXPECT_FALSE(r->sizing.signalled());
  EXPECT_TRUE(r->sizing_codes.empty());
  double lo = 1e30, hi = 0;
  for (double l : r->c_lengths) {
    lo = std::min(lo, l);
    hi = std::max(hi, l);
  }
  EXPECT_GT(hi, 1.15 * lo) << "the field should move";
  EXPECT_NE(r->c_lengths, graded->c_lengths);
  SwingWrapperEncodeStats stats;
  const std::vector<uint8_t> file = encode_or_die(*r, {}, &stats);
  EXPECT_EQ(stats.sizing_bytes, 0u);
  expect_round_trip(*r);
  expect_streams_byte_by_byte(file);
}

// Matched angles: each C vertex's angle takes one bit more or fewer where its L_g is far from L,
// on both sides alike, with each of the three signals.
TEST(SwingWrapperAdaptive, MatchedAngleStepRoundTripsBitForBit) {
  for (SizingSignal signal :
       {SizingSignal::kDerived, SizingSignal::kCodes, SizingSignal::kDerivedSteps}) {
    // A range of 3: L_g reaches past 2^(1/4) L either way.
    Result<RetileResult> fixed = retile_ellipsoid(signal, false, 3);
    Result<RetileResult> r = retile_ellipsoid(signal, true, 3);
    ASSERT_TRUE(fixed.is_ok()) << fixed.status().message();
    ASSERT_TRUE(r.is_ok()) << r.status().message();
    ASSERT_TRUE(r->sizing.matched_angles());
    size_t finer = 0, coarser = 0;
    for (double l : r->c_lengths) {
      const int k = RetileOptions{}.angle_bits;  // retile_ellipsoid() keeps the default
      const int bits = matched_angle_bits(l, r->edge_length, k);
      finer += bits > k ? 1 : 0;
      coarser += bits < k ? 1 : 0;
    }
    EXPECT_GT(finer + coarser, 10u) << "some gates should change their bits";
    EXPECT_NE(r->mesh.positions, fixed->mesh.positions);
    expect_round_trip(*r);
    expect_streams_byte_by_byte(encode_or_die(*r));
  }
}

// At the same triangle count the signalled field places them better (L2 x triangles, which
// corrects the small difference in count linearly), summed over three sizes: one retiling's
// error moves by a few per cent with the details of its growth.
TEST(SwingWrapperAdaptive, SignalledCodesLowerTheErrorAtEqualCount) {
  SWW_REQUIRE_MODEL(path, "spot.obj");
  Result<IndexedMesh> mesh = load_mesh(path.string(), {}, nullptr);
  ASSERT_TRUE(mesh.is_ok()) << mesh.status().message();
  double error_times_count[2] = {0, 0};
  for (double triangles : {1200.0, 1500.0, 3000.0}) {
    for (int codes = 0; codes < 2; ++codes) {
      RetileOptions options;
      options.edge_length = edge_length_for_triangles(*mesh, triangles);
      if (codes == 1) {
        options.adapt.strength = 1;
        options.adapt.signal = SizingSignal::kCodes;
      }
      Result<RetileResult> r = retile(*mesh, options);
      ASSERT_TRUE(r.is_ok()) << r.status().message();
      const IndexedMesh out = without_holes(*r);
      Result<SurfaceDistance> d = measure_surface_distance(*mesh, out);
      ASSERT_TRUE(d.is_ok());
      error_times_count[codes] += d->symmetric.rms * static_cast<double>(out.num_triangles());
    }
  }
  EXPECT_LT(error_times_count[1], 0.92 * error_times_count[0]);
  RecordProperty("codes_over_uniform", std::to_string(error_times_count[1] / error_times_count[0]));
}

TEST(SwingWrapperAdaptive, HeaderRejectsBadParameters) {
  const IndexedMesh mesh = test::sphere(3);
  Result<RetileResult> r = retile(mesh, adaptive_options(mesh, 300));
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  const std::vector<uint8_t> file = encode_or_die(*r);
  ASSERT_TRUE(decode_swg(file).is_ok());
  // Payload bytes 2..6: strength, range, reference, grading, rule.
  const std::vector<std::pair<size_t, uint8_t>> edits = {
      {2, 0}, {2, 101}, {3, 5}, {3, 200}, {4, 0}, {5, 0}, {5, 100}, {6, 3}, {6, 0xf0}, {6, 0x80}};
  for (const auto& [at, value] : edits) {
    Result<IndexedMesh> decoded = decode_swg(rewrap(file, at, value));
    ASSERT_FALSE(decoded.is_ok()) << "byte " << at << " = " << int{value};
    EXPECT_EQ(decoded.status().code(), StatusCode::kCorruptData) << decoded.status().message();
  }
  EXPECT_EQ(decode_swg(rewrap(file, 3, 5)).status().message(),
            "swingwrapper: header: sizing range must be in 11..80, got 5");
  // The retired combined field (rule signal 2) is refused by name, with or without matched
  // angles.
  for (uint8_t rule : {0x20, 0x60}) {
    Result<IndexedMesh> decoded = decode_swg(rewrap(file, 6, rule));
    ASSERT_FALSE(decoded.is_ok()) << int{rule};
    EXPECT_EQ(decoded.status().code(), StatusCode::kUnsupported);
    EXPECT_EQ(decoded.status().message(),
              "swingwrapper: header: sizing signal 'combined' (2) is no longer supported");
  }
  // A retiling whose parameters are out of range is refused by the encoder.
  RetileResult bad = *r;
  bad.sizing.range = 200;
  EXPECT_EQ(encode_swingwrapper(bad, {}).status().code(), StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace sww
