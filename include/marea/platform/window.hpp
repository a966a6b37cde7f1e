// marea/platform/window.hpp -- a GLFW window with an OpenGL 4.5 core
// context, for programs that have no window of their own (marea's viewer).
// Part of the optional marea::platform component:
//   find_package(marea REQUIRED COMPONENTS platform)  ->  marea::platform
//
// What it does NOT do: marea::gl never uses it (the renderer draws into the
// caller's framebuffer); no input handling beyond what GLFW gives through
// handle(); one window per object.
//
// Usage:
//   auto win = marea::platform::Window::create(1280, 720, "my water", log);
//   if (!win) { report(win.error()); return 1; }
//   while (!(*win)->should_close()) { draw(); (*win)->swap_and_poll(); }
//
// Thread safety: create and use on the main thread (GLFW's rule).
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
