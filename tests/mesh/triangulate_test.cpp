// Polygon triangulation: n - 2 triangles that keep the polygon's orientation, cover its area
// once and form a disk bounded by the polygon's own edges, for convex, concave, pinched and
// tilted polygons; and the fan fallback for collinear, self-intersecting and very long ones.
#include "mesh/triangulate.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <map>
#include <random>
#include <utility>
#include <vector>

#include "mesh_test_util.h"

namespace sww {
namespace {

struct Polygon {
  std::vector<glm::dvec3> positions;
  std::vector<uint32_t> corners;
};

// A polygon in the plane z = 0 from 2D points, corners in the given order.
Polygon planar(const std::vector<glm::dvec2>& points) {
  Polygon p;
  for (const glm::dvec2& q : points) p.positions.emplace_back(q.x, q.y, 0.0);
  for (uint32_t i = 0; i < points.size(); ++i) p.corners.push_back(i);
  return p;
}

// The polygon with its positions rotated (a rigid motion, so areas stay) and its corners stored
// in a shuffled vertex array, so that indices differ from positions in the polygon.
Polygon tilted_and_shuffled(const Polygon& in) {
  const glm::dvec3 axis = glm::normalize(glm::dvec3(1, 2, 3));
  const double angle = 1.1;
  Polygon out;
  const size_t n = in.positions.size();
  out.positions.resize(n + 2, glm::dvec3(9, 9, 9));  // two unused vertices first
  for (size_t i = 0; i < n; ++i) {
    const glm::dvec3& v = in.positions[i];
    // Rodrigues' rotation.
    const glm::dvec3 r = v * std::cos(angle) + glm::cross(axis, v) * std::sin(angle) +
                         axis * glm::dot(axis, v) * (1 - std::cos(angle));
    const auto slot = static_cast<uint32_t>(n + 1 - i);  // reversed storage
    out.positions[slot] = r;
  }
  for (uint32_t c : in.corners) out.corners.push_back(static_cast<uint32_t>(n + 1 - c));
  return out;
}

Polygon reversed(Polygon p) {
  std::reverse(p.corners.begin(), p.corners.end());
  return p;
}

glm::dvec3 newell(const Polygon& p) {
  glm::dvec3 n(0.0);
  for (size_t i = 0; i < p.corners.size(); ++i) {
    const glm::dvec3& a = p.positions[p.corners[i]];
    const glm::dvec3& b = p.positions[p.corners[(i + 1) % p.corners.size()]];
    n += glm::cross(a, b);
  }
  return n;  // twice the vector area
}

glm::dvec3 triangle_normal(const Polygon& p, const Triangle& t) {
  return glm::cross(p.positions[t[1]] - p.positions[t[0]], p.positions[t[2]] - p.positions[t[0]]);
}

// The triangles are a triangulation of the polygon: n - 2 of them over its corners, each facing
// the polygon's way (or flat when `flat_allowed`), their areas summing to the polygon's, every
// polygon edge used once in its direction and every other edge twice, once each way (a disk).
::testing::AssertionResult triangulates(const Polygon& p, const std::vector<Triangle>& tris,
                                        bool flat_allowed = false) {
  const size_t n = p.corners.size();
  if (tris.size() != n - 2) {
    return ::testing::AssertionFailure() << tris.size() << " triangles for " << n << " corners";
  }
  const glm::dvec3 normal = newell(p);
  const double area = 0.5 * glm::length(normal);
  double sum = 0;
  std::map<std::pair<uint32_t, uint32_t>, int> edges;
  for (const Triangle& t : tris) {
    for (uint32_t v : t) {
      if (std::find(p.corners.begin(), p.corners.end(), v) == p.corners.end()) {
        return ::testing::AssertionFailure() << "vertex " << v << " is not a corner";
      }
    }
    const glm::dvec3 tn = triangle_normal(p, t);
    const double twice = glm::length(tn);
    sum += 0.5 * twice;
    const bool flat = twice <= 1e-12 * area;
    if (flat && !flat_allowed) {
      return ::testing::AssertionFailure()
             << "triangle (" << t[0] << ", " << t[1] << ", " << t[2] << ") is flat";
    }
    if (!flat && glm::dot(tn, normal) <= 0) {
      return ::testing::AssertionFailure()
             << "triangle (" << t[0] << ", " << t[1] << ", " << t[2] << ") is flipped";
    }
    for (int k = 0; k < 3; ++k) ++edges[{t[static_cast<size_t>(k)], t[(k + 1) % 3]}];
  }
  if (std::abs(sum - area) > 1e-9 * area) {
    return ::testing::AssertionFailure() << "triangles cover " << sum << ", polygon " << area;
  }
  for (size_t i = 0; i < n; ++i) {
    const std::pair<uint32_t, uint32_t> e = {p.corners[i], p.corners[(i + 1) % n]};
    if (edges[e] != 1) {
      return ::testing::AssertionFailure()
             << "polygon edge " << e.first << " -> " << e.second << " used " << edges[e];
    }
    edges.erase(e);
  }
  for (const auto& [e, count] : edges) {
    const auto back = edges.find({e.second, e.first});
    if (count != 1 || back == edges.end() || back->second != 1) {
      return ::testing::AssertionFailure()
             << "inner edge " << e.first << " -> " << e.second << " is not a shared diagonal";
    }
  }
  return ::testing::AssertionSuccess();
}

std::vector<Triangle> run(const Polygon& p, bool expect_simple = true) {
  std::vector<Triangle> tris;
  EXPECT_EQ(triangulate_polygon(p.positions, p.corners, tris), expect_simple);
  return tris;
}

// A concave "comb": a 5 x 1 bar with three unit teeth, 12 corners, counter-clockwise, area 8.
Polygon comb() {
  return planar({{0, 0},
                 {5, 0},
                 {5, 2},
                 {4, 2},
                 {4, 1},
                 {3, 1},
                 {3, 2},
                 {2, 2},
                 {2, 1},
                 {1, 1},
                 {1, 2},
                 {0, 2}});
}

// A concave saw: five teeth over a 6 x 1 base, no three corners on a line (so that rounding in
// a tilted plane cannot make a straight run look like an ear).
Polygon saw() {
  return planar({{0, 0}, {6, 0}, {6, 2}, {5, 1}, {4, 2.2}, {3, 1.1}, {2, 2.4}, {1, 0.9}, {0, 2}});
}

// A ten-pointed star, radii 1 and 0.4, counter-clockwise.
Polygon star() {
  std::vector<glm::dvec2> points;
  for (int i = 0; i < 20; ++i) {
    const double r = i % 2 == 0 ? 1.0 : 0.4, a = 3.14159265358979323846 * i / 10;
    points.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return planar(points);
}

TEST(Triangulate, TriangleIsKept) {
  const Polygon p = planar({{0, 0}, {1, 0}, {0, 1}});
  const std::vector<Triangle> tris = run(p);
  EXPECT_EQ(tris, (std::vector<Triangle>{{0, 1, 2}}));
}

TEST(Triangulate, ConvexPolygonsAreFanned) {
  const Polygon square = planar({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  EXPECT_EQ(run(square), (std::vector<Triangle>{{0, 1, 2}, {0, 2, 3}}));
  std::vector<glm::dvec2> circle;
  for (int i = 0; i < 9; ++i) circle.emplace_back(std::cos(i * 0.7), std::sin(i * 0.7));
  const Polygon nonagon = planar(circle);
  EXPECT_TRUE(triangulates(nonagon, run(nonagon)));
  EXPECT_TRUE(triangulates(reversed(nonagon), run(reversed(nonagon))));
  EXPECT_TRUE(triangulates(tilted_and_shuffled(nonagon), run(tilted_and_shuffled(nonagon))));
}

TEST(Triangulate, AppendsToTheTrianglesGiven) {
  const Polygon square = planar({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  std::vector<Triangle> tris = {{7, 8, 9}};
  EXPECT_TRUE(triangulate_polygon(square.positions, square.corners, tris));
  EXPECT_EQ(tris, (std::vector<Triangle>{{7, 8, 9}, {0, 1, 2}, {0, 2, 3}}));
}

TEST(Triangulate, ConcavePolygonsAreEarClipped) {
  // A fan from corner 0 of the comb would cross its teeth.
  const Polygon c = comb();
  EXPECT_DOUBLE_EQ(0.5 * glm::length(newell(c)), 8.0);
  EXPECT_TRUE(triangulates(c, run(c)));
  EXPECT_TRUE(triangulates(star(), run(star())));
  // Either orientation, any plane, any vertex numbering: the orientation is the polygon's.
  EXPECT_TRUE(triangulates(saw(), run(saw())));
  int variant = 0;
  for (const Polygon& p :
       {reversed(comb()), tilted_and_shuffled(saw()), reversed(tilted_and_shuffled(saw())),
        tilted_and_shuffled(star()), reversed(tilted_and_shuffled(star()))}) {
    EXPECT_TRUE(triangulates(p, run(p))) << "variant " << variant++;
  }
  // Concave at the first corner, where a fan would start.
  const Polygon dart = planar({{0, 0.5}, {-1, -1}, {2, 0.5}, {-1, 2}});
  EXPECT_TRUE(triangulates(dart, run(dart)));
}

// Two unit squares touching at the point (1, 1), which corners 2 and 6 share. Its six
// triangles cannot all have area: the squares hold only four (every corner is a square's
// corner), so two are flat, at the pinch. None may lie outside: the ear test once let corner 6
// through as the third corner of an "ear" (7, 2, 5) over the empty quarter between the squares
// and then fanned the rest into the clockwise (5, 6, 7) that cancelled its area.
TEST(Triangulate, PinchedPolygonIsClippedInside) {
  const Polygon p = planar({{0, 0}, {1, 0}, {1, 1}, {2, 1}, {2, 2}, {1, 2}, {1, 1}, {0, 1}});
  EXPECT_DOUBLE_EQ(0.5 * glm::length(newell(p)), 2.0);
  const std::vector<Triangle> tris = run(p);
  EXPECT_TRUE(triangulates(p, tris, /*flat_allowed=*/true));
  int with_area = 0;
  for (const Triangle& t : tris) {
    if (glm::length(triangle_normal(p, t)) == 0) continue;
    ++with_area;
    const glm::dvec3 centre = (p.positions[t[0]] + p.positions[t[1]] + p.positions[t[2]]) / 3.0;
    EXPECT_EQ(centre.x < 1, centre.y < 1)
        << "(" << t[0] << ", " << t[1] << ", " << t[2] << ") lies outside both squares";
  }
  EXPECT_EQ(with_area, 4);
  int variant = 0;
  for (const Polygon& q : {reversed(p), tilted_and_shuffled(p), reversed(tilted_and_shuffled(p))}) {
    EXPECT_TRUE(triangulates(q, run(q), true)) << "variant " << variant++;
  }
}

// A square with a square hole, joined by a slit from corner (0, 0) to the hole's corner
// (1, 1), which the ring runs along both ways: corners at one position that must not block the
// ears beside the slit, and no flat triangle.
TEST(Triangulate, SlitPolygonIsClipped) {
  const Polygon p =
      planar({{0, 0}, {4, 0}, {4, 4}, {0, 4}, {0, 0}, {1, 1}, {1, 3}, {3, 3}, {3, 1}, {1, 1}});
  EXPECT_DOUBLE_EQ(0.5 * glm::length(newell(p)), 12.0);
  EXPECT_TRUE(triangulates(p, run(p)));
  int variant = 0;
  for (const Polygon& q : {reversed(p), tilted_and_shuffled(p), reversed(tilted_and_shuffled(p))}) {
    EXPECT_TRUE(triangulates(q, run(q))) << "variant " << variant++;
  }
}

TEST(Triangulate, NonPlanarQuadKeepsItsOrientation) {
  Polygon p = planar({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  p.positions[2].z = 0.2;  // bent along a diagonal
  const std::vector<Triangle> tris = run(p);
  ASSERT_EQ(tris.size(), 2u);
  for (const Triangle& t : tris) EXPECT_GT(triangle_normal(p, t).z, 0) << t[0] << t[1] << t[2];
}

TEST(Triangulate, CollinearCornersStillGiveNMinusTwo) {
  // A corner on a straight edge: a convex polygon, fanned; the fan from corner 0 through the
  // straight run has one flat triangle, which validation reports later.
  const Polygon p = planar({{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}});
  const std::vector<Triangle> tris = run(p);
  EXPECT_TRUE(triangulates(p, tris, /*flat_allowed=*/true));
  // In a tilted plane rounding can clip three corners of a straight run as a flat "ear": the
  // comb's notch bottoms at y = 1 give one such sliver, flat but never flipped.
  EXPECT_TRUE(triangulates(tilted_and_shuffled(comb()), run(tilted_and_shuffled(comb())), true));
  // All corners on one line: no normal to project along; fanned, reported as not simple.
  const Polygon line = planar({{0, 0}, {1, 0}, {2, 0}, {3, 0}});
  EXPECT_EQ(run(line, false).size(), 2u);
  // A concave polygon with a straight run still clips to non-flat triangles.
  const Polygon notch = planar({{0, 0}, {1, 0}, {2, 0}, {2, 2}, {1, 1}, {0, 2}});
  EXPECT_TRUE(triangulates(notch, run(notch)));
}

TEST(Triangulate, PolygonWithoutEarsIsFannedAndReported) {
  // A self-intersecting heptagon (found by search) on which ear clipping gets stuck: what is
  // left is fanned, so that the count still holds.
  const Polygon p = planar({{3, 3}, {2, 5}, {2, 4}, {4, 3}, {5, 3}, {3, 2}, {1, 6}});
  const std::vector<Triangle> tris = run(p, false);
  EXPECT_EQ(tris.size(), 5u);
  for (const Triangle& t : tris) {
    for (uint32_t v : t) EXPECT_LT(v, 7u);
  }
}

TEST(Triangulate, LongPolygonsAreFanned) {
  std::vector<glm::dvec2> circle;
  const size_t n = kMaxEarClipCorners + 1;
  for (size_t i = 0; i < n; ++i) {
    const double a = 6.283185307179586 * static_cast<double>(i) / static_cast<double>(n);
    circle.emplace_back(std::cos(a), std::sin(a));
  }
  const Polygon p = planar(circle);
  const std::vector<Triangle> tris = run(p, false);
  ASSERT_EQ(tris.size(), n - 2);
  EXPECT_EQ(tris.front(), (Triangle{0, 1, 2}));
  EXPECT_EQ(tris.back(), (Triangle{0, static_cast<uint32_t>(n - 2), static_cast<uint32_t>(n - 1)}));
  // Just below the limit a convex polygon is fanned and reported simple.
  circle.resize(kMaxEarClipCorners);
  EXPECT_TRUE(triangulates(planar(circle), run(planar(circle))));
}

// A star-shaped polygon around the origin: corner i at angle 2 pi i / n, at a random radius
// between the two given (corner 0 at `first_radius`), counter-clockwise.
std::vector<glm::dvec2> random_star(std::mt19937& rng, int n, double first_radius,
                                    double min_radius, double max_radius) {
  std::uniform_real_distribution<double> radius(min_radius, max_radius);
  std::vector<glm::dvec2> points;
  for (int i = 0; i < n; ++i) {
    const double a = 6.283185307179586 * i / n, r = i == 0 ? first_radius : radius(rng);
    points.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return points;
}

// 500 each of two random stars touching at a corner and of a star with a star-shaped hole reached
// by a slit, in the plane z = 0 and tilted.
TEST(Triangulate, RandomPinchedAndSlitPolygonsAreClippedInside) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> corners(3, 9);
  for (int i = 0; i < 500; ++i) {
    SCOPED_TRACE(i);
    // Two stars touching at a point: corner 0 of the first, the leftmost corner of the second.
    const std::vector<glm::dvec2> a = random_star(rng, corners(rng), 1.5, 0.3, 1.0);
    const std::vector<glm::dvec2> b = random_star(rng, corners(rng), 1.0, 0.3, 1.0);
    const size_t left = static_cast<size_t>(
        std::min_element(b.begin(), b.end(), [](auto& p, auto& q) { return p.x < q.x; }) -
        b.begin());
    std::vector<glm::dvec2> pinched = a;
    for (size_t k = 0; k < b.size(); ++k)
      pinched.push_back(b[(left + k) % b.size()] - b[left] + a[0]);
    // A star with a star-shaped hole, joined by a slit along the positive x axis.
    std::vector<glm::dvec2> slit = random_star(rng, corners(rng), 3.0, 1.5, 3.0);
    const std::vector<glm::dvec2> hole = random_star(rng, corners(rng), 0.5, 0.2, 0.5);
    slit.push_back(slit[0]);
    slit.push_back(hole[0]);
    for (size_t k = hole.size() - 1; k > 0; --k) slit.push_back(hole[k]);
    slit.push_back(hole[0]);
    for (const Polygon& p : {planar(pinched), planar(slit)}) {
      EXPECT_TRUE(triangulates(p, run(p), true));
      EXPECT_TRUE(triangulates(tilted_and_shuffled(p), run(tilted_and_shuffled(p)), true));
    }
  }
}

}  // namespace
}  // namespace sww
