// The ocean rendered far from the origin: world positions are reduced
// modulo each cascade's period in double precision before they become
// float (shaders/ocean/surface.glsl), so a Beaufort 4 sea seen from 10^6 m
// and 10^7 m away from the origin looks like the one at the origin. With
// cascade periods that divide both distances the sea there IS the origin's,
// so the images are compared by statistics of the water's luminance: mean
// and standard deviation within 2%, high-frequency energy (speckle) within
// 10%. Before the reduction `marea render` (480x270, 256^2, default
// periods) measured high-frequency energy x1.74 at 10^6 m and x2.89 at
// 10^7 m; with the lookups reduced but the view still built at the eye,
// this test measured +4.6% mean and +12.8% high-frequency energy at 10^7 m.
#include <epoxy/gl.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "gl/gl_test_support.hpp"
#include "gl/image_compare.hpp"
#include "gl/ocean_render_support.hpp"
#include "marea/gl/ocean_renderer.hpp"
#include "marea/ocean_presets.hpp"

namespace marea::test {
namespace {

constexpr int kW = 240, kH = 136;

struct WaterStats {
  double mean = 0, std = 0, hf = 0;
};

// Rows below the horizon (pitch -8 deg, fov 55: the horizon near row 0.37 h).
WaterStats water_stats(const Rgba8Image& img) {
  const int y0 = static_cast<int>(0.45 * img.height);
  double sum = 0, sum2 = 0, hf = 0;
  long n = 0, nhf = 0;
  for (int y = y0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const double v = luma(img, x, y);
      sum += v;
      sum2 += v * v;
      ++n;
      if (x == 0 || x == img.width - 1 || y == y0 || y == img.height - 1) continue;
      const double lap = luma(img, x - 1, y) + luma(img, x + 1, y) + luma(img, x, y - 1) + luma(img, x, y + 1) - 4 * v;
      hf += lap * lap;
      ++nhf;
    }
  WaterStats s;
  s.mean = sum / static_cast<double>(n);
  s.std = std::sqrt(std::max(0.0, sum2 / static_cast<double>(n) - s.mean * s.mean));
  s.hf = hf / static_cast<double>(nhf);
  return s;
}

class OceanFarOriginGLTest : public GLTest {};

TEST_F(OceanFarOriginGLTest, RendersAtTenToTheSixAndSevenMetresMatchTheOrigin) {
  gl::ShaderLibrary shaders(logger());
  const SeaPreset& sea = sea_preset(SeaPresetId::beaufort4);
  gl::OceanSimDesc d;
  d.ocean = sea.ocean_desc(128, 4, 7);
  d.ocean.patch_sizes_m = {1000.0, 250.0, 62.5, 15.625};  // divide 1e6 and 1e7
  d.path = gl::OceanSimPath::cpu_upload;
  d.foam = sea.foam_desc();
  d.timers = false;
  gl::OceanSimulation sim = gl::OceanSimulation::create(d, shaders, logger());
  for (int k = 8; k >= 0; --k) sim.update(6.0 - 0.25 * k);
  gl::OceanRenderer r(shaders, logger());
  const auto noon = settings_for(time_of_day_preset(TimeOfDayId::noon));
  auto render_at = [&](float x, float z) {
    Camera c;
    c.position = {x, 10.0f, z};
    c.pitch_deg = -8.0f;
    c.yaw_deg = 210.0f;
    return render_ocean_image(r, c, noon, sim, 6.0, kW, kH, logger());
  };
  const Rgba8Image origin = render_at(0.0f, 0.0f);
  MAREA_VERIFY_NO_GL_ERROR();
  write_png(std::string(MAREA_TEST_OUTPUT_DIR) + "/ocean_far_origin_0.png", origin);
  const WaterStats o = water_stats(origin);
  for (const float far : {1e6f, 1e7f}) {
    const Rgba8Image img = render_at(far, far);
    write_png(std::string(MAREA_TEST_OUTPUT_DIR) + "/ocean_far_origin_" + std::to_string(static_cast<long>(far)) +
                  ".png",
              img);
    const WaterStats s = water_stats(img);
    std::printf("%g m: luma mean %.2f / %.2f, std %.2f / %.2f, high-frequency energy %.2f / %.2f\n",
                static_cast<double>(far), s.mean, o.mean, s.std, o.std, s.hf, o.hf);
    EXPECT_NEAR(s.mean / o.mean, 1.0, 0.02) << "at " << far << " m";
    EXPECT_NEAR(s.std / o.std, 1.0, 0.02) << "at " << far << " m";
    EXPECT_NEAR(s.hf / o.hf, 1.0, 0.10) << "at " << far << " m (speckle)";
  }
  EXPECT_EQ(captured.count_level(LogLevel::error), 0u) << captured.dump();
}

}  // namespace
}  // namespace marea::test
