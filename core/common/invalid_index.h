// kInvalidIndex: the "no vertex / face / corner" value of every uint32_t index in the project
// (corner table opposites, retiler and coder indices, BVH nodes).
#pragma once

#include <cstdint>
#include <limits>

namespace sww {

constexpr uint32_t kInvalidIndex = std::numeric_limits<uint32_t>::max();

}  // namespace sww
