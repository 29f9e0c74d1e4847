// The per-part choice between retiling and simplification: parts split by component and area,
// the budget split by equal slope, auto never worse than either single mode on fixed inputs,
// a smooth sphere beside a CAD-like cube coded as parts of both kinds below both single-mode
// files, and the parts file streaming to the same mesh.
#include "mixed/mixed_encoder.h"

#include <cmath>

#include "codec/parts_codec.h"
#include "codec/stream_decoder.h"
#include "mesh/mesh_io.h"
#include "mesh/mesh_measures.h"
#include "metrics/surface_distance.h"
#include "support/synthetic_meshes.h"
#include "support/test_support.h"

namespace sww {
namespace {

IndexedMesh scaled(IndexedMesh m, double s) {
  for (glm::dvec3& p : m.positions) p *= s;
  return m;
}

TEST(SplitIntoParts, ComponentsWithAShareOfTheAreaAreParts) {
  // A sphere, a torus beside it, and three tetrahedra far below 1% of the area.
  IndexedMesh mesh = test::merged(test::sphere(3), test::torus(12, 8), {3, 0, 0});
  for (int i = 0; i < 3; ++i) {
    mesh = test::merged(mesh, scaled(test::tetrahedron(), 0.01), {-3.0 - i, 0, 0});
  }
  std::vector<size_t> components;
  const std::vector<IndexedMesh> parts = split_into_parts(mesh, &components);
  ASSERT_EQ(parts.size(), 3u);
  EXPECT_EQ(components, (std::vector<size_t>{1, 1, 3}));
  EXPECT_EQ(parts[0].triangles.size(), test::sphere(3).triangles.size());
  EXPECT_EQ(parts[1].triangles.size(), test::torus(12, 8).triangles.size());
  EXPECT_EQ(parts[2].triangles.size(), 12u);
  EXPECT_EQ(parts[2].positions.size(), 12u);
  size_t faces = 0;
  double area = 0;
  for (const IndexedMesh& p : parts) {
    faces += p.triangles.size();
    area += surface_area(p);
  }
  EXPECT_EQ(faces, mesh.triangles.size());
  EXPECT_NEAR(area, surface_area(mesh), 1e-9 * area);
  // The first part is the sphere as it was.
  EXPECT_EQ(parts[0].positions, test::sphere(3).positions);
  EXPECT_EQ(parts[0].triangles, test::sphere(3).triangles);
  // One component: one part.
  EXPECT_EQ(split_into_parts(test::sphere(2)).size(), 1u);
}

PartModel power_law(double scale, double exponent, size_t min_bytes) {
  PartModel m;
  for (size_t b : {size_t{200}, size_t{2000}}) {
    m.retile.points.push_back({b, scale * std::pow(static_cast<double>(b), -exponent)});
  }
  m.min_bytes = min_bytes;
  return m;
}

TEST(SplitBudget, EqualSlopeAtTheTotal) {
  // e_i = c_i b^-2: the optimum has b_i proportional to c_i^(1/3).
  const std::vector<PartModel> parts = {power_law(1.0, 2, 10), power_law(8.0, 2, 10),
                                        power_law(27.0, 2, 10)};
  const std::vector<size_t> b = split_budget(parts, 6000);
  ASSERT_EQ(b.size(), 3u);
  EXPECT_EQ(b[0] + b[1] + b[2], 6000u);
  EXPECT_NEAR(static_cast<double>(b[0]), 1000, 30);
  EXPECT_NEAR(static_cast<double>(b[1]), 2000, 40);
  EXPECT_NEAR(static_cast<double>(b[2]), 3000, 60);
  // The slopes de/db agree within the grid's resolution.
  for (size_t i = 0; i < 3; ++i) {
    const double slope =
        (modelled_error(parts[i], b[i] + 10) - modelled_error(parts[i], b[i])) / 10;
    const double first =
        (modelled_error(parts[0], b[0] + 10) - modelled_error(parts[0], b[0])) / 10;
    EXPECT_NEAR(slope / first, 1.0, 0.1) << i;
  }
  EXPECT_EQ(split_budget(parts, 6000), b) << "deterministic";
  // A part unusable below 2,500 bytes gets at least that.
  std::vector<PartModel> floor = parts;
  floor[0].retile.min_bytes = 2500;
  EXPECT_GE(split_budget(floor, 6000)[0], 2500u);
  // A part that no mode models (nothing fitted it) is left its minimum, not the whole total,
  // and the others share the rest by their slopes.
  std::vector<PartModel> unmodelled = parts;
  unmodelled[0] = PartModel{};
  unmodelled[0].min_bytes = 48;
  const std::vector<size_t> u = split_budget(unmodelled, 6000);
  EXPECT_LE(u[0], 60u);
  EXPECT_EQ(u[0] + u[1] + u[2], 6000u);
  EXPECT_NEAR(static_cast<double>(u[1]) / static_cast<double>(u[2]), 2.0 / 3.0, 0.05);
}

// The symmetric L2 of `file`'s mesh against `mesh`, in % of its diagonal.
double l2_of(const IndexedMesh& mesh, const std::vector<uint8_t>& file) {
  Result<IndexedMesh> decoded = decode_swg(file);
  EXPECT_TRUE(decoded.is_ok()) << decoded.status().message();
  if (!decoded.is_ok()) return 1e9;
  Result<SurfaceDistance> d = measure_surface_distance(mesh, *decoded);
  EXPECT_TRUE(d.is_ok());
  return d.is_ok() ? d->symmetric.rms_pct : 1e9;
}

MixedEncodeSettings settings_for(size_t bytes, EncodeMode mode) {
  MixedEncodeSettings s;
  s.mode = mode;
  s.size.target_bytes = bytes;
  s.size.threads = 1;
  return s;
}

Result<MixedEncoding> encode(const IndexedMesh& mesh, size_t bytes, EncodeMode mode) {
  return encode_mixed(mesh, settings_for(bytes, mode));
}

TEST(EncodeMixed, AutoIsTheBetterOfTheTwoOnOnePart) {
  // A smooth sphere (retiling's ground) and a flat-faced cube (simplification's).
  for (const IndexedMesh& mesh : {test::sphere(4), test::grid_cube(12)}) {
    Result<MixedEncoding> a = encode(mesh, 1200, EncodeMode::kAuto);
    Result<MixedEncoding> r = encode(mesh, 1200, EncodeMode::kRetile);
    Result<MixedEncoding> s = encode(mesh, 1200, EncodeMode::kSimplify);
    ASSERT_TRUE(a.is_ok()) << a.status().message();
    ASSERT_TRUE(r.is_ok()) << r.status().message();
    ASSERT_TRUE(s.is_ok()) << s.status().message();
    ASSERT_EQ(a->parts.size(), 1u);
    const PartReport& p = a->parts[0];
    EXPECT_TRUE(p.retile.ok && p.simplify.ok) << p.reason;
    const double l2 = l2_of(mesh, a->file);
    EXPECT_LE(l2, l2_of(mesh, r->file) * (1 + 1e-9));
    EXPECT_LE(l2, l2_of(mesh, s->file) * (1 + 1e-9));
    EXPECT_LE(a->file.size(), 1200u * 103 / 100);
    // The file is the winner's, as it is.
    EXPECT_EQ(a->file, p.chosen == EncodeMode::kRetile ? r->file : s->file);
  }
}

TEST(EncodeMixed, SmoothBesideFlatBecomesPartsOfBothKinds) {
  const IndexedMesh mesh = test::merged(test::sphere(5), test::grid_cube(12), {3, 0, 0});
  const size_t budget = 1500;
  Result<MixedEncoding> a = encode(mesh, budget, EncodeMode::kAuto);
  ASSERT_TRUE(a.is_ok()) << a.status().message();
  ASSERT_EQ(a->parts.size(), 2u);
  EXPECT_EQ(a->parts[0].chosen, EncodeMode::kRetile) << a->parts[0].reason;
  EXPECT_EQ(a->parts[1].chosen, EncodeMode::kSimplify) << a->parts[1].reason;
  EXPECT_EQ(a->file[5], static_cast<uint8_t>(ContainerMode::kParts));
  EXPECT_LE(a->file.size(), budget * 103 / 100);
  EXPECT_GE(a->file.size(), budget * 97 / 100);
  // Below both single-mode files of the same size.
  const double l2 = l2_of(mesh, a->file);
  Result<MixedEncoding> r = encode(mesh, a->file.size(), EncodeMode::kRetile);
  Result<MixedEncoding> s = encode(mesh, a->file.size(), EncodeMode::kSimplify);
  ASSERT_TRUE(r.is_ok() && s.is_ok());
  EXPECT_LT(l2, l2_of(mesh, r->file));
  EXPECT_LT(l2, l2_of(mesh, s->file));
  // Streamed byte by byte, the same mesh.
  StreamDecoder d;
  for (uint8_t byte : a->file) ASSERT_TRUE(d.feed(&byte, 1).is_ok());
  ASSERT_TRUE(d.done());
  const IndexedMesh streamed = d.mesh();
  EXPECT_EQ(streamed.triangles, a->decoded.triangles);
  EXPECT_EQ(streamed.positions, a->decoded.positions);
}

TEST(EncodeMixed, ManySmallPartsAreSimplifiedAsOne) {
  // Eight small spheres in a row: as eight parts, eight payload headers; simplified as one
  // part, one header and one error order across them.
  IndexedMesh mesh = test::sphere(2);
  for (int i = 1; i < 8; ++i) mesh = test::merged(mesh, test::sphere(2), {2.5 * i, 0, 0});
  ASSERT_EQ(split_into_parts(mesh).size(), 8u);
  // At 450 bytes eight parts do not fit; at 600 they do, at five times the whole's L2.
  for (const size_t budget : {450, 600}) {
    SCOPED_TRACE(budget);
    Result<MixedEncoding> a = encode(mesh, budget, EncodeMode::kAuto);
    ASSERT_TRUE(a.is_ok()) << a.status().message();
    ASSERT_EQ(a->parts.size(), 1u);
    const PartReport& p = a->parts[0];
    EXPECT_EQ(p.components, 8u) << p.reason;
    EXPECT_EQ(p.chosen, EncodeMode::kSimplify);
    EXPECT_NE(p.reason.find("simplified as one part of 8 components"), std::string::npos)
        << p.reason;
    EXPECT_EQ(a->file[5], static_cast<uint8_t>(ContainerMode::kLossless));
    EXPECT_LE(a->file.size(), budget);
    // The same file as the simplification of the whole, and its L2 as measured.
    Result<MixedEncoding> s = encode(mesh, budget, EncodeMode::kSimplify);
    ASSERT_TRUE(s.is_ok());
    EXPECT_EQ(a->file, s->file);
    EXPECT_NEAR(l2_of(mesh, a->file), p.simplify.l2_pct, 0.02 * p.simplify.l2_pct);
  }
}

// The retiling trials of a one-part auto coding keep their RetileFailure on both ways out: as
// `progress` sees them and in the result's search (the viewer lists them from the first). The
// thin plate at 1,000 bytes: the first trials fail, the simplification is delivered.
TEST(EncodeMixed, KeepsTheRetilingTrialsFailures) {
  Result<IndexedMesh> mesh =
      load_mesh((test::assets_dir() / "cad" / "thin_plate_g12.obj").string(), {}, nullptr);
  ASSERT_TRUE(mesh.is_ok()) << mesh.status().message();
  MixedEncodeSettings settings;
  settings.size.target_bytes = 1000;
  settings.size.max_trials = 4;
  std::vector<SwingWrapperTrial> seen;
  Result<MixedEncoding> r =
      encode_mixed(*mesh, settings, [&seen](const SwingWrapperTrial& t) { seen.push_back(t); });
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  ASSERT_TRUE(r->retiling.has_value());
  const std::vector<SwingWrapperTrial>& kept = r->retiling->trials;
  ASSERT_EQ(seen.size(), kept.size());
  size_t failed = 0;
  for (size_t i = 0; i < kept.size(); ++i) {
    SCOPED_TRACE("trial " + std::to_string(i + 1));
    EXPECT_EQ(seen[i].requested_length, kept[i].requested_length);
    if (kept[i].ok) continue;
    ++failed;
    ASSERT_TRUE(kept[i].retile_failure.has_value()) << kept[i].failure;
    ASSERT_TRUE(seen[i].retile_failure.has_value()) << seen[i].failure;
    EXPECT_EQ(seen[i].retile_failure->step, kept[i].retile_failure->step);
    EXPECT_EQ(seen[i].retile_failure->original_face, kept[i].retile_failure->original_face);
  }
  EXPECT_GT(failed, 0u);
}

TEST(EncodeMixed, ZeroTargetIsRefused) {
  EXPECT_EQ(encode(test::sphere(2), 0, EncodeMode::kAuto).status().code(),
            StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace sww
