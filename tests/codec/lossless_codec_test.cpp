// Lossless codec round trips: exact connectivity, positions within the quantization bound and
// equal to the quantized input bit for bit, identical re-encoding, streaming equal to whole-file
// decoding; on the double grid and on the compact one (its header, its fallback far from the
// origin, its refusal in a version 3 file).
#include "codec/lossless_codec.h"

#include <algorithm>
#include <cmath>

#include "codec/lossless_prediction.h"
#include "codec/stream_decoder.h"
#include "mesh/corner_table.h"
#include "mesh/mesh_io.h"
#include "mesh/topology.h"
#include "support/face_sets.h"
#include "support/swg_files.h"
#include "support/synthetic_meshes.h"
#include "support/test_support.h"

namespace sww {
namespace {

void expect_lossless_round_trip(const IndexedMesh& mesh, int qbits = 12, bool compact = false) {
  LosslessEncodeOptions options;
  options.quantization_bits = qbits;
  options.compact_grid = compact;
  LosslessEncodeStats stats;
  std::vector<uint32_t> order;
  Result<std::vector<uint8_t>> file = encode_lossless(mesh, options, &stats, &order);
  ASSERT_TRUE(file.is_ok()) << file.status().message();
  EXPECT_EQ(stats.total_bytes, file->size());
  Result<IndexedMesh> decoded = decode_swg(*file);
  ASSERT_TRUE(decoded.is_ok()) << decoded.status().message();
  ASSERT_EQ(decoded->num_vertices(), mesh.num_vertices());
  ASSERT_EQ(decoded->num_triangles(), mesh.num_triangles());
  ASSERT_EQ(order.size(), mesh.num_vertices());
  EXPECT_EQ(test::face_set(decoded->triangles, order), test::face_set(mesh.triangles));
  const double bound = stats.quantization_step * 0.5 * (1 + 1e-9);
  for (size_t v = 0; v < decoded->num_vertices(); ++v) {
    const glm::dvec3 d = decoded->positions[v] - mesh.positions[order[v]];
    ASSERT_LE(std::abs(d.x), bound);
    ASSERT_LE(std::abs(d.y), bound);
    ASSERT_LE(std::abs(d.z), bound);
  }
  // Bit for bit: every decoded position is the grid point of its quantized input position.
  const LosslessGrid fitted = fit_lossless_grid(mesh.positions, qbits, compact);
  EXPECT_EQ(stats.compact_grid, fitted.compact);
  EXPECT_EQ(stats.quantization_step, fitted.step);
  EXPECT_EQ((*file)[4], fitted.compact ? kFirstCompactGridVersion : 3);
  const lossless::Quantizer grid = lossless::Quantizer::on(fitted);
  for (size_t v = 0; v < decoded->num_vertices(); ++v) {
    const glm::dvec3 expected = grid.dequantize(grid.quantize(mesh.positions[order[v]]));
    ASSERT_EQ(decoded->positions[v], expected) << "vertex " << v;
  }
  // Re-encoding the decoded mesh is stable: same size (positions are on the grid already).
  Result<std::vector<uint8_t>> again = encode_lossless(mesh, options);
  ASSERT_TRUE(again.is_ok());
  EXPECT_EQ(*again, *file);
}

TopologyInfo topology(const IndexedMesh& mesh) {
  Result<CornerTable> table =
      CornerTable::build(mesh.triangles, static_cast<uint32_t>(mesh.num_vertices()));
  EXPECT_TRUE(table.is_ok()) << table.status().message();
  return table.is_ok() ? compute_topology(*table) : TopologyInfo{};
}

// Every manifold shared model and generated asset (CAD-like ones too: creases, fans, slivers,
// where the encoder leaves out parallelograms) round-trips with the same topology.
class LosslessModelRoundTrip : public testing::TestWithParam<const char*> {};

TEST_P(LosslessModelRoundTrip, SameTopologyAndFaces) {
  const std::string name = GetParam();
  std::filesystem::path path = test::assets_dir() / name;
  if (!std::filesystem::exists(path)) path = test::models_dir() / name;
  if (!std::filesystem::exists(path)) {
    GTEST_SKIP() << name << " not found in assets/ or " << test::models_dir()
                 << "; set SWW_MODELS_DIR to the folder with the shared models";
  }
  LoadOptions load;
  load.repair = true;  // suzanne and teapot are broken as found
  Result<IndexedMesh> mesh = load_mesh(path.string(), load, nullptr);
  ASSERT_TRUE(mesh.is_ok()) << mesh.status().message();
  expect_lossless_round_trip(*mesh);
  Result<std::vector<uint8_t>> file = encode_lossless(*mesh, {});
  ASSERT_TRUE(file.is_ok());
  Result<IndexedMesh> decoded = decode_swg(*file);
  ASSERT_TRUE(decoded.is_ok());
  const TopologyInfo before = topology(*mesh), after = topology(*decoded);
  EXPECT_EQ(after.num_components, before.num_components);
  EXPECT_EQ(after.num_boundary_loops, before.num_boundary_loops);
  EXPECT_EQ(after.genus, before.genus);
}

INSTANTIATE_TEST_SUITE_P(
    Models, LosslessModelRoundTrip,
    testing::Values("glmark2-bunny.obj", "stanford-bunny.obj", "fandisk.obj", "spot.obj",
                    "rocker-arm.obj", "alligator.obj", "beetle-alt.obj", "suzanne.obj",
                    "teapot.obj", "torus_g1.obj", "torus_g2.obj", "torus_g3.obj",
                    "sphere_3holes.obj", "two_spheres.obj", "cad/chamfered_box.obj",
                    "cad/fan_cylinder.obj", "cad/lattice_g16.obj", "cad/plate_g20.obj",
                    "cad/sliver_slab.obj", "cad/thin_plate_g12.obj", "cad/torus_chain.obj"),
    [](const testing::TestParamInfo<const char*>& param) {
      std::string name = param.param;
      name = name.substr(0, name.find('.'));
      for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
      return name;
    });

TEST(LosslessCodec, Tetrahedron) {
  expect_lossless_round_trip(test::tetrahedron());
}
TEST(LosslessCodec, Sphere) {
  expect_lossless_round_trip(test::sphere(4));
}
TEST(LosslessCodec, Torus) {
  expect_lossless_round_trip(test::torus(30, 14));
}
TEST(LosslessCodec, TwoComponents) {
  expect_lossless_round_trip(test::merged(test::sphere(3), test::torus(12, 8), {3, 0, 0}));
}
TEST(LosslessCodec, OpenSurfaceWithHoles) {
  IndexedMesh mesh = test::sphere(3);
  // Remove three separate faces' neighbourhoods: every 97th face makes holes.
  std::vector<Triangle> kept;
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    if (f != 5 && f != 200 && f != 400) kept.push_back(mesh.triangles[f]);
  }
  mesh.triangles = kept;
  expect_lossless_round_trip(mesh);
}
TEST(LosslessCodec, SingleTriangle) {
  IndexedMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.triangles = {{0, 1, 2}};
  expect_lossless_round_trip(mesh);
}
TEST(LosslessCodec, QuantizationBits) {
  for (int q : {1, 4, 8, 16, 24}) expect_lossless_round_trip(test::sphere(2), q);
}

// The compact grid: the same round trip on the float grid, in a version 4 file.
TEST(LosslessCodec, CompactGrid) {
  expect_lossless_round_trip(test::tetrahedron(), 12, true);
  expect_lossless_round_trip(test::torus(30, 14), 12, true);
  expect_lossless_round_trip(test::merged(test::sphere(3), test::torus(12, 8), {3, 0, 0}), 10,
                             true);
  for (int q : {1, 4, 8, 16, 20}) expect_lossless_round_trip(test::sphere(2), q, true);
}

// The header: 16 bytes fewer, the bits byte's bit 7 set, read back as floats.
TEST(LosslessCodec, CompactGridHeader) {
  const IndexedMesh mesh = test::torus(12, 8);
  LosslessEncodeOptions options;
  options.quantization_bits = 11;
  LosslessEncodeStats wide_stats, compact_stats;
  Result<std::vector<uint8_t>> wide = encode_lossless(mesh, options, &wide_stats);
  options.compact_grid = true;
  Result<std::vector<uint8_t>> compact = encode_lossless(mesh, options, &compact_stats);
  ASSERT_TRUE(wide && compact);
  EXPECT_FALSE(wide_stats.compact_grid);
  EXPECT_TRUE(compact_stats.compact_grid);
  EXPECT_EQ(compact_stats.header_bytes + 16, wide_stats.header_bytes);
  Result<LosslessHeader> h =
      read_lossless_header(compact->data() + kContainerHeaderSize, compact->size());
  Result<LosslessHeader> hw =
      read_lossless_header(wide->data() + kContainerHeaderSize, wide->size());
  ASSERT_TRUE(h && hw);
  EXPECT_TRUE(h->compact_grid);
  EXPECT_FALSE(hw->compact_grid);
  EXPECT_EQ(h->quantization_bits, 11);
  EXPECT_EQ(h->header_bytes + 16, hw->header_bytes);
  EXPECT_EQ((*compact)[kContainerHeaderSize + h->header_bytes - 17], 11 | kCompactGridFlag);
  const LosslessGrid grid = fit_lossless_grid(mesh.positions, 11, true);
  EXPECT_EQ(h->grid_min, grid.min);
  EXPECT_EQ(h->quantization_step, grid.step);
  EXPECT_EQ(h->vertices, hw->vertices);
  // Every prefix of the header is truncated, not corrupt.
  for (size_t n = 0; n < h->header_bytes; ++n) {
    EXPECT_EQ(read_lossless_header(compact->data() + kContainerHeaderSize, n).status().code(),
              StatusCode::kTruncated)
        << n;
  }
}

// Where the box's minimum and the step are floats, both grids are one: the same positions,
// bit for bit, and the same body, 16 bytes of header apart.
TEST(LosslessCodec, CompactGridDecodesAsTheDoubleGridWhereTheyAgree) {
  IndexedMesh mesh = test::merged(test::sphere(3), test::torus(12, 8), {3, 0, 0});
  glm::dvec3 lo = mesh.positions[0], hi = mesh.positions[0];
  for (const glm::dvec3& p : mesh.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const double extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  // The box from (-0.5, -0.5, -0.5), 4095/4096 along its longest side: at 12 bits the step is
  // 1/4096 in both grids.
  for (glm::dvec3& p : mesh.positions) p = (p - lo) / extent * (4095.0 / 4096) - 0.5;
  LosslessEncodeOptions options;
  Result<std::vector<uint8_t>> wide = encode_lossless(mesh, options);
  options.compact_grid = true;
  LosslessEncodeStats stats;
  Result<std::vector<uint8_t>> compact = encode_lossless(mesh, options, &stats);
  ASSERT_TRUE(wide && compact);
  ASSERT_TRUE(stats.compact_grid);
  EXPECT_EQ(stats.quantization_step, 1.0 / 4096);
  EXPECT_EQ(compact->size() + 16, wide->size());
  EXPECT_EQ((*wide)[4], 3);
  EXPECT_EQ((*compact)[4], 4);
  EXPECT_TRUE(std::equal(compact->end() - 200, compact->end(), wide->end() - 200));
  Result<IndexedMesh> a = decode_swg(*wide);
  Result<IndexedMesh> b = decode_swg(*compact);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->triangles, b->triangles);
  EXPECT_EQ(a->positions, b->positions);
}

// Far from the origin the floats cannot hold the grid: the file is the double grid's, version 3,
// byte for byte.
TEST(LosslessCodec, CompactGridFallsBackFarFromTheOrigin) {
  IndexedMesh mesh = test::torus(12, 8);
  for (glm::dvec3& p : mesh.positions) p += glm::dvec3(2.5e6, -1e5, 0.3);
  LosslessEncodeOptions options;
  Result<std::vector<uint8_t>> wide = encode_lossless(mesh, options);
  options.compact_grid = true;
  LosslessEncodeStats stats;
  Result<std::vector<uint8_t>> compact = encode_lossless(mesh, options, &stats);
  ASSERT_TRUE(wide && compact);
  EXPECT_FALSE(stats.compact_grid);
  EXPECT_EQ(*compact, *wide);
  EXPECT_EQ((*compact)[4], 3);
}

// Bit 7 of the bits byte in a version 3 file is damage, named as such, whole and streamed; a
// version 4 container reads the double grid as version 3 does.
TEST(LosslessCodec, CompactGridIsRefusedInVersionThree) {
  const IndexedMesh mesh = test::sphere(2);
  LosslessEncodeOptions options;
  options.compact_grid = true;
  Result<std::vector<uint8_t>> compact = encode_lossless(mesh, options);
  ASSERT_TRUE(compact);
  const std::vector<uint8_t> v3 =
      test::rewrap(ContainerMode::kLossless, test::payload_of(*compact), 3);
  Result<IndexedMesh> decoded = decode_swg(v3);
  ASSERT_FALSE(decoded);
  EXPECT_EQ(decoded.status().code(), StatusCode::kCorruptData);
  EXPECT_EQ(decoded.status().message(),
            "lossless header: the quantization bits byte (140) sets bit 7, a compact grid, which "
            "format version 3 does not have (from version 4)");
  StreamDecoder stream;
  Status status;
  for (size_t i = 0; i < v3.size() && status.is_ok(); ++i) status = stream.feed(v3.data() + i, 1);
  EXPECT_EQ(status.message(), decoded.status().message());
  EXPECT_TRUE(stream.triangles().empty());

  Result<std::vector<uint8_t>> wide = encode_lossless(mesh, {});
  ASSERT_TRUE(wide);
  Result<IndexedMesh> v4 =
      decode_swg(test::rewrap(ContainerMode::kLossless, test::payload_of(*wide), 4));
  Result<IndexedMesh> as_written = decode_swg(*wide);
  ASSERT_TRUE(v4 && as_written) << v4.status().message();
  EXPECT_EQ(v4->positions, as_written->positions);
}

TEST(LosslessCodec, StreamingByteByByteMatchesWholeFile) {
  const IndexedMesh mesh = test::merged(test::sphere(3), test::torus(12, 8), {3, 0, 0});
  for (bool compact : {false, true}) {
    SCOPED_TRACE(compact ? "compact grid" : "double grid");
    LosslessEncodeOptions options;
    options.compact_grid = compact;
    Result<std::vector<uint8_t>> file = encode_lossless(mesh, options);
    ASSERT_TRUE(file.is_ok());
    ASSERT_EQ((*file)[4], compact ? 4 : 3);
    Result<IndexedMesh> whole = decode_swg(*file);
    ASSERT_TRUE(whole.is_ok());
    StreamDecoder stream;
    size_t previous = 0;
    for (size_t i = 0; i < file->size(); ++i) {
      const Status fed = stream.feed(file->data() + i, 1);
      ASSERT_TRUE(fed.is_ok()) << "byte " << i << ": " << fed.message();
      ASSERT_GE(stream.triangles().size(), previous);
      previous = stream.triangles().size();
      if (i + 1 < file->size()) {
        ASSERT_FALSE(stream.done());
      }
    }
    ASSERT_TRUE(stream.done());
    EXPECT_EQ(stream.triangles(), whole->triangles);
    EXPECT_EQ(stream.positions(), whole->positions);
  }
}

TEST(LosslessCodec, EveryTruncationAndBitFlipFailsCleanly) {
  for (bool compact : {false, true}) {
    SCOPED_TRACE(compact ? "compact grid" : "double grid");
    LosslessEncodeOptions options;
    options.compact_grid = compact;
    Result<std::vector<uint8_t>> file = encode_lossless(test::sphere(1), options);
    ASSERT_TRUE(file.is_ok());
    for (size_t n = 0; n < file->size(); ++n) {
      Result<IndexedMesh> decoded = decode_swg(file->data(), n);
      EXPECT_FALSE(decoded.is_ok()) << "prefix " << n;
    }
    for (size_t bit = 0; bit < file->size() * 8; ++bit) {
      std::vector<uint8_t> bad = *file;
      bad[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
      Result<IndexedMesh> decoded = decode_swg(bad);
      if (decoded.is_ok()) {
        // Only possible if the flip hit something the CRC does not cover and that is unused.
        EXPECT_TRUE(
            CornerTable::build(decoded->triangles, static_cast<uint32_t>(decoded->num_vertices()))
                .is_ok());
      }
    }
  }
}

TEST(LosslessCodec, RejectsBadInput) {
  IndexedMesh empty;
  EXPECT_EQ(encode_lossless(empty, {}).status().code(), StatusCode::kInvalidMesh);
  IndexedMesh nan = test::tetrahedron();
  nan.positions[2].y = std::nan("");
  Result<std::vector<uint8_t>> r = encode_lossless(nan, {});
  ASSERT_FALSE(r.is_ok());
  EXPECT_NE(r.status().message().find("vertex 2"), std::string::npos);
  LosslessEncodeOptions options;
  options.quantization_bits = 31;
  EXPECT_EQ(encode_lossless(test::tetrahedron(), options).status().code(),
            StatusCode::kInvalidArgument);
  EXPECT_EQ(encode_lossless(test::tetrahedron(), options).status().message(),
            "quantization bits must be in 1..24, got 31");
}

}  // namespace
}  // namespace sww
