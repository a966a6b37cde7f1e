// Camera maths (marea/camera.hpp): yaw/pitch to a view matrix, the GL
// projection, and the renderers' FrameViews of a camera.
#include "marea/camera.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>

namespace marea {

glm::vec3 Camera::forward() const {
  const float pitch = glm::radians(std::clamp(pitch_deg, -89.0f, 89.0f));
  const float yaw = glm::radians(yaw_deg);
  // yaw is a compass heading (marea/azimuth.hpp): 0 looks down -Z (north),
  // 90 toward +X (east)
  // turned counter-clockwise seen from above.
  return {std::sin(yaw) * std::cos(pitch), std::sin(pitch), -std::cos(yaw) * std::cos(pitch)};
}

glm::vec3 Camera::right() const { return glm::normalize(glm::cross(forward(), glm::vec3(0, 1, 0))); }

glm::mat4 Camera::view() const { return glm::lookAt(position, position + forward(), glm::vec3(0, 1, 0)); }

glm::mat4 Camera::projection(float aspect) const {
  assert(aspect > 0 && near_m > 0 && far_m > near_m && "Camera::projection: bad aspect or clip planes");
  return glm::perspective(glm::radians(std::clamp(fov_y_deg, 1.0f, 170.0f)), aspect, near_m, far_m);
}

FrameView Camera::frame_view(float aspect, const DepthConvention& depth) const {
  FrameView v;
  v.view = view();
  v.projection = convert_projection(projection(aspect), depth);
  v.eye = position;
  v.depth = depth;
  return v;
}

glm::mat4 Camera::infinite_projection(float aspect, const DepthConvention& depth) const {
  const float near_plane = std::isfinite(near_m) ? std::clamp(near_m, 1e-3f, 100.0f) : 0.1f;
  const float fov = std::isfinite(fov_y_deg) ? std::clamp(fov_y_deg, 1.0f, 170.0f) : 55.0f;
  return perspective(glm::radians(fov), aspect, near_plane, kInfiniteFar, depth);
}

FrameView Camera::infinite_frame_view(float aspect, float min_eye_y_m, const DepthConvention& depth) const {
  Camera c = *this;
  if (!std::isfinite(c.position.x) || !std::isfinite(c.position.y) || !std::isfinite(c.position.z))
    c.position = glm::vec3(0, 10, 0);
  c.position.y = std::max(c.position.y, min_eye_y_m);
  FrameView v;
  v.view = c.view();
  v.projection = c.infinite_projection(aspect, depth);
  v.eye = c.position;
  v.depth = depth;
  return v;
}

Camera Camera::look_at(const glm::vec3& eye, const glm::vec3& target, float fov_y_deg) {
  Camera c;
  c.position = eye;
  c.fov_y_deg = fov_y_deg;
  const glm::vec3 d = glm::normalize(target - eye);
  c.pitch_deg = glm::degrees(std::asin(std::clamp(d.y, -1.0f, 1.0f)));
  c.yaw_deg = glm::degrees(std::atan2(d.x, -d.z));
  return c;
}

}  // namespace marea
