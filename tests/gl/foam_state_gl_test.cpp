// The one foam state as drawn (shaders/ocean/foam_look.glsl) and as a
// headless render starts it (OceanSimulation::spin_up):
//  * the covered fraction the renderer draws (its foam output) over a
//    top-down view of about one tile is the state's coverage (its mean,
//    marea::whitecap_coverage, which tests/sim/whitecap_coverage_test.cpp
//    holds to Monahan);
//  * streaks run along the wind: the autocorrelation of the drawn foam at a
//    2 m lag is largest within 20 degrees of the wind's direction;
//  * spin_up(60) is the integration from 0 (a viewer's 15 Hz frames from
//    t = 0 give the same coverage within 10%), not the 4 s spin-up the CLI
//    had (which leaves the coverage > 20% short).
// Beaufort 8 (19 m/s), 256^2 x 4 cascades (128^2 for the viewer-like run),
// the cpu_upload path (deterministic on any GL).
#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "gl/gl_test_support.hpp"
#include "gl/image_compare.hpp"
#include "gl/ocean_render_support.hpp"
#include "marea/azimuth.hpp"
#include "marea/gl/ocean_renderer.hpp"
#include "marea/gl/render_target.hpp"
#include "marea/ocean_presets.hpp"

namespace marea::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

gl::OceanSimulation make_sim(const SeaPreset& sea, const gl::ShaderLibrary& shaders, const Logger& log, int n) {
  gl::OceanSimDesc d;
  d.ocean = sea.ocean_desc(n, 4, 7);
  d.ocean.threads = 2;
  d.path = gl::OceanSimPath::cpu_upload;
  d.foam = sea.foam_desc();
  d.timers = false;
  return gl::OceanSimulation::create(d, shaders, log);
}

// The one foam state, read back from its layer of slope_foam (alpha).
std::vector<float> foam_state(const gl::OceanSimulation& sim) {
  const int n = sim.resolution(), c = sim.cascades().foam_cascade;
  std::vector<float> rgba(static_cast<size_t>(n) * static_cast<size_t>(n) * 4);
  glGetTextureSubImage(sim.slope_foam().id(), 0, 0, 0, c, n, n, 1, GL_RGBA, GL_FLOAT,
                       static_cast<GLsizei>(rgba.size() * sizeof(float)), rgba.data());
  std::vector<float> a(rgba.size() / 4);
  for (size_t i = 0; i < a.size(); ++i) a[i] = rgba[i * 4 + 3];
  return a;
}

// The renderer's foam output (covered fraction per pixel), looking straight down from `altitude_m`.
std::vector<float> drawn_foam(gl::OceanRenderer& r, const gl::OceanSimulation& sim, double t, float altitude_m, int w,
                              int h, const Logger& log) {
  auto rt = gl::RenderTarget::create(w, h, log, gl::RenderTargetFormat::rgba32f);
  if (!rt) return {};
  rt->bind();
  gl::OceanRenderSettings s = settings_for(time_of_day_preset(TimeOfDayId::noon));
  s.aov = gl::OceanAov::foam_height_depth;
  Camera cam;
  cam.position = {0.0f, altitude_m, 0.0f};
  cam.yaw_deg = 0.0f;  // image up = north (-z), image right = east (+x)
  cam.pitch_deg = -90.0f;
  r.render(cam, s, sim, t, {.viewport = {0, 0, w, h}, .clear = gl::ClearMode::all, .output = gl::OutputEncoding::linear_hdr});
  const std::vector<float> rgba = rt->read_rgba32f();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  std::vector<float> f(rgba.size() / 4);
  for (size_t i = 0; i < f.size(); ++i) f[i] = rgba[i * 4];
  return f;
}

double mean(const std::vector<float>& v) {
  double s = 0;
  for (float x : v) s += static_cast<double>(x);
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

void save_grey(const std::vector<float>& v, int w, int h, const std::string& name) {
  Rgba8Image img{w, h, std::vector<uint8_t>(static_cast<size_t>(w) * static_cast<size_t>(h) * 4, 255)};
  for (size_t i = 0; i < v.size(); ++i) {
    const auto g = static_cast<uint8_t>(std::clamp(v[i], 0.0f, 1.0f) * 255.0f + 0.5f);
    img.pixels[i * 4] = img.pixels[i * 4 + 1] = img.pixels[i * 4 + 2] = g;
  }
  write_png(std::string(MAREA_TEST_OUTPUT_DIR) + "/" + name + ".png", img);
}

class FoamStateGLTest : public GLTest {};

TEST_F(FoamStateGLTest, DrawnCoverageIsTheStatesAndStreaksRunAlongTheWind) {
  gl::ShaderLibrary shaders(logger());
  const SeaPreset& sea = sea_preset(SeaPresetId::beaufort8);
  gl::OceanSimulation sim = make_sim(sea, shaders, logger(), 256);
  sim.spin_up(60.0);
  gl::OceanRenderer r(shaders, logger(), small_ocean_scene());
  const double state = whitecap_coverage(foam_state(sim));

  // 1. Coverage: from 160 m up the view is 167 m x 296 m, about 1.4 tiles of 189 m.
  {
    constexpr int w = 320, h = 180;
    const std::vector<float> f = drawn_foam(r, sim, 60.0, 160.0f, w, h, logger());
    ASSERT_EQ(f.size(), static_cast<size_t>(w * h));
    save_grey(f, w, h, "foam_state_top_160m");
    const double drawn = mean(f);
    std::printf("beaufort8 t=60 s: foam state coverage %.4f, drawn from 160 m %.4f (ratio %.2f), Monahan %.4f\n", state,
                drawn, drawn / state, whitecap_fraction_monahan(sea.wind_speed_mps));
    EXPECT_NEAR(drawn / state, 1.0, 0.2);
  }

  // 2. Streaks: the drawn foam's autocorrelation at a 2 m lag, by direction.
  {
    constexpr int w = 480, h = 480;
    constexpr float altitude = 30.0f;
    const std::vector<float> f = drawn_foam(r, sim, 60.0, altitude, w, h, logger());
    ASSERT_EQ(f.size(), static_cast<size_t>(w * h));
    save_grey(f, w, h, "foam_state_top_30m");
    const double m = mean(f);
    double var = 0;
    for (float x : f) var += (static_cast<double>(x) - m) * (static_cast<double>(x) - m);
    ASSERT_GT(var, 0.0);
    // Square image, 55 deg: metres per pixel at the sea.
    const double mpp = 2.0 * static_cast<double>(altitude) * std::tan(27.5 * kPi / 180.0) / h;
    const double lag_px = 2.0 / mpp;
    double best = -2, best_az = 0, worst = 2;
    for (int a = 0; a < 180; a += 5) {
      // Azimuth a: east sin a, north cos a; pixels: x right = east, y down = south.
      const double dx = std::sin(a * kPi / 180.0) * lag_px, dy = -std::cos(a * kPi / 180.0) * lag_px;
      double c = 0, count = 0;
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          const int x2 = x + static_cast<int>(std::lround(dx)), y2 = y + static_cast<int>(std::lround(dy));
          if (x2 < 0 || y2 < 0 || x2 >= w || y2 >= h) continue;
          c += (static_cast<double>(f[static_cast<size_t>(y * w + x)]) - m) *
               (static_cast<double>(f[static_cast<size_t>(y2 * w + x2)]) - m);
          ++count;
        }
      const double corr = c / count / (var / static_cast<double>(f.size()));
      if (corr > best) best = corr, best_az = a;
      worst = std::min(worst, corr);
    }
    const double wind = std::fmod(sea.wind_direction_deg, 180.0);
    const double off = std::abs(std::remainder(best_az - wind, 180.0));
    std::printf("foam autocorrelation at 2 m: largest %.2f at azimuth %.0f deg (wind %.0f deg, %.0f off), smallest %.2f\n",
                best, best_az, wind, off, worst);
    EXPECT_LT(off, 20.0) << "streaks along the wind";
    EXPECT_GT(best, worst + 0.1) << "and clearly anisotropic";
  }
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(FoamStateGLTest, SpinUpIsTheIntegrationFromZero) {
  gl::ShaderLibrary shaders(logger());
  const SeaPreset& sea = sea_preset(SeaPresetId::beaufort8);
  constexpr double T = 60.0;
  // A headless render's start.
  gl::OceanSimulation render = make_sim(sea, shaders, logger(), 128);
  render.spin_up(T);
  // A viewer that ran from t = 0 at 15 Hz.
  gl::OceanSimulation viewer = make_sim(sea, shaders, logger(), 128);
  for (int k = 0; k <= static_cast<int>(T * 15); ++k) viewer.update(k / 15.0);
  // The CLI's old start: 4 s of history.
  gl::OceanSimulation short_history = make_sim(sea, shaders, logger(), 128);
  for (int k = 16; k >= 0; --k) short_history.update(T - 0.25 * k);
  const double c_render = whitecap_coverage(foam_state(render));
  const double c_viewer = whitecap_coverage(foam_state(viewer));
  const double c_short = whitecap_coverage(foam_state(short_history));
  std::printf("beaufort8 at t = %.0f s: coverage %.4f after spin_up, %.4f after 0..%.0f s at 15 Hz, %.4f after 4 s\n", T,
              c_render, c_viewer, T, c_short);
  ASSERT_GT(c_viewer, 0.0);
  EXPECT_NEAR(c_render / c_viewer, 1.0, 0.1);
  EXPECT_LT(c_short / c_viewer, 0.8) << "4 s of history is not the sea after 60 s";
  EXPECT_EQ(render.time_s(), T);
  MAREA_VERIFY_NO_GL_ERROR();
}

// The window follows the eye: far from the origin and after a move, the
// state on both paths against a reference written here in double (each
// texel's world point (i0 + (i - i0) mod n) h, every cascade bilinear there,
// the state's own cascade at the texel; texels the move reassigns restart
// at 0). Beaufort 8, 64^2 x 2 cascades (the state: cascade 1, 2.95 m texels).
TEST_F(FoamStateGLTest, WindowFollowsTheEyeOnBothPaths) {
  gl::ShaderLibrary shaders(logger());
  const SeaPreset& sea = sea_preset(SeaPresetId::beaufort8);
  for (gl::OceanSimPath path : {gl::OceanSimPath::gpu_compute, gl::OceanSimPath::cpu_upload}) {
    gl::OceanSimDesc d;
    d.ocean = sea.ocean_desc(64, 2, 7);
    d.path = path;
    d.foam = sea.foam_desc();
    d.foam.jacobian_threshold = 0.8;  // plenty of foam on a 64^2 grid
    d.timers = false;
    gl::OceanSimulation sim = gl::OceanSimulation::create(d, shaders, logger());
    ASSERT_EQ(sim.path(), path);
    const int n = sim.resolution(), fc = sim.cascades().foam_cascade;
    const double h = sim.patch_size_m(fc) / n;
    const FoamDesc fd = sim.foam();
    std::vector<double> ref(static_cast<size_t>(n) * static_cast<size_t>(n), 0.0);
    FoamWindow held{};
    auto index = [n](long long i0, int i) { return i0 + (((i - i0) % n) + n) % n; };
    auto step_ref = [&](double dt) {
      const FoamWindow w = sim.foam_window();
      const marea::Ocean& o = *sim.ocean();
      const double decay = std::exp(-dt / fd.decay_s), gain = fd.rate_per_s * dt;
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
          const long long I = index(w.i0, x), J = index(w.j0, y);
          const size_t k = static_cast<size_t>(y) * static_cast<size_t>(n) + static_cast<size_t>(x);
          if (I != index(held.i0, x) || J != index(held.j0, y)) ref[k] = 0.0;
          double jsum = 1.0;
          for (int c = 0; c < o.cascade_count(); ++c) {
            const std::vector<float>& Jc = o.fields(c).jacobian;
            auto at = [&](long long a, long long b) {
              const long long ma = ((a % n) + n) % n, mb = ((b % n) + n) % n;
              return static_cast<double>(Jc[static_cast<size_t>(mb * n + ma)]);
            };
            if (c == fc) {
              jsum += at(x, y) - 1.0;
              continue;
            }
            const double px = static_cast<double>(I) * h / o.band(c).patch_size_m * n;
            const double pz = static_cast<double>(J) * h / o.band(c).patch_size_m * n;
            const double fx0 = std::floor(px), fz0 = std::floor(pz), fx = px - fx0, fz = pz - fz0;
            const auto x0 = static_cast<long long>(fx0), z0 = static_cast<long long>(fz0);
            jsum += (1 - fz) * ((1 - fx) * at(x0, z0) + fx * at(x0 + 1, z0)) +
                    fz * ((1 - fx) * at(x0, z0 + 1) + fx * at(x0 + 1, z0 + 1)) - 1.0;
          }
          const double cov = std::clamp((fd.jacobian_threshold - jsum) / fd.softness, 0.0, 1.0);
          ref[k] = std::min(1.0, ref[k] * decay + gain * cov);
        }
      held = w;
    };
    double t = 10.0;
    sim.set_foam_center(5000.3, -777.7);
    sim.update(t);  // a max_step_s step from create()'s t = 0
    step_ref(fd.max_step_s);
    for (int k = 1; k <= 30; ++k) {
      if (k == 15) sim.set_foam_center(5020.3, -760.0);  // the eye moves ~20 m: ~7 texels each way
      t += 0.1;
      sim.update(t);
      step_ref(0.1);
    }
    const std::vector<float> tex = foam_state(sim);
    double mx = 0, total = 0;
    for (size_t i = 0; i < ref.size(); ++i) {
      mx = std::max(mx, std::abs(static_cast<double>(tex[i]) - ref[i]));
      total += ref[i];
    }
    std::printf("%s: window at (%lld, %lld), mean foam %.4f, max |state - reference| %.2e\n", gl::to_string(path),
                sim.foam_window().i0, sim.foam_window().j0, total / static_cast<double>(ref.size()), mx);
    EXPECT_GT(total, 0.01 * static_cast<double>(ref.size())) << "the test sea should make foam";
    EXPECT_LT(mx, 2e-3) << gl::to_string(path);
  }
  MAREA_VERIFY_NO_GL_ERROR();
}

}  // namespace
}  // namespace marea::test
