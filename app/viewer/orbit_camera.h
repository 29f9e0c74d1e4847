// OrbitCamera: the shared camera of all views, with MeshLab/Polyscope conventions: orbit with
// the left button, pan with the right or middle button, zoom with the wheel, reset to frame the
// model, and a short animated flight to a point (failure debugging).
//
// Plain math on GLM, no GL: the renderer only reads view() and projection().
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace sww::viewer {

class OrbitCamera {
 public:
  static constexpr float kFovYDegrees = 40.0f;

  // Frames a sphere of `radius` around `center`, looking from the front (-z) and a little above.
  void reset(const glm::vec3& center, float radius);

  // Mouse motion in pixels. Orbiting a full viewport width turns by 360 degrees; pitch is
  // clamped short of the poles. Panning moves the target so the point under the cursor follows
  // it (at the target's depth) in a viewport `viewport_height` pixels tall.
  void orbit(float dx_pixels, float dy_pixels, float viewport_width);
  void pan(float dx_pixels, float dy_pixels, float viewport_height);
  // Wheel steps: positive zooms in, each step by 10 %.
  void zoom(float steps);

  // Starts a flight that centres `point` at `distance` in `seconds`; update() advances it.
  void fly_to(const glm::vec3& point, float distance, float seconds);
  // Advances a running flight by `dt_seconds`; returns true while it is still moving.
  bool update(float dt_seconds);
  bool flying() const { return flight_time_ < flight_duration_; }

  glm::mat4 view() const;
  glm::mat4 projection(float aspect) const;
  glm::vec3 eye() const;
  const glm::vec3& target() const { return target_; }
  float distance() const { return distance_; }
  float scene_radius() const { return scene_radius_; }
  float yaw() const { return yaw_; }
  float pitch() const { return pitch_; }

  // Projects a world point to pixel coordinates (origin top left) of a viewport; z > 1 or < -1
  // in the returned value's third component means outside the depth range.
  glm::vec3 project(const glm::vec3& point, const glm::vec2& viewport_size) const;

 private:
  glm::vec3 target_{0.0f};
  float distance_ = 3.0f;
  float yaw_ = 0.0f;    // radians about +y
  float pitch_ = 0.3f;  // radians above the xz plane
  float scene_radius_ = 1.0f;
  // Flight: interpolates target and distance from the start values.
  glm::vec3 flight_from_{0.0f}, flight_to_{0.0f};
  float flight_from_distance_ = 0, flight_to_distance_ = 0;
  float flight_time_ = 0, flight_duration_ = 0;
};

}  // namespace sww::viewer
