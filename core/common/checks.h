// One wording for the checks that modules make on what they are given: an option or a decoded
// field within its range, a positive size, enough bytes for what is to be read. Each returns
// Status::ok() or a Status whose message names the value and what was expected, e.g.
// "quantization bits must be in 1..24, got 31" or "payload needs 40 bytes, 14 remain".
#pragma once

#include <cmath>
#include <cstdint>
#include <string>

#include "common/status.h"

namespace sww {

// kInvalidArgument "<what> must be positive" unless `value` is positive and finite.
inline Status check_positive(double value, const char* what) {
  if (value > 0 && std::isfinite(value)) return Status::ok();
  return Status(StatusCode::kInvalidArgument, std::string(what) + " must be positive");
}

// "<what> must be in <lo>..<hi>, got <value>" with `code` unless lo <= value <= hi:
// kInvalidArgument for a caller's option, kCorruptData for a field read from a stream.
inline Status check_in_range(int64_t value, int64_t lo, int64_t hi, const char* what,
                             StatusCode code = StatusCode::kInvalidArgument) {
  if (value >= lo && value <= hi) return Status::ok();
  return Status(code, std::string(what) + " must be in " + std::to_string(lo) + ".." +
                          std::to_string(hi) + ", got " + std::to_string(value));
}

// "<what> needs <needed> bytes, <left> remain" with `code` (kTruncated unless given) when fewer
// than `needed` bytes are left. `what` names the value and, where it helps, its offset.
inline Status check_bytes_left(uint64_t needed, uint64_t left, const std::string& what,
                               StatusCode code = StatusCode::kTruncated) {
  if (needed <= left) return Status::ok();
  return Status(code, what + " needs " + std::to_string(needed) + " bytes, " +
                          std::to_string(left) + " remain");
}

}  // namespace sww
