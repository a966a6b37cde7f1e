#include "marea/platform/gl_debug.hpp"

#include <epoxy/gl.h>

#include <string>

namespace marea::platform {
namespace {

void GLAPIENTRY on_debug_message(GLenum /*source*/, GLenum type, GLuint id, GLenum severity,
                                 GLsizei length, const GLchar* message, const void* user) {
  // Notifications (buffer placement hints etc.) are noise at info level.
  if (severity == GL_DEBUG_SEVERITY_NOTIFICATION) return;
  const auto* log = static_cast<const Logger*>(user);
  std::string text(message, length > 0 ? static_cast<size_t>(length) : std::char_traits<char>::length(message));
  text += " (GL debug id " + std::to_string(id) + ")";
  LogLevel level = LogLevel::info;
  if (type == GL_DEBUG_TYPE_ERROR || severity == GL_DEBUG_SEVERITY_HIGH) level = LogLevel::error;
  else if (severity == GL_DEBUG_SEVERITY_MEDIUM) level = LogLevel::warning;
  log->log(level, "gl.debug", text);
}

}  // namespace

std::shared_ptr<void> install_gl_debug_output(const Logger& log) {
  if (!(epoxy_gl_version() >= 43 || epoxy_has_gl_extension("GL_KHR_debug"))) {
    log.info("gl.debug_unavailable", "KHR_debug is not available; GL errors are checked with glGetError only");
    return nullptr;
  }
  auto owned = std::make_shared<Logger>(log);
  glEnable(GL_DEBUG_OUTPUT);
  glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  glDebugMessageCallback(on_debug_message, owned.get());
  return owned;
}

}  // namespace marea::platform
