// The lossless coder's quantization grid for a set of positions (lossless_grid.h).
#include "codec/lossless_grid.h"

#include <algorithm>
#include <glm/common.hpp>

namespace sww {

LosslessGrid fit_lossless_grid(const std::vector<glm::dvec3>& positions, int bits) {
  bits = std::clamp(bits, 1, kMaxQuantizationBits);
  LosslessGrid grid;
  grid.max_index = (uint32_t{1} << bits) - 1;
  if (positions.empty()) return grid;
  glm::dvec3 lo = positions[0], hi = positions[0];
  for (const glm::dvec3& p : positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const double extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  grid.min = lo;
  grid.step = extent > 0 ? extent / grid.max_index : 1.0;
  return grid;
}

}  // namespace sww
