// Free-flight controls for the viewer, driving a marea::Camera:
// WASD move, Q/E down/up, Shift x5, right mouse button drag to look, scroll
// wheel to change speed. App-side only: the library never reads input.
#pragma once

#include "marea/camera.hpp"

struct GLFWwindow;

namespace marea::app {

class FlyController {
 public:
  float speed_mps = 10.0f;

  // Reads the window's keyboard/mouse state and moves `camera` over dt.
  // Input ImGui wants (its window has focus/hover) is left alone.
  void update(GLFWwindow* window, double dt_s, bool ui_wants_keyboard, bool ui_wants_mouse, Camera& camera);
  void on_scroll(double dy);

 private:
  double last_x_ = 0, last_y_ = 0;
  bool dragging_ = false;
};

}  // namespace marea::app
