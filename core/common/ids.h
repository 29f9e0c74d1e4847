// Typed ids (as in Draco): VertexId, FaceId and CornerId cannot be mixed up by accident.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>

namespace sww {

template <typename Tag>
class StrongId {
 public:
  static constexpr uint32_t kInvalidValue = std::numeric_limits<uint32_t>::max();

  constexpr StrongId() = default;
  constexpr explicit StrongId(uint32_t value) : value_(value) {}

  static constexpr StrongId invalid() { return StrongId(); }
  constexpr bool is_valid() const { return value_ != kInvalidValue; }
  constexpr uint32_t value() const { return value_; }

  friend constexpr bool operator==(StrongId a, StrongId b) { return a.value_ == b.value_; }
  friend constexpr bool operator!=(StrongId a, StrongId b) { return a.value_ != b.value_; }
  friend constexpr bool operator<(StrongId a, StrongId b) { return a.value_ < b.value_; }

 private:
  uint32_t value_ = kInvalidValue;
};

using VertexId = StrongId<struct VertexTag>;
using FaceId = StrongId<struct FaceTag>;
using CornerId = StrongId<struct CornerTag>;

constexpr uint32_t kInvalidIndex = std::numeric_limits<uint32_t>::max();

}  // namespace sww

template <typename Tag>
struct std::hash<sww::StrongId<Tag>> {
  size_t operator()(sww::StrongId<Tag> id) const noexcept {
    return std::hash<uint32_t>()(id.value());
  }
};
