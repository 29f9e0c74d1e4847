// CAD-like shapes (see cad_shapes.h).
#include "cad_shapes.h"

#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <vector>

namespace sww::assets {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Orients every triangle of a convex solid outwards (its normal away from the origin, which
// must lie inside).
void orient_outwards(IndexedMesh* mesh) {
  for (Triangle& t : mesh->triangles) {
    const glm::dvec3 a = mesh->positions[t[0]], b = mesh->positions[t[1]],
                     c = mesh->positions[t[2]];
    if (glm::dot(glm::cross(b - a, c - a), a + b + c) < 0) std::swap(t[1], t[2]);
  }
}

uint32_t add(IndexedMesh* mesh, const glm::dvec3& p) {
  mesh->positions.push_back(p);
  return static_cast<uint32_t>(mesh->positions.size() - 1);
}

}  // namespace

IndexedMesh make_holed_plate(uint32_t nx, uint32_t ny, uint32_t hole_segments, double hole_radius,
                             double thickness) {
  IndexedMesh mesh;
  const uint32_t n = hole_segments;
  // Corner vertices of the cell grid, top and bottom.
  std::vector<uint32_t> top((nx + 1) * (ny + 1)), bottom((nx + 1) * (ny + 1));
  auto grid = [&](uint32_t i, uint32_t j) { return i + j * (nx + 1); };
  for (uint32_t j = 0; j <= ny; ++j) {
    for (uint32_t i = 0; i <= nx; ++i) {
      top[grid(i, j)] = add(&mesh, {double(i), double(j), thickness});
      bottom[grid(i, j)] = add(&mesh, {double(i), double(j), 0.0});
    }
  }
  for (uint32_t cj = 0; cj < ny; ++cj) {
    for (uint32_t ci = 0; ci < nx; ++ci) {
      // The cell's corners counter-clockwise from (ci, cj), at angles -135, -45, 45, 135
      // degrees around its centre, and the rim points between them.
      const std::array<uint32_t, 4> corner_ids = {grid(ci, cj), grid(ci + 1, cj),
                                                  grid(ci + 1, cj + 1), grid(ci, cj + 1)};
      const glm::dvec2 centre(ci + 0.5, cj + 0.5);
      std::vector<uint32_t> rim_top(n), rim_bottom(n);
      std::vector<double> rim_angle(n + 1);
      for (uint32_t k = 0; k <= n; ++k) rim_angle[k] = -0.75 * kPi + (k + 0.5) * 2 * kPi / n;
      for (uint32_t k = 0; k < n; ++k) {
        const double x = centre.x + hole_radius * std::cos(rim_angle[k]);
        const double y = centre.y + hole_radius * std::sin(rim_angle[k]);
        rim_top[k] = add(&mesh, {x, y, thickness});
        rim_bottom[k] = add(&mesh, {x, y, 0.0});
      }
      // Top and bottom: merge the corner loop and the rim by angle (4 + n triangles each).
      // Corner c fans to the rim points within 45 degrees of its own direction, so that every
      // rim segment it reaches faces it (the rim is visible from a corner up to
      // acos(radius / 0.707) > 45 degrees either way); the triangle between two corners stands
      // on the rim point at their edge's midpoint direction.
      uint32_t c = 0, r = 0;
      while (c < 4 || r < n) {
        const double next_corner = -0.75 * kPi + (c + 0.5) * 0.5 * kPi;
        const uint32_t corner = corner_ids[c % 4];
        if (r < n && (c == 4 || rim_angle[r + 1] <= next_corner)) {
          mesh.triangles.push_back({top[corner], rim_top[(r + 1) % n], rim_top[r]});
          mesh.triangles.push_back({bottom[corner], rim_bottom[r], rim_bottom[(r + 1) % n]});
          ++r;
        } else {
          const uint32_t next = corner_ids[(c + 1) % 4];
          mesh.triangles.push_back({top[corner], top[next], rim_top[r % n]});
          mesh.triangles.push_back({bottom[corner], rim_bottom[r % n], bottom[next]});
          ++c;
        }
      }
      // The hole's wall, facing its axis.
      for (uint32_t k = 0; k < n; ++k) {
        const uint32_t k1 = (k + 1) % n;
        mesh.triangles.push_back({rim_bottom[k], rim_top[k], rim_top[k1]});
        mesh.triangles.push_back({rim_bottom[k], rim_top[k1], rim_bottom[k1]});
      }
    }
  }
  // The outer walls: around the border counter-clockwise seen from above, facing outwards.
  std::vector<uint32_t> border;
  for (uint32_t i = 0; i < nx; ++i) border.push_back(grid(i, 0));
  for (uint32_t j = 0; j < ny; ++j) border.push_back(grid(nx, j));
  for (uint32_t i = nx; i > 0; --i) border.push_back(grid(i, ny));
  for (uint32_t j = ny; j > 0; --j) border.push_back(grid(0, j));
  for (size_t k = 0; k < border.size(); ++k) {
    const uint32_t a = border[k], b = border[(k + 1) % border.size()];
    mesh.triangles.push_back({bottom[a], bottom[b], top[b]});
    mesh.triangles.push_back({bottom[a], top[b], top[a]});
  }
  return mesh;
}

IndexedMesh make_fan_cylinder(uint32_t segments, double height) {
  IndexedMesh mesh;
  const uint32_t top_centre = add(&mesh, {0, 0, 0.5 * height});
  const uint32_t bottom_centre = add(&mesh, {0, 0, -0.5 * height});
  std::vector<uint32_t> top(segments), bottom(segments);
  for (uint32_t k = 0; k < segments; ++k) {
    const double a = 2 * kPi * k / segments;
    top[k] = add(&mesh, {std::cos(a), std::sin(a), 0.5 * height});
    bottom[k] = add(&mesh, {std::cos(a), std::sin(a), -0.5 * height});
  }
  for (uint32_t k = 0; k < segments; ++k) {
    const uint32_t k1 = (k + 1) % segments;
    mesh.triangles.push_back({top_centre, top[k], top[k1]});
    mesh.triangles.push_back({bottom_centre, bottom[k1], bottom[k]});
    mesh.triangles.push_back({bottom[k], bottom[k1], top[k1]});
    mesh.triangles.push_back({bottom[k], top[k1], top[k]});
  }
  orient_outwards(&mesh);
  return mesh;
}

IndexedMesh make_chamfered_box(double chamfer) {
  IndexedMesh mesh;
  const double in = 1 - chamfer;
  // point[corner][axis]: the corner's point on the face perpendicular to `axis`; corner bits
  // give the signs of x, y, z.
  std::array<std::array<uint32_t, 3>, 8> point{};
  auto sign = [](uint32_t corner, int axis) { return (corner >> axis) & 1 ? 1.0 : -1.0; };
  for (uint32_t c = 0; c < 8; ++c) {
    for (int axis = 0; axis < 3; ++axis) {
      glm::dvec3 p;
      for (int k = 0; k < 3; ++k) p[k] = sign(c, k) * (k == axis ? 1.0 : in);
      point[c][static_cast<size_t>(axis)] = add(&mesh, p);
    }
  }
  auto quad = [&](uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
    mesh.triangles.push_back({a, b, c});
    mesh.triangles.push_back({a, c, d});
  };
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const auto ax = static_cast<size_t>(axis);
    for (uint32_t s = 0; s < 2; ++s) {
      // The face perpendicular to `axis` on side s: its four corners in a cycle over (u, v).
      auto corner = [&](uint32_t bu, uint32_t bv) { return (s << axis) | (bu << u) | (bv << v); };
      quad(point[corner(0, 0)][ax], point[corner(1, 0)][ax], point[corner(1, 1)][ax],
           point[corner(0, 1)][ax]);
    }
    // The four chamfers along `axis`: between the faces perpendicular to u and v.
    for (uint32_t bu = 0; bu < 2; ++bu) {
      for (uint32_t bv = 0; bv < 2; ++bv) {
        const uint32_t c0 = (bu << u) | (bv << v), c1 = c0 | (1u << axis);
        quad(point[c0][static_cast<size_t>(u)], point[c1][static_cast<size_t>(u)],
             point[c1][static_cast<size_t>(v)], point[c0][static_cast<size_t>(v)]);
      }
    }
  }
  for (uint32_t c = 0; c < 8; ++c)
    mesh.triangles.push_back({point[c][0], point[c][1], point[c][2]});
  orient_outwards(&mesh);
  return mesh;
}

IndexedMesh make_sliver_slab(uint32_t segments, double thickness) {
  // The outline counter-clockwise from the fan's corner: (-1, -1), the arc from (0, -1) round
  // to (0, 1), then (-1, 1).
  std::vector<glm::dvec2> outline{{-1.0, -1.0}};
  for (uint32_t k = 0; k <= segments; ++k) {
    const double a = -0.5 * kPi + kPi * k / segments;
    outline.emplace_back(std::cos(a), std::sin(a));
  }
  outline.emplace_back(-1.0, 1.0);
  IndexedMesh mesh;
  std::vector<uint32_t> top, bottom;
  for (const glm::dvec2& p : outline) {
    top.push_back(add(&mesh, {p.x, p.y, 0.5 * thickness}));
    bottom.push_back(add(&mesh, {p.x, p.y, -0.5 * thickness}));
  }
  const size_t n = outline.size();
  for (size_t i = 1; i + 1 < n; ++i) {
    mesh.triangles.push_back({top[0], top[i], top[i + 1]});
    mesh.triangles.push_back({bottom[0], bottom[i + 1], bottom[i]});
  }
  for (size_t i = 0; i < n; ++i) {
    const size_t j = (i + 1) % n;
    mesh.triangles.push_back({bottom[i], bottom[j], top[j]});
    mesh.triangles.push_back({bottom[i], top[j], top[i]});
  }
  orient_outwards(&mesh);
  return mesh;
}

IndexedMesh make_hole_bracket(double cell) {
  constexpr int kNx = 12, kNy = 8, kNz = 6;
  // The filled cells: the base (y = 0) and the upright (x = 0), minus the holes, which keep a
  // wall of at least one cell around them so that no two cells meet along an edge alone.
  auto filled = [](int x, int y, int z) {
    if (x < 0 || y < 0 || z < 0 || x >= kNx || y >= kNy || z >= kNz) return false;
    if (y > 0 && x > 0) return false;
    const bool hole_z = z == 2 || z == 3;
    if (y == 0 && hole_z && (x == 4 || x == 5 || x == 8 || x == 9)) return false;
    if (x == 0 && hole_z && (y == 2 || y == 3 || y == 5 || y == 6)) return false;
    return true;
  };
  IndexedMesh mesh;
  std::vector<uint32_t> index((kNx + 1) * (kNy + 1) * (kNz + 1), UINT32_MAX);
  auto vertex = [&](const std::array<int, 3>& g) {
    uint32_t& at = index[static_cast<size_t>((g[0] * (kNy + 1) + g[1]) * (kNz + 1) + g[2])];
    if (at == UINT32_MAX) at = add(&mesh, glm::dvec3(g[0], g[1], g[2]) * cell);
    return at;
  };
  for (int x = 0; x < kNx; ++x) {
    for (int y = 0; y < kNy; ++y) {
      for (int z = 0; z < kNz; ++z) {
        if (!filled(x, y, z)) continue;
        for (size_t axis = 0; axis < 3; ++axis) {
          for (int side = 0; side < 2; ++side) {
            std::array<int, 3> n = {x, y, z};
            n[axis] += side == 0 ? -1 : 1;
            if (filled(n[0], n[1], n[2])) continue;
            // The face's corners in the (u, v) plane, u x v along +axis: counter-clockwise
            // seen from outside on the + side, reversed on the - side.
            const size_t u = (axis + 1) % 3, v = (axis + 2) % 3;
            std::array<uint32_t, 4> q{};
            constexpr int kDu[4] = {0, 1, 1, 0}, kDv[4] = {0, 0, 1, 1};
            for (size_t c = 0; c < 4; ++c) {
              std::array<int, 3> g = {x, y, z};
              g[axis] += side;
              g[u] += kDu[c];
              g[v] += kDv[c];
              q[c] = vertex(g);
            }
            if (side == 1) {
              mesh.triangles.push_back({q[0], q[1], q[2]});
              mesh.triangles.push_back({q[0], q[2], q[3]});
            } else {
              mesh.triangles.push_back({q[0], q[2], q[1]});
              mesh.triangles.push_back({q[0], q[3], q[2]});
            }
          }
        }
      }
    }
  }
  return mesh;
}

}  // namespace sww::assets
