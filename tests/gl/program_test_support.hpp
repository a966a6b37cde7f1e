// Test support for Program tests: a small offscreen target, a full-screen
// draw, and the pixel predicates the business-rule tests measure with
// (solid colour; the fallback's magenta/black stripes).
#pragma once

#include <epoxy/gl.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include "gl/gl_test_support.hpp"
#include "gl/image_compare.hpp"
#include "marea/gl/gl_object.hpp"
#include "marea/gl/program.hpp"

namespace marea::test {

using Rgba = std::array<int, 4>;

inline Rgba pixel(const Rgba8Image& image, size_t i) {
  return {image.pixels[4 * i], image.pixels[4 * i + 1], image.pixels[4 * i + 2], image.pixels[4 * i + 3]};
}

// Every pixel equals `colour` within `tolerance` per channel.
inline bool is_solid(const Rgba8Image& image, Rgba colour, int tolerance = 0) {
  if (image.pixels.empty()) return false;
  for (size_t i = 0; i < image.pixels.size() / 4; ++i) {
    const Rgba p = pixel(image, i);
    for (int c = 0; c < 4; ++c)
      if (std::abs(p[static_cast<size_t>(c)] - colour[static_cast<size_t>(c)]) > tolerance) return false;
  }
  return true;
}

// The fallback's look: only pure magenta and pure black, each on at least a
// quarter of the pixels (45-degree stripes of equal width).
inline bool is_fallback_stripes(const Rgba8Image& image) {
  const size_t n = image.pixels.size() / 4;
  size_t magenta = 0, black = 0;
  for (size_t i = 0; i < n; ++i) {
    const Rgba p = pixel(image, i);
    if (p == Rgba{255, 0, 255, 255})
      ++magenta;
    else if (p == Rgba{0, 0, 0, 255})
      ++black;
    else
      return false;
  }
  return n > 0 && magenta * 4 >= n && black * 4 >= n;
}

// "N colours: (r,g,b,a) x count, ..." for failure messages.
inline std::string describe(const Rgba8Image& image) {
  std::map<Rgba, size_t> histogram;
  for (size_t i = 0; i < image.pixels.size() / 4; ++i) ++histogram[pixel(image, i)];
  std::ostringstream s;
  s << histogram.size() << " colours:";
  int shown = 0;
  for (const auto& [c, count] : histogram) {
    if (++shown > 6) break;
    s << " (" << c[0] << "," << c[1] << "," << c[2] << "," << c[3] << ")x" << count;
  }
  return s.str();
}

class ProgramTest : public GLTest {
 protected:
  static constexpr int kSize = 32;  // pixels; llvmpipe is slow, the predicates need few

  void SetUp() override {
    GLTest::SetUp();
    if (IsSkipped()) return;
    GLuint id = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &id);
    colour_ = gl::GlObject(id, gl::GlObjectKind::texture);
    glTextureStorage2D(id, 1, GL_RGBA8, kSize, kSize);
    glCreateFramebuffers(1, &id);
    fbo_ = gl::GlObject(id, gl::GlObjectKind::framebuffer);
    glNamedFramebufferTexture(id, GL_COLOR_ATTACHMENT0, colour_.id(), 0);
    glCreateVertexArrays(1, &id);
    vao_ = gl::GlObject(id, gl::GlObjectKind::vertex_array);
  }
  void TearDown() override {
    fbo_.reset();
    colour_.reset();
    vao_.reset();
    GLTest::TearDown();
  }

  // Clears to a grey no test shader draws, draws one full-screen triangle
  // (vertices from gl_VertexID, no attributes) and reads the pixels back.
  Rgba8Image draw(const gl::Program& program) {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
    glViewport(0, 0, kSize, kSize);
    glClearColor(0.5f, 0.5f, 0.5f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    program.use();
    glBindVertexArray(vao_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glUseProgram(0);
    Rgba8Image image = read_framebuffer(kSize, kSize);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return image;
  }

  // Drops the KHR_debug reports of shader compile/link errors that a test
  // provoked on purpose (the GLTest teardown fails on any gl.debug error).
  // Only messages that are about shaders go; any other GL error stays.
  void forget_provoked_shader_errors() {
    auto& e = captured.entries;
    e.erase(std::remove_if(e.begin(), e.end(),
                           [](const CapturedLog::Entry& x) { return x.id == "gl.debug" && is_shader_report(x.text); }),
            e.end());
  }

  // Mesa's compiler messages start "0:7(13): error: ..."; Program mutes them
  // (source SHADER_COMPILER), so this is a safety net for other drivers.
  static bool is_shader_report(const std::string& text) {
    static const std::regex compiler(R"(^\d+:\d+\(\d+\): (error|warning))");
    return std::regex_search(text, compiler) || text.find("shader") != std::string::npos;
  }

  gl::GlObject colour_, fbo_, vao_;
};

}  // namespace marea::test
