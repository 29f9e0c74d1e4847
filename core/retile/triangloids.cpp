// Triangloids (section 3.3; see triangloids.h).
#include "retile/triangloids.h"

#include <string>

namespace sww::retiling {
namespace {

// The region grown face by face from the loop; every face is admitted once (face stamps).
class Flood {
 public:
  Flood(const Surface& surface, SearchScratch& scratch, Rejection* why)
      : surface_(surface), scratch_(scratch), stamp_(scratch.next(surface.mesh())), why_(why) {}

  uint32_t stamp() const { return stamp_; }
  const std::vector<FH>& region() const { return region_; }
  bool contains(FH f) const {
    return f.is_valid() && scratch_.face_stamp[static_cast<size_t>(f.idx())] == stamp_;
  }

  // Adds face f to the region unless it lies beyond M's boundary or in another triangloid.
  bool admit(FH f, const char* marked_reason) {
    if (!f.is_valid()) {
      why_->reason = "it reaches the boundary of M";
      return false;
    }
    if (surface_.triangloid(f) >= 0) {
      why_->reason = marked_reason;
      why_->triangloid = surface_.triangloid(f);
      return false;
    }
    if (!contains(f)) {
      scratch_.face_stamp[static_cast<size_t>(f.idx())] = stamp_;
      region_.push_back(f);
    }
    return true;
  }

  // Floods inwards from the faces admitted so far without crossing any path.
  bool spread(double area_limit) {
    const SurfaceMesh& m = surface_.mesh();
    double area = 0;
    for (size_t i = 0; i < region_.size(); ++i) {
      const FH f = region_[i];
      area += surface_.face_area(f);
      if (area > area_limit) {
        why_->reason = "its region is far larger than the triangle (it wraps around the surface)";
        return false;
      }
      for (HH h : m.fh_range(f)) {
        if (surface_.is_path(m.edge_handle(h))) continue;
        if (!admit(m.opposite_face_handle(h), "it touches another triangloid")) return false;
      }
    }
    return true;
  }

  // V - E + F of the region (vertex and edge stamps of this flood's stamp).
  int64_t euler_characteristic() {
    const SurfaceMesh& m = surface_.mesh();
    int64_t vertices = 0, edges = 0;
    for (FH f : region_) {
      for (HH h : m.fh_range(f)) {
        const EH e = m.edge_handle(h);
        if (scratch_.edge_stamp[static_cast<size_t>(e.idx())] != stamp_) {
          scratch_.edge_stamp[static_cast<size_t>(e.idx())] = stamp_;
          ++edges;
        }
        const VH v = m.to_vertex_handle(h);
        if (scratch_.vertex_stamp[static_cast<size_t>(v.idx())] != stamp_) {
          scratch_.vertex_stamp[static_cast<size_t>(v.idx())] = stamp_;
          ++vertices;
        }
      }
    }
    return vertices - edges + static_cast<int64_t>(region_.size());
  }

 private:
  const Surface& surface_;
  SearchScratch& scratch_;
  uint32_t stamp_;
  Rejection* why_;
  std::vector<FH> region_;
};

}  // namespace

bool mark_triangloid(Surface& surface, SearchScratch& scratch, const std::vector<VH>& loop,
                     int32_t id, double area_limit, Rejection* why) {
  const SurfaceMesh& m = surface.mesh();
  why->stage = "triangloid";
  Flood flood(surface, scratch, why);
  // The faces left of the loop.
  std::vector<HH> border;
  border.reserve(loop.size());
  for (size_t i = 0; i < loop.size(); ++i) {
    const HH h = m.find_halfedge(loop[i], loop[(i + 1) % loop.size()]);
    if (!h.is_valid()) {
      why->reason = "its bounding paths do not join";
      return false;
    }
    border.push_back(h);
    if (!flood.admit(m.face_handle(h), "it overlaps another triangloid")) return false;
  }
  if (!flood.spread(area_limit)) return false;
  // Reaching its own boundary from outside: the region holds the end of a handle (figure 5).
  for (HH h : border) {
    if (flood.contains(m.opposite_face_handle(h))) {
      why->reason = "it holds the end of a handle (the marking reaches its own boundary again)";
      return false;
    }
  }
  // A disk has Euler characteristic 1.
  const int64_t chi = flood.euler_characteristic();
  if (chi != 1) {
    why->reason = "it is not simply connected (Euler characteristic " + std::to_string(chi) + ")";
    return false;
  }
  for (FH f : flood.region()) surface.set_triangloid(f, id);
  return true;
}

}  // namespace sww::retiling
