// Orbit camera math (see orbit_camera.h).
#include "orbit_camera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace sww::viewer {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kMaxPitch = 1.55f;  // just short of 90 degrees, so `up` stays defined

}  // namespace

void OrbitCamera::reset(const glm::vec3& center, float radius) {
  target_ = center;
  scene_radius_ = radius > 0.0f ? radius : 1.0f;
  const float half_fov = glm::radians(kFovYDegrees) * 0.5f;
  distance_ = scene_radius_ / std::sin(half_fov) * 1.05f;
  yaw_ = 0.0f;
  pitch_ = 0.25f;
  flight_time_ = flight_duration_ = 0.0f;
}

void OrbitCamera::orbit(float dx_pixels, float dy_pixels, float viewport_width) {
  const float per_pixel = 2.0f * kPi / std::max(viewport_width, 1.0f);
  yaw_ -= dx_pixels * per_pixel;
  pitch_ = std::clamp(pitch_ + dy_pixels * per_pixel, -kMaxPitch, kMaxPitch);
}

void OrbitCamera::pan(float dx_pixels, float dy_pixels, float viewport_height) {
  const glm::mat4 v = view();
  const glm::vec3 right(v[0][0], v[1][0], v[2][0]);
  const glm::vec3 up(v[0][1], v[1][1], v[2][1]);
  const float world_per_pixel = 2.0f * distance_ * std::tan(glm::radians(kFovYDegrees) * 0.5f) /
                                std::max(viewport_height, 1.0f);
  target_ += (-dx_pixels * right + dy_pixels * up) * world_per_pixel;
}

void OrbitCamera::zoom(float steps) {
  distance_ *= std::pow(0.9f, steps);
  distance_ = std::clamp(distance_, scene_radius_ * 1e-3f, scene_radius_ * 100.0f);
}

void OrbitCamera::fly_to(const glm::vec3& point, float distance, float seconds) {
  flight_from_ = target_;
  flight_to_ = point;
  flight_from_distance_ = distance_;
  flight_to_distance_ = distance;
  flight_time_ = 0.0f;
  flight_duration_ = std::max(seconds, 1e-3f);
}

bool OrbitCamera::update(float dt_seconds) {
  if (!flying()) return false;
  flight_time_ = std::min(flight_time_ + dt_seconds, flight_duration_);
  const float t = flight_time_ / flight_duration_;
  const float s = t * t * (3.0f - 2.0f * t);  // smoothstep: eases in and out
  target_ = flight_from_ + (flight_to_ - flight_from_) * s;
  distance_ = flight_from_distance_ + (flight_to_distance_ - flight_from_distance_) * s;
  return flying();
}

glm::vec3 OrbitCamera::eye() const {
  const glm::vec3 offset(std::cos(pitch_) * std::sin(yaw_), std::sin(pitch_),
                         std::cos(pitch_) * std::cos(yaw_));
  return target_ + offset * distance_;
}

glm::mat4 OrbitCamera::view() const {
  return glm::lookAt(eye(), target_, glm::vec3(0.0f, 1.0f, 0.0f));
}

glm::mat4 OrbitCamera::projection(float aspect) const {
  // Near and far planes bracket the scene sphere, kept positive when the eye is inside it.
  const float near_plane = std::max(distance_ - scene_radius_ * 1.5f, distance_ * 1e-3f);
  const float far_plane = distance_ + scene_radius_ * 1.5f;
  // A viewport taller than wide (two views side by side) keeps the field of view across it, so
  // that the scene sphere framed by reset() fits both ways.
  const float a = std::max(aspect, 1e-3f);
  const float half_fov = glm::radians(kFovYDegrees) * 0.5f;
  const float fov_y = a >= 1.0f ? 2.0f * half_fov : 2.0f * std::atan(std::tan(half_fov) / a);
  return glm::perspective(fov_y, a, near_plane, far_plane);
}

glm::vec3 OrbitCamera::project(const glm::vec3& point, const glm::vec2& viewport_size) const {
  const float aspect = viewport_size.x / std::max(viewport_size.y, 1.0f);
  const glm::vec4 clip = projection(aspect) * view() * glm::vec4(point, 1.0f);
  if (clip.w <= 0.0f) return glm::vec3(0.0f, 0.0f, 2.0f);
  const glm::vec3 ndc = glm::vec3(clip) / clip.w;
  return glm::vec3((ndc.x * 0.5f + 0.5f) * viewport_size.x, (0.5f - ndc.y * 0.5f) * viewport_size.y,
                   ndc.z);
}

}  // namespace sww::viewer
