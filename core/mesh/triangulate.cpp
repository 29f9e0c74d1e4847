// Fan or ear-clipping triangulation of one polygon, in 2D after dropping the axis along which
// the polygon's Newell normal is largest.
#include "mesh/triangulate.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace sww {
namespace {

// Newell's normal: robust for non-planar and non-convex polygons; its length is twice the area.
glm::dvec3 newell_normal(const std::vector<glm::dvec3>& positions,
                         const std::vector<uint32_t>& polygon) {
  glm::dvec3 normal(0.0);
  for (size_t i = 0; i < polygon.size(); ++i) {
    const glm::dvec3& a = positions[polygon[i]];
    const glm::dvec3& b = positions[polygon[(i + 1) % polygon.size()]];
    normal +=
        glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  return normal;
}

// Projects onto the coordinate plane most orthogonal to `normal`, so that the polygon runs
// counter-clockwise in 2D.
std::vector<glm::dvec2> project(const std::vector<glm::dvec3>& positions,
                                const std::vector<uint32_t>& polygon, const glm::dvec3& normal) {
  const glm::dvec3 n = glm::abs(normal);
  int drop = 2;
  if (n.x >= n.y && n.x >= n.z)
    drop = 0;
  else if (n.y >= n.z)
    drop = 1;
  const int u = (drop + 1) % 3;
  const int v = (drop + 2) % 3;
  const bool flip = normal[drop] < 0.0;
  std::vector<glm::dvec2> points;
  points.reserve(polygon.size());
  for (uint32_t index : polygon) {
    const glm::dvec3& p = positions[index];
    points.emplace_back(p[u], flip ? -p[v] : p[v]);
  }
  return points;
}

double cross(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

bool is_convex(const std::vector<glm::dvec2>& points) {
  for (size_t i = 0; i < points.size(); ++i) {
    const size_t j = (i + 1) % points.size();
    const size_t k = (i + 2) % points.size();
    if (cross(points[i], points[j], points[k]) < 0.0) return false;
  }
  return true;
}

// True when p lies inside or on the counter-clockwise triangle (a, b, c).
bool in_triangle(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b,
                 const glm::dvec2& c) {
  return cross(a, b, p) >= 0.0 && cross(b, c, p) >= 0.0 && cross(c, a, p) >= 0.0;
}

double perp_dot(const glm::dvec2& u, const glm::dvec2& v) {
  return u.x * v.y - u.y * v.x;
}

// Where a direction d from an ear's vertex runs, relative to the ear's angle there between the
// sides `first` and `second` (counter-clockwise, less than a half turn apart).
enum class Heading { kOutside, kInside, kAlongFirst, kAlongSecond };

Heading heading(const glm::dvec2& d, const glm::dvec2& first, const glm::dvec2& second) {
  const double from_first = perp_dot(first, d), to_second = perp_dot(d, second);
  if (from_first > 0.0 && to_second > 0.0) return Heading::kInside;
  if (from_first == 0.0 && glm::dot(first, d) > 0.0) return Heading::kAlongFirst;
  if (to_second == 0.0 && glm::dot(second, d) > 0.0) return Heading::kAlongSecond;
  return Heading::kOutside;
}

// Whether the corner ring[i] is an ear: the triangle (a, b, c) it makes with its neighbours is
// counter-clockwise and lies inside what is left of the polygon.
//
// A corner elsewhere in the ring at the position of a, b or c (a polygon that touches itself
// there) blocks the ear when one of its two edges enters the ear's angle at that position. When
// none does, the ear is inside unless both of its polygon edges a -> b and b -> c are doubled
// (another edge of the ring runs along them): crossing an undoubled one from outside adds 1 to
// the winding number, which is 0 or 1 all along, so the triangle's is 1. Both doubled is how a
// pinched polygon ends: two spikes joined at the pinch, of no area, whose corner between them
// looks like an ear:
//
//        c            (a, b, c) is no ear: the ring is b c b' a, spikes b c and b' a
//        |
//    a - b = b'
//
// A spike itself (a and c at one position) is always clipped: its flat triangle removes it and
// changes no winding number.
bool is_ear(const std::vector<glm::dvec2>& points, const std::vector<size_t>& ring, size_t i) {
  const size_t n = ring.size();
  const glm::dvec2& a = points[ring[(i + n - 1) % n]];
  const glm::dvec2& b = points[ring[i]];
  const glm::dvec2& c = points[ring[(i + 1) % n]];
  if (a == c) return true;
  if (cross(a, b, c) <= 0.0) return false;
  bool ab_doubled = false, bc_doubled = false;
  for (size_t k = 0; k < n; ++k) {
    if (k == i || k == (i + 1) % n || k == (i + n - 1) % n) continue;
    const glm::dvec2& p = points[ring[k]];
    if (p != a && p != b && p != c) {
      if (in_triangle(p, a, b, c)) return false;
      continue;
    }
    for (const size_t m : {(k + n - 1) % n, (k + 1) % n}) {
      const glm::dvec2 d = points[ring[m]] - p;
      if (p == b) {
        const Heading h = heading(d, c - b, a - b);
        if (h == Heading::kInside) return false;
        bc_doubled = bc_doubled || h == Heading::kAlongFirst;
        ab_doubled = ab_doubled || h == Heading::kAlongSecond;
      } else if (p == a) {
        const Heading h = heading(d, b - a, c - a);
        if (h == Heading::kInside) return false;
        ab_doubled = ab_doubled || h == Heading::kAlongFirst;
      } else {
        const Heading h = heading(d, a - c, b - c);
        if (h == Heading::kInside) return false;
        bc_doubled = bc_doubled || h == Heading::kAlongSecond;
      }
    }
  }
  return !(ab_doubled && bc_doubled);
}

void fan(const std::vector<uint32_t>& polygon, const std::vector<size_t>& ring,
         std::vector<Triangle>& triangles) {
  for (size_t i = 1; i + 1 < ring.size(); ++i) {
    triangles.push_back({polygon[ring[0]], polygon[ring[i]], polygon[ring[i + 1]]});
  }
}

}  // namespace

bool triangulate_polygon(const std::vector<glm::dvec3>& positions,
                         const std::vector<uint32_t>& polygon, std::vector<Triangle>& triangles) {
  std::vector<size_t> ring(polygon.size());
  for (size_t i = 0; i < ring.size(); ++i) ring[i] = i;
  const glm::dvec3 normal = newell_normal(positions, polygon);
  if (polygon.size() == 3) {
    fan(polygon, ring, triangles);
    return true;
  }
  if (!(glm::dot(normal, normal) > 0.0) || polygon.size() > kMaxEarClipCorners) {
    fan(polygon, ring, triangles);
    return false;
  }
  const std::vector<glm::dvec2> points = project(positions, polygon, normal);
  if (is_convex(points)) {
    fan(polygon, ring, triangles);
    return true;
  }
  // Clip ears until a triangle remains; a full pass without an ear means the polygon is not
  // simple, and the remainder is fanned.
  size_t i = 0;
  size_t since_last_ear = 0;
  while (ring.size() > 3 && since_last_ear < ring.size()) {
    if (is_ear(points, ring, i)) {
      const size_t n = ring.size();
      triangles.push_back(
          {polygon[ring[(i + n - 1) % n]], polygon[ring[i]], polygon[ring[(i + 1) % n]]});
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
      if (i >= ring.size()) i = 0;
      since_last_ear = 0;
    } else {
      i = (i + 1) % ring.size();
      ++since_last_ear;
    }
  }
  const bool clipped = ring.size() == 3;
  fan(polygon, ring, triangles);
  return clipped;
}

}  // namespace sww
