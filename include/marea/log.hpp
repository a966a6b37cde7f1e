// marea/log.hpp -- how the library reports: one callback, stable message ids.
//
// What it is for: every diagnostic marea produces (a shader that does not
// compile, an image that cannot be read, a parameter out of range, a GL debug
// message) goes to the Logger the caller passed in. The library never writes
// to stdout/stderr and never exits; the application decides what to show.
//
// What it does NOT do: no global logger, no formatting policy, no files.
//
// Usage:
//   marea::Logger log{[](const marea::LogMessage& m) {
//     std::fprintf(stderr, "[%s] %s: %s\n", marea::to_string(m.level),
//                  std::string(m.id).c_str(), std::string(m.text).c_str());
//   }};
//   auto ocean = marea::Ocean::create(desc, log);   // components keep a copy of the Logger
//
// Thread safety: a Logger may be called from several threads at once (the
// FFT worker pool, for instance); the callback must tolerate that.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <utility>

namespace marea {

enum class LogLevel { debug, info, warning, error };

constexpr const char* to_string(LogLevel level) {
  switch (level) {
    case LogLevel::debug: return "debug";
    case LogLevel::info: return "info";
    case LogLevel::warning: return "warning";
    case LogLevel::error: return "error";
  }
  return "?";
}

struct LogMessage {
  LogLevel level = LogLevel::info;
  // Stable, dotted identifier such as "shader.compile_failed" or
  // "texture.load_failed": match on this, not on the text.
  std::string_view id;
  // Human-readable text naming the input and the reason.
  std::string_view text;
};

using LogCallback = std::function<void(const LogMessage&)>;

// A cheap-to-copy handle to the application's callback. A default-constructed
// Logger discards everything.
class Logger {
 public:
  Logger() = default;
  explicit Logger(LogCallback callback) : callback_(std::move(callback)) {}

  void log(LogLevel level, std::string_view id, std::string_view text) const {
    if (callback_) callback_(LogMessage{level, id, text});
  }
  void debug(std::string_view id, std::string_view text) const { log(LogLevel::debug, id, text); }
  void info(std::string_view id, std::string_view text) const { log(LogLevel::info, id, text); }
  void warning(std::string_view id, std::string_view text) const { log(LogLevel::warning, id, text); }
  void error(std::string_view id, std::string_view text) const { log(LogLevel::error, id, text); }

  explicit operator bool() const { return static_cast<bool>(callback_); }

 private:
  LogCallback callback_;
};

}  // namespace marea
