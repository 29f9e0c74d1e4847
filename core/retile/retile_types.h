// Small helpers and types that every piece of the retiler shares: vector lengths, the key of an
// edge of M', and why an attempted triangle was turned down.
#pragma once

#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <string>

namespace sww::retiling {

inline double length(const glm::dvec3& v) {
  return std::sqrt(glm::dot(v, v));
}

// v / |v|, or the zero vector for a zero v.
inline glm::dvec3 unit(const glm::dvec3& v) {
  const double n = std::sqrt(glm::dot(v, v));
  return n > 0 ? v / n : glm::dvec3(0.0);
}

// The edge {a, b} of M', whichever way round.
inline uint64_t edge_key(uint32_t a, uint32_t b) {
  return a < b ? (uint64_t{a} << 32) | b : (uint64_t{b} << 32) | a;
}

// The lengths every step works with, owned by the growth and read by the pieces.
struct Scale {
  double target_length = 0;  // L as asked for
  double edge_length = 0;    // L as the decoder derives it (set by the first component)
  double height = 0;         // L·√3/2, the C triangles' height over their gate
  double snap_radius = 0;    // RetileOptions::snap_threshold_rel · L
};

// Why an attempt failed (a path, a snap, a triangloid), for the failure report.
struct Rejection {
  std::string stage, reason;
  int32_t triangloid = -1;  // the triangloid it ran into, when there is one
};

}  // namespace sww::retiling
