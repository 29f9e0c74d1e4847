// encode_simplified_to_size: the file fits the budget, has the compact grid (16 bytes below the
// double grid's file of the same mesh), decodes (decode_swg) to exactly the mesh that was
// measured, its error is what the search reports, the work stays within the bound the header
// states, and budgets or options that cannot work are refused.
#include "simplify/encode_simplified.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "bitstream/container.h"
#include "codec/lossless_codec.h"
#include "codec/stream_decoder.h"
#include "mesh/mesh_io.h"
#include "metrics/surface_distance.h"
#include "support/synthetic_meshes.h"
#include "support/test_support.h"

namespace sww {
namespace {

bool same_bits(const IndexedMesh& a, const IndexedMesh& b) {
  return a.triangles == b.triangles && a.positions.size() == b.positions.size() &&
         std::memcmp(a.positions.data(), b.positions.data(),
                     a.positions.size() * sizeof(glm::dvec3)) == 0;
}

size_t encode_bound(const SimplificationSequence& seq, const SimplifiedSizeOptions& o) {
  const auto qs = static_cast<size_t>(o.max_quantization_bits - o.min_quantization_bits + 1);
  const auto steps =
      static_cast<size_t>(std::ceil(std::log2(static_cast<double>(seq.num_collapses()) + 1)));
  return qs * (2 + 2 * steps);
}

void expect_encoding_holds(const SimplificationSequence& seq, size_t budget,
                           const SimplifiedSizeOptions& options) {
  SCOPED_TRACE(budget);
  Result<SimplifiedEncoding> e = encode_sequence_to_size(seq, budget, options);
  ASSERT_TRUE(e) << e.status().message();
  EXPECT_LE(e->file.size(), budget);
  // The file decodes to the mesh that was measured, bit for bit.
  Result<IndexedMesh> decoded = decode_swg(e->file);
  ASSERT_TRUE(decoded) << decoded.status().message();
  EXPECT_TRUE(same_bits(*decoded, e->decoded));
  EXPECT_EQ(e->triangles, decoded->num_triangles());
  // It is a lossless file at the chosen quantization.
  Result<LosslessHeader> header = read_lossless_header(e->file.data() + kContainerHeaderSize,
                                                       e->file.size() - kContainerHeaderSize);
  ASSERT_TRUE(header) << header.status().message();
  EXPECT_EQ(header->quantization_bits, e->quantization_bits);
  // With the compact grid, in a version 4 file.
  EXPECT_TRUE(header->compact_grid);
  EXPECT_EQ(e->file[4], kFirstCompactGridVersion);
  // The error reported is the error of that mesh.
  Result<SurfaceDistance> d = measure_surface_distance(seq.input(), *decoded, options.measure);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->symmetric.rms_pct, e->l2_pct);
  // The best candidate was taken; every candidate fits; the work stays within its bound.
  ASSERT_FALSE(e->candidates.empty());
  size_t finalists = 0;
  for (const SimplifiedCandidate& c : e->candidates) {
    EXPECT_LE(c.bytes, budget);
    EXPECT_GE(c.screening_l2_pct, 0);
    if (c.l2_pct >= 0) {
      ++finalists;
      EXPECT_GE(c.l2_pct, e->l2_pct);
    }
    EXPECT_GE(c.quantization_bits, options.min_quantization_bits);
    EXPECT_LE(c.quantization_bits, options.max_quantization_bits);
  }
  EXPECT_EQ(finalists, std::min(options.finalists, e->candidates.size()));
  EXPECT_LE(e->encodes, encode_bound(seq, options));
  std::printf("budget %zu: %zu bytes, %zu triangles, q %d, L2 %.4f %%, %zu encodes\n", budget,
              e->file.size(), e->triangles, e->quantization_bits, e->l2_pct, e->encodes);
}

TEST(EncodeSimplified, FitsAndDecodesToWhatWasMeasured) {
  const IndexedMesh torus = test::torus(64, 32);  // 4096 triangles
  Result<SimplificationSequence> seq = SimplificationSequence::build(torus, {});
  ASSERT_TRUE(seq) << seq.status().message();
  SimplifiedSizeOptions options;
  options.measure.samples_per_direction = 50'000;
  for (size_t budget : {200, 600, 1500, 4000, 20000}) expect_encoding_holds(*seq, budget, options);
}

TEST(EncodeSimplified, OpenMeshWithSeveralComponents) {
  IndexedMesh mesh = test::merged(test::sphere(4), test::make_square(0, 0, 1, 1, 0, 24), {3, 0, 0});
  Result<SimplificationSequence> seq = SimplificationSequence::build(mesh, {});
  ASSERT_TRUE(seq) << seq.status().message();
  SimplifiedSizeOptions options;
  options.measure.samples_per_direction = 50'000;
  for (size_t budget : {300, 2500}) expect_encoding_holds(*seq, budget, options);
}

TEST(EncodeSimplified, WithoutScreeningOrGridPlacement) {
  const IndexedMesh torus = test::torus(48, 24);
  Result<SimplificationSequence> seq = SimplificationSequence::build(torus, {});
  ASSERT_TRUE(seq) << seq.status().message();
  SimplifiedSizeOptions options;
  options.measure.samples_per_direction = 50'000;
  options.screening_samples = 0;
  options.place_on_grid = false;
  Result<SimplifiedEncoding> e = encode_sequence_to_size(*seq, 900, options);
  ASSERT_TRUE(e) << e.status().message();
  EXPECT_LE(e->file.size(), 900u);
  for (const SimplifiedCandidate& c : e->candidates) {
    EXPECT_EQ(c.screening_l2_pct, -1);
    EXPECT_GE(c.l2_pct, e->l2_pct);  // every fit measured in full
  }
  Result<IndexedMesh> decoded = decode_swg(e->file);
  ASSERT_TRUE(decoded);
  EXPECT_TRUE(same_bits(*decoded, e->decoded));
}

// The file is the compact grid's encoding of the placed mesh, 16 bytes below the double grid's
// of the same mesh, which decodes to the same positions.
TEST(EncodeSimplified, CompactGridSavesSixteenBytesAtTheSameMesh) {
  const IndexedMesh torus = test::torus(64, 32);
  Result<SimplificationSequence> seq = SimplificationSequence::build(torus, {});
  ASSERT_TRUE(seq) << seq.status().message();
  SimplifiedSizeOptions options;
  options.measure.samples_per_direction = 50'000;
  for (size_t budget : {150, 300, 700}) {
    SCOPED_TRACE(budget);
    Result<SimplifiedEncoding> e = encode_sequence_to_size(*seq, budget, options);
    ASSERT_TRUE(e) << e.status().message();
    const IndexedMesh placed =
        seq->mesh_on_grid(seq->collapses_for(e->triangles), e->quantization_bits, true);
    LosslessEncodeOptions lossless;
    lossless.quantization_bits = e->quantization_bits;
    lossless.compact_grid = true;
    Result<std::vector<uint8_t>> compact = encode_lossless(placed, lossless);
    lossless.compact_grid = false;
    LosslessEncodeStats stats;
    Result<std::vector<uint8_t>> wide = encode_lossless(placed, lossless, &stats);
    ASSERT_TRUE(compact && wide);
    EXPECT_EQ(*compact, e->file);
    EXPECT_EQ(compact->size() + 16, wide->size());
    EXPECT_EQ((*wide)[4], 3);
    Result<IndexedMesh> a = decode_swg(*compact);
    Result<IndexedMesh> b = decode_swg(*wide);
    ASSERT_TRUE(a && b);
    ASSERT_EQ(a->triangles, b->triangles);
    for (size_t v = 0; v < a->num_vertices(); ++v) {
      const glm::dvec3 d = a->positions[v] - b->positions[v];
      ASSERT_LE(std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)}),
                1e-9 * stats.quantization_step)
          << v;
    }
    std::printf("budget %zu: %zu bytes with the compact grid, %zu with doubles\n", budget,
                compact->size(), wide->size());
  }
}

TEST(EncodeSimplified, TakesTheInputWholeWhenItFits) {
  const IndexedMesh sphere = test::sphere(2);  // 128 triangles
  SimplifiedSizeOptions options;
  options.min_quantization_bits = options.max_quantization_bits = 12;
  Result<SimplifiedEncoding> e = encode_simplified_to_size(sphere, 100000, options);
  ASSERT_TRUE(e) << e.status().message();
  EXPECT_EQ(e->triangles, sphere.num_triangles());
  EXPECT_EQ(e->candidates.size(), 1u);
  EXPECT_EQ(e->encodes, 2u);  // the smallest mesh, then the input
}

TEST(EncodeSimplified, CadPartAtSeveralBudgets) {
  Result<IndexedMesh> mesh =
      load_mesh((test::assets_dir() / "cad" / "plate_g22.obj").string(), {}, nullptr);
  ASSERT_TRUE(mesh) << mesh.status().message();
  Result<SimplificationSequence> seq = SimplificationSequence::build(*mesh, {});
  ASSERT_TRUE(seq) << seq.status().message();
  SimplifiedSizeOptions options;
  options.measure.samples_per_direction = 50'000;
  for (size_t budget : {1000, 3000, 8000}) expect_encoding_holds(*seq, budget, options);
}

// The search stops two quantizations past the best screened one: the same file as the search of
// every q, from fewer encodes where the error rises past its best q (where it keeps falling, as
// when the whole input fits, every q is tried).
TEST(EncodeSimplified, StopsPastTheBestQuantization) {
  Result<IndexedMesh> plate =
      load_mesh((test::assets_dir() / "cad" / "plate_g22.obj").string(), {}, nullptr);
  ASSERT_TRUE(plate) << plate.status().message();
  size_t stopped = 0;
  for (const IndexedMesh& mesh : {*plate, test::torus(48, 24)}) {
    Result<SimplificationSequence> seq = SimplificationSequence::build(mesh, {});
    ASSERT_TRUE(seq) << seq.status().message();
    for (size_t budget : {600, 2000}) {
      SCOPED_TRACE(budget);
      SimplifiedSizeOptions every;
      every.stop_after_worse = 0;
      Result<SimplifiedEncoding> a = encode_sequence_to_size(*seq, budget);
      Result<SimplifiedEncoding> b = encode_sequence_to_size(*seq, budget, every);
      ASSERT_TRUE(a && b);
      EXPECT_EQ(a->file, b->file);
      EXPECT_LE(a->encodes, b->encodes);
      if (a->candidates.size() < b->candidates.size()) ++stopped;
    }
  }
  EXPECT_GE(stopped, 2u);
}

TEST(EncodeSimplified, RefusesWhatCannotFit) {
  const IndexedMesh torus = test::torus(24, 12);
  Result<SimplifiedEncoding> e = encode_simplified_to_size(torus, 20);
  ASSERT_FALSE(e);
  EXPECT_EQ(e.status().code(), StatusCode::kInvalidArgument);
  SimplifiedSizeOptions bad;
  bad.min_quantization_bits = 0;
  EXPECT_EQ(encode_simplified_to_size(torus, 5000, bad).status().code(),
            StatusCode::kInvalidArgument);
  bad = {};
  bad.max_quantization_bits = 5;  // below the minimum, 6
  EXPECT_EQ(encode_simplified_to_size(torus, 5000, bad).status().code(),
            StatusCode::kInvalidArgument);
  bad = {};
  bad.finalists = 0;
  EXPECT_EQ(encode_simplified_to_size(torus, 5000, bad).status().code(),
            StatusCode::kInvalidArgument);
  bad = {};
  bad.size_tolerance = 1.5;
  EXPECT_EQ(encode_simplified_to_size(torus, 5000, bad).status().code(),
            StatusCode::kInvalidArgument);
  IndexedMesh empty;
  EXPECT_EQ(encode_simplified_to_size(empty, 5000).status().code(), StatusCode::kInvalidMesh);
}

}  // namespace
}  // namespace sww
