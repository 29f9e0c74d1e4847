// The decoder-derived sizing field (see sizing.h).
#include "geometry/sizing.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <string>

#include "common/checks.h"
#include "common/numeric.h"
#include "geometry/dihedral.h"

namespace sww {
namespace {

// 2^(k/8) for k = 0..7, the steps of the reference's log scale.
constexpr double kEighthPowers[8] = {1.0,
                                     1.0905077326652577,
                                     1.1892071150027210,
                                     1.2968395546510096,
                                     1.4142135623730951,
                                     1.5422108254079407,
                                     1.6817928305074290,
                                     1.8340080864093424};
constexpr int kReferenceZero = 160;
// The estimate's ratio to the reference is clamped here before its root is taken, far beyond
// any range the field can have (8^6), so that Newton's iteration has a bounded start.
constexpr double kMaxRatio = 1e6;
// kCodes: a code moves L_g only when the target is this many grading steps away (measured on
// the bunny: 0.5 steps cost 0.9 bits per code, 0.8 steps 0.4, for about the same error).
constexpr double kCodeDeadZone = 0.8;
// kSmoothed: what a gate vertex inherited weighs as much as this many decoded edges.
constexpr double kInheritedWeight = 4;

// The signals by their value in the rule; 2 (combined) is retired.
constexpr const char* kSignalNames[] = {"derived", "codes", "combined", "steps"};
constexpr bool kSignalSupported[] = {true, true, false, true};

uint64_t key_of(uint32_t a, uint32_t b) {
  return a < b ? (uint64_t{a} << 32) | b : (uint64_t{b} << 32) | a;
}

// (x / x_ref)^-e for h ∝ κ^-e with x ∝ κ², in ]0, ∞[ for y in [1/kMaxRatio, kMaxRatio].
double field_ratio(double y, SizingExponent exponent) {
  const double q = std::sqrt(y);  // ∝ κ
  switch (exponent) {
    case SizingExponent::kHalf:
      return 1 / std::sqrt(q);
    case SizingExponent::kSixth:
      return 1 / newton_cbrt(std::sqrt(q));
    case SizingExponent::kThird:
      break;
  }
  return 1 / newton_cbrt(q);
}

}  // namespace

Status check_sizing_params(const SizingParams& p, StatusCode code) {
  if (p.strength == 0) return Status::ok();
  SWW_RETURN_IF_ERROR(check_in_range(p.strength, 0, kMaxSizingStrength, "sizing strength", code));
  SWW_RETURN_IF_ERROR(
      check_in_range(p.range, kMinSizingRange, kMaxSizingRange, "sizing range", code));
  SWW_RETURN_IF_ERROR(check_in_range(p.reference, 1, 255, "sizing reference", code));
  SWW_RETURN_IF_ERROR(
      check_in_range(p.grading, kMinSizingGrading, kMaxSizingGrading, "sizing grading", code));
  const int exponent = p.rule & 3, estimator = (p.rule >> 2) & 3;
  if (exponent > 2 || estimator > 2 || (p.rule & 0x80) != 0) {
    return Status(code, "sizing rule " + std::to_string(p.rule) + " is unknown");
  }
  const auto signal = static_cast<size_t>((p.rule >> 4) & 3);
  if (!kSignalSupported[signal]) {
    return Status(StatusCode::kUnsupported, std::string("sizing signal '") + kSignalNames[signal] +
                                                "' (" + std::to_string(signal) +
                                                ") is no longer supported");
  }
  return Status::ok();
}

const char* sizing_signal_name(SizingSignal signal) {
  return kSignalNames[static_cast<size_t>(signal) & 3];
}

bool sizing_signal_from_name(const std::string& name, SizingSignal* signal) {
  for (size_t i = 0; i < 4; ++i) {
    if (kSignalSupported[i] && name == kSignalNames[i]) {
      *signal = static_cast<SizingSignal>(i);
      return true;
    }
  }
  return false;
}

int matched_angle_bits(double length, double edge_length, int k) {
  const double r = length / edge_length;
  const double r4 = (r * r) * (r * r);
  const int bits = r4 >= 2 ? k + 1 : 2 * r4 <= 1 ? k - 1 : k;
  return std::clamp(bits, kMinAngleBits, kMaxAngleBits);
}

GateQuantizers::GateQuantizers(int k, bool matched) : k_(k), matched_(matched) {
  q_.emplace_back(k);
  if (!matched) return;
  for (int d : {-1, 1}) q_.emplace_back(std::clamp(k + d, kMinAngleBits, kMaxAngleBits));
}

int GateQuantizers::index_for(double length, double edge_length) const {
  if (!matched_) return 0;
  const int bits = matched_angle_bits(length, edge_length, k_);
  return bits < k_ ? 1 : bits > k_ ? 2 : 0;
}

uint32_t GateQuantizers::convert(uint32_t code, int from, int to) const {
  const AngleQuantizer& a = (*this)[from];
  const AngleQuantizer& b = (*this)[to];
  return a.bits() == b.bits() ? code : b.quantize(a.angle(code));
}

uint8_t sizing_reference_code(double x) {
  if (!(x > 0)) return 1;
  const double code = std::round(8 * std::log2(x)) + kReferenceZero;
  return static_cast<uint8_t>(std::clamp(code, 1.0, 255.0));
}

double sizing_reference_value(uint8_t code) {
  const int k = static_cast<int>(code) - kReferenceZero;
  const int whole = k >= 0 ? k / 8 : -((-k + 7) / 8);  // floor(k / 8)
  return std::ldexp(kEighthPowers[k - 8 * whole], whole);
}

double newton_cbrt(double c) {
  if (!(c > 0)) return 0;
  // (2 + c) / 3 >= c^(1/3) (the means of 1, 1, c), and from above Newton's iteration on the
  // convex z³ - c decreases monotonically: stop when it stops decreasing.
  double z = (2 + c) / 3;
  for (int i = 0; i < 200; ++i) {
    const double next = (2 * z + c / (z * z)) / 3;
    if (!(next < z)) break;
    z = next;
  }
  return z;
}

Result<SizingParams> sizing_params(const SizingOptions& o, double edge_length) {
  SizingParams p;
  if (!(o.strength >= 0) || o.strength > 1) {
    return Status(StatusCode::kInvalidArgument, "the adaptive strength must be in 0..1");
  }
  p.strength = static_cast<uint8_t>(std::lround(o.strength * kMaxSizingStrength));
  if (p.strength == 0) return SizingParams{};
  if (!(o.range >= 1.1) || o.range > 8) {
    return Status(StatusCode::kInvalidArgument, "the adaptive range must be in 1.1..8");
  }
  if (!(o.grading >= 1 + 1.0 / 64) || o.grading > 2) {
    return Status(StatusCode::kInvalidArgument, "the adaptive grading must be in 1.016..2");
  }
  if (!(o.reference_curvature > 0) || !std::isfinite(o.reference_curvature) || !(edge_length > 0)) {
    return Status(StatusCode::kInvalidArgument, "the reference curvature must be positive");
  }
  p.range = static_cast<uint8_t>(std::lround(o.range * 10));
  p.grading = static_cast<uint8_t>(std::lround((o.grading - 1) * 64));
  const double kl = o.reference_curvature * edge_length;
  p.reference = sizing_reference_code(kl * kl);
  p.rule = static_cast<uint8_t>(
      static_cast<uint8_t>(o.exponent) | (static_cast<uint8_t>(o.estimator) << 2) |
      (static_cast<uint8_t>(o.signal) << 4) | (o.match_angle_step ? 0x40 : 0));
  SWW_RETURN_IF_ERROR(check_sizing_params(p, StatusCode::kInvalidArgument));
  return p;
}

void SizingField::reset(const SizingParams& params, double edge_length) {
  params_ = params;
  edge_length_ = edge_length;
  theta2_.clear();
  len2_.clear();
  length_.clear();
  inherited_.clear();
  edges_.clear();
  last_estimate_ = -1;
  open_edges_.clear();
  if (!params.enabled()) {
    strength_ = 0;
    lo_ = hi_ = grading_ = reference_ = 1;
    return;
  }
  strength_ = static_cast<double>(params.strength) / kMaxSizingStrength;
  const double half_range = std::sqrt(static_cast<double>(params.range) / 10);
  lo_ = 1 + strength_ * (1 / half_range - 1);
  hi_ = 1 + strength_ * (half_range - 1);
  grading_ = 1 + static_cast<double>(params.grading) / 64;
  reference_ = sizing_reference_value(params.reference);
}

void SizingField::grow(uint32_t v) {
  if (v >= theta2_.size()) {
    theta2_.resize(size_t{v} + 1, 0);
    len2_.resize(size_t{v} + 1, 0);
    edges_.resize(size_t{v} + 1, 0);
  }
}

void SizingField::add_face(uint32_t v0, uint32_t v1, uint32_t v2, const glm::dvec3& p0,
                           const glm::dvec3& p1, const glm::dvec3& p2) {
  const glm::dvec3 n = glm::cross(p1 - p0, p2 - p0);
  const double norm = std::sqrt(glm::dot(n, n));
  const bool valid = norm > 0 && std::isfinite(norm);
  const glm::dvec3 unit = valid ? n / norm : glm::dvec3(0.0);
  add_edge(v0, v1, p0, p1, unit, valid);
  add_edge(v1, v2, p1, p2, unit, valid);
  add_edge(v2, v0, p2, p0, unit, valid);
}

void SizingField::add_edge(uint32_t u, uint32_t v, const glm::dvec3& pu, const glm::dvec3& pv,
                           const glm::dvec3& normal, bool valid) {
  const uint64_t key = key_of(u, v);
  auto it = open_edges_.find(key);
  if (it == open_edges_.end()) {
    open_edges_.emplace(key, Edge{normal, valid});
    return;
  }
  const Edge other = it->second;
  open_edges_.erase(it);
  if (!valid || !other.valid) return;
  const double theta2 = std::max(0.0, 2 * (1 - glm::dot(normal, other.normal)));
  const glm::dvec3 d = pu - pv;
  const double len2 = glm::dot(d, d);
  if (!(len2 > 0)) return;
  grow(std::max(u, v));
  theta2_[u] += theta2;
  theta2_[v] += theta2;
  len2_[u] += len2;
  len2_[v] += len2;
  ++edges_[u];
  ++edges_[v];
}

void SizingField::set_vertex_length(uint32_t v, double length) {
  if (v >= length_.size()) {
    length_.resize(size_t{v} + 1, 0);
    inherited_.resize(size_t{v} + 1, -1);
  }
  length_[v] = length;
  inherited_[v] = last_estimate_;
}

double SizingField::estimate(uint32_t a, uint32_t b, uint32_t behind) const {
  double theta2 = 0, len2 = 0, edges = 0;
  const auto estimator = static_cast<SizingEstimator>((params_.rule >> 2) & 3);
  const bool with_behind = estimator != SizingEstimator::kGate;
  for (uint32_t v : {a, b, behind}) {
    if (v == behind && !with_behind) continue;
    if (v >= theta2_.size()) continue;
    theta2 += theta2_[v];
    len2 += len2_[v];
    edges += edges_[v];
  }
  const double raw = len2 > 0 ? edge_length_ * edge_length_ * theta2 / len2 : -1;
  if (estimator != SizingEstimator::kSmoothed) return raw;
  double sum = raw >= 0 ? raw * edges : 0, weight = raw >= 0 ? edges : 0;
  for (uint32_t v : {a, b}) {
    if (v < inherited_.size() && inherited_[v] >= 0) {
      sum += kInheritedWeight * inherited_[v];
      weight += kInheritedWeight;
    }
  }
  return weight > 0 ? sum / weight : -1;
}

double SizingField::target_length(double x) const {
  const double y = std::clamp(x / reference_, 1 / kMaxRatio, kMaxRatio);
  const double ratio = field_ratio(y, static_cast<SizingExponent>(params_.rule & 3));
  return edge_length_ * (1 + strength_ * (ratio - 1));
}

double SizingField::gate_length(uint32_t a, uint32_t b, uint32_t behind) {
  if (!params_.enabled()) return edge_length_;
  if (params_.signalled()) return base_length(a, b);
  // The neighbours' lengths: the field moves from them by at most the grading factor.
  const double base = (vertex_length(a) + vertex_length(b)) / 2;
  double length = base;
  const double x = estimate(a, b, behind);
  last_estimate_ = x;
  if (params_.derived_steps()) {
    if (x < 0) return base_length(a, b);
    // A step when the target is past g^0.8 of the base either way: ratio^5 against g^4.
    const double lo = edge_length_ * lo_, hi = edge_length_ * hi_;
    const double ratio = std::clamp(target_length(x), lo, hi) / base;
    const double g2 = grading_ * grading_, g4 = g2 * g2;
    const double r2 = ratio * ratio, r5 = r2 * r2 * ratio;
    const int code = r5 > g4 ? 1 : r5 * g4 < 1 ? -1 : 0;
    return coded_length(base, code);
  }
  if (x >= 0) length = std::clamp(target_length(x), base / grading_, base * grading_);
  return std::clamp(length, edge_length_ * lo_, edge_length_ * hi_);
}

double SizingField::base_length(uint32_t a, uint32_t b) const {
  const double base = (vertex_length(a) + vertex_length(b)) / 2;
  return std::clamp(base, edge_length_ * lo_, edge_length_ * hi_);
}

double SizingField::coded_length(double base, int code) const {
  const double length = code > 0 ? base * grading_ : code < 0 ? base / grading_ : base;
  return std::clamp(length, edge_length_ * lo_, edge_length_ * hi_);
}

int SizingField::code_for(double base, double target) const {
  // Past the range's ends a code would move nothing: aim at the nearest end.
  const double reachable = std::clamp(target, edge_length_ * lo_, edge_length_ * hi_);
  const double off = std::log(reachable / base) / std::log(grading_);
  if (off > kCodeDeadZone) return 1;
  if (off < -kCodeDeadZone) return -1;
  return 0;
}

double SizingField::height_of(double length) {
  return length * kSqrt3 / 2;
}

}  // namespace sww
