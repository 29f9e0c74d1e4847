// The sharpener on retiled CAD shapes and in the stream: a retiled cube's and cylinder's edges
// come back within a small fraction of L of the true edges with flat faces kept flat and the
// mesh a closed manifold of the same genus; the header carries the threshold, the decoder
// applies it (whole and byte by byte, bit for bit what the encoder's replay gives), old files
// decode as before, damaged flagged files fail cleanly, and the encoder leaves the flag off on
// a smooth shape.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>

#include "bitstream/container.h"
#include "codec/rate_control.h"
#include "codec/sharpen_fit.h"
#include "codec/stream_decoder.h"
#include "codec/surface_probe.h"
#include "codec/swingwrapper_codec.h"
#include "geometry/lift.h"
#include "mesh/mesh_validate.h"
#include "metrics/triangle_bvh.h"
#include "retile/retiler.h"
#include "sharpen/sharpen.h"
#include "support/retile_support.h"
#include "support/swg_files.h"
#include "support/synthetic_meshes.h"

namespace sww {
namespace {

constexpr uint8_t kCode = sharpen_code(56, SharpenPlan::kCreasesThenFaces);  // about 25 degrees

// A closed cylinder of radius 1 and height 2 around z, `segments` around, caps as fans.
IndexedMesh cylinder(uint32_t segments) {
  IndexedMesh m;
  for (uint32_t s = 0; s < segments; ++s) {
    const double a = 2 * M_PI * s / segments;
    m.positions.push_back({std::cos(a), std::sin(a), -1.0});
    m.positions.push_back({std::cos(a), std::sin(a), 1.0});
  }
  const auto bottom = static_cast<uint32_t>(m.positions.size());
  m.positions.push_back({0, 0, -1.0});
  m.positions.push_back({0, 0, 1.0});
  for (uint32_t s = 0; s < segments; ++s) {
    const uint32_t a = 2 * s, b = 2 * ((s + 1) % segments);
    m.triangles.push_back({a, b, b + 1});
    m.triangles.push_back({a, b + 1, a + 1});
    m.triangles.push_back({bottom, b, a});
    m.triangles.push_back({bottom + 1, a + 1, b + 1});
  }
  return m;
}

using test::retile_or_die;

std::vector<uint8_t> encode_with(const RetileResult& r, uint8_t lift, uint8_t sharpen) {
  SwingWrapperEncodeOptions options;
  options.angle_bits = 8;
  options.lift = lift;
  options.sharpen = sharpen;
  Result<std::vector<uint8_t>> file = encode_swingwrapper(r, options);
  EXPECT_TRUE(file.is_ok()) << file.status().message();
  return file.is_ok() ? *file : std::vector<uint8_t>{};
}

using test::same_mesh;

// The RMS distance from points along `edges` (pairs of end points) to `mesh`.
double edge_rms(const IndexedMesh& mesh,
                const std::vector<std::pair<glm::dvec3, glm::dvec3>>& edges) {
  Result<TriangleBvh> bvh = TriangleBvh::build(mesh);
  EXPECT_TRUE(bvh.is_ok());
  double sum = 0;
  int count = 0;
  for (const auto& [a, b] : edges) {
    // Stay clear of the corners, where three features meet and the test is of another kind.
    for (int i = 2; i <= 38; ++i) {
      const double d = bvh->closest_point(a + (b - a) * (i / 40.0)).distance;
      sum += d * d;
      ++count;
    }
  }
  return std::sqrt(sum / count);
}

// The cube's twelve edges.
std::vector<std::pair<glm::dvec3, glm::dvec3>> cube_edges() {
  std::vector<std::pair<glm::dvec3, glm::dvec3>> edges;
  for (int axis = 0; axis < 3; ++axis) {
    for (double s : {-1.0, 1.0}) {
      for (double t : {-1.0, 1.0}) {
        glm::dvec3 a(0.0), b(0.0);
        a[(axis + 1) % 3] = b[(axis + 1) % 3] = s;
        a[(axis + 2) % 3] = b[(axis + 2) % 3] = t;
        a[axis] = -1;
        b[axis] = 1;
        edges.emplace_back(a, b);
      }
    }
  }
  return edges;
}

void expect_closed_genus(const IndexedMesh& m, int64_t genus) {
  MeshReport report;
  Result<IndexedMesh> valid = validate_mesh(m, {}, &report);
  ASSERT_TRUE(valid.is_ok()) << valid.status().message();
  EXPECT_EQ(report.faces_flipped, 0u) << "no fold-overs: the orientation stays consistent";
  EXPECT_EQ(report.topology.num_boundary_loops, 0u);
  EXPECT_EQ(report.topology.genus, genus);
}

// Over four retilings of the cube (seeds at four places; one retiling's edges come back by
// 0.12 L to 0.15 L, so one alone says little).
TEST(Sharpen, CubeEdgesComeBackAndFacesStayFlat) {
  const IndexedMesh cube = test::grid_cube(4);
  double rounded = 0, sharp = 0, flat = 0;
  int runs = 0;
  for (uint32_t seed : {0u, 5u, 17u, 40u}) {
    SCOPED_TRACE(seed);
    RetileOptions options;
    options.angle_bits = 8;
    options.seed_vertex = seed;
    options.edge_length = edge_length_for_triangles(cube, 1500);
    Result<RetileResult> r = retile(cube, options);
    ASSERT_TRUE(r.is_ok()) << r.status().message();
    const double L = r->edge_length;
    const IndexedMesh before = decoded_mesh(*r, 0, 0), after = decoded_mesh(*r, 0, kCode);
    rounded += edge_rms(before, cube_edges()) / L;
    sharp += edge_rms(after, cube_edges()) / L;
    // The vertices farther than L from every edge of the cube stay on its faces (within the
    // angles' quantization).
    for (const glm::dvec3& p : after.positions) {
      std::array<double, 3> a = {std::abs(p.x), std::abs(p.y), std::abs(p.z)};
      std::sort(a.begin(), a.end());
      if (std::hypot(1 - a[1], 1 - a[2]) > L) flat = std::max(flat, std::abs(a[2] - 1) / L);
    }
    expect_closed_genus(after, 0);
    ++runs;
  }
  rounded /= runs;
  sharp /= runs;
  EXPECT_GT(rounded, 0.2) << "the retiling rounds the edges";
  // Measured: 0.29 L rounded, 0.12 L sharpened on average (0.14 L with version 2's face splits;
  // faces two wide along the edges keep part of the rounding, and a few vertices next to the
  // corners stay inside).
  EXPECT_LT(sharp, 0.13) << "rounded by " << rounded << " L";
  EXPECT_LT(sharp, 0.55 * rounded) << "rounded by " << rounded << " L";
  EXPECT_LT(flat, 0.03);
  RecordProperty("sharp_edge_rms_over_L", std::to_string(sharp));
}

TEST(Sharpen, CylinderRimsComeBack) {
  const RetileResult r = retile_or_die(cylinder(96), 2000);
  const double L = r.edge_length;
  const IndexedMesh before = decoded_mesh(r, 0, 0), after = decoded_mesh(r, 0, kCode);
  std::vector<std::pair<glm::dvec3, glm::dvec3>> rims;
  for (int s = 0; s < 96; ++s) {
    const double a = 2 * M_PI * s / 96, b = 2 * M_PI * (s + 1) / 96;
    for (double z : {-1.0, 1.0}) {
      rims.emplace_back(glm::dvec3(std::cos(a), std::sin(a), z),
                        glm::dvec3(std::cos(b), std::sin(b), z));
    }
  }
  const double rounded = edge_rms(before, rims);
  const double sharp = edge_rms(after, rims);
  // Measured: 0.28 L rounded, 0.11 L sharpened (0.20 L with version 2's two face-split
  // passes, which left gaps between the split faces along the rims).
  EXPECT_LT(sharp, 0.50 * rounded) << "rounded by " << rounded / L << " L";
  EXPECT_LT(sharp, 0.15 * L) << "rounded by " << rounded / L << " L";
  // The caps stay flat.
  for (const glm::dvec3& p : after.positions) {
    if (p.x * p.x + p.y * p.y < 0.8) {
      EXPECT_NEAR(std::abs(p.z), 1.0, 0.05 * L);
    }
  }
  expect_closed_genus(after, 0);
  RecordProperty("rim_rms_over_L", std::to_string(sharp / L));
  RecordProperty("rounded_rim_rms_over_L", std::to_string(rounded / L));
}

TEST(Sharpen, KeepsTheGenusOfATorusAndLeavesItSmooth) {
  const RetileResult r = retile_or_die(test::torus(40, 20), 1500);
  const IndexedMesh after = decoded_mesh(r, 0, kCode);
  expect_closed_genus(after, 1);
  SharpenStats stats;
  IndexedMesh m = without_holes(r);
  sharpen_mesh(m.positions, m.triangles, kCode, &stats);
  // Measured: 22 chamfer faces over both passes, 18 faces cut (a crease cut is two faces).
  EXPECT_LT(stats.chamfer_faces, m.num_triangles() / 50) << "a smooth torus has few chamfer faces";
  EXPECT_LT(stats.split_faces, m.num_triangles() / 50) << "and few are cut";
}

TEST(Sharpen, DecoderAppliesTheHeadersThresholdBitForBit) {
  const RetileResult r = retile_or_die(test::grid_cube(4), 1200);
  const std::vector<uint8_t> file = encode_with(r, 20, kCode);
  Result<ContainerView> view = parse_container(file.data(), file.size());
  ASSERT_TRUE(view.is_ok());
  Result<SwingWrapperHeader> h =
      parse_swingwrapper_header(view->payload, view->payload_size, view->payload_size);
  ASSERT_TRUE(h.is_ok()) << h.status().message();
  EXPECT_EQ(h->sharpen, kCode);
  EXPECT_EQ(h->lift, 20);
  EXPECT_EQ(h->angle_bits, 8);
  Result<IndexedMesh> decoded = decode_swg(file);
  ASSERT_TRUE(decoded.is_ok()) << decoded.status().message();
  EXPECT_TRUE(same_mesh(*decoded, decoded_mesh(r, 20, kCode)));
  EXPECT_GT(decoded->num_triangles(), r.mesh.num_triangles());
  // Byte by byte: the same mesh once the last byte is in.
  StreamDecoder stream;
  for (uint8_t byte : file) ASSERT_TRUE(stream.feed(&byte, 1).is_ok());
  ASSERT_TRUE(stream.done());
  EXPECT_TRUE(same_mesh(stream.mesh(), *decoded));
  // Overrides: off gives the lifted M', on without a flag the default threshold.
  Result<IndexedMesh> off = decode_swg(file, {SharpenMode::kOff});
  ASSERT_TRUE(off.is_ok());
  EXPECT_TRUE(same_mesh(*off, decoded_mesh(r, 20, 0)));
  const std::vector<uint8_t> plain = encode_with(r, 20, 0);
  EXPECT_EQ(file.size(), plain.size() + 1) << "the flag costs one header byte";
  Result<IndexedMesh> on = decode_swg(plain, {SharpenMode::kOn});
  ASSERT_TRUE(on.is_ok());
  EXPECT_TRUE(same_mesh(*on, decoded_mesh(r, 20, kDefaultSharpenCode)));
}

TEST(Sharpen, FilesWithoutTheFlagDecodeAsBefore) {
  const RetileResult r = retile_or_die(test::grid_cube(4), 800);
  const std::vector<uint8_t> plain = encode_with(r, 0, 0);
  Result<IndexedMesh> decoded = decode_swg(plain);
  ASSERT_TRUE(decoded.is_ok());
  EXPECT_TRUE(same_mesh(*decoded, without_holes(r)));
}

TEST(Sharpen, FlagWithoutThresholdIsCorrupt) {
  const RetileResult r = retile_or_die(test::grid_cube(4), 800);
  std::vector<uint8_t> file = encode_with(r, 0, kCode);
  Result<ContainerView> view = parse_container(file.data(), file.size());
  ASSERT_TRUE(view.is_ok());
  // Threshold 0 with the flag set.
  std::vector<uint8_t> payload(view->payload, view->payload + view->payload_size);
  ASSERT_NE(payload[1] & 0x40, 0);
  payload[2] = 0;
  Result<SwingWrapperHeader> h =
      parse_swingwrapper_header(payload.data(), payload.size(), payload.size());
  ASSERT_FALSE(h.is_ok());
  EXPECT_EQ(h.status().code(), StatusCode::kCorruptData);
  // The flag alone, the header cut after it: truncated.
  Result<SwingWrapperHeader> cut = parse_swingwrapper_header(payload.data(), 2, payload.size());
  ASSERT_FALSE(cut.is_ok());
  EXPECT_EQ(cut.status().code(), StatusCode::kTruncated);
}

// A SwingWrapper file with `payload` in a container of format `version`.
std::vector<uint8_t> rewrap(const std::vector<uint8_t>& payload, uint8_t version) {
  return test::rewrap(ContainerMode::kSwingWrapper, payload, version);
}

using test::payload_of;

// Format version 2 read the sharpening byte as a threshold for two face-split passes; such files
// decode as they did, whatever the byte would mean as a plan.
TEST(Sharpen, VersionTwoFilesKeepTheirFaceSplits) {
  const RetileResult r = retile_or_die(test::grid_cube(4), 1200);
  constexpr uint8_t kVersionTwoCode = 66;  // 30 degrees there; here threshold 64, two creases
  const std::vector<uint8_t> payload = payload_of(encode_with(r, 20, kVersionTwoCode));
  Result<IndexedMesh> old_file = decode_swg(rewrap(payload, 2));
  ASSERT_TRUE(old_file.is_ok()) << old_file.status().message();
  IndexedMesh expected = without_holes(r);
  apply_lift(expected.positions, expected.triangles, 20);
  sharpen_face_splits(expected.positions, expected.triangles, kVersionTwoCode);
  EXPECT_TRUE(same_mesh(*old_file, expected));
  Result<IndexedMesh> new_file = decode_swg(rewrap(payload, kFormatVersion));
  ASSERT_TRUE(new_file.is_ok()) << new_file.status().message();
  EXPECT_TRUE(same_mesh(*new_file, decoded_mesh(r, 20, kVersionTwoCode)));
  EXPECT_FALSE(same_mesh(*new_file, *old_file)) << "the two sharpeners differ on a cube";
  // --sharpen on without a flag: each version's default.
  DecodeOptions on;
  on.sharpen = SharpenMode::kOn;
  const std::vector<uint8_t> plain = payload_of(encode_with(r, 20, 0));
  Result<IndexedMesh> old_on = decode_swg(rewrap(plain, 2), on);
  ASSERT_TRUE(old_on.is_ok());
  IndexedMesh old_default = without_holes(r);
  apply_lift(old_default.positions, old_default.triangles, 20);
  sharpen_face_splits(old_default.positions, old_default.triangles, kDefaultFaceSplitCode);
  EXPECT_TRUE(same_mesh(*old_on, old_default));
}

// From version 3 the byte's bits 3-7 are the threshold and bits 0-2 the plan: codes below 8
// have no threshold, and plans 5 to 7 do not exist.
TEST(Sharpen, PlanWithoutThresholdIsCorrupt) {
  const RetileResult r = retile_or_die(test::grid_cube(4), 800);
  const std::vector<uint8_t> flagged = payload_of(encode_with(r, 0, kCode));
  ASSERT_NE(flagged[1] & 0x40, 0);
  for (const uint8_t code :
       {uint8_t{2}, uint8_t{7},
        static_cast<uint8_t>(sharpen_code(64, SharpenPlan::kFaceSplits) + 1)}) {
    SCOPED_TRACE(static_cast<int>(code));
    std::vector<uint8_t> payload = flagged;
    payload[2] = code;
    Result<IndexedMesh> decoded = decode_swg(rewrap(payload, kFormatVersion));
    ASSERT_FALSE(decoded.is_ok());
    EXPECT_EQ(decoded.status().code(), StatusCode::kCorruptData);
    EXPECT_NE(decoded.status().message().find("sharpening code " + std::to_string(code) +
                                              " has no threshold or no plan"),
              std::string::npos)
        << decoded.status().message();
    // The same byte was a threshold in version 2.
    EXPECT_TRUE(decode_swg(rewrap(payload, 2)).is_ok());
    // The encoder refuses it too.
    SwingWrapperEncodeOptions options;
    options.sharpen = code;
    Result<std::vector<uint8_t>> encoded = encode_swingwrapper(r, options);
    EXPECT_EQ(encoded.status().code(), StatusCode::kInvalidArgument);
  }
}

TEST(Sharpen, DamagedFlaggedFilesFailCleanly) {
  const RetileResult r = retile_or_die(test::grid_cube(3), 500);
  const std::vector<uint8_t> file = encode_with(r, 10, kCode);
  for (size_t n = 0; n < file.size(); ++n) {
    EXPECT_FALSE(decode_swg(file.data(), n).is_ok()) << "prefix of " << n << " bytes";
  }
  for (size_t bit = 0; bit < 8 * std::min<size_t>(file.size(), 64); ++bit) {
    std::vector<uint8_t> damaged = file;
    damaged[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
    (void)decode_swg(damaged);  // must not crash; the CRC catches payload damage
  }
}

TEST(Sharpen, EncoderLeavesASmoothShapeAloneOrBetter) {
  const IndexedMesh sphere = test::sphere(4);
  const RetileResult r = retile_or_die(sphere, 600);
  Result<SurfaceProbe> sphere_probe = SurfaceProbe::build(sphere);
  ASSERT_TRUE(sphere_probe.is_ok()) << sphere_probe.status().message();
  const SharpenFit fit = fit_sharpen_code(*sphere_probe, without_holes(r));
  EXPECT_LE(fit.rms_after, fit.rms_before);
  const IndexedMesh box = test::grid_cube(4);
  Result<SurfaceProbe> box_probe = SurfaceProbe::build(box);
  ASSERT_TRUE(box_probe.is_ok());
  const SharpenFit cad = fit_sharpen_code(*box_probe, without_holes(retile_or_die(box, 1200)));
  EXPECT_NE(cad.code, 0) << "a cube gains from its edges";
  EXPECT_LT(cad.rms_after, 0.5 * cad.rms_before);
}

}  // namespace
}  // namespace sww
