// Sides and their planes (see sharpen.h): the smooth regions beside a chamfer face, as groups
// of the flat faces around its corners, grouped greedily by normal; each side's plane, fitted
// to the faces of its group near its mean normal; and where two or three planes meet.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <utility>
#include <vector>

#include "mesh/indexed_mesh.h"
#include "sharpen/face_classes.h"
#include "sharpen/topology.h"

namespace sww::sharpening {

// Three planes meet in a corner only if their normals' triple product is at least this.
constexpr double kMinCornerVolume = 0.15;
// The most sides a set keeps; a face that fits none of them once there are this many is left
// out.
constexpr size_t kMaxSides = 8;
// A side's plane comes from its faces within about 5 degrees of its mean normal.
constexpr double kPlaneCos = 0.996;

// A smooth side: a group of flat faces and its plane, the area-weighted mean of the group's
// faces within kPlaneCos of the group's mean normal (faces leaning into a rounded strip would
// tilt it).
struct Side {
  glm::dvec3 normal_sum{0.0}, unit{0.0};
  double weight = 0, offset = 0;  // the plane: unit · x = offset
};

// The sides around a chamfer face, gathered face by face: a face joins the first side whose
// mean normal is within the threshold angle of its own (cos_t), or starts a side.
class SideSet {
 public:
  SideSet(const FaceGeometry& g, size_t num_vertices, double cos_t)
      : g_(g), cos_t_(cos_t), stamp_of_(g.area2.size(), 0), vertex_stamp_of_(num_vertices, 0) {}

  // Whether vertex v is new to this set (its star then has to be gathered; a star gathered
  // again adds nothing, every face of it having been seen).
  bool first_visit(uint32_t v) {
    if (vertex_stamp_of_[v] == stamp_) return false;
    vertex_stamp_of_[v] = stamp_;
    return true;
  }
  // Adds a flat face, once per set.
  void add(uint32_t face) {
    if (stamp_of_[face] == stamp_) return;
    stamp_of_[face] = stamp_;
    const glm::dvec3& n = g_.unit_normal[face];
    const double a = g_.area2[face];
    size_t s = 0;
    while (s < sides_.size() && glm::dot(n, sides_[s].unit) < cos_t_) ++s;
    if (s == sides_.size()) {
      if (sides_.size() == kMaxSides) return;
      sides_.emplace_back();
    }
    Side& side = sides_[s];
    side.normal_sum += a * n;
    side.weight += a;
    side.unit = side.normal_sum / std::sqrt(glm::dot(side.normal_sum, side.normal_sum));
    members_.emplace_back(face, static_cast<uint32_t>(s));
  }
  // Starts a new set: no faces, no sides.
  void clear();
  size_t size() const { return sides_.size(); }
  // The sides with their planes, by decreasing weight (ties by first appearance); valid until
  // the next call.
  const std::vector<Side>& by_weight() const;

 private:
  const FaceGeometry& g_;
  double cos_t_;
  // Each side's plane through the core of its faces, those near its mean normal.
  void fit_planes(std::vector<Side>& sides) const;

  uint32_t stamp_ = 1;
  std::vector<uint32_t> stamp_of_;         // per face, the stamp of the set that last saw it
  std::vector<uint32_t> vertex_stamp_of_;  // per vertex, the same for first_visit()
  std::vector<std::pair<uint32_t, uint32_t>> members_;  // (face, side) of each face kept
  std::vector<Side> sides_;
  mutable std::vector<Side> sorted_;  // by_weight()'s result
};

// Adds the flat faces around the corners of face t (of kinds `kind`, FaceClasses::kind) whose
// stars the set has not gathered yet.
void add_star_sides(const Topology& topo, const std::vector<uint8_t>& kind, const Triangle& t,
                    SideSet& sides);

// The point of the line where two planes meet that is nearest to c (false if parallel).
bool meet_two(const Side& a, const Side& b, const glm::dvec3& c, glm::dvec3& x);

// The point where three planes meet (false unless they make a corner: kMinCornerVolume).
bool meet_three(const Side& a, const Side& b, const Side& c, glm::dvec3& x);

}  // namespace sww::sharpening
