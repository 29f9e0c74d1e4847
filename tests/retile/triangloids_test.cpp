// The triangloid check (section 3.3) on its own: which regions it accepts and why it turns the
// others down.
#include "retile/triangloids.h"

#include "retile/retile_test_meshes.h"
#include "support/synthetic_meshes.h"
#include "support/test_support.h"

namespace sww::retiling {
namespace {

using test::flat_grid;
using test::grid_vertex;

constexpr uint32_t kN = 6;

// The square loop through grid vertices (i0, j0) .. (i1, j1), counter-clockwise seen from +z
// (or clockwise), walking every grid vertex on its sides.
std::vector<VH> square_loop(uint32_t i0, uint32_t j0, uint32_t i1, uint32_t j1, bool ccw = true) {
  std::vector<VH> loop;
  auto at = [](uint32_t i, uint32_t j) { return VH(static_cast<int>(grid_vertex(kN, i, j))); };
  for (uint32_t i = i0; i < i1; ++i) loop.push_back(at(i, j0));
  for (uint32_t j = j0; j < j1; ++j) loop.push_back(at(i1, j));
  for (uint32_t i = i1; i > i0; --i) loop.push_back(at(i, j1));
  for (uint32_t j = j1; j > j0; --j) loop.push_back(at(i0, j));
  if (!ccw) std::reverse(loop.begin(), loop.end());
  return loop;
}

void flag_loop(Surface* surface, const std::vector<VH>& loop) {
  SurfaceMesh& m = surface->mesh();
  for (size_t i = 0; i < loop.size(); ++i) {
    const HH h = m.find_halfedge(loop[i], loop[(i + 1) % loop.size()]);
    ASSERT_TRUE(h.is_valid());
    surface->add_path_edge(m.edge_handle(h));
  }
}

double marked_area(const Surface& surface, int32_t id, size_t* faces) {
  double area = 0;
  *faces = 0;
  for (FH f : surface.mesh().faces()) {
    if (surface.triangloid(f) != id) continue;
    area += surface.face_area(f);
    ++*faces;
  }
  return area;
}

TEST(Triangloids, MarksExactlyTheFacesInsideTheLoop) {
  Surface surface(flat_grid(kN));
  SearchScratch scratch;
  const std::vector<VH> loop = square_loop(1, 1, 3, 4);
  flag_loop(&surface, loop);
  Rejection why;
  ASSERT_TRUE(mark_triangloid(surface, scratch, loop, 7, 100.0, &why)) << why.reason;
  size_t faces = 0;
  EXPECT_DOUBLE_EQ(marked_area(surface, 7, &faces), 6.0);  // 2 x 3 unit squares
  EXPECT_EQ(faces, 12u);
  for (FH f : surface.mesh().faces()) {
    const int32_t id = surface.triangloid(f);
    EXPECT_TRUE(id == 7 || id == -1) << id;
  }
}

TEST(Triangloids, ALoopTheWrongWayRoundFloodsToMsBoundary) {
  Surface surface(flat_grid(kN));
  SearchScratch scratch;
  const std::vector<VH> loop = square_loop(1, 1, 3, 3, false);
  flag_loop(&surface, loop);
  Rejection why;
  EXPECT_FALSE(mark_triangloid(surface, scratch, loop, 0, 100.0, &why));
  EXPECT_EQ(why.stage, "triangloid");
  EXPECT_EQ(why.reason, "it reaches the boundary of M");
  size_t faces = 0;
  EXPECT_EQ(marked_area(surface, 0, &faces), 0.0);
}

TEST(Triangloids, RejectsARegionThatTouchesAnotherTriangloid) {
  Surface surface(flat_grid(kN));
  SearchScratch scratch;
  const std::vector<VH> loop = square_loop(1, 1, 4, 4);
  flag_loop(&surface, loop);
  // A face strictly inside the loop already belongs to triangloid 3.
  const FH inside(static_cast<int>(2 * (2 + 2 * kN)));  // square (2, 2), first triangle
  surface.set_triangloid(inside, 3);
  Rejection why;
  EXPECT_FALSE(mark_triangloid(surface, scratch, loop, 4, 100.0, &why));
  EXPECT_EQ(why.reason, "it touches another triangloid");
  EXPECT_EQ(why.triangloid, 3);
}

TEST(Triangloids, RejectsALoopOverAMarkedFace) {
  Surface surface(flat_grid(kN));
  SearchScratch scratch;
  const std::vector<VH> loop = square_loop(0, 0, 2, 2);
  flag_loop(&surface, loop);
  surface.set_triangloid(FH(0), 9);  // square (0, 0) lies on the loop's left
  Rejection why;
  EXPECT_FALSE(mark_triangloid(surface, scratch, loop, 1, 100.0, &why));
  EXPECT_EQ(why.reason, "it overlaps another triangloid");
  EXPECT_EQ(why.triangloid, 9);
}

TEST(Triangloids, RejectsARegionLargerThanTheLimit) {
  Surface surface(flat_grid(kN));
  SearchScratch scratch;
  const std::vector<VH> loop = square_loop(1, 1, 4, 4);
  flag_loop(&surface, loop);
  Rejection why;
  EXPECT_FALSE(mark_triangloid(surface, scratch, loop, 1, 8.5, &why));  // the region is 9
  EXPECT_NE(why.reason.find("far larger"), std::string::npos) << why.reason;
  EXPECT_TRUE(mark_triangloid(surface, scratch, loop, 1, 9.5, &why)) << why.reason;
}

TEST(Triangloids, RejectsALoopWhoseTwoSidesMeet) {
  // A meridian of a torus bounds no disk: flooding its left side wraps around the tube and
  // reaches the loop again from the other side (the end of a handle).
  const uint32_t nu = 12, nv = 6;
  Surface surface(test::torus(nu, nv));
  SearchScratch scratch;
  std::vector<VH> loop;
  for (uint32_t j = 0; j < nv; ++j) loop.push_back(VH(static_cast<int>(j)));  // (i = 0, j)
  flag_loop(&surface, loop);
  Rejection why;
  EXPECT_FALSE(mark_triangloid(surface, scratch, loop, 0, 1e9, &why));
  EXPECT_NE(why.reason.find("end of a handle"), std::string::npos) << why.reason;
}

TEST(Triangloids, RejectsLoopsThatDoNotJoin) {
  Surface surface(flat_grid(kN));
  SearchScratch scratch;
  std::vector<VH> loop = square_loop(1, 1, 3, 3);
  loop.erase(loop.begin() + 1);  // skips a vertex: two consecutive vertices share no edge
  Rejection why;
  EXPECT_FALSE(mark_triangloid(surface, scratch, loop, 0, 100.0, &why));
  EXPECT_EQ(why.reason, "its bounding paths do not join");
}

}  // namespace
}  // namespace sww::retiling
