// Support for the "guest in the engine's frame" GL tests: a stand-in
// engine's own framebuffer (any colour format, a float depth texture), an
// opaque quad it draws before the water, and a snapshot of the GL state a
// guest must leave as found.
#pragma once

#include <epoxy/gl.h>
#include <glm/glm.hpp>

#include <array>
#include <map>
#include <string>
#include <vector>

namespace marea::test {

// The engine's framebuffer: a colour texture of `colour_format` (GL_RGBA8,
// GL_RGBA16F) and a GL_DEPTH_COMPONENT32F texture, w x h.
class EngineTarget {
 public:
  EngineTarget(int w, int h, GLenum colour_format);
  ~EngineTarget();
  EngineTarget(const EngineTarget&) = delete;
  EngineTarget& operator=(const EngineTarget&) = delete;
  bool complete() const;
  void bind() const;  // draw + read framebuffer, viewport (0, 0, w, h)
  GLuint fbo() const { return fbo_; }
  int width() const { return w_; }
  int height() const { return h_; }
  // Texel (x, y) with y up (GL order), RGBA as floats (0..1 for RGBA8).
  std::vector<float> read_colour() const;
  std::vector<float> read_depth() const;
  glm::vec4 colour_at(const std::vector<float>& c, int x, int y) const {
    const size_t i = (static_cast<size_t>(y) * static_cast<size_t>(w_) + static_cast<size_t>(x)) * 4;
    return {c[i], c[i + 1], c[i + 2], c[i + 3]};
  }
  float depth_at(const std::vector<float>& d, int x, int y) const {
    return d[static_cast<size_t>(y) * static_cast<size_t>(w_) + static_cast<size_t>(x)];
  }
  // Writes the colour (clamped to 0..1, top row first) as a PNG.
  void save_png(const std::string& path) const;

 private:
  int w_, h_;
  GLuint fbo_ = 0, colour_ = 0, depth_ = 0;
};

// The engine's opaque pass: flat-coloured quads in world space, drawn with
// its own program and vertex array, depth test `func`, depth writes on.
class EngineQuads {
 public:
  EngineQuads();
  ~EngineQuads();
  EngineQuads(const EngineQuads&) = delete;
  EngineQuads& operator=(const EngineQuads&) = delete;
  bool ok() const { return program_ != 0; }
  GLuint program() const { return program_; }
  GLuint vertex_array() const { return vao_; }
  // Corners in strip order (a, b, c, d: a-b-c and b-c-d triangles).
  void draw(const glm::mat4& view_proj, const std::array<glm::vec3, 4>& corners, const glm::vec4& colour,
            GLenum depth_func, const glm::vec4& clip_plane = glm::vec4(0, 0, 0, 1)) const;

 private:
  GLuint program_ = 0, vao_ = 0;
};

// Every piece of GL state the contract in marea/gl/frame.hpp names, and
// some it promises not to touch, by name.
using GlStateSnapshot = std::map<std::string, std::vector<double>>;
GlStateSnapshot snapshot_gl_state();
// "" when equal; else the names and values that differ.
std::string diff_gl_state(const GlStateSnapshot& before, const GlStateSnapshot& after);

// Pixel (x, y), y up, of a world point seen through view_proj in a w x h viewport at (vx, vy).
glm::ivec2 pixel_of(const glm::mat4& view_proj, const glm::vec3& world, int vx, int vy, int w, int h);

}  // namespace marea::test
