// Routes KHR_debug messages of the current context to a marea::Logger.
#pragma once

#include <memory>

#include "marea/log.hpp"

namespace marea::platform {

// Enables synchronous debug output on the current context and forwards each
// message as "gl.debug" (errors as LogLevel::error). The returned object owns
// the Logger copy the GL driver calls back into; keep it alive as long as the
// context. Returns nullptr when KHR_debug is unavailable (logged as info).
std::shared_ptr<void> install_gl_debug_output(const Logger& log);

}  // namespace marea::platform
