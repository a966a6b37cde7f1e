// A shallow sea's bed (OceanRenderSettings::bed_depth_m): seen through the
// water from above and drawn for an eye under it, lit by the caustics of
// the sea's surface (Caustics::update_ocean), both passes timed in
// OceanFrameStats. Measured on small renders (llvmpipe).
#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "gl/gl_test_support.hpp"
#include "gl/ocean_render_support.hpp"

namespace marea::test {
namespace {

constexpr int kW = 160, kH = 90;

// Mean R - B, the mean red share R / (R + G + B) (a chromaticity: how warm,
// whatever the brightness), and the luma's std / mean over rows [y0, y1).
struct Region {
  double red_minus_blue = 0, green_minus_blue = 0, red_share = 0, luma = 0, contrast = 0;
};
Region region(const Rgba8Image& img, int y0, int y1) {
  double rb = 0, gb = 0, rs = 0, l = 0, l2 = 0;
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < img.width; ++x, ++n) {
      const uint8_t* p = &img.pixels[(static_cast<size_t>(y) * static_cast<size_t>(img.width) + static_cast<size_t>(x)) * 4];
      rb += static_cast<double>(p[0]) - static_cast<double>(p[2]);
      gb += static_cast<double>(p[1]) - static_cast<double>(p[2]);
      rs += static_cast<double>(p[0]) / std::max(1.0, static_cast<double>(p[0]) + p[1] + p[2]);
      const double v = luma(img, x, y);
      l += v;
      l2 += v * v;
    }
  Region r;
  r.red_minus_blue = rb / n;
  r.green_minus_blue = gb / n;
  r.red_share = rs / n;
  r.luma = l / n;
  r.contrast = std::sqrt(std::max(l2 / n - r.luma * r.luma, 0.0)) / std::max(r.luma, 1e-9);
  return r;
}

class OceanBedGLTest : public GLTest {};

// From above: over 3 m of clear sea the sand shows through (the water's
// pixels are brighter and redder than over deep water), the caustics pass
// runs and is timed; with no bed (the default) nothing of it runs.
TEST_F(OceanBedGLTest, AShallowBedShowsThroughTheWater) {
  gl::ShaderLibrary shaders(logger());
  gl::OceanRenderer renderer(shaders, logger(), small_ocean_scene());
  const gl::OceanSimulation sim = preset_simulation(sea_preset(SeaPresetId::calm), shaders, logger());
  Camera cam;
  cam.position = {0.0f, 6.0f, 0.0f};
  cam.pitch_deg = -60.0f;
  cam.fov_y_deg = 50.0f;
  gl::OceanRenderSettings s;
  s.sun_elevation_deg = 60.0f;
  gl::OceanFrameStats deep_stats, bed_stats;
  const Rgba8Image deep = render_ocean_image(renderer, cam, s, sim, 20.0, kW, kH, logger(), &deep_stats);
  s.bed_depth_m = 3.0f;
  const Rgba8Image bed = render_ocean_image(renderer, cam, s, sim, 20.0, kW, kH, logger(), &bed_stats);
  ASSERT_FALSE(deep.pixels.empty());
  const Region d = region(deep, kH / 3, kH), b = region(bed, kH / 3, kH);
  std::printf("deep: luma %.1f, G-B %.1f; 3 m bed: luma %.1f, G-B %.1f, contrast %.3f (deep %.3f); caustics %.1f ms\n",
              d.luma, d.green_minus_blue, b.luma, b.green_minus_blue, b.contrast, d.contrast, bed_stats.caustics_ms);
  EXPECT_GT(b.luma, d.luma + 10.0) << "the sand is brighter than deep water";
  EXPECT_GT(b.green_minus_blue, d.green_minus_blue + 10.0) << "the sand, seen through 3 m of water, is greener than the blue body";
  write_png(std::string(MAREA_TEST_OUTPUT_DIR) + "/ocean_bed_above.png", bed);
  EXPECT_FALSE(deep_stats.caustics);
  EXPECT_TRUE(bed_stats.caustics);
  EXPECT_GE(bed_stats.caustics_ms, 0.0);
  EXPECT_GE(bed_stats.bed_ms, 0.0);
  EXPECT_FALSE(captured.has("ocean.setting_clamped")) << captured.dump();
  EXPECT_TRUE(renderer.shaders_ok()) << captured.dump();
  // Deeper than 30 m the water hides a bed: clamped to 30, and said once.
  s.bed_depth_m = 80.0f;
  render_ocean_image(renderer, cam, s, sim, 20.0, kW, kH, logger());
  EXPECT_TRUE(captured.has("ocean.setting_clamped", "bed_depth_m")) << captured.dump();
  MAREA_VERIFY_NO_GL_ERROR();
}

// From under the water: an eye 1.5 m down looking at a bed 4 m deep sees the
// sand (warmer than the water's body it saw without a bed) and its
// caustics: the bed's luma varies several times more with them than
// without.
TEST_F(OceanBedGLTest, TheBedIsDrawnUnderTheSeaWithItsCaustics) {
  gl::ShaderLibrary shaders(logger());
  gl::OceanRenderer renderer(shaders, logger(), small_ocean_scene());
  const gl::OceanSimulation sim = preset_simulation(sea_preset(SeaPresetId::calm), shaders, logger());
  Camera cam;
  cam.position = {0.0f, -1.5f, 0.0f};
  cam.pitch_deg = -70.0f;
  cam.fov_y_deg = 50.0f;
  gl::OceanRenderSettings s;
  s.sun_elevation_deg = 70.0f;
  s.exposure = 2.0f;
  const Rgba8Image none = render_ocean_image(renderer, cam, s, sim, 20.0, kW, kH, logger());
  s.bed_depth_m = 4.0f;
  s.caustics = false;
  gl::OceanFrameStats flat_stats, lit_stats;
  const Rgba8Image flat = render_ocean_image(renderer, cam, s, sim, 20.0, kW, kH, logger(), &flat_stats);
  s.caustics = true;
  const Rgba8Image lit = render_ocean_image(renderer, cam, s, sim, 20.0, kW, kH, logger(), &lit_stats);
  const Region n = region(none, 0, kH), f = region(flat, 0, kH), l = region(lit, 0, kH);
  std::printf("under: no bed luma %.1f red share %.3f; bed without caustics luma %.1f red share %.3f contrast %.3f; "
              "with caustics luma %.1f contrast %.3f; bed pass %.1f ms\n",
              n.luma, n.red_share, f.luma, f.red_share, f.contrast, l.luma, l.contrast, lit_stats.bed_ms);
  // Warmer by chromaticity, not by R - B: the lit sand is ten times brighter
  // than the water's body, so any difference of channels grows with it.
  EXPECT_GT(f.red_share, n.red_share + 0.02) << "the sand, not the water's body";
  EXPECT_GT(f.luma, 3.0 * n.luma) << "the sunlit sand is brighter than the water's body";
  write_png(std::string(MAREA_TEST_OUTPUT_DIR) + "/ocean_bed_under.png", lit);
  EXPECT_FALSE(flat_stats.caustics);
  EXPECT_TRUE(lit_stats.caustics);
  EXPECT_GT(l.contrast, 3.0 * f.contrast + 0.02) << "caustic lines on the bed";
  EXPECT_NEAR(l.luma, f.luma, 0.25 * f.luma) << "the caustics move light about, they add little";
  EXPECT_GE(lit_stats.bed_ms, 0.0);
  EXPECT_TRUE(renderer.shaders_ok()) << captured.dump();
  MAREA_VERIFY_NO_GL_ERROR();
}

// Total internal reflection mirrors the water below, not a body colour: an
// eye 2 m under a still sea over a uniform bed 6 m down (no caustics)
// looks level. A ray leaving the eye at elevation a (outside Snell's
// window: a < 41.4 deg) is reflected at the surface down to the bed after
// (e + D) / sin a of water; the bed seen directly at depression b lies
// (D - e) / sin b away. The bed is lit the same everywhere, so where the
// two paths are equal the pixels must match (F = 1 in total reflection):
// measured at a = 12, 20 and 30 degrees against the row whose path is the
// same, within 3 of 255 per channel, and each far brighter than the body
// colour the surface used to mirror.
TEST_F(OceanBedGLTest, TotalInternalReflectionMirrorsTheBedBelow) {
  constexpr int kW2 = 64, kH2 = 360;
  constexpr float kFov = 90.0f, kEye = 2.0f, kDepth = 6.0f;
  gl::ShaderLibrary shaders(logger());
  gl::OceanRenderer renderer(shaders, logger(), small_ocean_scene());
  const gl::OceanSimulation sim = preset_simulation(sea_preset(SeaPresetId::still), shaders, logger());
  Camera cam;
  cam.position = {0.0f, -kEye, 0.0f};
  cam.pitch_deg = 0.0f;
  cam.yaw_deg = 90.0f;
  cam.fov_y_deg = kFov;
  gl::OceanRenderSettings s;
  s.sun_elevation_deg = 60.0f;
  s.fresnel = gl::FresnelModel::exact;
  s.exposure = 3.0f;
  s.bed_depth_m = kDepth;
  s.caustics = false;
  const Rgba8Image img = render_ocean_image(renderer, cam, s, sim, 20.0, kW2, kH2, logger());
  ASSERT_FALSE(img.pixels.empty());
  write_png(std::string(MAREA_TEST_OUTPUT_DIR) + "/ocean_tir_bed.png", img);
  // Pixel row (from the top) of a ray at `elevation` (radians), and the
  // mean colour of the two centre columns there (interpolated between rows).
  const double tan_half = std::tan(glm::radians(static_cast<double>(kFov)) / 2.0);
  const auto colour = [&](double elevation, int c) {
    const double y = (1.0 - std::tan(elevation) / tan_half) * kH2 / 2.0 - 0.5;
    const int y0 = static_cast<int>(std::floor(y));
    const double f = y - y0;
    double v = 0;
    for (int x = kW2 / 2 - 1; x <= kW2 / 2; ++x)
      for (int k = 0; k < 2; ++k) {
        const size_t o = (static_cast<size_t>(y0 + k) * static_cast<size_t>(kW2) + static_cast<size_t>(x)) * 4;
        v += (k == 0 ? 1.0 - f : f) * img.pixels[o + static_cast<size_t>(c)] / 2.0;
      }
    return v;
  };
  for (double a_deg : {12.0, 20.0, 30.0}) {
    const double a = glm::radians(a_deg);
    const double path = static_cast<double>(kEye + kDepth) / std::sin(a);
    const double b = std::asin(static_cast<double>(kDepth - kEye) / path);
    std::printf("elevation %.0f deg (path %.1f m) vs depression %.2f deg:", a_deg, path, glm::degrees(b));
    for (int c = 0; c < 3; ++c) {
      const double up = colour(a, c), down = colour(-b, c);
      std::printf(" %c %.1f / %.1f", "RGB"[c], up, down);
      EXPECT_NEAR(up, down, 3.0) << "channel " << c << " at " << a_deg << " deg";
    }
    std::printf("\n");
  }
  // The deep body the surface mirrored before: far darker than the bed's light.
  s.bed_depth_m = 0.0f;
  const Rgba8Image deep = render_ocean_image(renderer, cam, s, sim, 20.0, kW2, kH2, logger());
  const double y_body = (1.0 - std::tan(glm::radians(20.0)) / tan_half) * kH2 / 2.0;
  const double body_luma = luma(deep, kW2 / 2, static_cast<int>(y_body));
  const double bed_luma = luma(img, kW2 / 2, static_cast<int>(y_body));
  std::printf("the surface at 20 deg: mirroring the bed %.1f, the deep body %.1f\n", bed_luma, body_luma);
  EXPECT_GT(bed_luma, body_luma + 20.0);
  EXPECT_FALSE(captured.has("shader.unknown_uniform")) << captured.dump();
  MAREA_VERIFY_NO_GL_ERROR();
}

}  // namespace
}  // namespace marea::test
