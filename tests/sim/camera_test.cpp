// marea::Camera without a GL context: the yaw/pitch convention, look_at()
// as the inverse of forward(), the view matrix and the GL projection's
// depth range.
#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include <cmath>

#include "marea/camera.hpp"

namespace {

using marea::Camera;

void expect_near(const glm::vec3& a, const glm::vec3& b, float tol, const char* what) {
  EXPECT_NEAR(a.x, b.x, tol) << what;
  EXPECT_NEAR(a.y, b.y, tol) << what;
  EXPECT_NEAR(a.z, b.z, tol) << what;
}

TEST(Camera, YawZeroLooksDownMinusZAndNinetyTowardMinusX) {
  Camera c;
  c.pitch_deg = 0;
  expect_near(c.forward(), {0, 0, -1}, 1e-6f, "yaw 0");
  expect_near(c.right(), {1, 0, 0}, 1e-6f, "right at yaw 0");
  c.yaw_deg = 90;  // compass: east
  expect_near(c.forward(), {1, 0, 0}, 1e-6f, "yaw 90");
  c.yaw_deg = 0;
  c.pitch_deg = 30;
  expect_near(c.forward(), {0, std::sin(glm::radians(30.0f)), -std::cos(glm::radians(30.0f))}, 1e-6f, "pitch 30");
  c.pitch_deg = 120;  // clamped to 89
  EXPECT_NEAR(c.forward().y, std::sin(glm::radians(89.0f)), 1e-6f);
}

TEST(Camera, LookAtPointsForwardAtTheTarget) {
  const glm::vec3 eye(4, 1.2f, 52), target(-3, 0, 40);
  const Camera c = Camera::look_at(eye, target, 40.0f);
  EXPECT_EQ(c.position, eye);
  EXPECT_EQ(c.fov_y_deg, 40.0f);
  expect_near(c.forward(), glm::normalize(target - eye), 1e-5f, "forward");
}

TEST(Camera, ViewPutsTheEyeAtTheOriginLookingDownMinusZ) {
  const Camera c = Camera::look_at({10, 5, -7}, {0, 2, 3});
  const glm::mat4 v = c.view();
  expect_near(glm::vec3(v * glm::vec4(c.position, 1)), {0, 0, 0}, 1e-4f, "eye");
  const glm::vec3 ahead = glm::vec3(v * glm::vec4(c.position + 5.0f * c.forward(), 1));
  expect_near(ahead, {0, 0, -5}, 1e-4f, "5 m ahead");
}

TEST(Camera, ProjectionMapsNearAndFarToMinusOneAndOne) {
  Camera c;
  c.near_m = 0.5f;
  c.far_m = 800.0f;
  const glm::mat4 p = c.projection(16.0f / 9.0f);
  auto ndc_z = [&](float d) {
    const glm::vec4 clip = p * glm::vec4(0, 0, -d, 1);
    return clip.z / clip.w;
  };
  EXPECT_NEAR(ndc_z(0.5f), -1.0f, 1e-5f);
  EXPECT_NEAR(ndc_z(800.0f), 1.0f, 1e-4f);
  // The vertical field of view: a point at the top edge of the view.
  const float t = std::tan(glm::radians(c.fov_y_deg) / 2);
  const glm::vec4 top = p * glm::vec4(0, 10 * t, -10, 1);
  EXPECT_NEAR(top.y / top.w, 1.0f, 1e-5f);
}

}  // namespace
