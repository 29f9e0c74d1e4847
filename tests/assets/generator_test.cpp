// Tests of the asset generator: the topology of each generated mesh (genus, boundary loops,
// components through the corner table and V - E + F), its smoothness and triangle quality,
// that the broken meshes are broken as named, and that assets/ holds exactly what the
// generator writes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <map>
#include <string>
#include <utility>

#include "asset_files.h"
#include "asset_shapes.h"
#include "asset_topology.h"
#include "common/file_io.h"
#include "support/test_support.h"

namespace sww::assets {
namespace {

const IndexedMesh& mesh_named(const std::string& path) {
  static const std::vector<AssetMesh> meshes = asset_meshes();
  for (const AssetMesh& m : meshes) {
    if (m.path == path) return m.mesh;
  }
  ADD_FAILURE() << "no asset mesh " << path;
  static const IndexedMesh empty;
  return empty;
}

struct Expected {
  const char* path;
  int64_t genus;
  uint32_t boundary_loops;
  uint32_t components;
};

TEST(AssetTopology, GeneratedMeshesHaveTheirTopology) {
  const Expected expected[] = {{"torus_g1.obj", 1, 0, 1},
                               {"torus_g2.obj", 2, 0, 1},
                               {"torus_g3.obj", 3, 0, 1},
                               {"sphere_3holes.obj", 0, 3, 1},
                               {"two_spheres.obj", 0, 0, 2},
                               {"cad/plate_g20.obj", 20, 0, 1},
                               {"cad/thin_plate_g12.obj", 12, 0, 1},
                               {"cad/plate_g22.obj", 22, 0, 1},
                               {"cad/fan_cylinder.obj", 0, 0, 1},
                               {"cad/chamfered_box.obj", 0, 0, 1},
                               {"cad/torus_chain.obj", 3, 0, 3},
                               {"cad/torus_chain_g10.obj", 10, 0, 10},
                               {"cad/lattice_g16.obj", 16, 0, 1},
                               {"cad/sliver_slab.obj", 0, 0, 1},
                               {"cad/bracket_g4.obj", 4, 0, 1}};
  for (const Expected& e : expected) {
    Result<TopologySummary> t = summarize_topology(mesh_named(e.path));
    ASSERT_TRUE(t.is_ok()) << e.path << ": " << t.status().message();
    EXPECT_EQ(t->genus, e.genus) << e.path;
    EXPECT_EQ(t->boundary_loops, e.boundary_loops) << e.path;
    EXPECT_EQ(t->components, e.components) << e.path;
    EXPECT_EQ(t->non_manifold_vertices, 0u) << e.path;
    EXPECT_EQ(t->euler_characteristic,
              2 * int64_t{e.components} - 2 * e.genus - int64_t{e.boundary_loops})
        << e.path;
  }
}

TEST(AssetTopology, SummaryOfTinyMeshes) {
  IndexedMesh triangle;
  triangle.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 5, 5}};  // one unused vertex
  triangle.triangles = {{0, 1, 2}};
  Result<TopologySummary> t = summarize_topology(triangle);
  ASSERT_TRUE(t.is_ok());
  EXPECT_EQ(t->vertices, 3u);
  EXPECT_EQ(t->edges, 3u);
  EXPECT_EQ(t->boundary_loops, 1u);
  EXPECT_EQ(t->genus, 0);
  Result<TopologySummary> torus = summarize_topology(make_torus(1.0, 0.3, 5, 3));
  ASSERT_TRUE(torus.is_ok());
  EXPECT_EQ(torus->euler_characteristic, 0);
  EXPECT_EQ(torus->genus, 1);
}

// Per edge shared by two faces, the dot product of their unit normals.
std::vector<double> normal_dots_across_edges(const IndexedMesh& mesh) {
  std::vector<glm::dvec3> normals;
  for (const Triangle& t : mesh.triangles) {
    const glm::dvec3 n = glm::cross(mesh.positions[t[1]] - mesh.positions[t[0]],
                                    mesh.positions[t[2]] - mesh.positions[t[0]]);
    normals.push_back(glm::length(n) > 0 ? glm::normalize(n) : n);
  }
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> edge_face;
  std::vector<double> dots;
  for (uint32_t f = 0; f < mesh.triangles.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = mesh.triangles[f][k], b = mesh.triangles[f][(k + 1) % 3];
      auto it = edge_face.find({b, a});
      if (it == edge_face.end()) {
        edge_face[{a, b}] = f;
      } else {
        dots.push_back(glm::dot(normals[f], normals[it->second]));
      }
    }
  }
  return dots;
}

// Smooth enough to be retiled: neighbouring normals within a few degrees, no slivers.
TEST(AssetQuality, ClosedSurfacesAreSmoothAndWellShaped) {
  for (const char* path :
       {"torus_g1.obj", "torus_g2.obj", "torus_g3.obj", "sphere_3holes.obj", "two_spheres.obj"}) {
    const IndexedMesh& mesh = mesh_named(path);
    double min_angle = 180.0;
    for (const Triangle& t : mesh.triangles) {
      const glm::dvec3 p[3] = {mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]]};
      for (int k = 0; k < 3; ++k) {
        const glm::dvec3 u = glm::normalize(p[(k + 1) % 3] - p[k]);
        const glm::dvec3 v = glm::normalize(p[(k + 2) % 3] - p[k]);
        min_angle = std::min(min_angle, std::acos(glm::dot(u, v)) * 180.0 / M_PI);
      }
    }
    double max_bend = 0.0;
    for (double c : normal_dots_across_edges(mesh))
      max_bend = std::max(max_bend, std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / M_PI);
    EXPECT_GT(min_angle, 20.0) << path;
    EXPECT_LT(max_bend, 25.0) << path;
    RecordProperty(std::string(path) + "_min_angle_deg", std::to_string(min_angle));
    RecordProperty(std::string(path) + "_max_bend_deg", std::to_string(max_bend));
  }
}

// The CAD-like shapes are real solids: no two faces across an edge fold back onto each other,
// and the plates' top faces cover the top once (their areas add up to the cells minus the
// holes' polygons; overlapping fans, which fold the surface, add more).
TEST(AssetQuality, CadShapesDoNotFoldOntoThemselves) {
  for (const char* path : {"cad/plate_g20.obj", "cad/thin_plate_g12.obj", "cad/plate_g22.obj",
                           "cad/lattice_g16.obj", "cad/fan_cylinder.obj", "cad/chamfered_box.obj",
                           "cad/sliver_slab.obj", "cad/bracket_g4.obj", "cad/torus_chain.obj"}) {
    const std::vector<double> dots = normal_dots_across_edges(mesh_named(path));
    const auto folds = std::count_if(dots.begin(), dots.end(), [](double c) { return c < -0.99; });
    EXPECT_EQ(folds, 0) << path;
  }
  struct Plate {
    const char* path;
    double cells, segments, radius, thickness;
  };
  for (const Plate& plate : {Plate{"cad/plate_g20.obj", 20, 16, 0.3, 0.15},
                             Plate{"cad/thin_plate_g12.obj", 12, 32, 0.4, 0.04},
                             Plate{"cad/plate_g22.obj", 22, 64, 0.3, 0.25},
                             Plate{"cad/lattice_g16.obj", 16, 24, 0.3, 0.6}}) {
    const IndexedMesh& mesh = mesh_named(plate.path);
    double top = 0;
    for (const Triangle& t : mesh.triangles) {
      const glm::dvec3 p[3] = {mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]]};
      if (p[0].z == plate.thickness && p[1].z == plate.thickness && p[2].z == plate.thickness)
        top += 0.5 * glm::length(glm::cross(p[1] - p[0], p[2] - p[0]));
    }
    const double hole =
        0.5 * plate.segments * plate.radius * plate.radius * std::sin(2 * M_PI / plate.segments);
    EXPECT_NEAR(top, plate.cells * (1 - hole), 1e-4) << plate.path;
  }
}

TEST(AssetBroken, BrokenMeshesAreBrokenAsNamed) {
  Result<TopologySummary> edge = summarize_topology(mesh_named("broken/nonmanifold_edge.obj"));
  ASSERT_FALSE(edge.is_ok());
  EXPECT_NE(edge.status().message().find("non-manifold edge (0, 1)"), std::string::npos);
  Result<TopologySummary> bowtie = summarize_topology(mesh_named("broken/bowtie_vertex.obj"));
  ASSERT_TRUE(bowtie.is_ok());
  EXPECT_EQ(bowtie->non_manifold_vertices, 1u);
  Result<TopologySummary> moebius = summarize_topology(mesh_named("broken/moebius.obj"));
  ASSERT_FALSE(moebius.is_ok());
  EXPECT_NE(moebius.status().message().find("inconsistent orientation"), std::string::npos);
}

TEST(AssetFiles, DeterministicAndRoundTripping) {
  const std::vector<AssetFile> first = asset_files();
  const std::vector<AssetFile> second = asset_files();
  ASSERT_EQ(first.size(), second.size());
  for (size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(first[i].path, second[i].path);
    EXPECT_EQ(first[i].contents, second[i].contents) << first[i].path;
    EXPECT_LT(first[i].contents.size(), 300u * 1024u) << first[i].path;
  }
  // Every printed coordinate reads back to the double it came from.
  const IndexedMesh& torus = mesh_named("torus_g1.obj");
  const std::string text = format_obj(torus, {});
  size_t line_start = 0;
  for (const glm::dvec3& p : torus.positions) {
    const size_t line_end = text.find('\n', line_start);
    const std::string line = text.substr(line_start, line_end - line_start);
    line_start = line_end + 1;
    double x = 0, y = 0, z = 0;
    ASSERT_EQ(std::sscanf(line.c_str(), "v %lf %lf %lf", &x, &y, &z), 3) << line;
    EXPECT_EQ(x, p.x);
    EXPECT_EQ(y, p.y);
    EXPECT_EQ(z, p.z);
  }
}

TEST(AssetFiles, AssetsFolderMatchesTheGenerator) {
  for (const AssetFile& file : asset_files()) {
    const std::filesystem::path path = test::assets_dir() / file.path;
    Result<std::vector<uint8_t>> bytes = read_file(path.string());
    ASSERT_TRUE(bytes.is_ok()) << bytes.status().message() << " (regenerate with sww_make_assets)";
    EXPECT_EQ(std::string(bytes->begin(), bytes->end()), file.contents)
        << path << " differs from what sww_make_assets writes; regenerate it";
  }
}

}  // namespace
}  // namespace sww::assets
