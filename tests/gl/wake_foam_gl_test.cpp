// Wake foam on screen: a scenario's moving disturbance (a pressure patch at
// 2 m/s on still deep water) played by ScenarioRunner -- the wave field and
// the surface flow, whose advected foam is resampled onto the waves'
// texels and uploaded with them (WaveLayer::upload(field, foam)). Seen from
// straight above, the foam brightens a trail behind the patch and nothing
// ahead of it or far abeam; the waves alone draw the V (wave_layer_gl_test).
#include <epoxy/gl.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "gl/engine_frame_support.hpp"
#include "gl/gl_test_support.hpp"
#include "gl/ocean_render_support.hpp"
#include "marea/gl/ocean_renderer.hpp"
#include "marea/gl/wave_layer.hpp"
#include "marea/scenario.hpp"
#include "marea/surface_flow.hpp"

namespace marea::test {
namespace {

constexpr int kW = 160, kH = 160;
constexpr float kEyeHeight = 40.0f;
constexpr double kHalfView = 16.0;  // m

FrameView top_view() {
  FrameView v;
  v.eye = {0.0f, kEyeHeight, 0.0f};
  v.view = glm::lookAt(v.eye, glm::vec3(0.0f), glm::vec3(0.0f, 0.0f, -1.0f));
  const float fov = static_cast<float>(2.0 * std::atan(kHalfView / static_cast<double>(kEyeHeight)));
  v.projection = glm::perspective(fov, 1.0f, 0.5f, 500.0f);
  return v;
}

// World (x, z) under pixel (px, py), GL rows from the bottom: right = +x, up = -z.
std::pair<double, double> ground_under(int px, int py) {
  return {(2.0 * (px + 0.5) / kW - 1.0) * kHalfView, -(2.0 * (py + 0.5) / kH - 1.0) * kHalfView};
}

class WakeFoamGLTest : public GLTest {};

TEST_F(WakeFoamGLTest, AMovingDisturbanceLeavesAFoamTrailBehindIt) {
  // From x = -12 at 2 m/s for 8 s: at t = 8 s the patch is at x = 4.
  const std::string json = R"({
    "water": {"scene": "ocean", "sea": "still"},
    "waves": {"window_m": 48, "resolution": 256},
    "disturbances": [{"type": "moving", "t_s": 0, "position_m": [-12, 0], "velocity_mps": [2, 0],
                      "radius_m": 0.4, "strength_m": 0.05}]
  })";
  auto sc = parse_scenario(json, "wake_foam", logger());
  ASSERT_TRUE(sc.ok());
  auto run = ScenarioRunner::create(*sc, logger());
  ASSERT_TRUE(run.ok());
  ASSERT_TRUE(run->advance_to(8.0).ok());
  const double bx = -12 + 2 * run->field().time_s(), bz = 0.0;
  const WaveWindow w = run->field().window();
  std::vector<float> foam(static_cast<size_t>(w.resolution) * w.resolution);
  ASSERT_TRUE(run->flow().resample_foam(w, foam).ok());

  gl::ShaderLibrary shaders(logger());
  gl::OceanRenderer ocean(shaders, logger(), small_ocean_scene());
  const gl::OceanSimulation flat;
  gl::OceanRenderSettings s;
  s.sun_elevation_deg = 35;
  s.aerial_perspective = false;
  EngineTarget target(kW, kH, GL_RGBA16F);
  ASSERT_TRUE(target.complete());
  gl::WaveLayer bare, foamy;
  bare.upload(run->field());
  foamy.upload(run->field(), foam);
  auto render = [&](const gl::WaveLayer& l) {
    target.bind();
    ocean.render(top_view(), s, gl::LayeredSurface(flat, {l.layer()}), 0.0,
                 {.clear = gl::ClearMode::all, .output = gl::OutputEncoding::linear_hdr});
    return target.read_colour();
  };
  const std::vector<float> a = render(bare), b = render(foamy);
  target.save_png(std::string(MAREA_TEST_OUTPUT_DIR) + "/wake_foam_ocean.png");  // to look at

  // Mean brightening (foam - waves alone, luminance) in three regions.
  double behind = 0, ahead = 0, abeam = 0;
  int nb = 0, na = 0, nm = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const auto [gx, gz] = ground_under(x, y);
      const size_t p = 4 * (static_cast<size_t>(y) * kW + x);
      const double d = 0.2126 * static_cast<double>(b[p] - a[p]) + 0.7152 * static_cast<double>(b[p + 1] - a[p + 1]) +
                       0.0722 * static_cast<double>(b[p + 2] - a[p + 2]);
      const double dx = gx - bx, dz = std::abs(gz - bz);
      if (dx < -1.0 && dx > -10.0 && dz < 0.8) {
        behind += d;
        ++nb;
      } else if (dx > 2.0 && dx < 8.0 && dz < 0.8) {
        ahead += d;
        ++na;
      } else if (dz > 6.0) {
        abeam += d;
        ++nm;
      }
    }
  behind /= nb;
  ahead /= na;
  abeam /= nm;
  RecordProperty("brightening_behind", std::to_string(behind));
  RecordProperty("brightening_ahead", std::to_string(ahead));
  RecordProperty("brightening_abeam", std::to_string(abeam));
  EXPECT_GT(behind, 0.05) << "a visible trail of whitewater behind the patch";
  EXPECT_LT(std::abs(ahead), 0.02 * behind) << "none ahead of it";
  EXPECT_LT(std::abs(abeam), 0.02 * behind) << "none far abeam";
  EXPECT_TRUE(ocean.shaders_ok()) << captured.dump();
  MAREA_VERIFY_NO_GL_ERROR();
}

}  // namespace
}  // namespace marea::test
