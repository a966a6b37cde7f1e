// logged_error.hpp (internal) -- the library's failure convention in one
// place (marea/result.hpp): a function that returns an Error also logs that
// same Error, with its stable dotted id, through the caller's Logger.
#pragma once

#include <cstdio>
#include <string>
#include <utility>

#include "marea/log.hpp"
#include "marea/result.hpp"

namespace marea::detail {

// A number as a message shows it: printf's %g (six significant digits).
inline std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// Logs {id, message} as an error and returns it, for `return
// logged_error(log, "bake.io", "...");`.
inline Error logged_error(const Logger& log, const char* id, std::string message) {
  Error e{id, std::move(message)};
  log.error(e.id, e.message);
  return e;
}

}  // namespace marea::detail
