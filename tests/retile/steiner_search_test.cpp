// The fallback path search on its own: it goes around what is marked, looks no farther than
// the ellipse of paths within its limit, and stops at its budget of moves.
#include "retile/steiner_search.h"

#include "retile/retile_test_meshes.h"
#include "support/test_support.h"

namespace sww::retiling {
namespace {

constexpr uint32_t kN = 8;

VH at(uint32_t i, uint32_t j) {
  return VH(static_cast<int>(test::grid_vertex(kN, i, j)));
}

struct Fixture {
  Fixture() : surface(test::flat_grid(kN)), tracer(surface, scratch, scale, 10, false) {
    scale.edge_length = 2.0;
    // A wall of marked squares across the straight line at x = 4, open above y = 6.
    for (uint32_t j = 0; j < 6; ++j) {
      for (int k = 0; k < 2; ++k)
        surface.set_triangloid(FH(static_cast<int>(2 * (4 + j * kN) + k)), 0);
    }
  }
  SteinerQuery query(double limit, size_t max_moves) const {
    SteinerQuery q;
    q.from = at(2, 2);
    q.to = at(6, 2);
    q.spacing = 0.5;
    q.limit = limit;
    q.max_moves = max_moves;
    return q;
  }
  Surface surface;
  SearchScratch scratch;
  Scale scale;
  PathTracer tracer;
};

TEST(SteinerSearch, GoesAroundTheWallWithinItsBudget) {
  Fixture fx;
  SteinerQuery q = fx.query(20, 1000000);
  std::vector<PathNode> nodes;
  ASSERT_EQ(steiner_path(fx.surface, fx.scratch, fx.tracer, &q, &nodes), SteinerOutcome::kFound);
  EXPECT_FALSE(nodes.empty());
  EXPECT_GT(q.moves_used, 0u);
  EXPECT_LE(q.moves_used, q.max_moves);
}

TEST(SteinerSearch, ALimitShorterThanTheWayAroundFindsNoPath) {
  Fixture fx;
  // The way around the wall is longer than 2 * 4 + 4 = 12; the straight distance is 4.
  SteinerQuery q = fx.query(6, 1000000);
  std::vector<PathNode> nodes;
  EXPECT_EQ(steiner_path(fx.surface, fx.scratch, fx.tracer, &q, &nodes), SteinerOutcome::kNoPath);
  // It only looked inside the ellipse: far fewer moves than the whole search above.
  SteinerQuery whole = fx.query(20, 1000000);
  ASSERT_EQ(steiner_path(fx.surface, fx.scratch, fx.tracer, &whole, &nodes),
            SteinerOutcome::kFound);
  EXPECT_LT(q.moves_used, whole.moves_used);
}

TEST(SteinerSearch, StopsAtItsBudget) {
  Fixture fx;
  SteinerQuery q = fx.query(20, 50);
  std::vector<PathNode> nodes;
  EXPECT_EQ(steiner_path(fx.surface, fx.scratch, fx.tracer, &q, &nodes),
            SteinerOutcome::kOverBudget);
  // It stops once the budget is spent: at most one node's moves beyond it.
  EXPECT_GE(q.moves_used, 50u);
  EXPECT_LT(q.moves_used, 50u + 200u);
}

}  // namespace
}  // namespace sww::retiling
