// The adaptive edge length L_g of a C triangle (issue 12): a sizing field that the retiler and
// the SwingWrapper decoder both derive, gate by gate, from what is already decoded, so that it
// costs no side information beyond a few header bytes.
//
// Based on the adaptive-remeshing oracle in design/adaptive-notes.md: the local edge length
// h ∝ κ^(-1/3) (the exponent that minimises the L2 chordal error for a fixed triangle count),
// graded (h changes by a bounded factor from one vertex to the next) and clamped to a range of
// about 2. The SwingWrapper paper (section 3) keeps L uniform and names the side information an
// adaptive L would cost as its drawback; a field derived from decoded data has none.
//
// The curvature at a gate comes from the dihedral angles of the decoded edges at the gate's
// vertices (and, by default, at the tip of the triangle behind the gate): every edge whose two
// faces are decoded adds θ² ≈ 2 (1 - n1·n2) and its squared length ℓ² to both of its ends, and
// x = L² Σθ² / Σℓ² is (κ L)² up to a constant, which the reference curvature in the header
// cancels. Vertices with few decoded edges weigh little because they add few terms.
//
// Encoder and decoder must see the same faces in the same order (every committed face but those
// touching a hole's dummy vertex) and the same C vertex lengths. Everything is plain IEEE double
// arithmetic with sqrt as the only function (cube roots by Newton's iteration), with FP
// contraction off, so the field is bit-identical on every platform.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <string>
#include <unordered_map>
#include <vector>

#include "common/status.h"
#include "geometry/dihedral.h"

namespace sww {

// h ∝ κ^-e.
enum class SizingExponent : uint8_t { kThird = 0, kHalf = 1, kSixth = 2 };
// Whose decoded edges measure the curvature at gate (a, b).
enum class SizingEstimator : uint8_t {
  kGateAndBehind = 0,  // a, b and the tip of the triangle behind the gate
  kGate = 1,           // a and b
  // a, b and behind as kGateAndBehind, averaged with what a and b inherited: each C vertex
  // keeps the estimate of the gate that made it, so the field is smoothed along the growth.
  kSmoothed = 2,
};

// Where L_g comes from. Value 2 was "combined", the derived field corrected by such codes; it
// lost to the uniform L at equal bytes on every model measured and is gone:
// check_sizing_params() refuses it by name.
enum class SizingSignal : uint8_t {
  kDerived = 0,  // the decoded curvature estimate, graded and clamped (no side information)
  // A code per C vertex: L_g = (the gate vertices' mean length) · g^code for code -1, 0 or +1,
  // clamped to the range. The encoder picks each code from M's own curvature at scale L
  // (retile/surface_curvature.h) towards the field h ∝ κ^-e; the decoder reads it before the
  // angle. The rule's exponent applies; its estimator is not used.
  kCodes = 1,
  // The derived field in grading steps, with no side information: L_g is the gate vertices'
  // mean length, or one grading step shorter or longer when the decoded estimate's target lies
  // more than 0.8 steps away (the encoder's rule for kCodes, on the decoded curvature): where
  // the field is even, neighbours keep the same length.
  kDerivedSteps = 3,
};

// A signal's name for options and reports: "derived", "codes" or "steps" (and "combined" for
// the retired value 2, in the message that refuses it).
const char* sizing_signal_name(SizingSignal signal);
// The supported signal of a name sizing_signal_name() gives; false for any other.
bool sizing_signal_from_name(const std::string& name, SizingSignal* signal);

// The field's parameters as the stream carries them, one byte each.
struct SizingParams {
  uint8_t strength = 0;   // s = strength / 100 in 0..1; 0: uniform L, no header bytes
  uint8_t range = 20;     // r = range / 10 = h_max / h_min, kMinSizingRange..kMaxSizingRange
  uint8_t reference = 0;  // x_ref = 2^((reference - 160) / 8), 1..255
  uint8_t grading = 16;   // g = 1 + grading / 64: L_g within a factor g of its gate's lengths
  // bits 0-1 the exponent (SizingExponent), 2-3 SizingEstimator, 4-5 SizingSignal, 6 the angle
  // step matched to L_g (matched_angle_bits()); bit 7 is 0
  uint8_t rule = 0;
  bool enabled() const { return strength != 0; }
  // Where L_g comes from (kDerived when not enabled).
  SizingSignal signal() const {
    return enabled() ? static_cast<SizingSignal>((rule >> 4) & 3) : SizingSignal::kDerived;
  }
  // Whether the stream carries a code per C vertex (kCodes).
  bool signalled() const { return signal() == SizingSignal::kCodes; }
  // Whether L_g moves in whole grading steps from the derived estimate (kDerivedSteps).
  bool derived_steps() const { return signal() == SizingSignal::kDerivedSteps; }
  // Whether each C vertex's angle bits follow its L_g (matched_angle_bits()).
  bool matched_angles() const { return enabled() && (rule & 0x40) != 0; }
  const char* signal_name() const { return sizing_signal_name(signal()); }
};

constexpr uint8_t kMaxSizingStrength = 100;
constexpr uint8_t kMinSizingRange = 11, kMaxSizingRange = 80;
constexpr uint8_t kMinSizingGrading = 1, kMaxSizingGrading = 64;

// With matched angles, the bits of a C vertex's angle whose gate has length `length` (before a
// signalled code moves it), for k bits at L: k + 1 when length^4 >= 2 L^4, k - 1 when
// length^4 <= L^4 / 2, else k, within kMinAngleBits..kMaxAngleBits. The step so follows
// (L / L_g)^2 to within a factor of 2^(1/2): a tip's error (∝ L_g · step) weighs by the area
// it moves (∝ L_g^2), its bits go as -log2(step), and the error per bit is the same everywhere
// when the step is ∝ L_g^-2. Comparisons only, so that it is exact everywhere.
int matched_angle_bits(double length, double edge_length, int k);

// The angle quantizers of a stream, shared by the retiler and the traversal: k bits, and with
// matched angles those for k - 1 and k + 1 too.
class GateQuantizers {
 public:
  GateQuantizers(int k, bool matched);
  // The quantizer of a gate of length `length` (see matched_angle_bits()): 0 for k bits, 1 and
  // 2 for k - 1 and k + 1; 0 when not matched.
  int index_for(double length, double edge_length) const;
  const AngleQuantizer& operator[](int i) const { return q_[static_cast<size_t>(i)]; }
  // A code of quantizer `from` as the nearest code of quantizer `to`.
  uint32_t convert(uint32_t code, int from, int to) const;

 private:
  int k_;
  bool matched_;
  std::vector<AngleQuantizer> q_;
};

// kCorruptData (or `code`) naming the first field out of range, kUnsupported naming the
// retired signal 2 (combined); strength 0 is always valid.
Status check_sizing_params(const SizingParams& params, StatusCode code = StatusCode::kCorruptData);

// The options' values as header codes (rounded; strength in 1/100, range in 1/10, the
// reference curvature κ_ref in 1/model units on the log scale of SizingParams::reference for
// an edge length `edge_length`). kInvalidArgument for values out of range.
struct SizingOptions {
  double strength = 0;             // 0..1
  double range = 2;                // 1.1..8
  double grading = 1.25;           // 1.016..2
  double reference_curvature = 0;  // > 0
  bool match_angle_step = false;   // SizingParams::matched_angles()
  SizingExponent exponent = SizingExponent::kThird;
  SizingEstimator estimator = SizingEstimator::kGateAndBehind;
  SizingSignal signal = SizingSignal::kDerived;
};
Result<SizingParams> sizing_params(const SizingOptions& options, double edge_length);

// The header code of the dimensionless (κ L)² estimate `x` (nearest on the log scale).
uint8_t sizing_reference_code(double x);
// x_ref of a code (1..255).
double sizing_reference_value(uint8_t code);
// The cube root of c > 0 by Newton's iteration (exact IEEE steps, no libm beyond sqrt).
double newton_cbrt(double c);

class SizingField {
 public:
  // Uniform until reset() with the decoded L.
  SizingField() = default;
  SizingField(const SizingParams& params, double edge_length) { reset(params, edge_length); }
  void reset(const SizingParams& params, double edge_length);

  const SizingParams& params() const { return params_; }
  double edge_length() const { return edge_length_; }

  // A committed face with its decoded positions (never one with a dummy vertex).
  void add_face(uint32_t v0, uint32_t v1, uint32_t v2, const glm::dvec3& p0, const glm::dvec3& p1,
                const glm::dvec3& p2);
  // The length a vertex was made with (L_g of its gate; L for a component's first vertices).
  void set_vertex_length(uint32_t v, double length);
  double vertex_length(uint32_t v) const {
    return v < length_.size() && length_[v] > 0 ? length_[v] : edge_length_;
  }

  // The estimate x = (κ L)² at gate (a, b) with `behind` the tip of the triangle behind it;
  // negative when no decoded edge there has both faces yet.
  double estimate(uint32_t a, uint32_t b, uint32_t behind) const;
  // L_g at the gate: L when not enabled, else the graded, clamped field. Keeps the gate's
  // estimate for the next set_vertex_length() (kSmoothed).
  double gate_length(uint32_t a, uint32_t b, uint32_t behind);
  // The field's target for an estimate x = (κ L)²: L (1 + s ((x / x_ref)^(-e/2) - 1)), before
  // grading and clamping.
  double target_length(double x) const;
  // kCodes: the gate vertices' mean length, clamped to the range (L_g for code 0), which is
  // what gate_length() gives and a code in -1..1 moves by grading steps; coded_length() is L_g
  // for a code.
  double base_length(uint32_t a, uint32_t b) const;
  double coded_length(double base, int code) const;
  // The code for a target length: ±1 when the target is more than 0.8 grading steps above or
  // below the base length, else 0 (the encoder's choice; the decoder only reads codes).
  int code_for(double base, double target) const;
  // L_g as the C tip's height, the expression both sides use.
  static double height_of(double length);

 private:
  struct Edge {
    glm::dvec3 normal{0.0};
    bool valid = false;
  };
  void add_edge(uint32_t u, uint32_t v, const glm::dvec3& pu, const glm::dvec3& pv,
                const glm::dvec3& normal, bool valid);
  void grow(uint32_t v);

  SizingParams params_;
  double edge_length_ = 0;
  double strength_ = 0, lo_ = 1, hi_ = 1, grading_ = 1, reference_ = 1;
  std::vector<double> theta2_, len2_, length_;  // per vertex
  std::vector<double> inherited_;  // per vertex: the estimate of the gate that made it, or -1
  std::vector<uint32_t> edges_;    // per vertex: decoded edges with both faces
  double last_estimate_ = -1;
  std::unordered_map<uint64_t, Edge> open_edges_;  // edges with one decoded face
};

}  // namespace sww
