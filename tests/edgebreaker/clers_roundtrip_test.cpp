// Edgebreaker connectivity round trips on closed meshes of several topologies.
#include <algorithm>

#include "edgebreaker/clers_decoder.h"
#include "edgebreaker/clers_lengths.h"
#include "edgebreaker/clers_traversal.h"
#include "support/face_sets.h"
#include "support/synthetic_meshes.h"
#include "support/test_support.h"

namespace sww {
namespace {

void expect_round_trip(const IndexedMesh& mesh, size_t expected_merges) {
  Result<CornerTable> table =
      CornerTable::build(mesh.triangles, static_cast<uint32_t>(mesh.num_vertices()));
  ASSERT_TRUE(table.is_ok()) << table.status().message();
  Result<ClersTraversal> traversal = traverse_clers(*table);
  ASSERT_TRUE(traversal.is_ok()) << traversal.status().message();
  const ClersTraversal& t = *traversal;
  EXPECT_EQ(t.triangles.size(), mesh.num_triangles());
  EXPECT_EQ(t.vertex_order.size(), mesh.num_vertices());
  EXPECT_EQ(t.clers.merges.size(), expected_merges);

  // The traversal's own faces, mapped back, are the input faces.
  EXPECT_EQ(test::face_set(t.triangles, t.vertex_order), test::face_set(mesh.triangles));

  // The string alone gives back the S offsets, components and the same faces.
  Result<std::vector<uint32_t>> offsets = compute_s_offsets(t.clers);
  ASSERT_TRUE(offsets.is_ok()) << offsets.status().message();
  EXPECT_EQ(*offsets, t.clers.s_offsets);
  Result<std::vector<uint32_t>> starts = find_component_starts(t.clers.symbols, t.clers.merges);
  ASSERT_TRUE(starts.is_ok());
  EXPECT_EQ(*starts, t.clers.component_starts);
  Result<DecodedConnectivity> decoded = decode_clers(t.clers);
  ASSERT_TRUE(decoded.is_ok()) << decoded.status().message();
  EXPECT_EQ(decoded->triangles, t.triangles);
  EXPECT_EQ(decoded->opposites, t.opposites);
  for (size_t c = 0; c < decoded->opposites.size(); ++c) {
    ASSERT_NE(decoded->opposites[c], kInvalidIndex) << "corner " << c << " is not glued";
    EXPECT_EQ(decoded->opposites[decoded->opposites[c]], c);
  }
}

TEST(ClersRoundTrip, Tetrahedron) {
  expect_round_trip(test::tetrahedron(), 0);
}

TEST(ClersRoundTrip, Sphere) {
  expect_round_trip(test::sphere(4), 0);
}

TEST(ClersRoundTrip, TorusHasOneMerge) {
  expect_round_trip(test::torus(24, 12), 1);
}

TEST(ClersRoundTrip, ThinTorus) {
  expect_round_trip(test::torus(3, 3), 1);
}

TEST(ClersRoundTrip, TwoComponents) {
  expect_round_trip(test::merged(test::sphere(2), test::torus(10, 7), {3, 0, 0}), 1);
}

TEST(ClersRoundTrip, CorruptStringsFailCleanly) {
  Result<CornerTable> table = CornerTable::build(test::sphere(2).triangles, 66);
  ASSERT_TRUE(table.is_ok());
  Result<ClersTraversal> traversal = traverse_clers(*table);
  ASSERT_TRUE(traversal.is_ok());
  // Every single-symbol substitution either decodes or fails with a Status.
  const ClersString original = traversal->clers;
  for (size_t k = 0; k < original.symbols.size(); ++k) {
    for (Clers s : {Clers::kC, Clers::kL, Clers::kE, Clers::kR, Clers::kS}) {
      ClersString bad = original;
      bad.symbols[k] = s;
      Result<DecodedConnectivity> decoded = decode_clers(bad);
      if (!decoded.is_ok()) {
        EXPECT_EQ(decoded.status().code(), StatusCode::kCorruptData);
      }
    }
  }
}

}  // namespace
}  // namespace sww
