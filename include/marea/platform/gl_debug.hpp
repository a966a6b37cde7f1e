// marea/platform/gl_debug.hpp -- routes KHR_debug messages of the current
// context to a marea::Logger (part of the optional marea::platform component).
//
// Usage (after making a context current):
//   auto debug = marea::platform::install_gl_debug_output(log);  // keep it alive
//
// Thread safety: the GL thread; the driver calls back on it (synchronous output).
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
