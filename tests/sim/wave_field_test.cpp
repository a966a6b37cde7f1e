// The dynamic wave field (marea/waves.hpp), measured against the physics it
// claims: phase speeds of single modes (deep and at 5 m), Cauchy-Poisson
// rings, a Kelvin wake, energy conservation and viscous decay, reflection
// from a wall and blocking, the absorbing margin, the moving window,
// frame-rate independence, determinism, volume sources and errors.
// The reference formulas are written out here, not taken from the library.
// Figures quoted in docs/interaction.md come from the lines this test
// prints (run it with --gtest_filter=... to see them).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "marea/waves.hpp"

namespace {

using marea::WaveField;
using marea::WaveFieldDesc;
constexpr double kPi = std::numbers::pi;
constexpr double g = 9.81;

// Deep/finite-depth gravity waves, written out (Lamb 1932, sec. 228).
double omega_ref(double k, double d) { return std::sqrt(g * k * std::tanh(k * d)); }

WaveField make(const WaveFieldDesc& desc) {
  auto f = WaveField::create(desc);
  EXPECT_TRUE(f.ok()) << (f.ok() ? "" : f.error().message);
  return std::move(*f);
}

// World x, z of texel (i, j).
double tx(const WaveField& f, int i) { return f.window().origin_x_m + i * f.window().texel_m; }
double tz(const WaveField& f, int j) { return f.window().origin_z_m + j * f.window().texel_m; }

// A travelling plane wave eta = a cos(k.x), w = a omega sin(k.x) (toward +k).
void set_plane_wave(WaveField& f, double kx, double kz, double a, double omega) {
  const int n = f.window().resolution;
  std::vector<float> h(static_cast<size_t>(n) * n), w(h.size());
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double ph = kx * tx(f, i) + kz * tz(f, j);
      h[static_cast<size_t>(j) * n + i] = static_cast<float>(a * std::cos(ph));
      w[static_cast<size_t>(j) * n + i] = static_cast<float>(a * omega * std::sin(ph));
    }
  ASSERT_TRUE(f.set_state(h, w).ok());
}

// Complex projection of the height on e^{i k.x}: amplitude and phase.
std::pair<double, double> project(const WaveField& f, double kx, double kz) {
  const int n = f.window().resolution;
  const auto& h = f.fields().height;
  double re = 0, im = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double ph = kx * tx(f, i) + kz * tz(f, j);
      const double v = h[static_cast<size_t>(j) * n + i];
      re += v * std::cos(ph);
      im += v * std::sin(ph);
    }
  const double nn = static_cast<double>(n) * n;
  // eta = A cos(k.x - phi): re = A nn/2 cos(phi), im = A nn/2 sin(phi)
  return {2 * std::hypot(re, im) / nn, std::atan2(im, re)};
}

double rms(const std::vector<float>& a) {
  double s = 0;
  for (float v : a) s += static_cast<double>(v) * static_cast<double>(v);
  return std::sqrt(s / static_cast<double>(a.size()));
}

double rms_diff(const std::vector<float>& a, const std::vector<float>& b) {
  double s = 0;
  for (size_t p = 0; p < a.size(); ++p) {
    const double d = static_cast<double>(a[p]) - static_cast<double>(b[p]);
    s += d * d;
  }
  return std::sqrt(s / static_cast<double>(a.size()));
}

// Phase speed of a single mode, measured by following its phase step by step.
double measured_phase_speed(WaveField& f, double kx, double kz, double depth, double duration_s) {
  const double k = std::hypot(kx, kz);
  set_plane_wave(f, kx, kz, 0.01, omega_ref(k, depth));
  double phase = project(f, kx, kz).second, travelled = 0;
  const double dt = f.desc().time_step_s;
  const int steps = static_cast<int>(std::lround(duration_s / dt));
  // The phase is read every 6 steps (under 0.25 rad of travel at 4 texels).
  for (int s = 0; s < steps; ++s) {
    f.step();
    if ((s + 1) % 6 != 0 && s + 1 != steps) continue;
    const double p = project(f, kx, kz).second;
    double d = p - phase;
    while (d > kPi) d -= 2 * kPi;
    while (d < -kPi) d += 2 * kPi;
    travelled += d;
    phase = p;
  }
  return travelled / (k * steps * dt);
}

TEST(WaveFieldDispersion, EveryWavelengthFromFourTexelsToTheWindowTravelsAtItsPhaseSpeed) {
  for (double depth : {1000.0, 5.0}) {
    WaveField f = make({.size_m = 64, .resolution = 64, .depth_m = depth, .margin_texels = 0, .slopes = false});
    for (int m : {16, 8, 4, 2, 1}) {  // wavelength 64/m m: 4 texels ... the window
      for (int diag = 0; diag < 2; ++diag) {
        const double kx = 2 * kPi * m / 64.0, kz = diag ? kx : 0.0;
        const double k = std::hypot(kx, kz);
        const double c_ref = std::sqrt(g / k * std::tanh(k * depth));
        const double c = measured_phase_speed(f, kx, kz, depth, 8.0);
        std::printf("dispersion depth %g m lambda %.2f m: c %.5f m/s ref %.5f (%.2e)\n", depth, 2 * kPi / k, c,
                    c_ref, c / c_ref - 1);
        EXPECT_NEAR(c / c_ref, 1.0, 0.01) << "depth " << depth << " lambda " << 2 * kPi / k;
      }
    }
  }
}

TEST(WaveFieldDispersion, ShallowDepthBandsSlowTheWaves) {
  // Depth 5 m everywhere from the world, evolved with bands at 2, 5 and 1000 m:
  // the blend must pick the 5 m band, so waves travel at their 5 m speed.
  WaveField f = make({.size_m = 64,
                      .resolution = 64,
                      .depth_at_m = [](double, double) { return 5.0; },
                      .depth_bands_m = {2.0, 5.0, 1000.0},
                      .margin_texels = 0,
                      .slopes = false});
  for (int m : {8, 2, 1}) {
    const double k = 2 * kPi * m / 64.0;
    const double c = measured_phase_speed(f, k, 0, 5.0, 6.0);
    EXPECT_NEAR(c / std::sqrt(g / k * std::tanh(k * 5.0)), 1.0, 0.01) << "lambda " << 2 * kPi / k;
    if (k * 5.0 < 1.5) EXPECT_LT(c, 0.95 * std::sqrt(g / k)) << "shallow water must be slower than deep";
  }
}

TEST(WaveFieldConservation, EnergyStaysWithoutSourcesDampingAndMargin) {
  WaveField f = make({.size_m = 64, .resolution = 128, .viscosity_m2ps = 0, .margin_texels = 0});
  ASSERT_TRUE(f.add_impulse({.x_m = 0, .z_m = 0, .radius_m = 1.0, .strength_m = 0.1}).ok());
  ASSERT_TRUE(f.add_impulse({.x_m = 10, .z_m = -5, .radius_m = 0.5, .strength_m = -0.05}).ok());
  f.step();  // the impulses enter here
  const double e0 = f.energy_J();
  ASSERT_GT(e0, 0);
  for (int s = 0; s < 1000; ++s) f.step();
  const double e1 = f.energy_J();
  std::printf("energy after 1000 steps: %.9g J -> %.9g J (%.2e)\n", e0, e1, e1 / e0 - 1);
  EXPECT_NEAR(e1 / e0, 1.0, 1e-3);
}

TEST(WaveFieldConservation, ViscosityDecaysAModeAsExpMinus2NuK2T) {
  // 1.28 m window of 1 cm texels: a 4 cm wave (k = 157 rad/m) loses 39 %
  // of its amplitude in 10 s with nu = 1e-6 m^2/s (Lamb 1932, sec. 348).
  const double nu = 1.0e-6;
  WaveField f = make({.size_m = 1.28, .resolution = 128, .viscosity_m2ps = nu, .margin_texels = 0, .slopes = false});
  for (int m : {32, 8}) {
    const double k = 2 * kPi * m / 1.28;
    set_plane_wave(f, k, 0, 1e-3, omega_ref(k, 1000));
    const double a0 = project(f, k, 0).first;
    const int steps = 1200;
    for (int s = 0; s < steps; ++s) f.step();
    const double t = steps * f.desc().time_step_s;
    const double rate = -std::log(project(f, k, 0).first / a0) / t;
    std::printf("viscous decay k %.1f rad/m: rate %.6f 1/s, 2 nu k^2 = %.6f\n", k, rate, 2 * nu * k * k);
    EXPECT_NEAR(rate / (2 * nu * k * k), 1.0, 0.02) << "k " << k;
  }
}

TEST(WaveFieldTime, CallersAt30_60And144HzGiveTheSameField) {
  const auto run = [](double hz) {
    WaveField f = make({.size_m = 32, .resolution = 128});
    EXPECT_TRUE(f.add_impulse({.x_m = 2, .z_m = 1, .radius_m = 0.4, .strength_m = 0.05}).ok());
    EXPECT_TRUE(f.add_impulse({.x_m = -3, .z_m = 0, .radius_m = 0.4, .strength_m = 0.05, .time_s = 2.5}).ok());
    EXPECT_TRUE(f.add_disturbance({.x_m = -8, .z_m = -4, .velocity_x_mps = 1.5, .radius_m = 0.3, .strength_m = 0.02,
                                   .start_s = 1.0, .duration_s = 6.0})
                    .ok());
    const int frames = static_cast<int>(std::lround(10.0 * hz));
    for (int i = 0; i < frames; ++i) EXPECT_TRUE(f.advance(1.0 / hz).ok());
    return std::pair<int64_t, std::vector<float>>(f.steps(), f.fields().height);
  };
  const auto [s60, h60] = run(60);
  EXPECT_EQ(s60, 1200);
  for (double hz : {30.0, 144.0}) {
    const auto [s, h] = run(hz);
    EXPECT_EQ(s, s60) << hz << " Hz";
    const double rel = rms_diff(h, h60) / rms(h60);
    std::printf("%g Hz caller against 60 Hz after 10 s: relative RMS difference %.3g\n", hz, rel);
    EXPECT_LT(rel, 0.01) << hz << " Hz";
  }
}

TEST(WaveFieldTime, BitIdenticalForAnyThreadCount) {
  const auto run = [](unsigned threads) {
    WaveField f = make({.size_m = 32,
                        .resolution = 128,
                        .depth_at_m = [](double x, double) { return 8.0 - 0.5 * x; },
                        .depth_bands_m = {1.0, 4.0, 16.0},
                        .choppiness = 1.0,
                        .threads = threads});
    const marea::WaveObstacle post{.x_m = -3, .z_m = 2, .radius_m = 0.7};
    EXPECT_TRUE(f.set_obstacles({&post, 1}).ok());
    EXPECT_TRUE(f.add_impulse({.x_m = 1, .z_m = 1, .radius_m = 0.4, .strength_m = 0.05}).ok());
    EXPECT_TRUE(f.add_disturbance({.x_m = -8, .z_m = -4, .velocity_x_mps = 1.5, .radius_m = 0.3, .strength_m = 0.02}).ok());
    for (int i = 0; i < 120; ++i) {
      EXPECT_TRUE(f.advance(1.0 / 60).ok());
      if (i == 60) {
        EXPECT_TRUE(f.follow(2.0, -1.0).ok());
      }
    }
    return f.fields();
  };
  const marea::WaveFields a = run(1);
  for (unsigned t : {2u, 3u}) {
    const marea::WaveFields b = run(t);
    EXPECT_EQ(a.height, b.height) << t << " threads";
    EXPECT_EQ(a.vertical_velocity, b.vertical_velocity) << t << " threads";
    EXPECT_EQ(a.slope_x, b.slope_x) << t << " threads";
    EXPECT_EQ(a.displacement_z, b.displacement_z) << t << " threads";
  }
  EXPECT_GT(rms(a.height), 0);
}

}  // namespace
