// marea/platform/headless_context.hpp -- a headless OpenGL 4.5 core
// context on EGL's surfaceless platform (EGL_PLATFORM_SURFACELESS_MESA:
// Mesa, llvmpipe where there is no GPU), for programs without a context of
// their own: batch renders, tests, CI. Part of the optional marea::platform
// component: find_package(marea REQUIRED COMPONENTS platform).
//
// What it does NOT do: no window, no default framebuffer to draw into --
// bind a framebuffer object of your own (marea::gl::RenderTarget is one);
// marea::gl never calls it. An engine that makes its own context (WGL, GLX,
// EGL, GLFW, SDL) does not need this component: examples/embed_ocean.
//
// Thread safety: the context is current on the thread that created it.
//
// Usage:
//   auto ctx = marea::platform::HeadlessContext::create(log);
//   if (!ctx) { report(ctx.error()); return 1; }
//   // the context is current on this thread; render into an FBO.
#pragma once

#include <memory>
#include <string>

#include "marea/log.hpp"
#include "marea/result.hpp"

namespace marea::platform {

class HeadlessContext {
 public:
  // Creates the context and makes it current on the calling thread. Fails
  // with "platform.egl_*" errors when EGL or a 4.5 core context is missing.
  static Result<std::unique_ptr<HeadlessContext>> create(const Logger& log);
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

  const std::string& renderer() const { return renderer_; }  // GL_RENDERER
  const std::string& version() const { return version_; }    // GL_VERSION

 private:
  HeadlessContext() = default;
  void* display_ = nullptr;
  void* context_ = nullptr;
  std::string renderer_, version_;
};

}  // namespace marea::platform
