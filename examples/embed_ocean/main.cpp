// embed_ocean -- marea as a guest in an engine's frame. The "engine" here
// owns everything: its EGL context (surfaceless, headless), its framebuffer
// (RGBA8 + 32-bit float depth), its camera and a reversed-Z 0..1 depth
// convention (glClipControl, cleared to 0, GL_GREATER). It draws a red cube
// half under the water first; then marea's ocean composes over it, depth-
// tested against the engine's depth, and -- through a SceneHook -- with the
// cube in its reflection. Writes embed_ocean.png.
//
// Three frames are drawn with the same camera and sea: without the cube,
// with the cube but no hook, and with the cube and the hook (the PNG).
// Exit status 0 when what a user should see is there, measured on pixels:
//   - the cube's upper half is red above the water;
//   - its lower half is hidden: below the waterline the frame with the cube
//     equals the frame without it (the water covers it);
//   - with the hook, the water in front of it reflects it (redder there).
// 1 when a check fails, 77 when no EGL/GL 4.5 context can be made.
#include <epoxy/egl.h>
#include <epoxy/gl.h>
#include <stb/stb_image_write.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <marea/gl/ocean_renderer.hpp>
#include <marea/gl/ocean_simulation.hpp>
#include <marea/gl/program.hpp>
#include <marea/gl/scene_hook.hpp>
#include <marea/ocean_presets.hpp>
#include <marea/view.hpp>

#include <cmath>
#include <cstdio>
#include <vector>

namespace {

constexpr int kW = 480, kH = 270;

// --- The engine's own context --------------------------------------------
bool make_context() {
  auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  EGLDisplay d = get_display ? get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr)
                             : eglGetDisplay(EGL_DEFAULT_DISPLAY);
  if (d == EGL_NO_DISPLAY || !eglInitialize(d, nullptr, nullptr) || !eglBindAPI(EGL_OPENGL_API)) return false;
  const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                            EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  EGLContext c = eglCreateContext(d, nullptr, EGL_NO_CONTEXT, attribs);
  return c != EGL_NO_CONTEXT && eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, c);
}

// --- The engine's own renderer: one cube, one colour ------------------------
const char* kCubeVs = R"(#version 450 core
layout(location = 0) in vec3 a_pos;
uniform mat4 u_view_proj;
uniform vec4 u_clip_plane;  // world plane; keep dot >= 0
void main() {
  gl_Position = u_view_proj * vec4(a_pos, 1.0);
  gl_ClipDistance[0] = dot(u_clip_plane, vec4(a_pos, 1.0));
})";
const char* kCubeFs = R"(#version 450 core
uniform vec3 u_colour;
out vec4 o_colour;
void main() { o_colour = vec4(u_colour, 1.0); })";

struct Cube {
  GLuint program = 0, vao = 0, vbo = 0;
  glm::vec3 centre{0.0f, 0.0f, -24.0f};
  float half = 2.0f;  // a 4 m cube, its centre on the still-water level

  void create() {
    auto stage = [](GLenum type, const char* src) {
      const GLuint s = glCreateShader(type);
      glShaderSource(s, 1, &src, nullptr);
      glCompileShader(s);
      return s;
    };
    const GLuint vs = stage(GL_VERTEX_SHADER, kCubeVs), fs = stage(GL_FRAGMENT_SHADER, kCubeFs);
    program = glCreateProgram();
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glLinkProgram(program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    // 12 triangles.
    std::vector<float> v;
    const int faces[6][4][3] = {{{-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}},     {{1, -1, -1}, {-1, -1, -1}, {-1, 1, -1}, {1, 1, -1}},
                                {{-1, -1, -1}, {-1, -1, 1}, {-1, 1, 1}, {-1, 1, -1}}, {{1, -1, 1}, {1, -1, -1}, {1, 1, -1}, {1, 1, 1}},
                                {{-1, 1, 1}, {1, 1, 1}, {1, 1, -1}, {-1, 1, -1}},     {{-1, -1, -1}, {1, -1, -1}, {1, -1, 1}, {-1, -1, 1}}};
    for (const auto& f : faces)
      for (int i : {0, 1, 2, 0, 2, 3})
        for (int k = 0; k < 3; ++k) v.push_back(centre[k] + half * static_cast<float>(f[i][k]));
    glCreateBuffers(1, &vbo);
    glNamedBufferData(vbo, static_cast<GLsizeiptr>(v.size() * sizeof(float)), v.data(), GL_STATIC_DRAW);
    glCreateVertexArrays(1, &vao);
    glVertexArrayVertexBuffer(vao, 0, vbo, 0, 3 * sizeof(float));
    glEnableVertexArrayAttrib(vao, 0);
    glVertexArrayAttribFormat(vao, 0, 3, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(vao, 0, 0);
  }
  // Draws with the depth test the convention asks for; `colour` as written.
  void draw(const glm::mat4& view, const glm::mat4& proj, const glm::vec4& clip_plane, bool greater,
            const glm::vec3& colour) const {
    glUseProgram(program);
    glUniformMatrix4fv(glGetUniformLocation(program, "u_view_proj"), 1, GL_FALSE, glm::value_ptr(proj * view));
    glUniform4fv(glGetUniformLocation(program, "u_clip_plane"), 1, glm::value_ptr(clip_plane));
    glUniform3fv(glGetUniformLocation(program, "u_colour"), 1, glm::value_ptr(colour));
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(greater ? GL_GREATER : GL_LESS);
    glDepthMask(GL_TRUE);
    glEnable(GL_CLIP_DISTANCE0);
    glBindVertexArray(vao);
    glDrawArrays(GL_TRIANGLES, 0, 36);
  }
};

// The cube's colour as the engine displays it (its sRGB output) and, for
// marea's captures, as linear radiance: colour / exposure (scene_hook.hpp).
const glm::vec3 kRed{0.85f, 0.06f, 0.04f};

struct Frame {
  std::vector<unsigned char> rgba;  // bottom row first, as GL reads
  glm::vec3 at(int x, int y_from_top) const {
    const size_t i = (static_cast<size_t>(kH - 1 - y_from_top) * kW + static_cast<size_t>(x)) * 4;
    return {rgba[i] / 255.0f, rgba[i + 1] / 255.0f, rgba[i + 2] / 255.0f};
  }
  // Mean colour of a small square around a pixel.
  glm::vec3 mean(int x, int y_from_top, int r = 3) const {
    glm::vec3 s(0.0f);
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) s += at(x + dx, y_from_top + dy);
    return s / static_cast<float>((2 * r + 1) * (2 * r + 1));
  }
};

int failures = 0;
void check(bool ok, const char* what, const glm::vec3& c) {
  std::printf("%s %s (rgb %.2f %.2f %.2f)\n", ok ? "ok  " : "FAIL", what, c.r, c.g, c.b);
  if (!ok) ++failures;
}

}  // namespace

int main() {
  if (!make_context()) {
    std::fprintf(stderr, "embed_ocean: no EGL / OpenGL 4.5 context\n");
    return 77;
  }
  const marea::Logger log([](const marea::LogMessage& m) {
    if (m.level >= marea::LogLevel::warning)
      std::fprintf(stderr, "[marea %s] %.*s\n", std::string(m.id).c_str(), static_cast<int>(m.text.size()),
                   m.text.data());
  });

  // The engine's framebuffer: colour + float depth, reversed Z over 0..1.
  GLuint fbo = 0, colour = 0, depth = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &colour);
  glTextureStorage2D(colour, 1, GL_RGBA8, kW, kH);
  glCreateTextures(GL_TEXTURE_2D, 1, &depth);
  glTextureStorage2D(depth, 1, GL_DEPTH_COMPONENT32F, kW, kH);
  glCreateFramebuffers(1, &fbo);
  glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0, colour, 0);
  glNamedFramebufferTexture(fbo, GL_DEPTH_ATTACHMENT, depth, 0);
  const marea::DepthConvention dc{.range = marea::DepthRange::zero_to_one, .reversed = true};

  // The engine's camera, 4 m above the sea, looking at the cube.
  const glm::vec3 eye(0.0f, 4.0f, 0.0f);
  const glm::mat4 view = glm::lookAt(eye, glm::vec3(0.0f, 0.5f, -24.0f), glm::vec3(0, 1, 0));
  const glm::mat4 proj = marea::perspective(glm::radians(50.0f), float(kW) / kH, 0.1f, marea::kInfiniteFar, dc);
  const marea::FrameView frame_view{.view = view, .projection = proj, .eye = eye, .depth = dc};

  // marea: shaders, a calm sea simulated on whatever path the GL offers.
  const marea::gl::ShaderLibrary shaders(log);
  marea::gl::OceanSimDesc sim_desc;
  sim_desc.ocean = marea::sea_preset(marea::SeaPresetId::calm).ocean_desc(128, 4, 7);
  marea::gl::OceanSimulation sim = marea::gl::OceanSimulation::create(sim_desc, shaders, log);
  marea::gl::OceanRenderer ocean(shaders, log);
  marea::gl::OceanRenderSettings settings;
  settings.sun_elevation_deg = 35.0f;
  const double t = 10.0;
  sim.update(t);

  Cube cube;
  cube.create();
  auto draw_frame = [&](bool with_cube, bool with_hook) {
    ocean.set_scene_hook(with_hook ? marea::gl::SceneHook([&](const marea::gl::ScenePassRequest& r) {
      cube.draw(r.view, r.projection, r.clip_plane, marea::depth_test_greater(r.depth), kRed / r.exposure);
    })
                                   : marea::gl::SceneHook());
    // The engine's opaque pass.
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, kW, kH);
    glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearDepth(0.0);  // reversed Z: far is 0
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (with_cube) cube.draw(view, proj, glm::vec4(0, 0, 0, 1), /*greater=*/true, kRed);
    // marea composes its sky and sea over it (no clear: FrameTarget's default).
    ocean.render(frame_view, settings, sim, t);
    Frame f;
    f.rgba.resize(static_cast<size_t>(kW) * kH * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, kW, kH, GL_RGBA, GL_UNSIGNED_BYTE, f.rgba.data());
    return f;
  };
  const Frame empty = draw_frame(false, false), plain = draw_frame(true, false), full = draw_frame(true, true);

  // Where to look: the cube's front face 1.2 m above the water, and 0.6 m
  // below it (where the water in front mirrors the face's lower part).
  auto pixel_of = [&](const glm::vec3& world) {
    const glm::vec4 c = proj * view * glm::vec4(world, 1.0f);
    const float x = (c.x / c.w * 0.5f + 0.5f) * kW, y = (c.y / c.w * 0.5f + 0.5f) * kH;
    return glm::ivec2(static_cast<int>(x), kH - 1 - static_cast<int>(y));
  };
  const glm::vec3 front = cube.centre + glm::vec3(0.0f, 0.0f, cube.half);
  const glm::ivec2 above = pixel_of(front + glm::vec3(0, 1.2f, 0)), below = pixel_of(front - glm::vec3(0, 0.6f, 0));
  const glm::vec3 up = full.mean(above.x, above.y), sky = empty.mean(above.x, above.y);
  check(up.r > 2.0f * up.g && up.r > 2.0f * up.b, "the cube is red above the water", up);
  check(!(sky.r > 2.0f * sky.g), "without the cube that pixel is not red", sky);
  const glm::vec3 hidden = plain.mean(below.x, below.y), water = empty.mean(below.x, below.y);
  const glm::vec3 d = glm::abs(hidden - water);
  check(std::max({d.r, d.g, d.b}) < 6.0f / 255.0f, "below the water the cube is hidden (= the frame without it)",
        hidden);
  const glm::vec3 mirrored = full.mean(below.x, below.y);
  // The sea's roughness blurs the mirror image (as it blurs the sky's), so
  // the reflection shows as a red tint; the frames are deterministic, so
  // any tint is the hook's.
  check(mirrored.r - mirrored.b > hidden.r - hidden.b + 0.05f, "with the hook the water reflects the cube", mirrored);

  // The frame with the hook, top row first.
  std::vector<unsigned char> png(full.rgba.size());
  for (int y = 0; y < kH; ++y)
    std::copy_n(&full.rgba[static_cast<size_t>(kH - 1 - y) * kW * 4], kW * 4, &png[static_cast<size_t>(y) * kW * 4]);
  if (!stbi_write_png("embed_ocean.png", kW, kH, 4, png.data(), kW * 4)) {
    std::fprintf(stderr, "embed_ocean: cannot write embed_ocean.png\n");
    return 1;
  }
  std::printf("embed_ocean: wrote embed_ocean.png (%dx%d); %d check(s) failed\n", kW, kH, failures);
  return failures == 0 ? 0 : 1;
}
