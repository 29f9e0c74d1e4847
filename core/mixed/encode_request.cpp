// EncodeRequest: checks and the coders' settings (see encode_request.h).
#include "mixed/encode_request.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>

#include "geometry/dihedral.h"
#include "geometry/lift.h"
#include "mixed/mixed_encoder.h"

namespace sww {
namespace {

Status invalid(const std::string& message) {
  return Status(StatusCode::kInvalidArgument, message);
}

// A strength in (0, 1) written in full ("0.5"), as --lift takes it; false for anything else.
bool parse_lift_strength(const std::string& text, double* strength) {
  try {
    size_t used = 0;
    const double c = std::stod(text, &used);
    if (used != text.size() || !(c > 0 && c < 1)) return false;
    *strength = c;
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

bool in_range(double x, double lo, double hi) {
  return x >= lo && x <= hi;
}

Status check_adapt(const SizingOptions& a) {
  if (!in_range(a.strength, 0, 1)) {
    return invalid("--adapt: expected a strength in [0, 1], got " + std::to_string(a.strength));
  }
  if (!in_range(a.range, 1.1, 8)) {
    return invalid("--adapt-range: expected 1.1 to 8, got " + std::to_string(a.range));
  }
  if (!in_range(a.grading, 1.016, 2)) {
    return invalid("--adapt-grading: expected 1.016 to 2, got " + std::to_string(a.grading));
  }
  return Status::ok();
}

}  // namespace

Status check_encode_request(const EncodeRequest& r) {
  // Exactly one kind of encoding.
  const int kinds = (r.lossless ? 1 : 0) + (r.size_bytes > 0 ? 1 : 0) + (r.length > 0 ? 1 : 0);
  if (kinds == 0) return invalid("give --size BYTES, --length L or --lossless");
  if (kinds > 1) return invalid("--size, --length and --lossless exclude each other");
  if (r.length < 0 || !std::isfinite(r.length)) {
    return invalid("--length: expected a positive number, got " + std::to_string(r.length));
  }
  if (r.mode != "auto" && r.size_bytes == 0) return invalid("--mode requires --size");
  if (!encode_mode_from_name(r.mode)) {
    return invalid("--mode: expected auto, retile or simplify, got '" + r.mode + "'");
  }
  // The ranges the parser checks.
  if (r.quantization_bits < 1 || r.quantization_bits > kMaxQuantizationBits) {
    return invalid("--qbits: expected 1 to " + std::to_string(kMaxQuantizationBits) + ", got " +
                   std::to_string(r.quantization_bits));
  }
  if (r.angle_bits != 0 && (r.angle_bits < kMinAngleBits || r.angle_bits > kMaxAngleBits)) {
    return invalid("--angle-bits: expected " + std::to_string(kMinAngleBits) + " to " +
                   std::to_string(kMaxAngleBits) + ", got " + std::to_string(r.angle_bits));
  }
  if (r.threads < 0 || r.threads > 64) {
    return invalid("--threads: expected 0 to 64, got " + std::to_string(r.threads));
  }
  double strength = 0;
  if (r.lift != "auto" && r.lift != "off" && !parse_lift_strength(r.lift, &strength)) {
    return invalid("--lift: expected auto, off or a strength in (0, 1), got '" + r.lift + "'");
  }
  if (r.sharpen != "auto" && r.sharpen != "off") {
    return invalid("--sharpen: expected auto or off, got '" + r.sharpen + "'");
  }
  if (r.denoise != "auto" && r.denoise != "off") {
    return invalid("--denoise: expected auto or off, got '" + r.denoise + "'");
  }
  return check_adapt(r.adapt);
}

SwingWrapperEncodeSettings swingwrapper_settings(const EncodeRequest& r) {
  SwingWrapperEncodeSettings settings;
  settings.retile.edge_length = r.length;
  // --size sets the ceiling from the budget (encode_to_size); --length has its own.
  if (r.length > 0) settings.retile.max_triangles = r.max_triangles;
  settings.retile.snap_threshold_rel = r.snap;
  settings.retile.close_corners = r.close_corners;
  settings.retile.adapt = r.adapt;
  if (r.seed_vertex >= 0) settings.retile.seed_vertex = static_cast<uint32_t>(r.seed_vertex);
  settings.auto_angle_bits = r.angle_bits == 0;
  settings.retile.angle_bits = r.angle_bits == 0 ? 8 : r.angle_bits;
  // The lift: fitted, none, or a fixed strength.
  const std::string lift = r.paper ? "off" : r.lift;
  settings.auto_lift = lift == "auto";
  double strength = 0;
  if (lift != "auto" && lift != "off" && parse_lift_strength(lift, &strength)) {
    const double code = std::round(strength * kLiftSteps);
    settings.codec.lift = static_cast<uint8_t>(std::clamp(code, 1.0, kLiftSteps - 1.0));
  }
  settings.auto_sharpen = !r.paper && r.sharpen == "auto";
  settings.auto_denoise = !r.paper && r.denoise == "auto";
  if (r.paper) {
    settings.codec.clers_context = SwClersContext::kOrder2;
    settings.codec.angle_prediction = SwAnglePrediction::kZero;
  }
  return settings;
}

Result<std::vector<uint8_t>> encode_request(const IndexedMesh& mesh, const EncodeRequest& r,
                                            const std::function<bool()>& cancelled) {
  SWW_RETURN_IF_ERROR(check_encode_request(r));
  // Lossless: the input's connectivity.
  if (r.lossless) {
    LosslessEncodeOptions options;
    options.quantization_bits = r.quantization_bits;
    return encode_lossless(mesh, options, nullptr);
  }
  SwingWrapperEncodeSettings settings = swingwrapper_settings(r);
  // At a size: the mode's search.
  if (r.size_bytes > 0) {
    MixedEncodeSettings mixed;
    mixed.mode = *encode_mode_from_name(r.mode);
    mixed.retile = settings;
    mixed.size.target_bytes = r.size_bytes;
    mixed.size.threads = r.threads;
    Result<MixedEncoding> e = encode_mixed(mesh, mixed, {}, cancelled);
    if (!e) return e.status();
    return std::move(e->file);
  }
  // At a length: one retiling.
  if (cancelled) settings.retile.on_progress = [&cancelled](size_t) { return !cancelled(); };
  Result<SwingWrapperEncoding> e = encode_mesh_swingwrapper(mesh, settings);
  if (!e) return e.status();
  return std::move(e->file);
}

}  // namespace sww
