// The generated CAD-like inputs (assets/cad/: handles, thin walls, slivers, large flat faces):
// at each size every retiling either is closed and of the input's genus, or fails with a report
// that says where (a gate or a face of M, and a point next to M). The cases that retile today are
// pinned as such, so that a change that loses one is seen. Times are the bench's
// (bench/hard_inputs_bench.cpp), not asserted here.
#include <algorithm>
#include <cstdio>
#include <glm/geometric.hpp>
#include <string>

#include "mesh/corner_table.h"
#include "mesh/mesh_io.h"
#include "mesh/topology.h"
#include "retile/retiler.h"
#include "support/test_support.h"

namespace sww {
namespace {

struct Shape {
  bool closed = false;
  int64_t genus = -1;
};

Shape shape_of(const IndexedMesh& mesh) {
  Result<CornerTable> table =
      CornerTable::build(mesh.triangles, static_cast<uint32_t>(mesh.num_vertices()));
  EXPECT_TRUE(table.is_ok());
  if (!table.is_ok()) return {};
  const TopologyInfo topology = compute_topology(*table);
  EXPECT_TRUE(table->non_manifold_vertices().empty());
  return {topology.num_boundary_loops == 0, topology.genus};
}

IndexedMesh cad(const std::string& name) {
  Result<IndexedMesh> mesh =
      load_mesh((test::assets_dir() / "cad" / (name + ".obj")).string(), {}, nullptr);
  EXPECT_TRUE(mesh.is_ok()) << mesh.status().message();
  return mesh.is_ok() ? *mesh : IndexedMesh{};
}

struct HardCase {
  const char* name;
  double triangles;
  bool must_retile;  // retiles today: a failure is a regression
};

void PrintTo(const HardCase& c, std::ostream* out) {
  *out << c.name << " at " << c.triangles << " triangles";
}

class HardInputs : public testing::TestWithParam<HardCase> {};

TEST_P(HardInputs, RetilesClosedWithItsGenusOrReportsWhere) {
  const HardCase& c = GetParam();
  const IndexedMesh mesh = cad(c.name);
  ASSERT_FALSE(mesh.triangles.empty());
  const Shape input = shape_of(mesh);
  RetileOptions options;
  options.edge_length = edge_length_for_triangles(mesh, c.triangles);
  RetileFailure failure;
  Result<RetileResult> r = retile(mesh, options, &failure);
  if (r.is_ok()) {
    const Shape output = shape_of(without_holes(*r));
    EXPECT_TRUE(output.closed);
    EXPECT_EQ(output.genus, input.genus);
    return;
  }
  EXPECT_FALSE(c.must_retile) << r.status().message();
  ASSERT_EQ(r.status().code(), StatusCode::kRetileFailure) << r.status().message();
  EXPECT_FALSE(failure.stage.empty());
  EXPECT_FALSE(failure.reason.empty());
  // It says where: a gate of M' or a face of M (the first triangle has neither), and a point
  // next to M.
  if (failure.step > 0) {
    EXPECT_TRUE(failure.gate_a != kInvalidIndex || failure.original_face != kInvalidIndex)
        << failure.message();
  }
  double nearest = 1e300;
  for (const glm::dvec3& p : mesh.positions)
    nearest = std::min(nearest, glm::length(p - failure.point));
  EXPECT_LT(nearest, 4 * options.edge_length) << failure.message();
  std::printf("report: %s\n", failure.message().c_str());
}

// A run that fails (here the first seed of the genus-20 plate at 3,000 triangles, L a little
// above its thickness, after 1,287 steps) is repaired by replays that forbid one choice near
// the failing gate: retile() returns M' closed and of the plate's genus from the same seed.
TEST(HardInputRepairs, AFailedRunIsRepairedByReplay) {
  const IndexedMesh mesh = cad("plate_g20");
  ASSERT_FALSE(mesh.triangles.empty());
  RetileOptions options;
  options.edge_length = edge_length_for_triangles(mesh, 3000);
  options.attempts = 1;
  Result<std::unique_ptr<Retiler>> plain = Retiler::create(mesh, options);
  ASSERT_TRUE(plain.is_ok());
  ASSERT_EQ((*plain)->run().code(), StatusCode::kRetileFailure)
      << "the plain run retiles now: this test needs one that fails";
  Result<RetileResult> r = retile(mesh, options);
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  const Shape output = shape_of(without_holes(*r));
  EXPECT_TRUE(output.closed);
  EXPECT_EQ(output.genus, 20);
  EXPECT_FALSE(r->avoided.empty());
  // The result names its run: a Retiler given its seed and avoided choices replays it (the
  // viewer's step-through does so).
  RetileOptions replay = options;
  replay.seed_vertex = r->seed_vertex;
  replay.avoid = r->avoided;
  Result<std::unique_ptr<Retiler>> again = Retiler::create(mesh, replay);
  ASSERT_TRUE(again.is_ok());
  ASSERT_TRUE((*again)->run().is_ok());
  EXPECT_EQ((*again)->triangles(), r->mesh.triangles);
  EXPECT_EQ((*again)->positions(), r->mesh.positions);
}

// A forbidden choice changes that step, or stops the run there when the step has no other,
// and no earlier step.
TEST(HardInputRepairs, AvoidedChoiceChangesItsStepOnly) {
  const IndexedMesh mesh = cad("torus_chain");
  ASSERT_FALSE(mesh.triangles.empty());
  RetileOptions options;
  options.edge_length = edge_length_for_triangles(mesh, 1000);
  Result<std::unique_ptr<Retiler>> plain = Retiler::create(mesh, options);
  ASSERT_TRUE(plain.is_ok());
  ASSERT_TRUE((*plain)->run().is_ok());
  const std::vector<int64_t> tips = (*plain)->step_tips();
  ASSERT_GT(tips.size(), 300u);
  size_t changed_steps = 0;
  for (size_t step = 50; step <= 300; step += 50) {
    RetileOptions avoiding = options;
    avoiding.avoid.push_back({step, tips[step]});
    Result<std::unique_ptr<Retiler>> other = Retiler::create(mesh, avoiding);
    ASSERT_TRUE(other.is_ok());
    const Status status = (*other)->run();
    const std::vector<int64_t>& changed = (*other)->step_tips();
    ASSERT_GE(changed.size(), step);
    EXPECT_TRUE(
        std::equal(tips.begin(), tips.begin() + static_cast<std::ptrdiff_t>(step), changed.begin()))
        << step;
    if (changed.size() == step) {  // no other choice: the run stops at this step
      ASSERT_EQ(status.code(), StatusCode::kRetileFailure) << step;
      EXPECT_EQ((*other)->failure()->step, step);
    } else {
      EXPECT_NE(changed[step], tips[step]) << step;
      ++changed_steps;
    }
  }
  EXPECT_GE(changed_steps, 2u);
}

INSTANTIATE_TEST_SUITE_P(
    Cad, HardInputs,
    testing::Values(HardCase{"plate_g20", 1000, false}, HardCase{"plate_g20", 3000, true},
                    HardCase{"plate_g20", 8000, true}, HardCase{"thin_plate_g12", 1000, false},
                    HardCase{"thin_plate_g12", 8000, false},
                    HardCase{"thin_plate_g12", 20000, true},
                    // Genus 22 at a third of its triangles.
                    HardCase{"plate_g22", 1953, true}, HardCase{"fan_cylinder", 1000, true},
                    HardCase{"fan_cylinder", 8000, true}, HardCase{"chamfered_box", 1000, true},
                    HardCase{"chamfered_box", 8000, true},  // ran for minutes once
                    HardCase{"chamfered_box", 20000, true}, HardCase{"torus_chain", 1000, true},
                    HardCase{"torus_chain", 3000, true},
                    // Genus 10 at a third of its triangles.
                    HardCase{"torus_chain_g10", 2560, true}, HardCase{"lattice_g16", 565, false},
                    HardCase{"lattice_g16", 1000, true}, HardCase{"lattice_g16", 1500, true},
                    HardCase{"lattice_g16", 3000, true}, HardCase{"sliver_slab", 1000, true},
                    HardCase{"sliver_slab", 8000, true}),
    [](const testing::TestParamInfo<HardCase>& param) {
      return std::string(param.param.name) + "_" +
             std::to_string(static_cast<int>(param.param.triangles));
    });

}  // namespace
}  // namespace sww
