// The caller's scene seen through the water (FrameTarget::scene_colour /
// scene_depth): an engine draws a red plate lying under the surface, copies
// its colour and depth, and the water is drawn over it with the copies.
// Measured: the plate shows through the water where it lies (redder than
// the water alone), a deeper plate is dimmer (Beer-Lambert), pixels with
// nothing under the water are unchanged bit for bit, and bad textures are
// refused with a message.
#include <epoxy/gl.h>
#include <glm/gtc/matrix_transform.hpp>

#include <array>
#include <string>
#include <vector>

#include "gl/engine_frame_support.hpp"
#include "gl/gl_test_support.hpp"
#include "gl/lake_render_support.hpp"
#include "gl/ocean_render_support.hpp"
#include "marea/gl/ocean_renderer.hpp"
#include "marea/gl/renderer.hpp"

namespace marea::test {
namespace {

constexpr int kW = 96, kH = 64;

// Copies of an engine target's colour (RGBA16F) and depth (32F) textures.
class SceneCopy {
 public:
  SceneCopy() {
    glCreateTextures(GL_TEXTURE_2D, 1, &colour_);
    glTextureStorage2D(colour_, 1, GL_RGBA16F, kW, kH);
    glCreateTextures(GL_TEXTURE_2D, 1, &depth_);
    glTextureStorage2D(depth_, 1, GL_DEPTH_COMPONENT32F, kW, kH);
    glCreateFramebuffers(1, &fbo_);
    glNamedFramebufferTexture(fbo_, GL_COLOR_ATTACHMENT0, colour_, 0);
    glNamedFramebufferTexture(fbo_, GL_DEPTH_ATTACHMENT, depth_, 0);
  }
  ~SceneCopy() {
    glDeleteFramebuffers(1, &fbo_);
    glDeleteTextures(1, &colour_);
    glDeleteTextures(1, &depth_);
  }
  SceneCopy(const SceneCopy&) = delete;
  SceneCopy& operator=(const SceneCopy&) = delete;
  void copy_from(const EngineTarget& t) const {
    glBlitNamedFramebuffer(t.fbo(), fbo_, 0, 0, kW, kH, 0, 0, kW, kH, GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT,
                           GL_NEAREST);
  }
  gl::TextureRef colour() const { return {colour_, GL_TEXTURE_2D}; }
  gl::TextureRef depth() const { return {depth_, GL_TEXTURE_2D}; }

 private:
  GLuint colour_ = 0, depth_ = 0, fbo_ = 0;
};

// Looking down at the water from 6 m, 12 m back from the origin.
FrameView view() {
  FrameView v;
  v.eye = {0.0f, 6.0f, 12.0f};
  v.view = glm::lookAt(v.eye, glm::vec3(0.0f, 0.0f, 0.0f), glm::vec3(0, 1, 0));
  v.projection = glm::perspective(glm::radians(50.0f), static_cast<float>(kW) / kH, 0.1f, 1000.0f);
  return v;
}

// The engine's frame: cleared, then (unless depth_m < 0) a red plate of
// 8 x 8 m lying flat at y = -depth_m under the origin. In linear HDR
// encoding, red 1 is 1 / exposure kcd/m^2.
void engine_frame(EngineTarget& target, const EngineQuads& quads, float depth_m) {
  target.bind();
  glClearColor(0, 0, 0, 1);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (depth_m < 0) return;
  const FrameView v = view();
  const float y = -depth_m;
  quads.draw(v.projection * v.view, {glm::vec3(-4, y, -4), glm::vec3(4, y, -4), glm::vec3(-4, y, 4), glm::vec3(4, y, 4)},
             glm::vec4(1, 0, 0, 1), GL_LESS);
}

// Mean red minus mean blue over the pixels where the plate lies (from the
// engine's depth: anything drawn), and the largest change elsewhere.
struct Measure {
  double plate_red = 0;
  double max_change_elsewhere = 0;
};
Measure measure(const std::vector<float>& with, const std::vector<float>& without, const std::vector<float>& depth,
                const EngineTarget& t) {
  Measure m;
  int n = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const glm::vec4 a = t.colour_at(with, x, y), b = t.colour_at(without, x, y);
      if (t.depth_at(depth, x, y) < 1.0f) {
        m.plate_red += static_cast<double>(a.r - b.r);
        ++n;
      } else {
        m.max_change_elsewhere = std::max(m.max_change_elsewhere, static_cast<double>(glm::length(a - b)));
      }
    }
  m.plate_red /= std::max(n, 1);
  return m;
}

class SceneRefractionGLTest : public GLTest {};

TEST_F(SceneRefractionGLTest, TheOceanShowsWhatLiesUnderItDimmedWithDepth) {
  gl::ShaderLibrary shaders(logger());
  gl::OceanRenderer ocean(shaders, logger(), small_ocean_scene());
  const gl::OceanSimulation flat;
  EngineTarget target(kW, kH, GL_RGBA16F);
  EngineQuads quads;
  ASSERT_TRUE(target.complete() && quads.ok());
  SceneCopy copy;
  gl::OceanRenderSettings s;
  s.aerial_perspective = false;
  // One plate depth: the water over the engine's frame without and with the copies.
  auto plate_at = [&](float depth_m) {
    engine_frame(target, quads, depth_m);
    const std::vector<float> engine_depth = target.read_depth();
    ocean.render(view(), s, flat, 0.0, {.output = gl::OutputEncoding::linear_hdr});
    const std::vector<float> without = target.read_colour();
    engine_frame(target, quads, depth_m);
    copy.copy_from(target);
    ocean.render(view(), s, flat, 0.0,
                 {.output = gl::OutputEncoding::linear_hdr, .scene_colour = copy.colour(), .scene_depth = copy.depth()});
    target.save_png(std::string(MAREA_TEST_OUTPUT_DIR) + "/scene_refraction_ocean_" +
                    std::to_string(static_cast<int>(depth_m * 10)) + ".png");  // to look at
    return measure(target.read_colour(), without, engine_depth, target);
  };
  const Measure shallow = plate_at(0.5f), deep = plate_at(4.0f), none = plate_at(-1.0f);
  RecordProperty("shallow_red", std::to_string(shallow.plate_red));
  RecordProperty("deep_red", std::to_string(deep.plate_red));
  EXPECT_GT(shallow.plate_red, 0.05) << "the plate at 0.5 m shows through";
  EXPECT_GT(deep.plate_red, 0.0);
  // Red light: about 0.35 /m. Down and back up 3.5 m more of water (a bit
  // more along the slanted rays) leaves under exp(-0.35 * 7) = 0.09 of it.
  EXPECT_LT(deep.plate_red, 0.15 * shallow.plate_red) << "shallow " << shallow.plate_red << ", deep " << deep.plate_red;
  EXPECT_EQ(shallow.max_change_elsewhere, 0.0) << "nothing under the water there: unchanged";
  EXPECT_EQ(none.max_change_elsewhere, 0.0);
  EXPECT_FALSE(captured.has("frame.bad_scene_texture")) << captured.dump();
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(SceneRefractionGLTest, TheLakeShowsTheCallersObjectInFrontOfItsBed) {
  gl::ShaderLibrary shaders(logger());
  gl::LakeRenderer lake(shaders, logger(), small_lake_scene());
  EngineTarget target(kW, kH, GL_RGBA16F);
  EngineQuads quads;
  ASSERT_TRUE(target.complete() && quads.ok());
  SceneCopy copy;
  gl::LakeSettings s;
  s.ripple_strength = 0;
  s.draw_sky = false;
  s.reflection = gl::ReflectionMode::static_environment;
  engine_frame(target, quads, 0.5f);
  const std::vector<float> engine_depth = target.read_depth();
  lake.render(view(), s, 0.0, {.output = gl::OutputEncoding::linear_hdr});
  const std::vector<float> without = target.read_colour();
  engine_frame(target, quads, 0.5f);
  copy.copy_from(target);
  lake.render(view(), s, 0.0,
              {.output = gl::OutputEncoding::linear_hdr, .scene_colour = copy.colour(), .scene_depth = copy.depth()});
  const Measure m = measure(target.read_colour(), without, engine_depth, target);
  EXPECT_GT(m.plate_red, 0.05) << "the caller's plate 0.5 m down shows through the lake";
  EXPECT_EQ(m.max_change_elsewhere, 0.0);
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(SceneRefractionGLTest, BadSceneTexturesAreRefusedAndChangeNothing) {
  gl::ShaderLibrary shaders(logger());
  gl::OceanRenderer ocean(shaders, logger(), small_ocean_scene());
  const gl::OceanSimulation flat;
  EngineTarget target(kW, kH, GL_RGBA16F);
  EngineQuads quads;
  ASSERT_TRUE(target.complete() && quads.ok());
  SceneCopy copy;
  const gl::OceanRenderSettings s;
  engine_frame(target, quads, 0.5f);
  ocean.render(view(), s, flat, 0.0, {.output = gl::OutputEncoding::linear_hdr});
  const std::vector<float> plain = target.read_colour();
  // Colour without depth; a cube-map target; the bound framebuffer's own attachment.
  GLint bound_colour = 0;
  glGetNamedFramebufferAttachmentParameteriv(target.fbo(), GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME,
                                             &bound_colour);
  const gl::FrameTarget bad[] = {
      {.output = gl::OutputEncoding::linear_hdr, .scene_colour = copy.colour()},
      {.output = gl::OutputEncoding::linear_hdr,
       .scene_colour = {copy.colour().id, GL_TEXTURE_CUBE_MAP},
       .scene_depth = copy.depth()},
      {.output = gl::OutputEncoding::linear_hdr,
       .scene_colour = {static_cast<unsigned>(bound_colour), GL_TEXTURE_2D},
       .scene_depth = copy.depth()},
  };
  const char* ids[] = {"frame.bad_scene_texture", "frame.bad_scene_texture", "frame.scene_texture_bound"};
  for (size_t i = 0; i < 3; ++i) {
    captured.entries.clear();
    engine_frame(target, quads, 0.5f);
    copy.copy_from(target);
    ocean.render(view(), s, flat, 0.0, bad[i]);
    EXPECT_TRUE(captured.has(ids[i])) << i << "\n" << captured.dump();
    EXPECT_EQ(target.read_colour(), plain) << i;
  }
  MAREA_VERIFY_NO_GL_ERROR();
}

}  // namespace
}  // namespace marea::test
