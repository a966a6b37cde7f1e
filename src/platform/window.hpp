// A GLFW window with an OpenGL 4.5 core context, for the viewer.
// Application-side: the library never owns the window.
#pragma once

#include <memory>
#include <string>

#include "marea/log.hpp"
#include "marea/result.hpp"

struct GLFWwindow;

namespace marea::platform {

class Window {
 public:
  // Opens a window and makes its context current. Fails with
  // "platform.glfw_*" when there is no display or no 4.5 core context.
  static Result<std::unique_ptr<Window>> create(int width, int height, const std::string& title,
                                                const Logger& log);
  // True when a display is reachable (X11 DISPLAY or WAYLAND_DISPLAY set).
  static bool display_available();
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  GLFWwindow* handle() const { return window_; }
  bool should_close() const;
  void swap_and_poll();
  void framebuffer_size(int& width, int& height) const;

 private:
  Window() = default;
  GLFWwindow* window_ = nullptr;
};

}  // namespace marea::platform
