// The Edgebreaker state machine driven by hand: gates, tips, loop lengths, the triangles and
// opposites each step produces, S and M surgery, dummy-vertex gates and refused steps.
//
// The strings are those of tiny closed meshes (checked against traverse_clers()): the
// tetrahedron (CRE), a triangular bipyramid (CCRLE) and the 3 x 3 torus, whose string has
// every symbol: CCCCRCSCRMSRLSEEE with S offsets 3, 6, 2 and one M (depth 0, offset 2, loop of 4).
#include "edgebreaker/active_boundary.h"

#include <algorithm>
#include <string>

#include "edgebreaker/clers_traversal.h"
#include "mesh/corner_table.h"
#include "support/face_sets.h"
#include "support/synthetic_meshes.h"

namespace sww {
namespace {

// The node `offset` steps after `node`.
uint32_t walk(const ActiveBoundary& b, uint32_t node, uint32_t offset) {
  for (uint32_t i = 0; i < offset; ++i) node = b.node_next(node);
  return node;
}

// The vertices of the loop through `node`, starting there.
std::vector<uint32_t> loop_vertices(const ActiveBoundary& b, uint32_t node) {
  std::vector<uint32_t> out;
  uint32_t n = node;
  do {
    out.push_back(b.node_vertex(n));
    n = b.node_next(n);
  } while (n != node);
  return out;
}

// The opposites the boundary recorded are those of the corner table of its triangles, and
// every corner has one: the steps glued a closed surface.
void expect_closed_with_table_opposites(const ActiveBoundary& b, uint32_t num_vertices) {
  Result<CornerTable> table = CornerTable::build(b.triangles(), num_vertices);
  ASSERT_TRUE(table.is_ok()) << table.status().message();
  ASSERT_EQ(b.opposites().size(), 3 * b.triangles().size());
  for (uint32_t c = 0; c < table->num_corners(); ++c) {
    ASSERT_FALSE(table->is_boundary(c)) << "corner " << c;
    EXPECT_EQ(b.opposites()[c], table->opposite(c)) << "corner " << c;
  }
}

TEST(ActiveBoundary, StartComponentMakesATriangleLoop) {
  ActiveBoundary b(/*track_vertex_nodes=*/true);
  EXPECT_FALSE(b.has_gate());
  b.start_component(4, 7, 9);
  ASSERT_TRUE(b.has_gate());
  const ActiveBoundary::Gate g = b.gate();
  EXPECT_EQ(g.a, 4u);
  EXPECT_EQ(g.b, 7u);
  EXPECT_EQ(g.behind, 9u);
  EXPECT_EQ(g.face, 0u);
  EXPECT_EQ(b.node_behind(g.node), 9u);
  EXPECT_EQ(b.current_loop_length(), 3u);
  EXPECT_EQ(loop_vertices(b, g.node), (std::vector<uint32_t>{4, 7, 9}));
  // On a triangle the L and R tips are the same node: the third vertex.
  EXPECT_EQ(b.left_tip_node(), b.right_tip_node());
  EXPECT_EQ(b.node_vertex(b.left_tip_node()), 9u);
  EXPECT_EQ(b.triangles(), (std::vector<Triangle>{{4, 7, 9}}));
  EXPECT_EQ(b.stack_size(), 0u);
  // Offsets count from the gate's second node.
  Result<ActiveBoundary::Location> right = b.locate(b.right_tip_node());
  ASSERT_TRUE(right.is_ok());
  EXPECT_TRUE(right->on_current_loop);
  EXPECT_EQ(right->offset, 1u);
  Result<ActiveBoundary::Location> gate = b.locate(g.node);
  ASSERT_TRUE(gate.is_ok());
  EXPECT_EQ(gate->offset, 2u);
  EXPECT_EQ(b.nodes_of_vertex(7), std::vector<uint32_t>{b.node_next(g.node)});
  EXPECT_TRUE(b.vertex_on_boundary(9));
  EXPECT_FALSE(b.vertex_on_boundary(5));
}

TEST(ActiveBoundary, TetrahedronByCRE) {
  ActiveBoundary b(true);
  b.enable_opposites();
  b.start_component(0, 1, 2);

  // C: the triangle (b, a, t) across the gate 0 -> 1; the gate becomes t -> b.
  EXPECT_EQ(b.apply_c(3), 1u);
  EXPECT_EQ(b.triangles().back(), (Triangle{1, 0, 3}));
  ActiveBoundary::Gate g = b.gate();
  EXPECT_EQ(g.a, 3u);
  EXPECT_EQ(g.b, 1u);
  EXPECT_EQ(g.behind, 0u);
  EXPECT_EQ(g.face, 1u);
  EXPECT_EQ(b.current_loop_length(), 4u);
  EXPECT_EQ(loop_vertices(b, g.node), (std::vector<uint32_t>{3, 1, 2, 0}));
  EXPECT_EQ(b.node_vertex(b.left_tip_node()), 0u);
  EXPECT_EQ(b.node_vertex(b.right_tip_node()), 2u);
  // Only the gate's edge is glued so far: corner 2 (vertex 2, across 0 -> 1) with corner 5
  // (vertex 3, across 1 -> 0).
  EXPECT_EQ(b.opposites()[2], 5u);
  EXPECT_EQ(b.opposites()[5], 2u);
  EXPECT_EQ(std::count(b.opposites().begin(), b.opposites().end(), kInvalidIndex), 4);

  // R: the tip is next(b); the right edge is glued and the gate keeps its node, now a -> t.
  Result<uint32_t> r = b.apply_r();
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  EXPECT_EQ(*r, 2u);
  EXPECT_EQ(b.triangles().back(), (Triangle{1, 3, 2}));
  g = b.gate();
  EXPECT_EQ(g.a, 3u);
  EXPECT_EQ(g.b, 2u);
  EXPECT_EQ(g.behind, 1u);
  EXPECT_EQ(b.current_loop_length(), 3u);
  EXPECT_TRUE(b.nodes_of_vertex(1).empty()) << "vertex 1 is inside now";
  EXPECT_FALSE(b.vertex_on_boundary(1));

  // E: the loop of three closes and, with nothing stacked, the component ends.
  Result<uint32_t> e = b.apply_e();
  ASSERT_TRUE(e.is_ok()) << e.status().message();
  EXPECT_EQ(*e, 3u);
  EXPECT_EQ(b.triangles().back(), (Triangle{2, 3, 0}));
  EXPECT_FALSE(b.has_gate());
  for (uint32_t v = 0; v < 4; ++v) EXPECT_FALSE(b.vertex_on_boundary(v)) << v;
  expect_closed_with_table_opposites(b, 4);
}

TEST(ActiveBoundary, BipyramidByCCRLE) {
  ActiveBoundary b(true);
  b.enable_opposites();
  b.start_component(0, 1, 2);
  b.apply_c(3);
  b.apply_c(4);
  ASSERT_EQ(b.current_loop_length(), 5u);
  ASSERT_TRUE(b.apply_r().is_ok());
  EXPECT_EQ(b.current_loop_length(), 4u);
  // L: the tip is prev(a); the left edge is glued and the gate moves to the tip, t -> b.
  const ActiveBoundary::Gate before = b.gate();
  const uint32_t left = b.left_tip_node();
  const uint32_t tip = b.node_vertex(left);
  Result<uint32_t> l = b.apply_l();
  ASSERT_TRUE(l.is_ok()) << l.status().message();
  EXPECT_EQ(b.triangles().back(), (Triangle{before.b, before.a, tip}));
  EXPECT_EQ(b.gate().node, left);
  EXPECT_EQ(b.gate().a, tip);
  EXPECT_EQ(b.gate().b, before.b);
  EXPECT_EQ(b.gate().face, *l);
  EXPECT_FALSE(b.node_active(before.node));
  EXPECT_EQ(b.current_loop_length(), 3u);
  ASSERT_TRUE(b.apply_e().is_ok());
  EXPECT_FALSE(b.has_gate());
  EXPECT_EQ(b.triangles(), (std::vector<Triangle>{
                               {0, 1, 2}, {1, 0, 3}, {1, 3, 4}, {1, 4, 2}, {2, 4, 3}, {2, 3, 0}}));
  expect_closed_with_table_opposites(b, 5);
}

// The 3 x 3 torus's string, driven step by step with the loop surgery checked at each S and M.
TEST(ActiveBoundary, TorusBySplitsAndAMerge) {
  const std::string symbols = "CCCCRCSCRMSRLSEEE";
  const std::vector<uint32_t> s_offsets = {3, 6, 2};
  // The same string as the encoder's, so that the steps below are those of a real mesh.
  const IndexedMesh torus = test::torus(3, 3);
  Result<CornerTable> input = CornerTable::build(torus.triangles, 9);
  ASSERT_TRUE(input.is_ok());
  Result<ClersTraversal> traversal = traverse_clers(*input);
  ASSERT_TRUE(traversal.is_ok()) << traversal.status().message();
  std::string encoded;
  for (Clers s : traversal->clers.symbols) encoded += clers_char(s);
  ASSERT_EQ(encoded, symbols);
  ASSERT_EQ(traversal->clers.s_offsets, s_offsets);
  ASSERT_EQ(traversal->clers.merges.size(), 1u);

  ActiveBoundary b(true);
  b.enable_opposites();
  b.start_component(0, 1, 2);
  uint32_t next_vertex = 3;
  size_t s = 0;
  bool checked_repeat = false;
  for (size_t k = 0; k < symbols.size(); ++k) {
    SCOPED_TRACE(testing::Message() << "symbol " << k << " " << symbols[k]);
    ASSERT_TRUE(b.has_gate());
    const uint32_t n = b.current_loop_length();
    const size_t stacked = b.stack_size();
    Result<uint32_t> face = 0u;
    switch (symbols[k]) {
      case 'C':
        face = b.apply_c(next_vertex++);
        EXPECT_EQ(b.current_loop_length(), n + 1);
        break;
      case 'L':
        face = b.apply_l();
        EXPECT_EQ(b.current_loop_length(), n - 1);
        break;
      case 'R':
        face = b.apply_r();
        EXPECT_EQ(b.current_loop_length(), n - 1);
        break;
      case 'E': {
        ASSERT_EQ(n, 3u);
        const uint32_t resumed = stacked > 0 ? b.loop_length_from(b.stacked_gate_node(0)) : 0;
        face = b.apply_e();
        if (stacked > 0) {
          EXPECT_EQ(b.stack_size(), stacked - 1);
          EXPECT_EQ(b.current_loop_length(), resumed);
        }
        break;
      }
      case 'S': {
        const uint32_t offset = s_offsets[s++];
        const uint32_t tip = walk(b, b.node_next(b.gate().node), offset);
        Result<ActiveBoundary::Location> where = b.locate(tip);
        ASSERT_TRUE(where.is_ok());
        EXPECT_TRUE(where->on_current_loop);
        EXPECT_EQ(where->offset, offset);
        const uint32_t gate_node = b.gate().node;
        face = b.apply_s(offset);
        // The right part (t -> b ... ) goes on; the left part (a -> t ...) is stacked.
        EXPECT_EQ(b.current_loop_length(), offset + 1);
        ASSERT_EQ(b.stack_size(), stacked + 1);
        EXPECT_EQ(b.stacked_gate_node(0), gate_node);
        EXPECT_EQ(b.loop_length_from(gate_node), n - offset);
        // t is on both loops: its old node on the stacked one, a new node as the gate's a.
        EXPECT_EQ(b.gate().a, b.node_vertex(tip));
        EXPECT_NE(b.gate().node, tip);
        Result<ActiveBoundary::Location> old = b.locate(tip);
        ASSERT_TRUE(old.is_ok());
        EXPECT_FALSE(old->on_current_loop);
        EXPECT_EQ(old->depth, 0u);
        break;
      }
      case 'M': {
        const MergeInfo merge = traversal->clers.merges[0];
        ASSERT_EQ(merge.depth, 0u);
        ASSERT_EQ(merge.offset, 2u);
        ASSERT_EQ(b.loop_length_from(b.stacked_gate_node(merge.depth)), merge.length);
        const uint32_t tip = walk(b, b.stacked_gate_node(merge.depth), merge.offset);
        Result<ActiveBoundary::Location> where = b.locate(tip);
        ASSERT_TRUE(where.is_ok());
        EXPECT_FALSE(where->on_current_loop);
        EXPECT_EQ(where->depth, merge.depth);
        EXPECT_EQ(where->offset, merge.offset);
        face = b.apply_m(merge.depth, merge.offset);
        // The stacked loop joins the current one, with the tip twice on it.
        EXPECT_EQ(b.current_loop_length(), n + merge.length + 1);
        EXPECT_EQ(b.stack_size(), stacked - 1);
        // The tip's old node is now on the current loop, n steps after b, and the gate starts
        // at its new one: an S to the old node would repeat vertex a in one triangle.
        EXPECT_EQ(b.gate().a, b.node_vertex(tip));
        Result<ActiveBoundary::Location> twin = b.locate(tip);
        ASSERT_TRUE(twin.is_ok());
        ASSERT_TRUE(twin->on_current_loop);
        EXPECT_EQ(twin->offset, n);
        ActiveBoundary copy = b;
        Result<uint32_t> repeat = copy.apply_s(twin->offset);
        ASSERT_FALSE(repeat.is_ok());
        EXPECT_EQ(repeat.status().code(), StatusCode::kCorruptData);
        EXPECT_EQ(repeat.status().message(), "S would repeat a vertex in one triangle");
        checked_repeat = true;
        break;
      }
    }
    ASSERT_TRUE(face.is_ok()) << face.status().message();
    EXPECT_EQ(*face, k + 1) << "faces are numbered in creation order";
  }
  EXPECT_TRUE(checked_repeat);
  EXPECT_FALSE(b.has_gate());
  EXPECT_EQ(next_vertex, 9u);
  EXPECT_EQ(b.triangles(), traversal->triangles);
  expect_closed_with_table_opposites(b, 9);
  // Mapped back to the input vertices, the faces are the torus's.
  EXPECT_EQ(test::face_set(b.triangles(), traversal->vertex_order),
            test::face_set(torus.triangles));
}

// apply_tip_node() names each step by the tip's node alone, as the encoder and retiler use it.
TEST(ActiveBoundary, TipNodesGiveTheLabels) {
  const std::string symbols = "CCCCRCSCRMSRLSEEE";
  const std::vector<uint32_t> s_offsets = {3, 6, 2};
  ActiveBoundary b(true);
  b.start_component(0, 1, 2);
  uint32_t next_vertex = 3;
  size_t s = 0;
  std::string labels;
  for (const char symbol : symbols) {
    if (symbol == 'C') {
      b.apply_c(next_vertex++);
      labels += 'C';
      continue;
    }
    uint32_t tip = ActiveBoundary::kNoNode;
    switch (symbol) {
      case 'L':
      case 'E':
        tip = b.left_tip_node();
        break;
      case 'R':
        tip = b.right_tip_node();
        break;
      case 'S':
        tip = walk(b, b.node_next(b.gate().node), s_offsets[s++]);
        break;
      case 'M':
        tip = walk(b, b.stacked_gate_node(0), 2);
        break;
    }
    Clers label = Clers::kC;
    Result<uint32_t> face = b.apply_tip_node(tip, &label);
    ASSERT_TRUE(face.is_ok()) << symbol << ": " << face.status().message();
    labels += clers_char(label);
  }
  EXPECT_EQ(labels, symbols);
  EXPECT_FALSE(b.has_gate());
}

TEST(ActiveBoundary, ImpossibleStepsAreRefused) {
  ActiveBoundary b;
  b.start_component(0, 1, 2);
  // On a loop of three only E closes.
  Result<uint32_t> l = b.apply_l();
  EXPECT_EQ(l.status().code(), StatusCode::kCorruptData);
  EXPECT_EQ(l.status().message(), "L on a loop of three edges (expected E)");
  EXPECT_EQ(b.apply_r().status().message(), "R on a loop of three edges (expected E)");
  Result<uint32_t> m = b.apply_m(0, 0);
  EXPECT_EQ(m.status().code(), StatusCode::kCorruptData);
  EXPECT_EQ(m.status().message(), "M names stacked loop 0 of 0");
  // A refused step leaves the state as it was.
  EXPECT_EQ(b.triangles().size(), 1u);
  EXPECT_EQ(b.current_loop_length(), 3u);

  b.apply_c(3);
  b.apply_c(4);
  b.apply_c(5);
  ASSERT_EQ(b.current_loop_length(), 6u);  // 5 -> 1 -> 2 -> 0 -> 3 -> 4
  EXPECT_EQ(b.apply_e().status().message(), "E on a loop longer than three edges");
  EXPECT_EQ(b.apply_s(1).status().message(), "S offset 1 is below 2");
  EXPECT_EQ(b.apply_s(4).status().message(), "S offset 4 names the L tip");
  EXPECT_EQ(b.apply_s(5).status().message(), "S offset 5 runs past the loop");
  EXPECT_EQ(b.apply_s(40).status().code(), StatusCode::kCorruptData);
  EXPECT_EQ(b.triangles().size(), 4u);
  EXPECT_EQ(b.current_loop_length(), 6u);
  // A valid S, then an M whose offset runs around the stacked loop.
  ASSERT_TRUE(b.apply_s(2).is_ok());
  ASSERT_EQ(b.stack_size(), 1u);
  EXPECT_EQ(b.apply_m(1, 0).status().message(), "M names stacked loop 1 of 1");
  EXPECT_EQ(b.apply_m(0, 4).status().message(), "M offset 4 runs past the loop");
}

TEST(ActiveBoundary, LocateRefusesNodesOffTheLoops) {
  ActiveBoundary b;
  b.start_component(0, 1, 2);
  b.apply_c(3);
  ASSERT_TRUE(b.apply_r().is_ok());  // deactivates the node of vertex 1
  uint32_t inactive = ActiveBoundary::kNoNode;
  for (uint32_t n = 0; n < 4; ++n) {
    if (!b.node_active(n)) inactive = n;
  }
  ASSERT_NE(inactive, ActiveBoundary::kNoNode);
  EXPECT_EQ(b.node_vertex(inactive), 1u);
  Result<ActiveBoundary::Location> where = b.locate(inactive);
  EXPECT_EQ(where.status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(where.status().message(), "node " + std::to_string(inactive) + " is not active");
  EXPECT_EQ(b.locate(99).status().code(), StatusCode::kInvalidArgument);
  // A finished component leaves no gate; its nodes stay inactive in the next one.
  ASSERT_TRUE(b.apply_e().is_ok());
  EXPECT_EQ(b.locate(0).status().code(), StatusCode::kInvalidArgument);
  b.start_component(4, 5, 6);
  const uint32_t old = 3;  // vertex 3's node, inactive since the E
  EXPECT_EQ(b.locate(old).status().code(), StatusCode::kInvalidArgument);
  EXPECT_TRUE(b.locate(b.gate().node).is_ok());
}

TEST(ActiveBoundary, GatesSkipDummyVertices) {
  ActiveBoundary b;
  EXPECT_FALSE(b.has_dummies());
  EXPECT_TRUE(b.skip_dummy_gates().is_ok()) << "no dummies, no gate: nothing to do";
  b.start_component(0, 1, 2);
  // A hole's fan: a C whose tip is the dummy vertex 3. Both new edges touch it, so the gate moves
  // on along the loop to the first edge of two real vertices.
  b.mark_dummy(3);
  EXPECT_TRUE(b.has_dummies());
  EXPECT_TRUE(b.is_dummy(3));
  EXPECT_FALSE(b.is_dummy(2));
  EXPECT_FALSE(b.is_dummy(1000)) << "beyond the marked ones";
  b.apply_c(3);
  ASSERT_EQ(b.gate().a, 3u);
  ASSERT_TRUE(b.skip_dummy_gates().is_ok());
  EXPECT_EQ(b.gate().a, 1u);
  EXPECT_EQ(b.gate().b, 2u);
  EXPECT_EQ(loop_vertices(b, b.gate().node), (std::vector<uint32_t>{1, 2, 0, 3}));
  // A gate of two real vertices stays.
  ASSERT_TRUE(b.skip_dummy_gates().is_ok());
  EXPECT_EQ(b.gate().a, 1u);
  // With 2 a dummy as well, every edge of 1 -> 2 -> 0 -> 3 touches one.
  b.mark_dummy(2);
  Status stuck = b.skip_dummy_gates();
  EXPECT_EQ(stuck.code(), StatusCode::kCorruptData);
  EXPECT_EQ(stuck.message(), "every edge of the current loop touches a hole's dummy vertex");
}

TEST(ActiveBoundary, ClersCharNamesEverySymbol) {
  std::string all;
  for (int s = 0; s < kNumClersSymbols; ++s) all += clers_char(static_cast<Clers>(s));
  EXPECT_EQ(all, "CLERSM");  // the enum's order: C L E R S M
  EXPECT_EQ(clers_char(static_cast<Clers>(kNumClersSymbols)), '?');
}

}  // namespace
}  // namespace sww
