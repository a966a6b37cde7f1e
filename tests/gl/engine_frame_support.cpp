// Stand-in engine for the guest-frame GL tests (engine_frame_support.hpp).
#include "gl/engine_frame_support.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gl/image_compare.hpp"

namespace marea::test {

EngineTarget::EngineTarget(int w, int h, GLenum colour_format) : w_(w), h_(h) {
  glCreateTextures(GL_TEXTURE_2D, 1, &colour_);
  glTextureStorage2D(colour_, 1, colour_format, w, h);
  glCreateTextures(GL_TEXTURE_2D, 1, &depth_);
  glTextureStorage2D(depth_, 1, GL_DEPTH_COMPONENT32F, w, h);
  glCreateFramebuffers(1, &fbo_);
  glNamedFramebufferTexture(fbo_, GL_COLOR_ATTACHMENT0, colour_, 0);
  glNamedFramebufferTexture(fbo_, GL_DEPTH_ATTACHMENT, depth_, 0);
}

EngineTarget::~EngineTarget() {
  glDeleteFramebuffers(1, &fbo_);
  glDeleteTextures(1, &colour_);
  glDeleteTextures(1, &depth_);
}

bool EngineTarget::complete() const {
  return glCheckNamedFramebufferStatus(fbo_, GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
}

void EngineTarget::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, w_, h_);
}

std::vector<float> EngineTarget::read_colour() const {
  std::vector<float> c(static_cast<size_t>(w_) * static_cast<size_t>(h_) * 4);
  glGetTextureImage(colour_, 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(c.size() * sizeof(float)), c.data());
  return c;
}

std::vector<float> EngineTarget::read_depth() const {
  std::vector<float> d(static_cast<size_t>(w_) * static_cast<size_t>(h_));
  glGetTextureImage(depth_, 0, GL_DEPTH_COMPONENT, GL_FLOAT, static_cast<GLsizei>(d.size() * sizeof(float)),
                    d.data());
  return d;
}

void EngineTarget::save_png(const std::string& path) const {
  const std::vector<float> c = read_colour();
  Rgba8Image img;
  img.width = w_;
  img.height = h_;
  img.pixels.resize(static_cast<size_t>(w_) * static_cast<size_t>(h_) * 4);
  for (int y = 0; y < h_; ++y)
    for (int x = 0; x < w_; ++x)
      for (int k = 0; k < 4; ++k) {
        const float v = c[(static_cast<size_t>(y) * static_cast<size_t>(w_) + static_cast<size_t>(x)) * 4 +
                          static_cast<size_t>(k)];
        img.pixels[(static_cast<size_t>(h_ - 1 - y) * static_cast<size_t>(w_) + static_cast<size_t>(x)) * 4 +
                   static_cast<size_t>(k)] = static_cast<uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
      }
  write_png(path, img);
}

namespace {

const char* kQuadVert = R"(#version 450 core
uniform mat4 u_view_proj;
uniform vec3 u_corners[4];
uniform vec4 u_clip = vec4(0.0, 0.0, 0.0, 1.0);  // world plane, keep dot >= 0 (when GL_CLIP_DISTANCE0 is on)
void main() {
  vec3 p = u_corners[gl_VertexID];
  gl_ClipDistance[0] = dot(u_clip, vec4(p, 1.0));
  gl_Position = u_view_proj * vec4(p, 1.0);
}
)";
const char* kQuadFrag = R"(#version 450 core
uniform vec4 u_colour;
layout(location = 0) out vec4 o_colour;
void main() { o_colour = u_colour; }
)";

GLuint compile(GLenum stage, const char* src) {
  const GLuint s = glCreateShader(stage);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    std::fprintf(stderr, "engine quad shader: %s\n", log);
  }
  return s;
}

}  // namespace

EngineQuads::EngineQuads() {
  const GLuint vs = compile(GL_VERTEX_SHADER, kQuadVert), fs = compile(GL_FRAGMENT_SHADER, kQuadFrag);
  program_ = glCreateProgram();
  glAttachShader(program_, vs);
  glAttachShader(program_, fs);
  glLinkProgram(program_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) {
    glDeleteProgram(program_);
    program_ = 0;
  }
  glCreateVertexArrays(1, &vao_);
}

EngineQuads::~EngineQuads() {
  glDeleteProgram(program_);
  glDeleteVertexArrays(1, &vao_);
}

void EngineQuads::draw(const glm::mat4& view_proj, const std::array<glm::vec3, 4>& corners, const glm::vec4& colour,
                       GLenum depth_func, const glm::vec4& clip_plane) const {
  glUseProgram(program_);
  glUniform4fv(glGetUniformLocation(program_, "u_clip"), 1, &clip_plane.x);
  glUniformMatrix4fv(glGetUniformLocation(program_, "u_view_proj"), 1, GL_FALSE, &view_proj[0][0]);
  glUniform3fv(glGetUniformLocation(program_, "u_corners"), 4, &corners[0].x);
  glUniform4fv(glGetUniformLocation(program_, "u_colour"), 1, &colour.x);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(depth_func);
  glDepthMask(GL_TRUE);
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
}

GlStateSnapshot snapshot_gl_state() {
  GlStateSnapshot s;
  auto ints = [&](const char* name, GLenum e, int n) {
    std::array<GLint, 4> v{};
    glGetIntegerv(e, v.data());
    s[name] = std::vector<double>(v.begin(), v.begin() + n);
  };
  auto floats = [&](const char* name, GLenum e, int n) {
    std::array<GLfloat, 4> v{};
    glGetFloatv(e, v.data());
    s[name] = std::vector<double>(v.begin(), v.begin() + n);
  };
  auto bools = [&](const char* name, GLenum e, int n) {
    std::array<GLboolean, 4> v{};
    glGetBooleanv(e, v.data());
    s[name] = std::vector<double>(v.begin(), v.begin() + n);
  };
  auto enabled = [&](const char* name, GLenum cap) { s[std::string("enabled ") + name] = {glIsEnabled(cap) ? 1.0 : 0.0}; };
  ints("draw framebuffer", GL_DRAW_FRAMEBUFFER_BINDING, 1);
  ints("read framebuffer", GL_READ_FRAMEBUFFER_BINDING, 1);
  ints("viewport", GL_VIEWPORT, 4);
  ints("scissor box", GL_SCISSOR_BOX, 4);
  ints("program", GL_CURRENT_PROGRAM, 1);
  ints("vertex array", GL_VERTEX_ARRAY_BINDING, 1);
  ints("active texture", GL_ACTIVE_TEXTURE, 1);
  ints("depth func", GL_DEPTH_FUNC, 1);
  ints("clip origin", GL_CLIP_ORIGIN, 1);
  ints("clip depth mode", GL_CLIP_DEPTH_MODE, 1);
  ints("polygon mode", GL_POLYGON_MODE, 2);
  ints("blend src rgb", GL_BLEND_SRC_RGB, 1);
  ints("blend dst rgb", GL_BLEND_DST_RGB, 1);
  ints("blend equation", GL_BLEND_EQUATION_RGB, 1);
  ints("cull face mode", GL_CULL_FACE_MODE, 1);
  ints("front face", GL_FRONT_FACE, 1);
  ints("array buffer", GL_ARRAY_BUFFER_BINDING, 1);
  ints("uniform buffer", GL_UNIFORM_BUFFER_BINDING, 1);
  ints("unpack alignment", GL_UNPACK_ALIGNMENT, 1);
  ints("pack alignment", GL_PACK_ALIGNMENT, 1);
  ints("draw buffer", GL_DRAW_BUFFER, 1);
  bools("depth mask", GL_DEPTH_WRITEMASK, 1);
  bools("colour mask", GL_COLOR_WRITEMASK, 4);
  floats("depth clear", GL_DEPTH_CLEAR_VALUE, 1);
  floats("colour clear", GL_COLOR_CLEAR_VALUE, 4);
  floats("polygon offset factor", GL_POLYGON_OFFSET_FACTOR, 1);
  floats("polygon offset units", GL_POLYGON_OFFSET_UNITS, 1);
  floats("depth range", GL_DEPTH_RANGE, 2);
  floats("blend colour", GL_BLEND_COLOR, 4);
  enabled("depth test", GL_DEPTH_TEST);
  enabled("blend", GL_BLEND);
  enabled("cull face", GL_CULL_FACE);
  enabled("scissor test", GL_SCISSOR_TEST);
  enabled("stencil test", GL_STENCIL_TEST);
  enabled("framebuffer srgb", GL_FRAMEBUFFER_SRGB);
  enabled("clip distance 0", GL_CLIP_DISTANCE0);
  enabled("seamless cube maps", GL_TEXTURE_CUBE_MAP_SEAMLESS);
  enabled("polygon offset fill", GL_POLYGON_OFFSET_FILL);
  enabled("polygon offset line", GL_POLYGON_OFFSET_LINE);
  enabled("depth clamp", GL_DEPTH_CLAMP);
  enabled("multisample", GL_MULTISAMPLE);
  // Indexed uniform buffer bindings (marea's blocks use 8 to 18): buffer, start, size.
  for (GLuint b = 0; b < 24; ++b) {
    GLint buffer = 0;
    GLint64 start = 0, size = 0;
    glGetIntegeri_v(GL_UNIFORM_BUFFER_BINDING, b, &buffer);
    glGetInteger64i_v(GL_UNIFORM_BUFFER_START, b, &start);
    glGetInteger64i_v(GL_UNIFORM_BUFFER_SIZE, b, &size);
    s["uniform buffer " + std::to_string(b)] = {static_cast<double>(buffer), static_cast<double>(start),
                                                static_cast<double>(size)};
  }
  GLint active = 0;
  glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
  for (int u = 0; u < 8; ++u) {
    glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + u));
    const std::string unit = "unit " + std::to_string(u) + " ";
    ints((unit + "2D").c_str(), GL_TEXTURE_BINDING_2D, 1);
    ints((unit + "2D array").c_str(), GL_TEXTURE_BINDING_2D_ARRAY, 1);
    ints((unit + "cube map").c_str(), GL_TEXTURE_BINDING_CUBE_MAP, 1);
    ints((unit + "sampler").c_str(), GL_SAMPLER_BINDING, 1);
  }
  glActiveTexture(static_cast<GLenum>(active));
  return s;
}

std::string diff_gl_state(const GlStateSnapshot& before, const GlStateSnapshot& after) {
  std::string out;
  for (const auto& [name, v] : before) {
    const auto it = after.find(name);
    if (it == after.end() || it->second != v) {
      out += name + ": before";
      for (double x : v) out += " " + std::to_string(x);
      out += ", after";
      if (it != after.end())
        for (double x : it->second) out += " " + std::to_string(x);
      out += "\n";
    }
  }
  return out;
}

glm::ivec2 pixel_of(const glm::mat4& view_proj, const glm::vec3& world, int vx, int vy, int w, int h) {
  const glm::vec4 c = view_proj * glm::vec4(world, 1.0f);
  const glm::vec2 ndc = glm::vec2(c) / c.w;
  return {vx + static_cast<int>(std::floor((ndc.x * 0.5f + 0.5f) * static_cast<float>(w))),
          vy + static_cast<int>(std::floor((ndc.y * 0.5f + 0.5f) * static_cast<float>(h)))};
}

}  // namespace marea::test
