// The headless context the renderer draws into: GL 4.5 core with compute.
#include <epoxy/gl.h>

#include "gl/gl_test_support.hpp"

namespace marea::test {
namespace {

class ContextGLTest : public GLTest {};

TEST_F(ContextGLTest, IsOpenGL45CoreWithCompute) {
  GLint major = 0, minor = 0, profile = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  EXPECT_GE(major * 10 + minor, 45);
  EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT);
  GLint work_group_count = 0;
  glGetIntegeri_v(GL_MAX_COMPUTE_WORK_GROUP_COUNT, 0, &work_group_count);
  EXPECT_GT(work_group_count, 0);
}

TEST_F(ContextGLTest, DebugOutputReachesTheLogger) {
  // An invalid enum must come back through KHR_debug as a "gl.debug" error.
  glEnable(0xFFFF);
  EXPECT_NE(drain_gl_errors(), "");
  EXPECT_TRUE(captured.has("gl.debug")) << captured.dump();
  captured.entries.clear();  // the error was provoked on purpose
}

}  // namespace
}  // namespace marea::test
