// The application's side of marea's log callback: messages go to stderr
// and into a short ring buffer the viewer shows in its panel.
#pragma once

#include <cstdio>
#include <deque>
#include <memory>
#include <mutex>
#include <string>

#include "marea/log.hpp"

namespace marea::app {

class AppLog {
 public:
  struct Line {
    LogLevel level;
    std::string text;
  };
  // `min_level`: messages below it are not printed (they are still kept).
  explicit AppLog(LogLevel min_level = LogLevel::info) : state_(std::make_shared<State>()) {
    state_->min_level = min_level;
  }
  Logger logger() const {
    return Logger([state = state_](const LogMessage& m) {
      std::string line = std::string(m.id) + ": " + std::string(m.text);
      std::lock_guard lock(state->mutex);
      if (m.level >= LogLevel::warning) state->warned = true;
      if (m.level >= state->min_level) std::fprintf(stderr, "[%s] %s\n", to_string(m.level), line.c_str());
      state->lines.push_back({m.level, std::move(line)});
      if (state->lines.size() > 200) state->lines.pop_front();
    });
  }
  // Whether a warning or an error (a fallback) was logged so far.
  bool warned() const {
    std::lock_guard lock(state_->mutex);
    return state_->warned;
  }
  std::deque<Line> lines() const {
    std::lock_guard lock(state_->mutex);
    return state_->lines;
  }

 private:
  struct State {
    std::mutex mutex;
    std::deque<Line> lines;
    LogLevel min_level = LogLevel::info;
    bool warned = false;
  };
  std::shared_ptr<State> state_;
};

}  // namespace marea::app
