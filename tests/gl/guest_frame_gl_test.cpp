// The renderers as guests in an engine's frame (issue 7): both the lake
// and the ocean leave every piece of GL state as found, draw only inside
// the caller's viewport without clearing what the engine drew, share a
// reversed-Z 0..1 depth buffer with the engine's opaque pass (each
// occluding the other where it is nearer), and write linear HDR that
// scales with exposure and tone-maps on the CPU to their sRGB output.
#include <epoxy/gl.h>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "gl/engine_frame_support.hpp"
#include "gl/gl_test_support.hpp"
#include "gl/lake_render_support.hpp"
#include "gl/ocean_render_support.hpp"
#include "marea/display.hpp"
#include "marea/gl/ocean_renderer.hpp"
#include "marea/gl/renderer.hpp"
#include "marea/gl/scene_hook.hpp"
#include "marea/view.hpp"

namespace marea::test {
namespace {

constexpr int kW = 160, kH = 90;

// One set of renderers for the file (llvmpipe compiles shaders slowly);
// their log goes to the running test's capture.
CapturedLog* g_sink = nullptr;

Logger sink_logger() {
  return Logger([](const LogMessage& m) {
    if (g_sink) g_sink->entries.push_back({m.level, std::string(m.id), std::string(m.text)});
  });
}

class GuestFrameGLTest : public GLTest {
 protected:
  void SetUp() override {
    GLTest::SetUp();
    if (IsSkipped()) return;
    g_sink = &captured;
  }
  void TearDown() override {
    g_sink = nullptr;
    GLTest::TearDown();
  }
  static const gl::ShaderLibrary& shaders() {
    static gl::ShaderLibrary s(sink_logger());
    return s;
  }
  static gl::LakeRenderer& lake() {
    static gl::LakeRenderer r(shaders(), sink_logger(), small_lake_scene());
    return r;
  }
  static gl::OceanRenderer& ocean() {
    static gl::OceanRenderer r(shaders(), sink_logger(), small_ocean_scene());
    return r;
  }
  static const gl::OceanSimulation& sea() {
    static gl::OceanSimulation s = preset_simulation(sea_preset(SeaPresetId::beaufort6), shaders(), sink_logger());
    return s;
  }
  static const gl::OceanSimulation& flat_sea() {
    static gl::OceanSimulation s;
    return s;
  }
  static std::string out(const std::string& name) { return std::string(MAREA_TEST_OUTPUT_DIR) + "/" + name; }
};

// Each renderer behind one signature: draws `view` into the bound frame.
using Draw = std::function<void(const FrameView&, const gl::FrameTarget&, float exposure)>;

struct Guest {
  const char* name;
  Camera camera;
  Draw draw;
};

std::vector<Guest> guests(gl::LakeRenderer& lake, gl::OceanRenderer& ocean, const gl::OceanSimulation& sim) {
  Camera lake_cam;  // the default: above the south shallows, looking north over the lake
  Camera ocean_cam;
  ocean_cam.position = {0.0f, 6.0f, 0.0f};
  ocean_cam.pitch_deg = -6.0f;
  ocean_cam.yaw_deg = 0.0f;
  return {
      {"lake", lake_cam,
       [&lake](const FrameView& v, const gl::FrameTarget& t, float exposure) {
         gl::LakeSettings s;
         s.exposure = exposure;
         lake.render(v, s, 1.0, t);
       }},
      {"ocean", ocean_cam,
       [&ocean, &sim](const FrameView& v, const gl::FrameTarget& t, float exposure) {
         gl::OceanRenderSettings s;
         s.exposure = exposure;
         s.sky = SkyKind::preetham;  // its brighter horizon puts values above display white (the HDR check)
         ocean.render(v, s, sim, 20.0, t);
       }},
  };
}

struct ScenePassRequestLog {
  gl::ScenePassKind kind;
  glm::vec4 clip;
  glm::vec3 eye;
};

FrameView view_for(const Camera& cam, float aspect, const DepthConvention& dc) {
  FrameView v;
  v.view = cam.view();
  v.projection = perspective(glm::radians(cam.fov_y_deg), aspect, 0.1f, kInfiniteFar, dc);
  v.eye = cam.position;
  v.depth = dc;
  return v;
}

TEST_F(GuestFrameGLTest, EveryPieceOfGlStateIsLeftAsFound) {
  EngineTarget target(kW, kH, GL_RGBA8), other(8, 8, GL_RGBA8);
  ASSERT_TRUE(target.complete());
  EngineQuads engine;
  ASSERT_TRUE(engine.ok());
  GLuint tex2d = 0, cube = 0, sampler = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &tex2d);
  glTextureStorage2D(tex2d, 1, GL_RGBA8, 4, 4);
  glCreateTextures(GL_TEXTURE_CUBE_MAP, 1, &cube);
  glTextureStorage2D(cube, 1, GL_RGBA8, 4, 4);
  glCreateSamplers(1, &sampler);
  // The engine's own uniform buffers, on marea's binding points (8, 10 and
  // 12 to 18: ranges, 9 and 11: the whole buffer) and on the generic binding.
  GLuint ubo[3] = {};
  glCreateBuffers(3, ubo);
  for (GLuint b : ubo) glNamedBufferStorage(b, 1024, nullptr, GL_DYNAMIC_STORAGE_BIT);
  for (const Guest& g : guests(lake(), ocean(), sea())) {
    for (gl::ClearMode clear : {gl::ClearMode::none, gl::ClearMode::all}) {
      // An engine in the middle of its frame, with unusual state everywhere.
      glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target.fbo());
      glBindFramebuffer(GL_READ_FRAMEBUFFER, other.fbo());
      glViewport(7, 5, 101, 61);
      glEnable(GL_SCISSOR_TEST);
      glScissor(3, 2, 150, 80);
      glDepthFunc(GL_GREATER);
      glDepthMask(GL_FALSE);
      glClearDepth(0.25);
      glClearColor(0.1f, 0.2f, 0.3f, 0.4f);
      glEnable(GL_BLEND);
      glBlendFunc(GL_ONE, GL_ONE);
      glEnable(GL_CULL_FACE);
      glCullFace(GL_FRONT);
      glFrontFace(GL_CW);
      glDisable(GL_DEPTH_TEST);
      glEnable(GL_FRAMEBUFFER_SRGB);
      glDisable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
      glEnable(GL_POLYGON_OFFSET_FILL);
      glPolygonOffset(2.0f, 3.0f);
      glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
      glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
      glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
      glUseProgram(engine.program());
      glBindVertexArray(engine.vertex_array());
      glBindTextureUnit(0, tex2d);
      glBindTextureUnit(2, cube);
      glBindSampler(1, sampler);
      glActiveTexture(GL_TEXTURE3);
      GLint ubo_align = 256;
      glGetIntegerv(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT, &ubo_align);
      glBindBufferRange(GL_UNIFORM_BUFFER, 8, ubo[0], ubo_align, 512);
      glBindBufferBase(GL_UNIFORM_BUFFER, 9, ubo[1]);
      glBindBufferRange(GL_UNIFORM_BUFFER, 10, ubo[2], 0, 256);
      glBindBufferBase(GL_UNIFORM_BUFFER, 11, ubo[0]);
      for (GLuint point = 12; point <= 18; ++point)
        glBindBufferRange(GL_UNIFORM_BUFFER, point, ubo[point % 3], ((point - 12) % 2) * ubo_align, 256);
      glBindBufferBase(GL_UNIFORM_BUFFER, 3, ubo[1]);
      glBindBuffer(GL_UNIFORM_BUFFER, ubo[2]);
      const GlStateSnapshot before = snapshot_gl_state();
      g.draw(view_for(g.camera, 101.0f / 61.0f, {}), {.viewport = {0, 0, 0, 0}, .clear = clear}, 1.0f);
      const GlStateSnapshot after = snapshot_gl_state();
      EXPECT_EQ(diff_gl_state(before, after), "") << g.name << ", clear " << gl::to_string(clear);
      MAREA_VERIFY_NO_GL_ERROR();
      // Back to GL's defaults for the next case and the tests after.
      glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
      glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
      glClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
      glDisable(GL_SCISSOR_TEST);
      glDisable(GL_BLEND);
      glDisable(GL_CULL_FACE);
      glCullFace(GL_BACK);
      glFrontFace(GL_CCW);
      glDisable(GL_FRAMEBUFFER_SRGB);
      glDisable(GL_POLYGON_OFFSET_FILL);
      glDepthFunc(GL_LESS);
      glDepthMask(GL_TRUE);
      glClearDepth(1.0);
      glBindSampler(1, 0);
      for (GLuint b : {3u, 8u, 9u, 10u}) glBindBufferBase(GL_UNIFORM_BUFFER, b, 0);
      glBindBuffer(GL_UNIFORM_BUFFER, 0);
      glActiveTexture(GL_TEXTURE0);
      glUseProgram(0);
      glBindVertexArray(0);
    }
  }
  glBindTextureUnit(0, 0);
  glBindTextureUnit(2, 0);
  glDeleteTextures(1, &tex2d);
  glDeleteTextures(1, &cube);
  glDeleteSamplers(1, &sampler);
  glDeleteBuffers(3, ubo);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  EXPECT_EQ(captured.count_level(LogLevel::error), 0u) << captured.dump();
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(GuestFrameGLTest, DrawsOnlyInsideTheViewportAndClearsNothingByDefault) {
  EngineQuads engine;
  ASSERT_TRUE(engine.ok());
  const glm::ivec4 vp(40, 20, 80, 50);  // x, y, w, h of 160 x 90
  const glm::vec4 magenta(1, 0, 1, 1), green(0, 1, 0, 1);
  for (const Guest& g : guests(lake(), ocean(), sea())) {
    EngineTarget target(kW, kH, GL_RGBA8);
    ASSERT_TRUE(target.complete());
    target.bind();
    glClearColor(magenta.r, magenta.g, magenta.b, magenta.a);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glClearColor(0, 0, 0, 1);
    // The engine's opaque pass in the split-screen view: a green panel 4 m
    // ahead, on the left of the view.
    glViewport(vp.x, vp.y, vp.z, vp.w);
    const FrameView v = view_for(g.camera, static_cast<float>(vp.z) / static_cast<float>(vp.w), {});
    const glm::mat4 vp_m = v.projection * v.view;
    const glm::vec3 f = g.camera.forward(), r = g.camera.right(), u = glm::cross(r, f), c = g.camera.position + 4.0f * f;
    const std::array<glm::vec3, 4> panel{c - 3.0f * r - 1.0f * u, c - 1.0f * r - 1.0f * u, c - 3.0f * r + 1.0f * u,
                                         c - 1.0f * r + 1.0f * u};
    engine.draw(vp_m, panel, green, GL_LESS);
    glUseProgram(0);
    glBindVertexArray(0);
    const std::vector<float> depth_before = target.read_depth();
    g.draw(v, {}, 1.0f);  // default target: the bound viewport, clear none
    MAREA_VERIFY_NO_GL_ERROR();
    target.save_png(out(std::string("guest_viewport_") + g.name + ".png"));
    const std::vector<float> colour = target.read_colour(), depth = target.read_depth();
    long outside_changed = 0, inside_magenta = 0, inside = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        const bool in = x >= vp.x && x < vp.x + vp.z && y >= vp.y && y < vp.y + vp.w;
        const glm::vec4 p = target.colour_at(colour, x, y);
        if (!in) {
          if (p != magenta || target.depth_at(depth, x, y) != target.depth_at(depth_before, x, y)) ++outside_changed;
        } else {
          ++inside;
          if (p == magenta) ++inside_magenta;
        }
      }
    EXPECT_EQ(outside_changed, 0) << g.name << ": pixels outside the viewport changed";
    EXPECT_EQ(inside_magenta, 0) << g.name << ": pixels inside the viewport not drawn, of " << inside;
    // The engine's panel is still there: not cleared, and nearer than sky and water.
    const glm::ivec2 pc = pixel_of(vp_m, 0.25f * (panel[0] + panel[1] + panel[2] + panel[3]), vp.x, vp.y, vp.z, vp.w);
    ASSERT_TRUE(pc.x > vp.x && pc.x < vp.x + vp.z && pc.y > vp.y && pc.y < vp.y + vp.w);
    EXPECT_EQ(target.colour_at(colour, pc.x, pc.y), green) << g.name;
    EXPECT_EQ(target.depth_at(depth, pc.x, pc.y), target.depth_at(depth_before, pc.x, pc.y)) << g.name;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }
  EXPECT_EQ(captured.count_level(LogLevel::error), 0u) << captured.dump();
}

TEST_F(GuestFrameGLTest, ReversedZeroToOneDepthIsSharedWithTheEnginesOpaquePass) {
  EngineQuads engine;
  ASSERT_TRUE(engine.ok());
  const DepthConvention dc{.range = DepthRange::zero_to_one, .reversed = true};
  const glm::vec4 red(1, 0, 0, 1);
  for (const Guest& g : guests(lake(), ocean(), flat_sea())) {
    const FrameView v = view_for(g.camera, static_cast<float>(kW) / kH, dc);
    const glm::mat4 vp_m = v.projection * v.view;
    // A red panel standing half in the water, 26 m ahead, facing the camera.
    glm::vec3 f = g.camera.forward();
    f.y = 0;
    f = glm::normalize(f);
    const glm::vec3 r = glm::normalize(glm::cross(f, glm::vec3(0, 1, 0)));
    const glm::vec3 base = g.camera.position * glm::vec3(1, 0, 1) + 26.0f * f;
    const std::array<glm::vec3, 4> panel{base - 3.0f * r + glm::vec3(0, -2.5f, 0), base + 3.0f * r + glm::vec3(0, -2.5f, 0),
                                         base - 3.0f * r + glm::vec3(0, 2.5f, 0), base + 3.0f * r + glm::vec3(0, 2.5f, 0)};
    auto frame = [&](bool with_panel, EngineTarget& target) {
      target.bind();
      glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
      glClearDepth(0.0);  // reversed: far is 0
      glClearColor(0, 0, 0, 1);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      if (with_panel) engine.draw(vp_m, panel, red, GL_GREATER);
      glUseProgram(0);
      glBindVertexArray(0);
      g.draw(v, {}, 1.0f);
      glClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
      glClearDepth(1.0);
      glDepthFunc(GL_LESS);
    };
    EngineTarget with(kW, kH, GL_RGBA8), without(kW, kH, GL_RGBA8);
    ASSERT_TRUE(with.complete());
    frame(true, with);
    frame(false, without);
    MAREA_VERIFY_NO_GL_ERROR();
    with.save_png(out(std::string("guest_reversed_z_") + g.name + ".png"));
    const std::vector<float> cw = with.read_colour(), cwo = without.read_colour(), dw = with.read_depth();
    // Above the water the panel is nearer than anything behind it: red.
    const glm::ivec2 above = pixel_of(vp_m, base + glm::vec3(0, 1.5f, 0), 0, 0, kW, kH);
    EXPECT_EQ(with.colour_at(cw, above.x, above.y), red) << g.name << " at " << above.x << "," << above.y;
    EXPECT_NE(without.colour_at(cwo, above.x, above.y), red) << g.name;
    // Below the water the surface is nearer: the water is drawn over the
    // panel exactly as without it, and its depth is the surface's.
    const glm::vec3 under = base + glm::vec3(0, -1.5f, 0);
    const glm::ivec2 below = pixel_of(vp_m, under, 0, 0, kW, kH);
    const glm::vec4 a = with.colour_at(cw, below.x, below.y), b = without.colour_at(cwo, below.x, below.y);
    EXPECT_LT(glm::length(glm::vec3(a - b)), 3.0f / 255.0f) << g.name << ": the submerged panel shows through";
    // Where the eye's ray to `under` crosses the mean water level y = 0.
    const glm::vec3 e = g.camera.position;
    const glm::vec3 hit = e + (under - e) * (e.y / (e.y - under.y));
    const float want = window_depth(v, hit), got = with.depth_at(dw, below.x, below.y);
    EXPECT_NEAR(got, want, 0.1f * want) << g.name << ": the water's depth in the reversed buffer";
    EXPECT_GT(got, window_depth(v, under)) << g.name << ": the surface is nearer than the panel (reversed: greater)";
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }
  EXPECT_EQ(captured.count_level(LogLevel::error), 0u) << captured.dump();
}

TEST_F(GuestFrameGLTest, LinearHdrOutputScalesWithExposureAndTonemapsToTheSrgbOutput) {
  for (const Guest& g : guests(lake(), ocean(), sea())) {
    Camera cam = g.camera;
    const FrameView v = view_for(cam, static_cast<float>(kW) / kH, {});
    auto hdr = [&](float exposure) {
      EngineTarget t(kW, kH, GL_RGBA16F);
      t.bind();
      g.draw(v, {.viewport = {0, 0, kW, kH}, .clear = gl::ClearMode::all, .output = gl::OutputEncoding::linear_hdr},
             exposure);
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      return t.read_colour();
    };
    const std::vector<float> h1 = hdr(1.0f), h2 = hdr(2.0f);
    EngineTarget ldr(kW, kH, GL_RGBA8);
    ldr.bind();
    g.draw(v, {.viewport = {0, 0, kW, kH}, .clear = gl::ClearMode::all}, 1.0f);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    const std::vector<float> s1 = ldr.read_colour();
    MAREA_VERIFY_NO_GL_ERROR();
    // Doubling the exposure doubles every value (half floats: ~1e-3).
    double worst_ratio = 0, max_value = 0, max_err = 0, sum_err = 0;
    long n = 0;
    for (size_t i = 0; i < h1.size(); i += 4)
      for (size_t k = 0; k < 3; ++k) {
        const double a = h1[i + k], b = h2[i + k];
        max_value = std::max(max_value, a);
        if (a > 1e-3) worst_ratio = std::max(worst_ratio, std::abs(b / a - 2.0));
      }
    for (size_t i = 0; i < h1.size(); i += 4) {
      const glm::vec3 cpu = display_encode(glm::vec3(h1[i], h1[i + 1], h1[i + 2]));
      for (int k = 0; k < 3; ++k) {
        const double err = std::abs(static_cast<double>(cpu[k]) - static_cast<double>(s1[i + static_cast<size_t>(k)])) * 255.0;
        max_err = std::max(max_err, err);
        sum_err += err;
        ++n;
      }
    }
    std::printf("[ measure  ] %s: HDR max %.2f, worst |ratio - 2| %.2e at 2x exposure; CPU tone map vs sRGB output "
                "max %.2f mean %.3f (of 255)\n",
                g.name, max_value, worst_ratio, max_err, sum_err / static_cast<double>(n));
    EXPECT_LT(worst_ratio, 4e-3) << g.name;
    EXPECT_GT(max_value, 1.0) << g.name << ": no value above display white (the sun, its glitter)";
    EXPECT_TRUE(std::isfinite(max_value));
    EXPECT_LE(max_err, 2.0) << g.name;
    EXPECT_LT(sum_err / static_cast<double>(n), 0.3) << g.name;
  }
  EXPECT_EQ(captured.count_level(LogLevel::error), 0u) << captured.dump();
}

TEST_F(GuestFrameGLTest, ARolledViewTiltsTheHorizonByTheRoll) {
  // The Camera helper has no roll; a caller's view matrix may: the edge of
  // the sea (where the water's depth starts) runs at the roll angle.
  Camera cam;
  cam.position = {0.0f, 6.0f, 0.0f};
  cam.pitch_deg = 0.0f;
  cam.yaw_deg = -30.0f;  // 30 degrees west of north
  for (float roll_deg : {0.0f, 20.0f, -35.0f}) {
    FrameView v = view_for(cam, static_cast<float>(kW) / kH, {});
    v.view = glm::rotate(glm::mat4(1.0f), glm::radians(roll_deg), glm::vec3(0, 0, -1)) * v.view;
    EngineTarget target(kW, kH, GL_RGBA8);
    target.bind();
    gl::OceanRenderSettings s;
    ocean().render(v, s, flat_sea(), 0.0, {.clear = gl::ClearMode::all});
    MAREA_VERIFY_NO_GL_ERROR();
    const std::vector<float> d = target.read_depth();
    // Lowest row (y up) of each column where the sky (depth still 1) starts.
    auto edge = [&](int x) {
      for (int y = 0; y < kH; ++y)
        if (target.depth_at(d, x, y) == 1.0f) return static_cast<double>(y);
      return -1.0;
    };
    const int x0 = 40, x1 = 120;
    const double e0 = edge(x0), e1 = edge(x1);
    ASSERT_GE(e0, 0.0);
    ASSERT_GE(e1, 0.0);
    // Square pixels (aspect = kW / kH): the angle is atan(dy / dx). The
    // view turned by +roll about the viewing axis turns the image of the
    // horizon by -roll.
    const double tilt = glm::degrees(std::atan2(e1 - e0, static_cast<double>(x1 - x0)));
    std::printf("[ measure  ] roll %.0f deg: horizon tilt %.2f deg\n", static_cast<double>(roll_deg), tilt);
    EXPECT_NEAR(tilt, -static_cast<double>(roll_deg), 1.5);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }
}

TEST_F(GuestFrameGLTest, ClearDepthKeepsTheCallersColourAndLetsTheWaterThrough) {
  EngineQuads engine;
  ASSERT_TRUE(engine.ok());
  Camera cam;
  cam.position = {0.0f, 6.0f, 0.0f};
  cam.pitch_deg = -10.0f;
  const FrameView v = view_for(cam, static_cast<float>(kW) / kH, {});
  const glm::mat4 vp_m = v.projection * v.view;
  const glm::vec4 magenta(1, 0, 1, 1), green(0, 1, 0, 1);
  EngineTarget target(kW, kH, GL_RGBA8);
  target.bind();
  glClearColor(magenta.r, magenta.g, magenta.b, magenta.a);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glClearColor(0, 0, 0, 1);
  // A green panel 3 m ahead, low in the view (in front of the sea).
  const glm::vec3 f = cam.forward(), r = cam.right(), u = glm::cross(r, f), c = cam.position + 3.0f * f - 0.6f * u;
  const std::array<glm::vec3, 4> panel{c - 0.5f * r - 0.3f * u, c + 0.5f * r - 0.3f * u, c - 0.5f * r + 0.3f * u,
                                       c + 0.5f * r + 0.3f * u};
  engine.draw(vp_m, panel, green, GL_LESS);
  glUseProgram(0);
  glBindVertexArray(0);
  gl::OceanRenderSettings s;
  s.draw_sky = false;  // the caller's background stays
  ocean().render(v, s, sea(), 20.0, {.clear = gl::ClearMode::depth});
  MAREA_VERIFY_NO_GL_ERROR();
  target.save_png(out("guest_clear_depth_ocean.png"));
  const std::vector<float> col = target.read_colour();
  // Top row: above the horizon, no sky drawn, colour not cleared.
  EXPECT_EQ(target.colour_at(col, kW / 2, kH - 1), magenta);
  // The panel's depth was cleared: the sea is drawn over it.
  const glm::ivec2 pc = pixel_of(vp_m, c, 0, 0, kW, kH);
  const glm::vec4 p = target.colour_at(col, pc.x, pc.y);
  EXPECT_NE(p, green);
  EXPECT_NE(p, magenta);
  EXPECT_GT(p.b, p.r) << "sea blue where the panel was";
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

TEST_F(GuestFrameGLTest, TheEnginesSceneAppearsInTheLakesReflectionAndThroughItsWaterViaTheHook) {
  EngineQuads engine;
  ASSERT_TRUE(engine.ok());
  const Camera cam;  // (0, 3, 76) looking north over the lake
  const FrameView v = gl::LakeRenderer::frame_view(cam, static_cast<float>(kW) / kH);
  const glm::mat4 vp_m = v.projection * v.view;
  // A red panel standing on the water 36 m ahead, from 0.5 to 5 m up.
  const std::array<glm::vec3, 4> panel{glm::vec3(-6, 0.5f, 40), glm::vec3(6, 0.5f, 40), glm::vec3(-6, 5, 40),
                                       glm::vec3(6, 5, 40)};
  // And a green one under the water, 1 to 3 m deep, 20 m ahead.
  const std::array<glm::vec3, 4> submerged{glm::vec3(-5, -3, 56), glm::vec3(5, -3, 56), glm::vec3(-5, -1, 56),
                                           glm::vec3(5, -1, 56)};
  const glm::vec4 red(1, 0, 0, 1), green(0, 1, 0, 1);
  gl::LakeSettings s;
  s.ripple_strength = 0.2f;
  std::vector<ScenePassRequestLog> calls;
  auto frame = [&](bool hook, EngineTarget& target) {
    calls.clear();
    if (hook)
      lake().set_scene_hook([&](const gl::ScenePassRequest& r) {
        calls.push_back({r.kind, r.clip_plane, r.eye});
        // Linear radiance that displays like the main pass's red: c / exposure.
        engine.draw(r.projection * r.view, panel, glm::vec4(0.5f / r.exposure, 0, 0, 1), GL_LESS, r.clip_plane);
        engine.draw(r.projection * r.view, submerged, glm::vec4(0, 0.5f / r.exposure, 0, 1), GL_LESS, r.clip_plane);
      });
    else
      lake().set_scene_hook({});
    target.bind();
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    engine.draw(vp_m, panel, red, GL_LESS);  // the engine's opaque pass
    engine.draw(vp_m, submerged, green, GL_LESS);
    glUseProgram(0);
    glBindVertexArray(0);
    lake().render(v, s, 1.0);
  };
  EngineTarget with(kW, kH, GL_RGBA8), without(kW, kH, GL_RGBA8);
  frame(true, with);
  const std::vector<ScenePassRequestLog> hooked = calls;
  frame(false, without);
  lake().set_scene_hook({});
  MAREA_VERIFY_NO_GL_ERROR();
  with.save_png(out("guest_hook_reflection_lake.png"));
  without.save_png(out("guest_hook_no_reflection_lake.png"));
  // Six faces of the reflection and six of the refraction, each with the
  // clip plane of its side of the water.
  int refl = 0, refr = 0;
  for (const ScenePassRequestLog& c : hooked) {
    const float side = glm::dot(c.clip, glm::vec4(cam.position, 1.0f));
    if (c.kind == gl::ScenePassKind::reflection) {
      ++refl;
      EXPECT_GE(side, 0.0f);
      EXPECT_LT(c.eye.y, 0.0f);  // the mirrored eye
    } else if (c.kind == gl::ScenePassKind::refraction) {
      ++refr;
      EXPECT_LT(side, 0.0f);
    }
  }
  EXPECT_EQ(refl, 6);
  EXPECT_EQ(refr, 6);
  // The panel's mirror image in the water: red with the hook, not without.
  const glm::ivec2 m = pixel_of(vp_m, glm::vec3(0, -2.75f, 40), 0, 0, kW, kH);
  const glm::vec4 a = with.colour_at(with.read_colour(), m.x, m.y), b = without.colour_at(without.read_colour(), m.x, m.y);
  std::printf("[ measure  ] mirror image of the engine's panel at %d,%d: with the hook %.2f %.2f %.2f, without %.2f %.2f "
              "%.2f\n",
              m.x, m.y, static_cast<double>(a.r), static_cast<double>(a.g), static_cast<double>(a.b),
              static_cast<double>(b.r), static_cast<double>(b.g), static_cast<double>(b.b));
  EXPECT_GT(a.r - a.g, b.r - b.g + 0.15f);
  // The submerged panel seen through the water (the refraction capture):
  // greener with the hook.
  const glm::ivec2 sp = pixel_of(vp_m, glm::vec3(0, -2, 56), 0, 0, kW, kH);
  const glm::vec4 sa = with.colour_at(with.read_colour(), sp.x, sp.y), sb = without.colour_at(without.read_colour(), sp.x, sp.y);
  std::printf("[ measure  ] the submerged panel at %d,%d: with the hook %.2f %.2f %.2f, without %.2f %.2f %.2f\n", sp.x,
              sp.y, static_cast<double>(sa.r), static_cast<double>(sa.g), static_cast<double>(sa.b),
              static_cast<double>(sb.r), static_cast<double>(sb.g), static_cast<double>(sb.b));
  EXPECT_GT(sa.g - sa.r, sb.g - sb.r + 0.05f);  // measured 0.19 vs 0.09 (4 m clarity, 1-3 m deep)
  EXPECT_EQ(captured.count_level(LogLevel::error), 0u) << captured.dump();
}

TEST_F(GuestFrameGLTest, TheEnginesSceneAppearsInTheOceansReflectionViaTheHook) {
  EngineQuads engine;
  ASSERT_TRUE(engine.ok());
  Camera cam;
  cam.position = {0.0f, 3.0f, 0.0f};
  cam.pitch_deg = -4.0f;
  const FrameView v = view_for(cam, static_cast<float>(kW) / kH, {});
  const glm::mat4 vp_m = v.projection * v.view;
  // A red panel floating 30 m ahead, from 1 to 6 m above the flat sea.
  const std::array<glm::vec3, 4> panel{glm::vec3(-6, 1, -30), glm::vec3(6, 1, -30), glm::vec3(-6, 6, -30),
                                       glm::vec3(6, 6, -30)};
  int calls = 0;
  auto frame = [&](bool hook, EngineTarget& target) {
    if (hook)
      ocean().set_scene_hook([&](const gl::ScenePassRequest& r) {
        ++calls;
        EXPECT_EQ(r.kind, gl::ScenePassKind::reflection);
        EXPECT_LT(r.eye.y, 0.0f);
        engine.draw(r.projection * r.view, panel, glm::vec4(0.5f / r.exposure, 0, 0, 1), GL_LESS, r.clip_plane);
      });
    else
      ocean().set_scene_hook({});
    target.bind();
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    engine.draw(vp_m, panel, glm::vec4(1, 0, 0, 1), GL_LESS);
    glUseProgram(0);
    glBindVertexArray(0);
    gl::OceanRenderSettings s;
    ocean().render(v, s, flat_sea(), 0.0);
  };
  EngineTarget with(kW, kH, GL_RGBA8), without(kW, kH, GL_RGBA8);
  frame(true, with);
  frame(false, without);
  ocean().set_scene_hook({});
  MAREA_VERIFY_NO_GL_ERROR();
  with.save_png(out("guest_hook_reflection_ocean.png"));
  without.save_png(out("guest_hook_no_reflection_ocean.png"));
  EXPECT_EQ(calls, 6);
  const glm::ivec2 m = pixel_of(vp_m, glm::vec3(0, -3.5f, -30), 0, 0, kW, kH);
  const glm::vec4 a = with.colour_at(with.read_colour(), m.x, m.y), b = without.colour_at(without.read_colour(), m.x, m.y);
  std::printf("[ measure  ] mirror image of the panel in the sea at %d,%d: with the hook %.2f %.2f %.2f, without %.2f "
              "%.2f %.2f\n",
              m.x, m.y, static_cast<double>(a.r), static_cast<double>(a.g), static_cast<double>(a.b),
              static_cast<double>(b.r), static_cast<double>(b.g), static_cast<double>(b.b));
  EXPECT_GT(a.r - a.b, b.r - b.b + 0.1f);
  EXPECT_EQ(captured.count_level(LogLevel::error), 0u) << captured.dump();
}

}  // namespace
}  // namespace marea::test
