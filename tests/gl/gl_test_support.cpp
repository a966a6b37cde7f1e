#include "gl/gl_test_support.hpp"

#include <epoxy/gl.h>

#include <cstdio>
#include <memory>

#include "marea/platform/gl_debug.hpp"
#include "marea/platform/headless_context.hpp"

namespace marea::test {
namespace {

struct ProcessContext {
  std::unique_ptr<platform::HeadlessContext> context;
  std::shared_ptr<void> debug;
  std::string failure;
  CapturedLog* sink = nullptr;  // the running test's log
};

ProcessContext& process_context() {
  static ProcessContext pc = [] {
    ProcessContext p;
    Logger log([](const LogMessage& m) {
      std::fprintf(stderr, "[%s] %.*s: %.*s\n", to_string(m.level), static_cast<int>(m.id.size()), m.id.data(),
                   static_cast<int>(m.text.size()), m.text.data());
    });
    auto ctx = platform::HeadlessContext::create(log);
    if (!ctx) {
      p.failure = ctx.error().message;
      return p;
    }
    p.context = std::move(*ctx);
    return p;
  }();
  return pc;
}

}  // namespace

bool CapturedLog::has(std::string_view id) const {
  for (const auto& e : entries)
    if (e.id == id) return true;
  return false;
}

bool CapturedLog::has(std::string_view id, std::string_view needle) const {
  for (const auto& e : entries)
    if (e.id == id && e.text.find(needle) != std::string::npos) return true;
  return false;
}

size_t CapturedLog::count_level(LogLevel level) const {
  size_t n = 0;
  for (const auto& e : entries) n += e.level == level ? 1 : 0;
  return n;
}

std::string CapturedLog::dump() const {
  std::string s;
  for (const auto& e : entries) s += std::string("[") + to_string(e.level) + "] " + e.id + ": " + e.text + "\n";
  return s;
}

Logger GLTest::logger() {
  return Logger([this](const LogMessage& m) {
    captured.entries.push_back({m.level, std::string(m.id), std::string(m.text)});
  });
}

void GLTest::SetUp() {
  auto& pc = process_context();
  if (!pc.context) GTEST_SKIP() << "no headless OpenGL 4.5 context: " << pc.failure;
  // KHR_debug messages go to this test's captured log.
  pc.debug = platform::install_gl_debug_output(logger());
  drain_gl_errors();
}

void GLTest::TearDown() {
  auto& pc = process_context();
  if (!pc.context) return;
  MAREA_VERIFY_NO_GL_ERROR();
  glFinish();
  pc.debug.reset();
  glDebugMessageCallback(nullptr, nullptr);
  bool gl_error_reported = false;
  for (const auto& e : captured.entries) gl_error_reported |= e.id == "gl.debug" && e.level == LogLevel::error;
  EXPECT_FALSE(gl_error_reported) << "KHR_debug reported GL errors during the test:\n" << captured.dump();
}

std::string drain_gl_errors() {
  std::string errors;
  for (int i = 0; i < 32; ++i) {
    GLenum e = glGetError();
    if (e == GL_NO_ERROR) break;
    char buf[32];
    std::snprintf(buf, sizeof buf, "0x%04X ", e);
    errors += buf;
  }
  return errors;
}

}  // namespace marea::test

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
