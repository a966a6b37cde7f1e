#include "marea/platform/window.hpp"

#include <epoxy/gl.h>
#include <GLFW/glfw3.h>

#include <cstdlib>

namespace marea::platform {
namespace {
// GLFW reports errors through a process-wide callback with no user pointer;
// the message is kept here and attached to the Error we return.
thread_local std::string g_last_glfw_error;
void on_glfw_error(int code, const char* description) {
  g_last_glfw_error = std::string(description ? description : "?") + " (GLFW error " + std::to_string(code) + ")";
}
}  // namespace

bool Window::display_available() {
  const char* x11 = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  return (x11 && *x11) || (wayland && *wayland);
}

Result<std::unique_ptr<Window>> Window::create(int width, int height, const std::string& title,
                                               const Logger& log) {
  glfwSetErrorCallback(on_glfw_error);
  if (!glfwInit()) {
    Error e{"platform.glfw_init_failed", "cannot initialise GLFW: " + g_last_glfw_error};
    log.error(e.id, e.message);
    return e;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, GLFW_TRUE);
  GLFWwindow* handle = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!handle) {
    Error e{"platform.glfw_no_window", "cannot open a window with an OpenGL 4.5 core context: " + g_last_glfw_error};
    log.error(e.id, e.message);
    glfwTerminate();
    return e;
  }
  glfwMakeContextCurrent(handle);
  glfwSwapInterval(1);
  std::unique_ptr<Window> w(new Window());
  w->window_ = handle;
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  log.info("platform.context", std::string("window context: ") + (version ? version : "?") + " on " +
                                   (renderer ? renderer : "?"));
  return w;
}

Window::~Window() {
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

bool Window::should_close() const { return glfwWindowShouldClose(window_) != 0; }

void Window::swap_and_poll() {
  glfwSwapBuffers(window_);
  glfwPollEvents();
}

void Window::framebuffer_size(int& width, int& height) const { glfwGetFramebufferSize(window_, &width, &height); }

}  // namespace marea::platform
