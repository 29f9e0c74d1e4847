// The dihedral-angle construction of C vertices, shared bit for bit by encoder and decoder.
//
// Based on section 3 of the SwingWrapper paper (Attene et al. 2003): a C triangle is isosceles
// over its gate a -> b with height h = L·√3/2, so its tip lies on the circle of radius h around
// the gate's midpoint in the gate's bisecting plane, and one angle fixes it. The angle is
// measured in that plane from the flat continuation of the triangle behind the gate (angle 0 is
// a dihedral angle of 180 degrees), positive towards the side opposite that triangle's normal.
//
// Encoder and decoder must call these functions on the same (decoded) inputs: they use only
// +, -, *, /, sqrt and a cosine/sine table that exact_sin_cos() fills without libm, with FP
// contraction off (see CMakeLists.txt), so the results agree to the last bit on every platform.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

namespace sww {

constexpr int kMinAngleBits = 2;
constexpr int kMaxAngleBits = 16;

// An orthonormal frame at a gate: `u` points along the flat continuation of the triangle behind,
// `w` = e x u completes the bisecting plane, `e` runs along the gate.
struct GateFrame {
  glm::dvec3 mid{0.0}, e{0.0}, u{0.0}, w{0.0};
};

// With `behind` on the gate's line (its distance from the line at most 1e-12 of its distance
// from the midpoint: rounding's residue), u is a unit vector perpendicular to the gate chosen by
// e alone; a gate of zero length has e along x.
GateFrame gate_frame(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& behind);

// The angle of `point` around the gate, in (-pi, pi].
double tip_angle(const GateFrame& frame, const glm::dvec3& point);

// Quantizes angles to `bits` bits: code k stands for the angle 2*pi*k / 2^bits.
// Tips on M's boundary (holes as dummy-vertex fans) stand where the boundary is rather than at
// L·√3/2 from their gate: their distance from the gate's midpoint within the bisecting plane
// is `height` * code / kTipHeightSteps for a height code in 1..kMaxTipHeightCode (0: the full
// `height`, as for every other tip), and they are moved off the plane along the gate by
// `height` * lateral / kTipHeightSteps for a lateral code in -kMaxTipLateral..kMaxTipLateral.
// Encoder and decoder call these functions.
constexpr uint32_t kTipHeightSteps = 16;
constexpr uint32_t kMaxTipHeightCode = 24;  // 1.5 times the full height
constexpr int32_t kMaxTipLateral = 16;      // the full height either way
inline double tip_height(double height, uint32_t code) {
  return code == 0 || code > kMaxTipHeightCode
             ? height
             : height * static_cast<double>(code) / static_cast<double>(kTipHeightSteps);
}
inline double tip_lateral(double height, int32_t code) {
  return height * static_cast<double>(code) / static_cast<double>(kTipHeightSteps);
}
// The codes nearest to a point at in-plane distance `distance` and offset `lateral` along the
// gate; the height code is 1..kMaxTipHeightCode (never 0).
uint32_t tip_height_code(double height, double distance);
int32_t tip_lateral_code(double height, double lateral);

class AngleQuantizer {
 public:
  explicit AngleQuantizer(int bits);

  int bits() const { return bits_; }
  uint32_t num_codes() const { return static_cast<uint32_t>(cos_.size()); }
  uint32_t quantize(double angle) const;
  double angle(uint32_t code) const;
  // The decoded tip for `code`: mid + height * (cos * u + sin * w).
  glm::dvec3 place_tip(const GateFrame& frame, double height, uint32_t code) const;

 private:
  int bits_;
  std::vector<double> cos_, sin_;
};

}  // namespace sww
