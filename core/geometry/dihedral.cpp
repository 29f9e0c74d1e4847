// Gate frames, tip angles and their quantization (see dihedral.h).
#include "geometry/dihedral.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "geometry/sin_cos.h"

namespace sww {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;
// The vertex behind is taken to be on the gate's line when its distance from it is at most this
// fraction of its distance from the gate's midpoint. Rounding leaves a few ulps of the latter
// (about 1e-16 of it) where the distance is 0 off the axes; a direction read from a component
// this small would be noise.
constexpr double kOnGateLineRel = 1e-12;

glm::dvec3 normalized_or(const glm::dvec3& v, const glm::dvec3& fallback) {
  const double n = std::sqrt(glm::dot(v, v));
  return n > 0 ? v / n : fallback;
}

// A unit vector perpendicular to unit vector e, chosen by e's smallest component.
glm::dvec3 any_perpendicular(const glm::dvec3& e) {
  const double ax = std::abs(e.x), ay = std::abs(e.y), az = std::abs(e.z);
  const glm::dvec3 axis = ax <= ay && ax <= az ? glm::dvec3(1, 0, 0)
                          : ay <= az           ? glm::dvec3(0, 1, 0)
                                               : glm::dvec3(0, 0, 1);
  return normalized_or(glm::cross(e, axis), glm::dvec3(0, 0, 1));
}

}  // namespace

GateFrame gate_frame(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& behind) {
  GateFrame f;
  f.mid = (a + b) * 0.5;
  f.e = normalized_or(b - a, glm::dvec3(1, 0, 0));
  const glm::dvec3 r = behind - f.mid;
  const glm::dvec3 r_perp = r - glm::dot(r, f.e) * f.e;
  const double len = std::sqrt(glm::dot(r_perp, r_perp));
  f.u = len > kOnGateLineRel * std::sqrt(glm::dot(r, r)) ? -r_perp / len : any_perpendicular(f.e);
  f.w = glm::cross(f.e, f.u);
  return f;
}

double tip_angle(const GateFrame& frame, const glm::dvec3& point) {
  const glm::dvec3 r = point - frame.mid;
  return std::atan2(glm::dot(r, frame.w), glm::dot(r, frame.u));
}

AngleQuantizer::AngleQuantizer(int bits) : bits_(bits) {
  const uint32_t n = 1u << bits;
  cos_.resize(n);
  sin_.resize(n);
  for (uint32_t k = 0; k < n; ++k) {
    const SinCos sc = exact_sin_cos(angle(k));
    cos_[k] = sc.cos;
    sin_[k] = sc.sin;
  }
}

uint32_t AngleQuantizer::quantize(double angle_rad) const {
  const double n = static_cast<double>(1u << bits_);
  double k = std::round(angle_rad / kTwoPi * n);
  k = std::fmod(k, n);
  if (k < 0) k += n;
  return static_cast<uint32_t>(k) & ((1u << bits_) - 1);
}

double AngleQuantizer::angle(uint32_t code) const {
  const uint32_t n = 1u << bits_;
  const double k = code >= n / 2 ? static_cast<double>(code) - n : static_cast<double>(code);
  return k * kTwoPi / n;
}

glm::dvec3 AngleQuantizer::place_tip(const GateFrame& frame, double height, uint32_t code) const {
  return frame.mid + height * (cos_[code] * frame.u + sin_[code] * frame.w);
}

uint32_t tip_height_code(double height, double distance) {
  const double steps = height > 0 && std::isfinite(distance)
                           ? std::round(distance / height * static_cast<double>(kTipHeightSteps))
                           : static_cast<double>(kTipHeightSteps);
  return static_cast<uint32_t>(std::clamp(steps, 1.0, static_cast<double>(kMaxTipHeightCode)));
}

int32_t tip_lateral_code(double height, double lateral) {
  const double steps = height > 0 && std::isfinite(lateral)
                           ? std::round(lateral / height * static_cast<double>(kTipHeightSteps))
                           : 0.0;
  return static_cast<int32_t>(
      std::clamp(steps, -static_cast<double>(kMaxTipLateral), static_cast<double>(kMaxTipLateral)));
}

}  // namespace sww
