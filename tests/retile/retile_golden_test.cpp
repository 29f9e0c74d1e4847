// Golden CRCs of whole retilings: labels, connectivity, every bit of every position, the codes
// the stream carries, the partition, and the step records an observer sees. They pin the
// retiler's behaviour bit for bit, so that a restructuring that should change nothing is seen
// to change nothing, in the release and the sanitizer tree alike. A change that is meant to
// alter retilings updates these values in the same commit and says why.
#include <cstring>

#include "bitstream/crc32.h"
#include "mesh/mesh_io.h"
#include "retile/retiler.h"
#include "support/synthetic_meshes.h"
#include "support/test_support.h"

namespace sww {
namespace {

class Digest {
 public:
  template <typename T>
  void add(const std::vector<T>& values) {
    add_value(values.size());
    if (!values.empty())
      crc_ = crc32_update(crc_, reinterpret_cast<const uint8_t*>(values.data()),
                          values.size() * sizeof(T));
  }
  template <typename T>
  void add_value(const T& value) {
    uint8_t bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    crc_ = crc32_update(crc_, bytes, sizeof(T));
  }
  void add_point(const glm::dvec3& p) {
    add_value(p.x);
    add_value(p.y);
    add_value(p.z);
  }
  uint32_t value() const { return crc_; }

 private:
  uint32_t crc_ = 0;
};

uint32_t result_crc(const RetileResult& r) {
  Digest d;
  d.add(r.mesh.positions);
  d.add(r.mesh.triangles);
  d.add(r.face_labels);
  d.add(r.starts_component);
  d.add(r.clers.symbols);
  d.add(r.clers.s_offsets);
  for (const MergeInfo& m : r.clers.merges) {
    d.add_value(m.depth);
    d.add_value(m.offset);
    d.add_value(m.length);
  }
  d.add(r.clers.dummy_symbols);
  d.add(r.clers.component_starts);
  d.add(r.angle_codes);
  d.add(r.height_codes);
  d.add(r.lateral_codes);
  d.add(r.first_vertices);
  d.add_value(r.edge_length);
  d.add(r.hole_faces);
  d.add(r.dummy_vertices);
  d.add(r.partition.positions);
  d.add(r.partition.triangles);
  d.add(r.partition_ids);
  d.add_value(r.stats.plane_paths);
  d.add_value(r.stats.fallback_paths);
  d.add_value(r.stats.corner_closings);
  return d.value();
}

// Steps the retiler by hand and digests what each step reports.
uint32_t steps_crc(const IndexedMesh& mesh, const RetileOptions& options) {
  Result<std::unique_ptr<Retiler>> retiler = Retiler::create(mesh, options);
  EXPECT_TRUE(retiler.is_ok()) << retiler.status().message();
  if (!retiler.is_ok()) return 0;
  Digest d;
  RetileStep step;
  while (!(*retiler)->finished()) {
    const size_t before = (*retiler)->steps_taken();
    const Status status = (*retiler)->step(&step);
    EXPECT_TRUE(status.is_ok()) << status.message();
    if (!status.is_ok()) return 0;
    if ((*retiler)->steps_taken() == before) break;  // the call that only found the end
    d.add_value(step.index);
    d.add_value(step.label);
    d.add_value(step.starts_component);
    d.add_value(step.face);
    d.add_value(step.gate_a);
    d.add_value(step.gate_b);
    d.add_value(step.behind);
    d.add_point(step.circle_center);
    d.add_point(step.circle_axis);
    d.add_value(step.circle_radius);
    d.add(step.candidates);
    d.add_value(step.has_sample);
    d.add_point(step.sample);
    d.add_value(step.snap_radius);
    d.add_value(step.snapped_to);
    d.add_value(step.closed_corner);
    d.add_value(step.tip);
    d.add_value(step.triangloid);
  }
  return d.value();
}

IndexedMesh asset(const char* name) {
  Result<IndexedMesh> mesh = load_mesh((test::assets_dir() / name).string(), {}, nullptr);
  EXPECT_TRUE(mesh.is_ok()) << mesh.status().message();
  return mesh.is_ok() ? *mesh : IndexedMesh{};
}

struct GoldenCase {
  const char* name;
  double triangles;
  HoleMode holes;
  bool close_corners;
  uint32_t crc;
};

// Generated inputs by name.
IndexedMesh input_of(const std::string& name) {
  if (name == "torus") return test::torus(48, 20);
  if (name == "coarse_torus") return test::torus(12, 6);  // retiled finer than its faces
  return asset(name.c_str());
}

void PrintTo(const GoldenCase& c, std::ostream* out) {
  *out << c.name << " at " << c.triangles << " triangles";
}

class RetileGolden : public testing::TestWithParam<GoldenCase> {};

TEST_P(RetileGolden, ResultIsBitForBitUnchanged) {
  const GoldenCase& c = GetParam();
  const std::string name = c.name;
  IndexedMesh mesh;
  if (name.rfind("models/", 0) == 0) {
    SWW_REQUIRE_MODEL(path, name.substr(7));
    Result<IndexedMesh> loaded = load_mesh(path.string(), {}, nullptr);
    ASSERT_TRUE(loaded.is_ok()) << loaded.status().message();
    mesh = std::move(*loaded);
  } else {
    mesh = input_of(name);
  }
  ASSERT_FALSE(mesh.triangles.empty());
  RetileOptions options;
  options.edge_length = edge_length_for_triangles(mesh, c.triangles);
  options.holes = c.holes;
  options.close_corners = c.close_corners;
  Result<RetileResult> r = retile(mesh, options);
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  EXPECT_EQ(result_crc(*r), c.crc) << c.name << ": " << r->mesh.num_triangles()
                                   << " triangles, crc 0x" << std::hex << result_crc(*r);
}

INSTANTIATE_TEST_SUITE_P(
    Generated, RetileGolden,
    testing::Values(GoldenCase{"torus", 600, HoleMode::kAuto, true, 0x4bfa1dd3},
                    GoldenCase{"torus", 600, HoleMode::kAuto, false, 0xf7a54b4d},
                    GoldenCase{"coarse_torus", 1500, HoleMode::kAuto, true, 0x28a4f96f},
                    GoldenCase{"torus_g2.obj", 900, HoleMode::kAuto, true, 0x81932de8},
                    GoldenCase{"two_spheres.obj", 700, HoleMode::kAuto, true, 0xfd0a827a},
                    GoldenCase{"sphere_3holes.obj", 800, HoleMode::kDummyFans, true, 0x3f6fdf26},
                    GoldenCase{"sphere_3holes.obj", 800, HoleMode::kPatches, true, 0xd593e511},
                    GoldenCase{"models/glmark2-bunny.obj", 3000, HoleMode::kAuto, true, 0x9c9cf27b},
                    GoldenCase{"models/alligator.obj", 2000, HoleMode::kAuto, true, 0x14f80800},
                    GoldenCase{"models/stanford-bunny.obj", 2000, HoleMode::kPatches, true,
                               0xbdb6e823}),
    [](const testing::TestParamInfo<GoldenCase>& param) {
      std::string name = param.param.name;
      if (name.rfind("models/", 0) == 0) name = name.substr(7);
      name = name.substr(0, name.find('.'));
      for (char& ch : name) ch = ch == '-' ? '_' : ch;
      const char* holes = param.param.holes == HoleMode::kPatches ? "_patches" : "";
      return name + holes + (param.param.close_corners ? "" : "_paper_snap");
    });

TEST(RetileGoldenSteps, StepRecordsAreUnchanged) {
  const IndexedMesh sphere = asset("sphere_3holes.obj");
  RetileOptions options;
  options.edge_length = edge_length_for_triangles(sphere, 500);
  options.holes = HoleMode::kDummyFans;
  const uint32_t crc = steps_crc(sphere, options);
  EXPECT_EQ(crc, 0xecb17266u) << "crc 0x" << std::hex << crc;
}

}  // namespace
}  // namespace sww
