// Shapes for the test assets: parametric torus, voxel plates smoothed by Catmull-Clark,
// icospheres with holes, a Moebius strip (see asset_shapes.h).
#include "asset_shapes.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <map>
#include <tuple>
#include <utility>

namespace sww::assets {
namespace {

constexpr double kPi = 3.14159265358979323846;

using EdgeKey = std::pair<uint32_t, uint32_t>;

EdgeKey edge_key(uint32_t a, uint32_t b) {
  return {std::min(a, b), std::max(a, b)};
}

}  // namespace

IndexedMesh make_torus(double major_radius, double minor_radius, uint32_t segments_major,
                       uint32_t segments_minor) {
  IndexedMesh mesh;
  for (uint32_t i = 0; i < segments_major; ++i) {
    const double u = 2.0 * kPi * i / segments_major;
    for (uint32_t j = 0; j < segments_minor; ++j) {
      const double v = 2.0 * kPi * j / segments_minor;
      const double ring = major_radius + minor_radius * std::cos(v);
      mesh.positions.push_back(
          {ring * std::cos(u), ring * std::sin(u), minor_radius * std::sin(v)});
    }
  }
  auto id = [&](uint32_t i, uint32_t j) {
    return (i % segments_major) * segments_minor + j % segments_minor;
  };
  // (i, j) -> (i+1, j) -> (i+1, j+1) -> (i, j+1) runs counter-clockwise seen from outside.
  for (uint32_t i = 0; i < segments_major; ++i) {
    for (uint32_t j = 0; j < segments_minor; ++j) {
      mesh.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      mesh.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  return mesh;
}

QuadMesh make_voxel_plate(uint32_t genus) {
  const int nx = static_cast<int>(2 * genus + 1);
  const int ny = 3;
  auto filled = [&](int x, int y, int z) {
    if (x < 0 || x >= nx || y < 0 || y >= ny || z != 0) return false;
    return !(y == 1 && x % 2 == 1);  // the holes
  };
  QuadMesh mesh;
  std::map<std::tuple<int, int, int>, uint32_t> lattice;
  auto vertex = [&](const std::array<int, 3>& p) {
    auto [it, inserted] = lattice.try_emplace({p[0], p[1], p[2]}, 0u);
    if (inserted) {
      it->second = static_cast<uint32_t>(mesh.positions.size());
      mesh.positions.push_back({p[0], p[1], p[2]});
    }
    return it->second;
  };
  // A cube face towards an empty neighbour, along axis a: the other two axes b, c are cyclic
  // (e_b x e_c = e_a), so corners 0, e_b, e_b + e_c, e_c run counter-clockwise seen from +a.
  for (int x = 0; x < nx; ++x) {
    for (int y = 0; y < ny; ++y) {
      if (!filled(x, y, 0)) continue;
      for (int a = 0; a < 3; ++a) {
        for (int side = 0; side < 2; ++side) {
          std::array<int, 3> n = {x, y, 0};
          n[static_cast<size_t>(a)] += side == 1 ? 1 : -1;
          if (filled(n[0], n[1], n[2])) continue;
          const auto b = static_cast<size_t>((a + 1) % 3);
          const auto c = static_cast<size_t>((a + 2) % 3);
          std::array<int, 3> p0 = {x, y, 0};
          p0[static_cast<size_t>(a)] += side;
          std::array<int, 3> p1 = p0, p2 = p0, p3 = p0;
          p1[b] += 1;
          p2[b] += 1;
          p2[c] += 1;
          p3[c] += 1;
          if (side == 1) {
            mesh.quads.push_back({vertex(p0), vertex(p1), vertex(p2), vertex(p3)});
          } else {
            mesh.quads.push_back({vertex(p0), vertex(p3), vertex(p2), vertex(p1)});
          }
        }
      }
    }
  }
  return mesh;
}

QuadMesh catmull_clark(const QuadMesh& mesh) {
  const auto num_vertices = static_cast<uint32_t>(mesh.positions.size());
  // Edges, numbered in order of first appearance, with their two faces.
  std::map<EdgeKey, uint32_t> edge_index;
  std::vector<EdgeKey> edges;
  std::vector<std::array<uint32_t, 2>> edge_faces;
  std::vector<std::array<uint32_t, 4>> quad_edges(mesh.quads.size());
  for (uint32_t f = 0; f < mesh.quads.size(); ++f) {
    for (uint32_t i = 0; i < 4; ++i) {
      const EdgeKey key = edge_key(mesh.quads[f][i], mesh.quads[f][(i + 1) % 4]);
      auto [it, inserted] = edge_index.try_emplace(key, static_cast<uint32_t>(edges.size()));
      if (inserted) {
        edges.push_back(key);
        edge_faces.push_back({f, f});
      } else {
        edge_faces[it->second][1] = f;
      }
      quad_edges[f][i] = it->second;
    }
  }
  const auto num_edges = static_cast<uint32_t>(edges.size());
  QuadMesh out;
  out.positions.resize(num_vertices + num_edges + mesh.quads.size());
  // Face points.
  std::vector<glm::dvec3> face_point(mesh.quads.size());
  for (size_t f = 0; f < mesh.quads.size(); ++f) {
    glm::dvec3 sum(0.0);
    for (uint32_t v : mesh.quads[f]) sum += mesh.positions[v];
    face_point[f] = sum * 0.25;
    out.positions[num_vertices + num_edges + f] = face_point[f];
  }
  // Edge points: the average of the edge's ends and its two face points.
  for (uint32_t e = 0; e < num_edges; ++e) {
    out.positions[num_vertices + e] =
        (mesh.positions[edges[e].first] + mesh.positions[edges[e].second] +
         face_point[edge_faces[e][0]] + face_point[edge_faces[e][1]]) *
        0.25;
  }
  // Vertex points: (Q + 2R + (n - 3) P) / n with Q the mean face point, R the mean edge midpoint.
  std::vector<glm::dvec3> face_sum(num_vertices, glm::dvec3(0.0));
  std::vector<glm::dvec3> mid_sum(num_vertices, glm::dvec3(0.0));
  std::vector<uint32_t> valence(num_vertices, 0);
  for (size_t f = 0; f < mesh.quads.size(); ++f) {
    for (uint32_t v : mesh.quads[f]) face_sum[v] += face_point[f];
  }
  for (const EdgeKey& e : edges) {
    const glm::dvec3 mid = (mesh.positions[e.first] + mesh.positions[e.second]) * 0.5;
    mid_sum[e.first] += mid;
    mid_sum[e.second] += mid;
    ++valence[e.first];
    ++valence[e.second];
  }
  for (uint32_t v = 0; v < num_vertices; ++v) {
    const double n = valence[v];
    out.positions[v] = (face_sum[v] / n + 2.0 * mid_sum[v] / n + (n - 3.0) * mesh.positions[v]) / n;
  }
  // Each quad v0 v1 v2 v3 becomes (v_i, edge i, face, edge i-1), keeping the orientation.
  for (uint32_t f = 0; f < mesh.quads.size(); ++f) {
    const uint32_t center = num_vertices + num_edges + f;
    for (uint32_t i = 0; i < 4; ++i) {
      out.quads.push_back({mesh.quads[f][i], num_vertices + quad_edges[f][i], center,
                           num_vertices + quad_edges[f][(i + 3) % 4]});
    }
  }
  return out;
}

IndexedMesh triangulate(const QuadMesh& mesh) {
  IndexedMesh out;
  out.positions = mesh.positions;
  for (const auto& q : mesh.quads) {
    const double d02 = glm::distance(mesh.positions[q[0]], mesh.positions[q[2]]);
    const double d13 = glm::distance(mesh.positions[q[1]], mesh.positions[q[3]]);
    if (d02 <= d13) {
      out.triangles.push_back({q[0], q[1], q[2]});
      out.triangles.push_back({q[0], q[2], q[3]});
    } else {
      out.triangles.push_back({q[0], q[1], q[3]});
      out.triangles.push_back({q[1], q[2], q[3]});
    }
  }
  return out;
}

IndexedMesh make_genus_surface(uint32_t genus, uint32_t levels, double scale) {
  QuadMesh mesh = make_voxel_plate(genus);
  for (uint32_t i = 0; i < levels; ++i) mesh = catmull_clark(mesh);
  const glm::dvec3 center(static_cast<double>(2 * genus + 1) / 2.0, 1.5, 0.5);
  for (glm::dvec3& p : mesh.positions) p = (p - center) * scale;
  return triangulate(mesh);
}

IndexedMesh make_icosphere(uint32_t levels, double radius, const glm::dvec3& center) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  IndexedMesh mesh;
  mesh.positions = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                    {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  mesh.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                    {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                    {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                    {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (uint32_t level = 0; level < levels; ++level) {
    std::map<EdgeKey, uint32_t> midpoints;
    auto midpoint = [&](uint32_t a, uint32_t b) {
      auto [it, inserted] = midpoints.try_emplace(edge_key(a, b), 0u);
      if (inserted) {
        it->second = static_cast<uint32_t>(mesh.positions.size());
        mesh.positions.push_back((mesh.positions[a] + mesh.positions[b]) * 0.5);
      }
      return it->second;
    };
    std::vector<Triangle> finer;
    finer.reserve(mesh.triangles.size() * 4);
    for (const Triangle& f : mesh.triangles) {
      const uint32_t ab = midpoint(f[0], f[1]);
      const uint32_t bc = midpoint(f[1], f[2]);
      const uint32_t ca = midpoint(f[2], f[0]);
      finer.push_back({f[0], ab, ca});
      finer.push_back({f[1], bc, ab});
      finer.push_back({f[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    mesh.triangles = std::move(finer);
  }
  for (glm::dvec3& p : mesh.positions) p = center + glm::normalize(p) * radius;
  return mesh;
}

IndexedMesh cut_holes(const IndexedMesh& sphere, const glm::dvec3& center,
                      const std::vector<glm::dvec3>& directions, double hole_angle_rad) {
  const double min_cos = std::cos(hole_angle_rad);
  std::vector<bool> in_hole(sphere.positions.size(), false);
  for (size_t v = 0; v < sphere.positions.size(); ++v) {
    const glm::dvec3 n = glm::normalize(sphere.positions[v] - center);
    for (const glm::dvec3& d : directions) {
      if (glm::dot(n, glm::normalize(d)) > min_cos) in_hole[v] = true;
    }
  }
  IndexedMesh out;
  std::vector<uint32_t> remap(sphere.positions.size(), UINT32_MAX);
  for (const Triangle& t : sphere.triangles) {
    if (in_hole[t[0]] || in_hole[t[1]] || in_hole[t[2]]) continue;
    Triangle kept;
    for (size_t k = 0; k < 3; ++k) {
      if (remap[t[k]] == UINT32_MAX) {
        remap[t[k]] = static_cast<uint32_t>(out.positions.size());
        out.positions.push_back(sphere.positions[t[k]]);
      }
      kept[k] = remap[t[k]];
    }
    out.triangles.push_back(kept);
  }
  return out;
}

IndexedMesh merge(const IndexedMesh& a, const IndexedMesh& b) {
  IndexedMesh out = a;
  const auto offset = static_cast<uint32_t>(a.positions.size());
  out.positions.insert(out.positions.end(), b.positions.begin(), b.positions.end());
  for (const Triangle& t : b.triangles) {
    out.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  }
  return out;
}

IndexedMesh make_moebius(uint32_t segments, double half_width) {
  IndexedMesh mesh;
  // Across-strip offset turns by half a turn over the loop: vertex 2i is one edge, 2i + 1 the
  // other, and the last quad joins edge one to edge two.
  for (uint32_t i = 0; i < segments; ++i) {
    const double t = 2.0 * kPi * i / segments;
    const glm::dvec3 c(std::cos(t), std::sin(t), 0.0);
    const glm::dvec3 across =
        half_width * (std::cos(t / 2.0) * c + std::sin(t / 2.0) * glm::dvec3(0, 0, 1));
    mesh.positions.push_back(c + across);
    mesh.positions.push_back(c - across);
  }
  for (uint32_t i = 0; i < segments; ++i) {
    const uint32_t a = 2 * i, b = 2 * i + 1;
    const bool last = i + 1 == segments;
    const uint32_t c = last ? 0 : 2 * i + 3;  // the twist swaps the two edges
    const uint32_t d = last ? 1 : 2 * i + 2;
    mesh.triangles.push_back({a, b, c});
    mesh.triangles.push_back({a, c, d});
  }
  return mesh;
}

}  // namespace sww::assets
