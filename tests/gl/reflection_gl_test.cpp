// Reflection techniques behind their interface: what each captures, from
// where, how often -- checked with a scene drawer that records its passes
// and paints each capture a known colour -- and the seam itself: a
// technique of the test's own (its own GLSL module from an override
// directory) injected into the lake and the ocean takes over what the
// water reflects.
#include <epoxy/gl.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <vector>

#include "gl/gl_test_support.hpp"
#include "gl/image_compare.hpp"
#include "gl/lake_render_support.hpp"
#include "gl/ocean_render_support.hpp"
#include "marea/gl/reflection.hpp"
#include "marea/gl/render_target.hpp"
#include "marea/gl/renderer.hpp"

namespace marea::test {
namespace {

class ReflectionGLTest : public GLTest {};

struct Recorder {
  std::vector<gl::ScenePassRequest> passes;
  // Paints the face: red for passes keeping what is above the water, blue below.
  void operator()(const gl::ScenePassRequest& r) {
    passes.push_back(r);
    const bool keeps_above = r.clip_plane.y > 0;
    glClearColor(keeps_above ? 1.0f : 0.0f, 0.0f, keeps_above ? 0.0f : 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
  }
};

glm::vec4 texel(unsigned cubemap, int size, int face) {
  std::vector<float> px(static_cast<size_t>(size) * size * 4 * 6);
  glGetTextureImage(cubemap, 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(px.size() * sizeof(float)), px.data());
  const float* p = &px[(static_cast<size_t>(face) * size * size + static_cast<size_t>(size / 2) * size + size / 2) * 4];
  return {p[0], p[1], p[2], p[3]};
}

gl::ReflectionContext context_at(const glm::vec3& eye, float water_level, uint64_t frame, Recorder& rec) {
  gl::ReflectionContext ctx;
  ctx.view.eye = eye;
  ctx.water_level_m = water_level;
  ctx.frame = frame;
  ctx.draw_scene = [&rec](const gl::ScenePassRequest& r) { rec(r); };
  return ctx;
}

TEST_F(ReflectionGLTest, DynamicCubemapCapturesFromTheMirroredCamera) {
  gl::DynamicCubemap dyn(32, 2);
  gl::ReflectionTechnique& tech = dyn;  // the lake's view of it
  Recorder rec;
  gl::ReflectionContext ctx = context_at({3.0f, 2.5f, -4.0f}, 0.5f, 1, rec);
  ASSERT_TRUE(tech.update(ctx));
  ASSERT_EQ(rec.passes.size(), 12u);  // six faces of reflection, six of refraction
  // Reflection: from the camera mirrored in y = 0.5, keeping what is above the water.
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(rec.passes[i].kind, gl::ScenePassKind::reflection);
    EXPECT_EQ(rec.passes[i].eye, glm::vec3(3.0f, -1.5f, -4.0f));
    EXPECT_EQ(rec.passes[i].clip_plane, glm::vec4(0, 1, 0, -0.5f));
  }
  // Refraction: just under the surface below the camera, keeping what is under the water.
  for (int i = 6; i < 12; ++i) {
    EXPECT_EQ(rec.passes[i].kind, gl::ScenePassKind::refraction);
    EXPECT_NEAR(rec.passes[i].eye.y, 0.45f, 1e-6f);
    EXPECT_EQ(rec.passes[i].clip_plane, glm::vec4(0, -1, 0, 0.5f));
  }
  ASSERT_TRUE(dyn.refraction_origin().has_value());
  EXPECT_EQ(dyn.reflection_origin(), glm::vec3(3.0f, -1.5f, -4.0f));
  // Each capture landed in its own map, on every face.
  for (int face = 0; face < 6; ++face) {
    EXPECT_EQ(texel(dyn.cubemap().id, 32, face), glm::vec4(1, 0, 0, 1)) << face;
    EXPECT_EQ(texel(dyn.refraction_cubemap().id, 16, face), glm::vec4(0, 0, 1, 1)) << face;
  }
  // Every 2 frames; invalidate() forces one.
  ctx.frame = 2;
  EXPECT_FALSE(tech.update(ctx));
  ctx.frame = 3;
  EXPECT_TRUE(tech.update(ctx));
  tech.invalidate();
  ctx.frame = 4;
  EXPECT_TRUE(tech.update(ctx));
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(ReflectionGLTest, CameraUnderWaterSwapsTheHalves) {
  gl::DynamicCubemap dyn(16, 1);
  Recorder rec;
  ASSERT_TRUE(dyn.update(context_at({0.0f, -2.0f, 0.0f}, 0.0f, 1, rec)));
  EXPECT_EQ(rec.passes[0].eye, glm::vec3(0.0f, 2.0f, 0.0f));
  EXPECT_EQ(rec.passes[0].clip_plane, glm::vec4(0, -1, 0, 0));  // the underwater side is reflected
  EXPECT_EQ(rec.passes[6].clip_plane, glm::vec4(0, 1, 0, 0));   // the world above is refracted
}

TEST_F(ReflectionGLTest, MipmappedCaptureWithoutRefractionForTheOcean) {
  gl::DynamicCubemap dyn(
      gl::DynamicCubemapDesc{.face_size = 32, .update_every = 1, .mipmaps = true, .refraction = false, .far_m = 2e4f});
  Recorder rec;
  ASSERT_TRUE(dyn.update(context_at({0.0f, 5.0f, 0.0f}, 0.0f, 1, rec)));
  EXPECT_EQ(rec.passes.size(), 6u);  // reflection faces only
  EXPECT_FALSE(dyn.refraction_cubemap());
  EXPECT_FALSE(dyn.refraction_origin().has_value());
  GLint levels = 0;
  glGetTextureParameteriv(dyn.cubemap().id, GL_TEXTURE_IMMUTABLE_LEVELS, &levels);
  EXPECT_EQ(dyn.cubemap().target, static_cast<unsigned>(GL_TEXTURE_CUBE_MAP));
  EXPECT_EQ(levels, 6);  // 32, 16, 8, 4, 2, 1
  // The last level is the mean of a uniformly red capture: still red.
  std::vector<float> px(6 * 4);
  glGetTextureImage(dyn.cubemap().id, 5, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(px.size() * sizeof(float)), px.data());
  EXPECT_NEAR(px[0], 1.0f, 1e-3f);
  EXPECT_NEAR(px[2], 0.0f, 1e-3f);
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(ReflectionGLTest, StaticEnvironmentNeverRenders) {
  gl::StaticEnvironment env({42u, GL_TEXTURE_CUBE_MAP}, 10.0f);
  gl::ReflectionTechnique& tech = env;
  Recorder rec;
  EXPECT_FALSE(tech.update(context_at({0, 1, 0}, 0.0f, 1, rec)));
  EXPECT_TRUE(rec.passes.empty());
  EXPECT_EQ(env.cubemap().id, 42u);
  EXPECT_EQ(env.cubemap().target, static_cast<unsigned>(GL_TEXTURE_CUBE_MAP));
  EXPECT_EQ(env.radiance_scale(), 10.0f);
  EXPECT_STREQ(tech.name(), "static");
  EXPECT_EQ(tech.fragment_module(), "reflection/environment.frag");
}

// A technique of the test's own: its GLSL module (written to an override
// directory) reflects a constant, known radiance; it records what the
// renderer handed it.
class ConstantTechnique final : public gl::ReflectionTechnique {
 public:
  explicit ConstantTechnique(glm::vec3 radiance) : radiance_(radiance) {}
  const char* name() const override { return "constant"; }
  std::string fragment_module() const override { return "test/constant.frag"; }
  bool update(const gl::ReflectionContext& ctx) override {
    contexts.push_back(ctx);
    // Ask for one capture pass, as a probe would, to see the renderer answers.
    if (ctx.draw_scene) {
      gl::ScenePassRequest r;
      r.kind = gl::ScenePassKind::reflection;
      r.eye = glm::vec3(ctx.view.eye.x, 2.0f * ctx.water_level_m - ctx.view.eye.y, ctx.view.eye.z);
      r.projection = glm::mat4(1.0f);
      captures_requested++;
      ctx.draw_scene(r);
    }
    return true;
  }
  int bind(const gl::Program& program, int first_unit) const override {
    units.push_back(first_unit);
    program.set("u_constant_radiance", radiance_);
    return 0;
  }
  std::vector<gl::ReflectionContext> contexts;
  mutable std::vector<int> units;
  int captures_requested = 0;

 private:
  glm::vec3 radiance_;
};

// Each test its own directory: ctest runs them in parallel processes.
std::filesystem::path write_constant_module(const std::string& body) {
  const std::filesystem::path dir = std::filesystem::path(MAREA_TEST_OUTPUT_DIR) / "reflection_modules" /
                                    ::testing::UnitTest::GetInstance()->current_test_info()->name();
  std::filesystem::create_directories(dir / "test");
  std::ofstream(dir / "test" / "constant.frag") << body;
  return dir;
}

const char* kConstantModule =
    "uniform vec3 u_constant_radiance;\n"
    "vec3 reflection_radiance(vec3 p, vec3 r, float alpha) { return u_constant_radiance; }\n"
    "vec3 refraction_radiance(vec3 p, vec3 t, float path_m) { return vec3(0.0); }\n";

// Mean red and blue of the rows below `from_row` (the water, looking down).
glm::dvec2 mean_red_blue(const Rgba8Image& img, int from_row) {
  glm::dvec2 sum(0);
  int n = 0;
  for (int y = from_row; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x, ++n) {
      const uint8_t* p = &img.pixels[(static_cast<size_t>(y) * img.width + x) * 4];
      sum += glm::dvec2(p[0], p[2]);
    }
  return n ? sum / static_cast<double>(n) : sum;
}

TEST_F(ReflectionGLTest, AnInjectedTechniqueDecidesWhatTheLakeReflects) {
  gl::ShaderLibrary shaders(logger());
  shaders.set_override_dir(write_constant_module(kConstantModule));
  gl::LakeRenderer lake(shaders, logger(), small_lake_scene());
  gl::LakeSettings s;
  s.ripple_strength = 0;
  Camera cam;
  cam.position = {0, 6, 20};
  cam.pitch_deg = -35;
  const int w = 96, h = 64;
  auto rt = gl::RenderTarget::create(w, h, logger());
  ASSERT_TRUE(rt);
  auto render = [&] {
    rt->bind();
    lake.render(cam, s, 0.0, {.viewport = {0, 0, w, h}, .clear = gl::ClearMode::all});
    Rgba8Image img = read_render_target(*rt);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return img;
  };
  const Rgba8Image builtin = render();
  auto tech = std::make_shared<ConstantTechnique>(glm::vec3(400.0f, 0.0f, 0.0f));  // kcd/m^2: saturating red
  lake.set_reflection_technique(tech);
  const Rgba8Image injected = render();
  EXPECT_TRUE(lake.shaders_ok()) << captured.dump();
  ASSERT_EQ(tech->contexts.size(), 1u);
  EXPECT_EQ(tech->contexts[0].view.eye, cam.position);
  EXPECT_EQ(tech->contexts[0].viewport, glm::ivec4(0, 0, w, h));
  EXPECT_EQ(tech->units, std::vector<int>{9});  // after the height map, the layers', the scene's, the gusts' and the objects' depth units (src/gl/gust_binding.hpp)
  EXPECT_EQ(lake.reflection_technique(), tech.get());
  const glm::dvec2 before = mean_red_blue(builtin, h / 2), after = mean_red_blue(injected, h / 2);
  EXPECT_GT(after.x, before.x + 40.0) << "red " << before.x << " -> " << after.x;
  EXPECT_LT(after.y, before.y) << "blue " << before.y << " -> " << after.y;
  // Back to the built-in one.
  lake.set_reflection_technique(nullptr);
  const Rgba8Image again = render();
  ASSERT_EQ(again.pixels.size(), builtin.pixels.size());
  int max_diff = 0;
  for (size_t i = 0; i < again.pixels.size(); ++i) max_diff = std::max(max_diff, std::abs(again.pixels[i] - builtin.pixels[i]));
  EXPECT_LE(max_diff, 1);
  EXPECT_STREQ(lake.reflection_technique()->name(), "dynamic");
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(ReflectionGLTest, AnInjectedTechniqueDecidesWhatTheOceanReflects) {
  gl::ShaderLibrary shaders(logger());
  shaders.set_override_dir(write_constant_module(kConstantModule));
  gl::OceanRenderer ocean(shaders, logger(), small_ocean_scene());
  gl::OceanSimulation sim = preset_simulation(sea_preset(SeaPresetId::calm), shaders, logger());
  gl::OceanRenderSettings s;
  s.foam = false;
  Camera cam;
  cam.position = {0, 8, 0};
  cam.pitch_deg = -20;
  const int w = 96, h = 64;
  const Rgba8Image builtin = render_ocean_image(ocean, cam, s, sim, 20.0, w, h, logger());
  EXPECT_STREQ(ocean.reflection_technique()->name(), "static");
  auto tech = std::make_shared<ConstantTechnique>(glm::vec3(400.0f, 0.0f, 0.0f));
  ocean.set_reflection_technique(tech);
  const Rgba8Image injected = render_ocean_image(ocean, cam, s, sim, 20.0, w, h, logger());
  EXPECT_TRUE(ocean.shaders_ok()) << captured.dump();
  EXPECT_EQ(tech->units, std::vector<int>{11});  // after the cascades, the sky, the layers', the scene's, the gusts' and the bed caustics' units
  EXPECT_EQ(tech->captures_requested, 1);
  const glm::dvec2 before = mean_red_blue(builtin, h * 3 / 4), after = mean_red_blue(injected, h * 3 / 4);
  EXPECT_GT(after.x, before.x + 40.0) << "red " << before.x << " -> " << after.x;
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(ReflectionGLTest, AModuleThatLacksTheLookupsFallsBackVisiblyAndSaysWhy) {
  gl::ShaderLibrary shaders(logger());
  shaders.set_override_dir(write_constant_module("uniform vec3 u_constant_radiance;\n"));
  gl::LakeRenderer lake(shaders, logger(), small_lake_scene());
  lake.set_reflection_technique(std::make_shared<ConstantTechnique>(glm::vec3(1.0f)));
  EXPECT_FALSE(lake.shaders_ok());
  EXPECT_TRUE(captured.has("shader.link_failed", "test/constant.frag")) << captured.dump();
  EXPECT_TRUE(captured.has("shader.fallback_used")) << captured.dump();
  // It still renders (the fallback's stripes), nothing crashes.
  auto rt = gl::RenderTarget::create(32, 32, logger());
  ASSERT_TRUE(rt);
  rt->bind();
  lake.render(Camera{}, gl::LakeSettings{}, 0.0, {.viewport = {0, 0, 32, 32}, .clear = gl::ClearMode::all});
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  MAREA_VERIFY_NO_GL_ERROR();
}

}  // namespace
}  // namespace marea::test
