// Shared support for GL tests: one headless EGL context per test process,
// a fixture that skips (saying why) only when no context can be made, and a
// GL error check after every test (Magnum's MAREA_VERIFY_NO_GL_ERROR habit).
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "marea/log.hpp"

namespace marea::test {

// Everything the library logged during the current test.
struct CapturedLog {
  struct Entry {
    LogLevel level;
    std::string id;
    std::string text;
  };
  std::vector<Entry> entries;
  bool has(std::string_view id) const;
  // True when some entry's id is `id` and its text contains `needle`.
  bool has(std::string_view id, std::string_view needle) const;
  size_t count_level(LogLevel level) const;
  std::string dump() const;
};

class GLTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;
  // A Logger that appends to `captured` (and to the process log).
  Logger logger();
  CapturedLog captured;
};

// glGetError drained; returns the list of errors as text ("" when none).
std::string drain_gl_errors();

}  // namespace marea::test

#define MAREA_VERIFY_NO_GL_ERROR() EXPECT_EQ(::marea::test::drain_gl_errors(), "")
