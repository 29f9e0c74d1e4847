// Orbit camera: framing, orbit, pan, zoom and flights.
#include "orbit_camera.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

namespace sww::viewer {
namespace {

TEST(OrbitCamera, ResetFramesTheSphere) {
  OrbitCamera camera;
  camera.reset(glm::vec3(1, 2, 3), 2.0f);
  EXPECT_EQ(camera.target(), glm::vec3(1, 2, 3));
  // The whole sphere projects inside a square viewport.
  for (const glm::vec3& d : {glm::vec3(2, 0, 0), glm::vec3(0, 2, 0), glm::vec3(0, 0, 2),
                             glm::vec3(-2, 0, 0), glm::vec3(0, -2, 0)}) {
    const glm::vec3 p = camera.project(glm::vec3(1, 2, 3) + d, glm::vec2(800, 800));
    EXPECT_GE(p.x, 0.0f);
    EXPECT_LE(p.x, 800.0f);
    EXPECT_GE(p.y, 0.0f);
    EXPECT_LE(p.y, 800.0f);
  }
  const glm::vec3 centre = camera.project(glm::vec3(1, 2, 3), glm::vec2(800, 600));
  EXPECT_NEAR(centre.x, 400.0f, 0.5f);
  EXPECT_NEAR(centre.y, 300.0f, 0.5f);
}

TEST(OrbitCamera, OrbitKeepsTheDistanceAndClampsPitch) {
  OrbitCamera camera;
  camera.reset(glm::vec3(0), 1.0f);
  const float distance = camera.distance();
  camera.orbit(200.0f, 0.0f, 800.0f);  // a quarter turn
  EXPECT_NEAR(glm::length(camera.eye() - camera.target()), distance, 1e-4f);
  EXPECT_NEAR(camera.yaw(), -3.14159265f / 2, 1e-4f);
  camera.orbit(0.0f, 100000.0f, 800.0f);
  EXPECT_LT(camera.pitch(), 1.5708f);
  EXPECT_GT(camera.pitch(), 1.5f);
}

TEST(OrbitCamera, PanMovesTheTargetAcrossTheScreen) {
  OrbitCamera camera;
  camera.reset(glm::vec3(0), 1.0f);
  const glm::vec3 before = camera.project(glm::vec3(0), glm::vec2(800, 800));
  camera.pan(100.0f, 0.0f, 800.0f);
  // The old target follows the cursor: 100 pixels to the right.
  const glm::vec3 after = camera.project(glm::vec3(0), glm::vec2(800, 800));
  EXPECT_NEAR(after.x - before.x, 100.0f, 1.0f);
  EXPECT_NEAR(after.y - before.y, 0.0f, 1.0f);
}

TEST(OrbitCamera, ZoomAndFlight) {
  OrbitCamera camera;
  camera.reset(glm::vec3(0), 1.0f);
  const float d = camera.distance();
  camera.zoom(1.0f);
  EXPECT_NEAR(camera.distance(), d * 0.9f, 1e-5f);
  camera.zoom(-1.0f);
  EXPECT_NEAR(camera.distance(), d, 1e-5f);
  camera.fly_to(glm::vec3(1, 0, 0), 0.5f, 1.0f);
  EXPECT_TRUE(camera.update(0.5f));
  EXPECT_NEAR(camera.target().x, 0.5f, 1e-5f);  // smoothstep is 0.5 at half time
  EXPECT_FALSE(camera.update(0.6f));
  EXPECT_EQ(camera.target(), glm::vec3(1, 0, 0));
  EXPECT_FLOAT_EQ(camera.distance(), 0.5f);
}

}  // namespace
}  // namespace sww::viewer
