#include "marea/platform/headless_context.hpp"

#include <epoxy/egl.h>
#include <epoxy/gl.h>
#include <cstdio>

#include <cstring>

namespace marea::platform {
namespace {

Error egl_error(const Logger& log, const char* id, const std::string& what) {
  std::string text = what + " (eglGetError 0x";
  char buf[16];
  std::snprintf(buf, sizeof buf, "%04X", static_cast<unsigned>(eglGetError()));
  text += buf;
  text += ")";
  log.error(id, text);
  return Error{id, text};
}

}  // namespace

Result<std::unique_ptr<HeadlessContext>> HeadlessContext::create(const Logger& log) {
  // Prefer the surfaceless Mesa platform: no X server, no GPU device needed.
  auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  EGLDisplay display = EGL_NO_DISPLAY;
  if (get_platform_display)
    display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display == EGL_NO_DISPLAY) display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  if (display == EGL_NO_DISPLAY)
    return egl_error(log, "platform.egl_no_display", "no EGL display (surfaceless Mesa platform unavailable)");
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor))
    return egl_error(log, "platform.egl_init_failed", "eglInitialize failed");
  if (!eglBindAPI(EGL_OPENGL_API)) {
    eglTerminate(display);
    return egl_error(log, "platform.egl_no_opengl", "EGL cannot bind desktop OpenGL");
  }
  const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                   EGL_NONE};
  EGLConfig config = nullptr;
  EGLint num_configs = 0;
  // Surfaceless contexts may need no config at all; try one, else none.
  if (!eglChooseConfig(display, config_attribs, &config, 1, &num_configs) || num_configs == 0) config = nullptr;
  const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                                    EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                    EGL_CONTEXT_OPENGL_DEBUG, EGL_TRUE, EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attribs);
  if (context == EGL_NO_CONTEXT) {
    Error e = egl_error(log, "platform.egl_no_context", "cannot create an OpenGL 4.5 core context");
    eglTerminate(display);
    return e;
  }
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    Error e = egl_error(log, "platform.egl_make_current_failed", "eglMakeCurrent (surfaceless) failed");
    eglDestroyContext(display, context);
    eglTerminate(display);
    return e;
  }
  std::unique_ptr<HeadlessContext> ctx(new HeadlessContext());
  ctx->display_ = display;
  ctx->context_ = context;
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  ctx->renderer_ = renderer ? renderer : "?";
  ctx->version_ = version ? version : "?";
  log.info("platform.context", "headless EGL context: " + ctx->version_ + " on " + ctx->renderer_);
  return ctx;
}

HeadlessContext::~HeadlessContext() {
  auto display = static_cast<EGLDisplay>(display_);
  eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display, static_cast<EGLContext>(context_));
  eglTerminate(display);
}

}  // namespace marea::platform
