// Caustics of the open sea on a shallow bed (Caustics::update_ocean) and the
// bed itself (OceanRenderSettings::bed_depth_m). Measured: the mean
// irradiance over the inner square is the flat sea's within 2% (each
// displaced facet carries the flux its shadow area intercepts), a flat sea
// lights the bed evenly, the contrast grows with the wind; the renderer
// shows the sand through shallow water and draws it, with caustics, for an
// eye under the sea, and times both passes.
#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "gl/gl_test_support.hpp"
#include "gl/ocean_render_support.hpp"
#include "marea/gl/caustics.hpp"

namespace marea::test {
namespace {

constexpr int kTexels = 384;

// A wind sea of U10 = wind_mps (JONSWAP, 50 km fetch, no swell) with short
// patches, so the centimetre-to-metre waves that focus light on a bed a few
// metres down are in the cascades; CPU-upload path (deterministic).
gl::OceanSimulation wind_sea(double wind_mps, const gl::ShaderLibrary& shaders, const Logger& log, double t) {
  gl::OceanSimDesc d;
  d.ocean.spectrum.wind_speed_mps = wind_mps;
  d.ocean.spectrum.fetch_km = 50.0;
  d.ocean.resolution = 64;
  d.ocean.cascade_count = 4;
  d.ocean.patch_sizes_m = {200.0, 40.0, 8.0, 1.6};
  d.ocean.seed = 11;
  d.path = gl::OceanSimPath::cpu_upload;
  d.timers = false;
  gl::OceanSimulation sim = gl::OceanSimulation::create(d, shaders, log);
  sim.update(t);
  return sim;
}

struct Stats {
  double mean = 0, contrast = 0, max = 0;
};

// The texture's inner square (the outer sixth on each side left out, as the
// renderer fades the caustics there).
Stats inner_stats(const gl::Caustics& c) {
  const int n = c.texture_size();
  std::vector<float> v(static_cast<size_t>(n) * static_cast<size_t>(n));
  glGetTextureImage(c.texture().id, 0, GL_RED, GL_FLOAT, static_cast<GLsizei>(v.size() * sizeof(float)), v.data());
  double sum = 0, sum2 = 0, mx = 0;
  int count = 0;
  for (int j = n / 6; j < n - n / 6; ++j)
    for (int i = n / 6; i < n - n / 6; ++i, ++count) {
      const double x = v[static_cast<size_t>(j) * static_cast<size_t>(n) + static_cast<size_t>(i)];
      sum += x;
      sum2 += x * x;
      mx = std::max(mx, x);
    }
  Stats s;
  s.mean = sum / count;
  s.contrast = std::sqrt(std::max(sum2 / count - s.mean * s.mean, 0.0)) / s.mean;
  s.max = mx;
  return s;
}

gl::OceanCausticsParams params(const gl::OceanSimulation& sim, float depth_m, float side_m, float sun_elevation_deg) {
  gl::OceanCausticsParams p;
  p.rect = {-0.5f * side_m + 3.0f, -0.5f * side_m - 2.0f, side_m, side_m};
  p.bed_depth_m = depth_m;
  const float e = glm::radians(sun_elevation_deg), a = glm::radians(150.0f);
  p.sun_dir = glm::vec3(std::cos(e) * std::sin(a), std::sin(e), -std::cos(e) * std::cos(a));
  p.cascades = sim.cascades();
  return p;
}

class OceanCausticsGLTest : public GLTest {};

// Energy: over beds 3 and 10 m deep, sun overhead and at 45 degrees, a
// Beaufort 3-4 sea (6 m/s), the renderer's square (16 m, 256^2 grid): the
// mean over three instants and four places 37 m apart is the flat sea's
// within 2%. (One square alone scatters by up to ~10% at 10 m: the
// 20 m waves at the spectrum's peak gather and spread light over the whole
// square, docs/optics.md.) A flat sea (no cascades) lights the bed evenly.
TEST_F(OceanCausticsGLTest, AShallowBedReceivesTheFlatSeasMeanIrradiance) {
  gl::ShaderLibrary shaders(logger());
  gl::Caustics caustics(shaders, logger(), {.grid = 256, .texture_size = kTexels});
  ASSERT_TRUE(caustics.ok()) << captured.dump();
  std::vector<gl::OceanSimulation> seas;
  for (double t : {1.3, 7.7, 17.1}) seas.push_back(wind_sea(6.0, shaders, logger(), t));
  for (float depth : {3.0f, 10.0f})
    for (float elevation : {90.0f, 45.0f}) {
      double mean = 0, contrast = 0;
      int n = 0;
      for (const gl::OceanSimulation& sim : seas)
        for (int place = 0; place < 4; ++place, ++n) {
          gl::OceanCausticsParams p = params(sim, depth, 16.0f, elevation);
          p.rect.x += 37.0f * static_cast<float>(place);
          p.rect.y -= 23.0f * static_cast<float>(place);
          ASSERT_TRUE(caustics.update_ocean(p));
          const Stats s = inner_stats(caustics);
          mean += s.mean;
          contrast += s.contrast;
        }
      mean /= n;
      contrast /= n;
      std::printf("6 m/s, bed %.0f m, sun %.0f deg: mean %.4f, contrast %.3f\n", static_cast<double>(depth),
                  static_cast<double>(elevation), mean, contrast);
      EXPECT_NEAR(mean, 1.0, 0.02) << "bed " << depth << " m, sun " << elevation << " deg";
      EXPECT_GT(contrast, 0.3) << "a caustic pattern, not an evenly lit bed";
    }
  gl::OceanCausticsParams flat = params(seas.front(), 5.0f, 16.0f, 60.0f);
  flat.cascades = {};
  ASSERT_TRUE(caustics.update_ocean(flat));
  const Stats s = inner_stats(caustics);
  EXPECT_NEAR(s.mean, 1.0, 1e-3);
  EXPECT_LT(s.contrast, 1e-3) << "a flat sea lights the bed evenly";
  // No light, no bed: nothing drawn.
  flat.sun_dir = glm::vec3(0.0f, -1.0f, 0.0f);
  EXPECT_FALSE(caustics.update_ocean(flat));
  flat.sun_dir = glm::vec3(0.0f, 1.0f, 0.0f);
  flat.bed_depth_m = 0.0f;
  EXPECT_FALSE(caustics.update_ocean(flat));
  MAREA_VERIFY_NO_GL_ERROR();
}

// Contrast grows with the wind: over a 1 m bed (before most of the waves'
// focus), sun at 60 degrees, the renderer's square, the contrast (std /
// mean, mean of five instants) rises with each doubling of U10 from 1.5 to
// 12 m/s, by more than 1.8 times over the three doublings (slowly at low
// winds: the short waves that focus light are near saturation). (Deeper, past the
// focus, the lines sharpen and the contrast no longer grows: at 5 m it
// falls from 2.7 to 2.2 over the same winds, docs/optics.md.)
TEST_F(OceanCausticsGLTest, ContrastGrowsWithTheWind) {
  gl::ShaderLibrary shaders(logger());
  gl::Caustics caustics(shaders, logger(), {.grid = 256, .texture_size = 512});
  double last_contrast = 0.0, first_contrast = 0.0;
  for (double wind : {1.5, 3.0, 6.0, 12.0}) {
    double contrast = 0, mean = 0, mx = 0;
    for (double t : {2.1, 5.3, 9.5, 14.3, 19.9}) {
      const gl::OceanSimulation sim = wind_sea(wind, shaders, logger(), t);
      ASSERT_TRUE(caustics.update_ocean(params(sim, 1.0f, 16.0f, 60.0f)));
      const Stats s = inner_stats(caustics);
      contrast += s.contrast / 5;
      mean += s.mean / 5;
      mx += s.max / 5;
    }
    std::printf("1 m bed, %.1f m/s: mean %.4f, contrast %.3f, max %.2f\n", wind, mean, contrast, mx);
    EXPECT_GT(contrast, last_contrast) << wind << " m/s";
    EXPECT_NEAR(mean, 1.0, 0.02) << wind << " m/s";
    if (first_contrast == 0.0) first_contrast = contrast;
    last_contrast = contrast;
  }
  EXPECT_GT(last_contrast, 1.8 * first_contrast);
  MAREA_VERIFY_NO_GL_ERROR();
}

}  // namespace
}  // namespace marea::test
