// The lake render, measured on the image: no GL errors, deterministic,
// alive (ripples move with time), brighter toward grazing angles (Fresnel),
// the dynamic reflection shows the scene, a user environment replaces the
// sky, and a golden image.
#include <epoxy/gl.h>
#include <stb/stb_image_write.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "gl/gl_test_support.hpp"
#include "gl/image_compare.hpp"
#include "gl/lake_render_support.hpp"
#include "marea/gl/program.hpp"
#include "marea/gl/render_target.hpp"
#include "marea/gl/renderer.hpp"
#include "marea/gl/texture.hpp"

namespace marea::test {
namespace {

// One renderer for the whole file (llvmpipe compiles shaders slowly); its
// log goes to the running test's capture.
CapturedLog* g_sink = nullptr;

class LakeGLTest : public GLTest {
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
  static Logger sink_logger() {
    return Logger([](const LogMessage& m) {
      if (g_sink) g_sink->entries.push_back({m.level, std::string(m.id), std::string(m.text)});
    });
  }
  static gl::LakeRenderer& renderer() {
    static gl::ShaderLibrary shaders(sink_logger());
    static gl::LakeRenderer r(shaders, sink_logger(), small_lake_scene());
    return r;
  }
  Rgba8Image render(const Camera& cam, const gl::LakeSettings& s, double t, int w = 160, int h = 90,
                    gl::FrameStats* stats = nullptr) {
    auto rt = gl::RenderTarget::create(w, h, logger());
    EXPECT_TRUE(rt.ok());
    if (!rt) return {};
    rt->bind();
    const gl::FrameStats st = renderer().render(cam, s, t, {.viewport = {0, 0, w, h}, .clear = gl::ClearMode::all});
    if (stats) *stats = st;
    Rgba8Image img = read_render_target(*rt);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return img;
  }
  static void save(const std::string& name, const Rgba8Image& img) {
    write_png(std::string(MAREA_TEST_OUTPUT_DIR) + "/" + name + ".png", img);
  }
};

bool is_red(const uint8_t* p) { return p[0] > 50 && p[0] > 2 * p[1] && p[0] > 2 * p[2]; }

int count_red(const Rgba8Image& img, int y0, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < img.width; ++x) n += is_red(&img.pixels[(static_cast<size_t>(y) * img.width + x) * 4]);
  return n;
}

TEST_F(LakeGLTest, RendersAFrameWithoutGLErrorsAndWithRealShaders) {
  const Rgba8Image img = render(Camera{}, gl::LakeSettings{}, 1.0, 320, 180);
  MAREA_VERIFY_NO_GL_ERROR();
  save("lake_default", img);
  EXPECT_TRUE(renderer().shaders_ok()) << captured.dump();
  EXPECT_EQ(captured.count_level(LogLevel::error), 0u) << captured.dump();
  EXPECT_EQ(captured.count_level(LogLevel::warning), 0u) << captured.dump();
  // The sky at the top is blue; the image is neither black nor saturated.
  const uint8_t* top = &img.pixels[(2 * 320 + 160) * 4];
  EXPECT_GT(top[2], top[0]) << int(top[0]) << "," << int(top[1]) << "," << int(top[2]);
  const double all = mean_luma(img, [](int, int) { return true; });
  EXPECT_GT(all, 40.0);
  EXPECT_LT(all, 220.0);
}

TEST_F(LakeGLTest, RenderIsDeterministic) {
  gl::LakeSettings s;
  const Rgba8Image a = render(Camera{}, s, 2.5);
  const Rgba8Image b = render(Camera{}, s, 2.5);
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  EXPECT_TRUE(a.pixels == b.pixels) << "two renders of the same frame differ";
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(LakeGLTest, FrameStatsTimeEachPass) {
  // Every pass has a time (llvmpipe: the CPU clock around glFinish, known
  // in the same frame); the caustics pass costs nothing when it is off.
  gl::LakeSettings on, off;
  off.caustics = false;
  gl::FrameStats a, b;
  (void)render(Camera{}, on, 1.0, 160, 90, &a);
  (void)render(Camera{}, off, 1.0, 160, 90, &b);
  std::printf("passes, ms: caustics %.2f (off: %.3f), reflection %.2f, scene %.2f, water %.2f\n", a.caustics_ms,
              b.caustics_ms, a.reflection_ms, a.scene_ms, a.water_ms);
  if (a.water_ms < 0) GTEST_SKIP() << "no timer results in the same frame on this GL (real GPUs: frames later)";
  EXPECT_TRUE(a.caustics);
  EXPECT_FALSE(b.caustics);
  EXPECT_GT(a.caustics_ms, 0.0);
  EXPECT_GT(a.reflection_ms, 0.0);
  EXPECT_GT(a.scene_ms, 0.0);
  EXPECT_GT(a.water_ms, 0.0);
  EXPECT_LT(b.caustics_ms, 0.1 * a.caustics_ms);
}

TEST_F(LakeGLTest, RipplesMoveWithTimeAndVanishAtZeroStrength) {
  gl::LakeSettings s;
  s.sky = SkyKind::preetham;  // the sky its threshold was measured under (the test is not about the sky)
  const Rgba8Image t0 = render(Camera{}, s, 0.0), t1 = render(Camera{}, s, 0.7);
  // Only the water changes: measure the lower half (all water from the default camera).
  double diff = 0;
  for (size_t i = t0.pixels.size() / 2; i < t0.pixels.size(); ++i) diff += std::abs(t0.pixels[i] - t1.pixels[i]);
  diff /= static_cast<double>(t0.pixels.size() / 2);
  EXPECT_GT(diff, 1.0) << "the surface does not move";
  s.ripple_strength = 0;
  const Rgba8Image m0 = render(Camera{}, s, 0.0), m1 = render(Camera{}, s, 0.7);
  EXPECT_TRUE(m0.pixels == m1.pixels) << "a mirror lake must not change with time";
}

TEST_F(LakeGLTest, ReflectionIsBrighterTowardGrazingAngles) {
  // Above the middle of the lake, looking down so that water fills the frame
  // from ~3 degrees below the horizon (top rows) to ~58 degrees (bottom rows).
  Camera cam;
  cam.position = {0.0f, 2.0f, 0.0f};
  cam.pitch_deg = -30.0f;
  cam.yaw_deg = 0.0f;  // north, away from the sun (azimuth 200): no glint in the measure
  for (gl::FresnelModel model : {gl::FresnelModel::schlick, gl::FresnelModel::exact}) {
    gl::LakeSettings s;
    s.fresnel = model;
    s.reflection = gl::ReflectionMode::static_environment;  // the sky only: no terrain in the measure
    s.ripple_strength = 0.3f;
    const Rgba8Image img = render(cam, s, 1.0);
    save(std::string("lake_fresnel_") + gl::to_string(model), img);
    const int h = img.height;
    const double grazing = mean_luma(img, [h](int, int y) { return y < h / 7; });
    const double down = mean_luma(img, [h](int, int y) { return y >= h - h / 7; });
    std::printf("[ measure  ] %s: water luma near the horizon %.1f, below the camera %.1f (ratio %.2f)\n",
                gl::to_string(model), grazing, down, grazing / down);
    EXPECT_GT(grazing, 1.5 * down) << gl::to_string(model);
  }
}

TEST_F(LakeGLTest, DynamicReflectionShowsTheSceneInTheWater) {
  // Looking at the red buoy across calm water: its mirror image lies below
  // the waterline only when the scene is rendered into the reflection map.
  const Camera cam = Camera::look_at({4.0f, 1.2f, 52.0f}, {4.0f, 0.0f, 42.0f}, 40.0f);
  gl::LakeSettings s;
  s.ripple_strength = 0.0f;
  s.reflection = gl::ReflectionMode::dynamic_cubemap;
  const Rgba8Image dyn = render(cam, s, 0.0);
  s.reflection = gl::ReflectionMode::static_environment;
  const Rgba8Image stat = render(cam, s, 0.0);
  save("lake_buoy_dynamic", dyn);
  save("lake_buoy_static", stat);
  // The buoy's waterline projects to the row of the buoy centre's height 0.
  const glm::vec4 clip = cam.projection(160.0f / 90.0f) * cam.view() * glm::vec4(4.0f, 0.0f, 42.0f, 1.0f);
  const int waterline = static_cast<int>((1.0f - (clip.y / clip.w * 0.5f + 0.5f)) * 90.0f);
  const int above_dyn = count_red(dyn, 0, waterline), below_dyn = count_red(dyn, waterline + 1, 90);
  const int above_stat = count_red(stat, 0, waterline), below_stat = count_red(stat, waterline + 1, 90);
  std::printf("[ measure  ] red pixels above/below the waterline (row %d): dynamic %d/%d, static %d/%d\n", waterline,
              above_dyn, below_dyn, above_stat, below_stat);
  EXPECT_GT(above_dyn, 20);                  // the buoy itself
  EXPECT_GT(below_dyn, above_dyn / 3);       // and its reflection
  EXPECT_LT(below_stat, below_dyn / 4 + 1);  // the sky alone cannot show it
  EXPECT_NEAR(above_stat, above_dyn, above_dyn / 5 + 2);
}

TEST_F(LakeGLTest, DynamicReflectionUpdatesEveryNFrames) {
  gl::LakeSettings s;
  s.reflection_update_every = 3;
  std::vector<bool> updated;
  renderer().invalidate_reflection();
  for (int i = 0; i < 7; ++i) {
    gl::FrameStats st;
    render(Camera{}, s, 0.1 * i, 32, 18, &st);
    updated.push_back(st.reflection_updated);
  }
  EXPECT_EQ(updated, (std::vector<bool>{true, false, false, true, false, false, true}));
  s.reflection = gl::ReflectionMode::static_environment;
  gl::FrameStats st;
  render(Camera{}, s, 0.0, 32, 18, &st);
  EXPECT_FALSE(st.reflection_updated);
}

TEST_F(LakeGLTest, UserEnvironmentReplacesTheSkyAndABadOneIsRejected) {
  // A 2:1 panorama: orange above the horizon, dark green below.
  const int w = 64, h = 32;
  std::vector<uint8_t> px(static_cast<size_t>(w) * h * 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      uint8_t* p = &px[(static_cast<size_t>(y) * w + x) * 3];
      const bool sky = y < h / 2;
      p[0] = sky ? 230 : 20;
      p[1] = sky ? 120 : 60;
      p[2] = sky ? 30 : 20;
    }
  const std::string path = std::string(MAREA_TEST_OUTPUT_DIR) + "/orange_env.png";
  ASSERT_TRUE(stbi_write_png(path.c_str(), w, h, 3, px.data(), w * 3));
  EXPECT_FALSE(renderer().set_environment(gl::Texture::fallback_cubemap()));
  EXPECT_TRUE(captured.has("lake.env_rejected")) << captured.dump();
  EXPECT_FALSE(renderer().has_user_environment());
  ASSERT_TRUE(renderer().set_environment(gl::Texture::load_environment(path, logger(), 64))) << captured.dump();
  const Rgba8Image img = render(Camera{}, gl::LakeSettings{}, 0.0);
  renderer().clear_environment();
  save("lake_user_env", img);
  const uint8_t* top = &img.pixels[(2 * 160 + 80) * 4];
  EXPECT_GT(top[0], top[2] + 60) << "sky should be orange: " << int(top[0]) << "," << int(top[1]) << "," << int(top[2]);
  const Rgba8Image back = render(Camera{}, gl::LakeSettings{}, 0.0);
  const uint8_t* top2 = &back.pixels[(2 * 160 + 80) * 4];
  EXPECT_GT(top2[2], top2[0]) << "procedural sky is back";
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(LakeGLTest, BadSettingsAreClampedAndLogged) {
  gl::LakeSettings s;
  s.ior = std::nanf("");
  s.ripple_strength = -3;
  const Rgba8Image img = render(Camera{}, s, 0.0, 32, 18);
  EXPECT_TRUE(captured.has("lake.setting_clamped", "ior")) << captured.dump();
  EXPECT_TRUE(captured.has("lake.setting_clamped", "ripple_strength")) << captured.dump();
  EXPECT_GT(mean_luma(img, [](int, int) { return true; }), 10.0);
  // NaN in every float setting takes the struct's documented default: the
  // image is the default image, byte for byte.
  gl::LakeSettings nan;
  for (float* f : {&nan.sun_elevation_deg, &nan.sun_azimuth_deg, &nan.turbidity, &nan.exposure, &nan.ior,
                   &nan.ripple_strength, &nan.water_turbidity})
    *f = std::nanf("");
  const Rgba8Image with_nan = render(Camera{}, nan, 0.5, 48, 27);
  const Rgba8Image with_defaults = render(Camera{}, gl::LakeSettings{}, 0.5, 48, 27);
  EXPECT_TRUE(with_nan.pixels == with_defaults.pixels) << "NaN settings must fall back to the defaults";
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(LakeGLTest, MatchesTheGoldenImage) {
  gl::LakeSettings s;
  s.sun_elevation_deg = 10.0f;
  s.sun_azimuth_deg = 20.0f;  // low sun ahead: glitter path, reflections, Fresnel
  const Rgba8Image img = render(Camera{}, s, 1.5, 160, 90);
  const ImageDiff d = compare_to_golden(img, "lake_160x90", 64.0, 2.0);
  std::printf("[ measure  ] golden lake_160x90: max delta %.0f, mean delta %.3f\n", d.max_delta, d.mean_delta);
  EXPECT_TRUE(d.ok) << d.message;
}

}  // namespace
}  // namespace marea::test
