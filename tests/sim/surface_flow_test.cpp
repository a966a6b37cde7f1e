// The surface flow (marea/surface_flow.hpp) and the current that carries
// the dynamic waves (WaveField::set_current), measured against what they
// claim: divergence after the projection (a double-precision DFT here, not
// the library's FFT), the viscous decay of a Taylor-Green vortex, foam mass
// through 60 s of advection, Galilean invariance of the waves, the wind's
// drift current and its relaxation, bodies dragging water, debris, frame
// rates, threads and errors. Figures quoted in docs/interaction.md come
// from the lines this test prints.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "marea/scenario.hpp"
#include "marea/surface_flow.hpp"
#include "marea/waves.hpp"
#include "sim/surface_flow_impl.hpp"  // detail::flow_use_avx2

namespace {

using marea::SurfaceFlow;
using marea::SurfaceFlowDesc;
constexpr double kPi = std::numbers::pi;
double D(float v) { return static_cast<double>(v); }

SurfaceFlow make(const SurfaceFlowDesc& d) {
  auto f = SurfaceFlow::create(d);
  EXPECT_TRUE(f.ok()) << (f.ok() ? "" : f.error().message);
  return std::move(*f);
}

double tx(const SurfaceFlow& f, int i) { return f.window().origin_x_m + i * f.window().texel_m; }
double tz(const SurfaceFlow& f, int j) { return f.window().origin_z_m + j * f.window().texel_m; }

// Double-precision 2D DFT of a real n*n field (separable, O(n^3)).
std::vector<std::complex<double>> dft2(const std::vector<float>& a, int n) {
  using C = std::complex<double>;
  std::vector<C> tw(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) tw[static_cast<size_t>(k)] = std::polar(1.0, -2 * kPi * k / n);
  std::vector<C> rows(a.size()), out(a.size());
  for (int j = 0; j < n; ++j)
    for (int k = 0; k < n; ++k) {
      C s = 0;
      for (int i = 0; i < n; ++i) s += static_cast<double>(a[static_cast<size_t>(j) * n + i]) * tw[static_cast<size_t>((k * i) % n)];
      rows[static_cast<size_t>(j) * n + k] = s;
    }
  for (int k = 0; k < n; ++k)
    for (int l = 0; l < n; ++l) {
      C s = 0;
      for (int j = 0; j < n; ++j) s += rows[static_cast<size_t>(j) * n + k] * tw[static_cast<size_t>((l * j) % n)];
      out[static_cast<size_t>(l) * n + k] = s;
    }
  return out;
}

// |k.u^| / (|k| |u^|) summed over the modes: 0 for a divergence-free field,
// about 0.7 for a generic one.
double relative_divergence(const std::vector<float>& u, const std::vector<float>& w, int n, double size_m) {
  const auto U = dft2(u, n), W = dft2(w, n);
  double num = 0, den = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double kx = 2 * kPi * (i < n / 2 ? i : i - n) / size_m, kz = 2 * kPi * (j < n / 2 ? j : j - n) / size_m;
      const size_t p = static_cast<size_t>(j) * n + i;
      num += std::norm(kx * U[p] + kz * W[p]);
      den += (kx * kx + kz * kz) * (std::norm(U[p]) + std::norm(W[p]));
    }
  return den > 0 ? std::sqrt(num / den) : 0.0;
}

// A Taylor-Green vortex u = A sin(k x) cos(k z), w = -A cos(k x) sin(k z)
// (divergence-free, a steady solution of Euler's equations).
void taylor_green(const SurfaceFlow& f, double k, double a, std::vector<float>& u, std::vector<float>& w) {
  const int n = f.window().resolution;
  u.assign(static_cast<size_t>(n) * n, 0.0f);
  w.assign(u.size(), 0.0f);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = tx(f, i), z = tz(f, j);
      u[static_cast<size_t>(j) * n + i] = static_cast<float>(a * std::sin(k * x) * std::cos(k * z));
      w[static_cast<size_t>(j) * n + i] = static_cast<float>(-a * std::cos(k * x) * std::sin(k * z));
    }
}

// Amplitude of the Taylor-Green pattern in (u, w): least squares.
double tg_amplitude(const SurfaceFlow& f, double k) {
  std::vector<float> u, w;
  taylor_green(f, k, 1.0, u, w);
  double num = 0, den = 0;
  const auto& fu = f.fields().velocity_x;
  const auto& fw = f.fields().velocity_z;
  for (size_t p = 0; p < u.size(); ++p) {
    num += D(fu[p]) * D(u[p]) + D(fw[p]) * D(w[p]);
    den += D(u[p]) * D(u[p]) + D(w[p]) * D(w[p]);
  }
  return num / den;
}

double rms(const std::vector<float>& a) {
  double s = 0;
  for (float v : a) s += D(v) * D(v);
  return std::sqrt(s / static_cast<double>(a.size()));
}

}  // namespace

// --- Projection ---------------------------------------------------------------

TEST(SurfaceFlowProjection, DivergenceAfterProjectionIsBelow1e5Relative) {
  const int n = 64;
  SurfaceFlow f = make({.size_m = 32, .resolution = n, .margin_texels = 0});
  // A generic field: smooth, with divergent and rotational parts.
  std::vector<float> u(static_cast<size_t>(n) * n), w(u.size());
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = 2 * kPi * i / n, z = 2 * kPi * j / n;
      u[static_cast<size_t>(j) * n + i] = static_cast<float>(0.3 * std::sin(x) + 0.2 * std::cos(3 * x + 2 * z) + 0.1 * std::exp(-std::pow(std::sin(x - 1), 2) * 8));
      w[static_cast<size_t>(j) * n + i] = static_cast<float>(0.25 * std::cos(z) - 0.15 * std::sin(2 * x - 5 * z) + 0.05 * std::sin(7 * z + x));
    }
  const double before = relative_divergence(u, w, n, 32);
  ASSERT_TRUE(f.set_state(u, w).ok());
  const double after = relative_divergence(f.fields().velocity_x, f.fields().velocity_z, n, 32);
  // And after steps with a body stirring and a wind drift.
  SurfaceFlow g = make({.size_m = 32, .resolution = n, .wind_speed_mps = 8, .wind_direction_deg = 30});
  const marea::FlowBody body{.x_m = -4, .z_m = 1, .radius_m = 1.2, .velocity_x_mps = 2, .velocity_z_mps = 0.5};
  ASSERT_TRUE(g.set_bodies({&body, 1}).ok());
  for (int s = 0; s < 120; ++s) g.step();
  const double stirred = relative_divergence(g.fields().velocity_x, g.fields().velocity_z, n, 32);
  std::printf("relative divergence: input %.3g, after set_state %.3g, after 120 stirred steps %.3g\n", before, after, stirred);
  EXPECT_GT(before, 0.1);  // the input was divergent: the test can fail
  EXPECT_LE(after, 1e-5);
  EXPECT_LE(stirred, 1e-5);
  EXPECT_GT(rms(g.fields().velocity_z), 0.0);
}

// --- Viscosity ----------------------------------------------------------------

TEST(SurfaceFlowViscosity, TaylorGreenDecaysAsExpMinus2NuK2T) {
  // Components (k, k): |k|^2 = 2 k^2, the amplitude decays as
  // exp(-nu |k|^2 t) = exp(-2 nu k^2 t) (Taylor & Green 1937).
  for (double a : {0.05, 1.0}) {
    const double size = 64, nu = 0.8;
    SurfaceFlow f = make({.size_m = size, .resolution = 64, .viscosity_m2ps = nu, .margin_texels = 0});
    const double k = 2 * kPi * 2 / size;
    std::vector<float> u, w;
    taylor_green(f, k, a, u, w);
    ASSERT_TRUE(f.set_state(u, w).ok());
    const double a0 = tg_amplitude(f, k);
    double worst = 0;
    for (int s = 1; s <= 4; ++s) {
      for (int t = 0; t < 150; ++t) f.step();  // 2.5 s each
      const double expect = a0 * std::exp(-2 * nu * k * k * f.time_s());
      const double got = tg_amplitude(f, k);
      worst = std::max(worst, std::abs(got / expect - 1));
    }
    std::printf("Taylor-Green A = %.2f m/s, nu = %.2f, k = %.4f rad/m, 10 s (decay to %.3f): worst relative error %.3g\n",
                a, nu, k, std::exp(-2 * nu * k * k * f.time_s()), worst);
    EXPECT_LE(worst, 0.02) << a;
  }
}

// --- Foam ---------------------------------------------------------------------

TEST(SurfaceFlowFoam, AdvectedFoamMassIsConservedOver60sWithoutDecay) {
  const int n = 64;
  const double size = 64;
  SurfaceFlow f = make({.size_m = size, .resolution = n, .viscosity_m2ps = 0.01, .margin_texels = 0, .foam_decay_s = 0});
  // A Taylor-Green vortex (1 m/s) plus a uniform current: foam is stretched
  // and carried round the periodic window.
  const double k = 2 * kPi / size;
  std::vector<float> u, w, foam(static_cast<size_t>(n) * n);
  taylor_green(f, k, 1.0, u, w);
  for (auto& v : u) v += 0.3f;
  for (auto& v : w) v += 0.1f;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double r2 = std::pow(tx(f, i) - 8, 2) + std::pow(tz(f, j) + 5, 2);
      foam[static_cast<size_t>(j) * n + i] = static_cast<float>(0.9 * std::exp(-r2 / 16));
    }
  ASSERT_TRUE(f.set_state(u, w, foam).ok());
  const double m0 = f.foam_area_m2();
  double worst = 0;
  for (int s = 0; s < 60; ++s) {
    ASSERT_TRUE(f.advance(1.0).ok());
    worst = std::max(worst, std::abs(f.foam_area_m2() / m0 - 1));
  }
  // The foam moved and was deformed: its overlap with the start is small.
  double dot = 0, a2 = 0, b2 = 0, lo = 1, hi = 0;
  for (size_t p = 0; p < foam.size(); ++p) {
    dot += D(foam[p]) * D(f.fields().foam[p]);
    a2 += D(foam[p]) * D(foam[p]);
    b2 += D(f.fields().foam[p]) * D(f.fields().foam[p]);
    lo = std::min(lo, static_cast<double>(f.fields().foam[p]));
    hi = std::max(hi, static_cast<double>(f.fields().foam[p]));
  }
  const double overlap = dot / std::sqrt(a2 * b2);
  std::printf("foam mass over 60 s: worst relative change %.3g; overlap with the start %.3f; range [%.4f, %.4f]\n", worst,
              overlap, lo, hi);
  EXPECT_LE(worst, 0.01);
  EXPECT_LT(overlap, 0.5);
  EXPECT_GE(lo, -0.01);
  EXPECT_LE(hi, 1.0);
}

TEST(SurfaceFlowFoam, DecaysWithItsTimeScaleAndSplashesSaturate) {
  SurfaceFlow f = make({.size_m = 32, .resolution = 32, .margin_texels = 0, .foam_decay_s = 2.0});
  ASSERT_TRUE(f.add_foam({.x_m = 0, .z_m = 0, .radius_m = 3, .amount = 0.8}).ok());
  ASSERT_TRUE(f.add_foam({.x_m = 0, .z_m = 0, .radius_m = 3, .amount = 0.8}).ok());
  f.step();
  const double peak = *std::max_element(f.fields().foam.begin(), f.fields().foam.end());
  EXPECT_NEAR(peak, 1 - 0.2 * 0.2, 0.01);  // two splashes: 1 - (1 - 0.8)^2, never above 1
  const double m0 = f.foam_area_m2();
  for (int s = 0; s < 120; ++s) f.step();  // 2 s more
  EXPECT_NEAR(f.foam_area_m2() / m0, std::exp(-1.0), 0.005);
}

TEST(SurfaceFlowFoam, ResampledOntoTheWavesTexelsKeepsItsArea) {
  SurfaceFlow f = make({.size_m = 32, .resolution = 32, .foam_decay_s = 0});
  ASSERT_TRUE(f.add_foam({.x_m = 3, .z_m = -4, .radius_m = 2, .amount = 0.7}).ok());
  f.step();
  // The same window: the same values.
  std::vector<float> same(32 * 32);
  ASSERT_TRUE(f.resample_foam(f.window(), same).ok());
  EXPECT_EQ(same, f.fields().foam);
  // A wave field of 4x the resolution over the same square.
  auto waves = marea::WaveField::create({.size_m = 32, .resolution = 128});
  ASSERT_TRUE(waves.ok());
  std::vector<float> fine(128 * 128);
  ASSERT_TRUE(f.resample_foam(waves->window(), fine).ok());
  double area = 0;
  for (float v : fine) area += D(v) * 0.25 * 0.25;
  std::printf("foam area on the flow's texels %.4f m^2, resampled onto 4x finer ones %.4f m^2\n", f.foam_area_m2(), area);
  EXPECT_NEAR(area / f.foam_area_m2(), 1.0, 0.01);
  std::vector<float> wrong(10);
  EXPECT_EQ(f.resample_foam(waves->window(), wrong).error().id, "flow.bad_span");
}

// resample_foam finds the bilinear weights once per row and column; every
// value must still be exactly sample(x, z).foam, inside and outside the
// window (a target that overhangs it on two sides, at a texel that is no
// multiple of the flow's).
TEST(SurfaceFlowFoam, ResampledValuesAreExactlyTheSampledOnes) {
  SurfaceFlow f = make({.size_m = 32, .resolution = 32, .foam_decay_s = 0});
  ASSERT_TRUE(f.add_foam({.x_m = 3, .z_m = -4, .radius_m = 5, .amount = 0.7}).ok());
  ASSERT_TRUE(f.add_foam({.x_m = -14, .z_m = 13, .radius_m = 3, .amount = 0.5}).ok());
  f.step();
  const marea::WaveWindow target{.origin_x_m = -27.3, .origin_z_m = -9.1, .texel_m = 0.37, .size_m = 0.37 * 96,
                                 .resolution = 96};
  std::vector<float> out(96 * 96, -1.0f);
  ASSERT_TRUE(f.resample_foam(target, out).ok());
  int inside = 0, outside = 0, mismatches = 0;
  for (int j = 0; j < 96; ++j)
    for (int i = 0; i < 96; ++i) {
      const marea::FlowSample s = f.sample(target.origin_x_m + i * target.texel_m, target.origin_z_m + j * target.texel_m);
      (s.inside ? inside : outside) += 1;
      if (out[static_cast<size_t>(j) * 96 + static_cast<size_t>(i)] != static_cast<float>(s.foam)) ++mismatches;
    }
  EXPECT_GT(inside, 1000);
  EXPECT_GT(outside, 1000);
  EXPECT_GT(*std::max_element(out.begin(), out.end()), 0.1f);
  EXPECT_EQ(mismatches, 0);
}

// --- Waves carried by a current: Galilean invariance ----------------------------

TEST(SurfaceFlowCurrent, MovingDisturbanceAndStillOneInACurrentMakeTheSameWaves) {
  // A: a pressure patch moving at U through still water, the window
  // following it. B: the same patch standing still, the water flowing past
  // at -U. In the patch's frame both are the same problem.
  const double U = 1.5, size = 32, T = 8.0;
  const int n = 128;
  const double h = size / n;
  const marea::WaveFieldDesc desc{.size_m = size, .resolution = n};
  auto a = marea::WaveField::create(desc);
  auto b = marea::WaveField::create(desc);
  auto c = marea::WaveField::create(desc);  // B without the current: no wake
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  ASSERT_TRUE(a->add_disturbance({.x_m = 0, .velocity_x_mps = U, .radius_m = 0.3, .strength_m = 0.02, .start_s = 0}).ok());
  ASSERT_TRUE(b->add_disturbance({.x_m = 0, .radius_m = 0.3, .strength_m = 0.02, .start_s = 0}).ok());
  ASSERT_TRUE(c->add_disturbance({.x_m = 0, .radius_m = 0.3, .strength_m = 0.02, .start_s = 0}).ok());
  ASSERT_TRUE(b->set_current(-U, 0).ok());
  for (int s = 0; s < static_cast<int>(T * 60); ++s) {
    ASSERT_TRUE(a->advance(1.0 / 60).ok());
    ASSERT_TRUE(a->follow(U * a->time_s(), 0).ok());
    ASSERT_TRUE(b->advance(1.0 / 60).ok());
    ASSERT_TRUE(c->advance(1.0 / 60).ok());
  }
  ASSERT_NEAR(U * a->time_s() / h, std::round(U * a->time_s() / h), 1e-6);  // the patch sits on a texel in both
  // Compare texel by texel relative to the patch, away from the margins.
  const int off_a = static_cast<int>(std::llround(U * a->time_s() / h) - a->window().origin_index_x);
  const int off_b = static_cast<int>(-b->window().origin_index_x);
  ASSERT_EQ(a->window().origin_index_z, b->window().origin_index_z);
  const int m = a->margin_texels() + 4;
  double d2 = 0, a2 = 0, c2 = 0;
  for (int j = m; j < n - m; ++j)
    for (int ib = m; ib < n - m; ++ib) {
      const int ia = ib - off_b + off_a;
      if (ia < m || ia >= n - m) continue;
      const double va = a->fields().height[static_cast<size_t>(j) * n + ia];
      const double vb = b->fields().height[static_cast<size_t>(j) * n + ib];
      const double vc = c->fields().height[static_cast<size_t>(j) * n + ib];
      d2 += (va - vb) * (va - vb);
      a2 += va * va;
      c2 += (va - vc) * (va - vc);
    }
  const double rel = std::sqrt(d2 / a2), rel_still = std::sqrt(c2 / a2);
  std::printf("Galilean invariance, U = %.1f m/s, %g s: RMS difference %.3g of the wake's RMS (%.3g mm); without the current %.3g\n",
              U, T, rel, 1e3 * std::sqrt(a2 / ((n - 2 * m) * (n - 2 * m))), rel_still);
  EXPECT_LE(rel, 0.05);
  EXPECT_GT(rel_still, 0.5);  // a still patch in still water makes no wake: the test can fail
}

TEST(SurfaceFlowCurrent, AModeIsDopplerShiftedByKDotU) {
  // A single mode in a current U along it: phase speed c + U.
  const double size = 32, U = 0.7;
  const int n = 64;
  auto f = marea::WaveField::create({.size_m = size, .resolution = n, .viscosity_m2ps = 0, .margin_texels = 0});
  ASSERT_TRUE(f.ok());
  const double k = 2 * kPi * 4 / size, omega = std::sqrt(9.81 * k);
  std::vector<float> hgt(static_cast<size_t>(n) * n), w(hgt.size());
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = f->window().origin_x_m + i * size / n;
      hgt[static_cast<size_t>(j) * n + i] = static_cast<float>(0.01 * std::cos(k * x));
      w[static_cast<size_t>(j) * n + i] = static_cast<float>(0.01 * omega * std::sin(k * x));
    }
  ASSERT_TRUE(f->set_state(hgt, w).ok());
  ASSERT_TRUE(f->set_current(U, 0).ok());
  const double t = 3.0;
  for (int s = 0; s < 360; ++s) f->step();
  // The phase after t: k x - (omega + k U) t.
  double re = 0, im = 0;
  for (int i = 0; i < n; ++i) {
    const double x = f->window().origin_x_m + i * size / n;
    re += D(f->fields().height[static_cast<size_t>(i)]) * std::cos(k * x);
    im += D(f->fields().height[static_cast<size_t>(i)]) * std::sin(k * x);
  }
  const double phase = std::atan2(im, re);
  const double expect = std::remainder((omega + k * U) * t, 2 * kPi);
  EXPECT_NEAR(std::remainder(phase - expect, 2 * kPi), 0.0, 1e-3) << phase << " vs " << expect;
  EXPECT_EQ(f->current_mps()[0], U);
}

// --- Wind drift -----------------------------------------------------------------

TEST(SurfaceFlowWind, DriftIsThreePercentDownwindAndTheMeanRelaxesTowardIt) {
  SurfaceFlow f = make({.size_m = 64, .resolution = 32, .wind_speed_mps = 10, .wind_direction_deg = 90});
  // Toward azimuth 90 = +x: 3 % of 10 m/s.
  EXPECT_NEAR(f.drift_velocity_mps()[0], 0.3, 1e-12);
  EXPECT_NEAR(f.drift_velocity_mps()[1], 0.0, 1e-12);
  EXPECT_NEAR(f.mean_velocity_mps()[0], 0.3, 1e-6);  // starts at the drift
  // The wind turns to blow toward the south (+z): the mean relaxes toward
  // (0, 0.3) as exp(-t / T).
  ASSERT_TRUE(f.set_wind(10, 180).ok());
  const double T = f.drift_relaxation_s();
  std::printf("drift relaxation time at U10 = 10 m/s: %.1f s\n", T);
  EXPECT_GT(T, 10.0);
  EXPECT_LT(T, 1000.0);
  const int steps = static_cast<int>(std::round(T / f.desc().time_step_s));
  for (int s = 0; s < steps; ++s) f.step();
  const double e = std::exp(-f.time_s() / T);
  const auto mean = f.mean_velocity_mps();
  EXPECT_NEAR(mean[0], 0.3 * e, 0.003);
  EXPECT_NEAR(mean[1], 0.3 * (1 - e), 0.003);
}

TEST(SurfaceFlowBodies, AMovingBodyDragsWaterAndLeavesWakeFoam) {
  SurfaceFlow f = make({.size_m = 64, .resolution = 64, .foam_decay_s = 0});
  const marea::WaveDisturbance boat{.x_m = -20, .velocity_x_mps = 2, .radius_m = 1.0, .start_s = 0, .duration_s = 10};
  ASSERT_TRUE(f.set_disturbances({&boat, 1}).ok());
  for (int s = 0; s < 10; ++s) ASSERT_TRUE(f.advance(1.0).ok());
  // Behind the boat (now at x = 0) the water moves along +x; ahead, still.
  const auto behind = f.sample(-4, 0), ahead = f.sample(8, 0), aside = f.sample(-10, 12);
  std::printf("after the boat: u behind %.3f, ahead %.3f, aside %.3f m/s; foam behind %.3f, aside %.3f\n",
              behind.velocity_x_mps, ahead.velocity_x_mps, aside.velocity_x_mps, behind.foam, aside.foam);
  float umax = 0;
  for (float v : f.fields().velocity_x) umax = std::max(umax, v);
  std::printf("largest u in the window: %.3f m/s (boat 2 m/s, coupling %.1f 1/s)\n", D(umax), f.desc().body_coupling_per_s);
  EXPECT_LE(umax, 1.25 * 2.0);  // the dragged water does not overtake the boat by much
  EXPECT_GT(behind.velocity_x_mps, 0.2);
  EXPECT_LT(std::abs(ahead.velocity_x_mps), 0.5 * behind.velocity_x_mps);
  EXPECT_GT(behind.foam, 0.3);
  EXPECT_LT(aside.foam, 0.05);
  EXPECT_GT(f.mean_velocity_mps()[0], 0.0);  // momentum along the boat's path
}

TEST(SurfaceFlowDebris, PointsDriftWithTheCurrent) {
  SurfaceFlow f = make({.size_m = 64, .resolution = 32, .wind_speed_mps = 5, .wind_direction_deg = 45});
  const marea::FlowParticle pts[] = {{.x_m = 1, .z_m = 2}, {.x_m = 500, .z_m = 0}};  // inside and outside
  ASSERT_TRUE(f.add_debris(pts).ok());
  for (int s = 0; s < 5; ++s) ASSERT_TRUE(f.advance(1.0).ok());
  const auto d = f.drift_velocity_mps();
  ASSERT_EQ(f.debris().size(), 2u);
  EXPECT_NEAR(f.debris()[0].x_m, 1 + d[0] * 5, 1e-4);
  EXPECT_NEAR(f.debris()[0].z_m, 2 + d[1] * 5, 1e-4);
  EXPECT_NEAR(f.debris()[1].x_m, 500 + d[0] * 5, 1e-9);
  EXPECT_GT(d[0], 0.0);
  EXPECT_LT(d[1], 0.0);  // toward azimuth 45: +x and -z
}

TEST(SurfaceFlowDebris, APointCirclesInAVortex) {
  // A Taylor-Green cell: a point near a cell centre stays on its closed streamline.
  const double size = 64, k = 2 * kPi / size;
  SurfaceFlow f = make({.size_m = size, .resolution = 64, .viscosity_m2ps = 0, .margin_texels = 0});
  std::vector<float> u, w;
  taylor_green(f, k, 0.5, u, w);
  ASSERT_TRUE(f.set_state(u, w).ok());
  const double cx = kPi / (2 * k), cz = kPi / (2 * k);  // a cell centre (stream function extremum)
  const marea::FlowParticle p{.x_m = cx + 6, .z_m = cz};
  ASSERT_TRUE(f.add_debris({&p, 1}).ok());
  const auto psi = [&](double x, double z) { return std::sin(k * x) * std::sin(k * z); };
  const double psi0 = psi(p.x_m, p.z_m);
  double worst = 0;
  for (int s = 0; s < 60; ++s) {
    ASSERT_TRUE(f.advance(1.0).ok());
    worst = std::max(worst, std::abs(psi(f.debris()[0].x_m, f.debris()[0].z_m) - psi0));
  }
  EXPECT_LT(worst, 0.01 * psi0);
  EXPECT_GT(std::hypot(f.debris()[0].x_m - p.x_m, f.debris()[0].z_m - p.z_m), 1.0);  // it moved
}

// --- Time and threads -------------------------------------------------------------

namespace {
SurfaceFlow busy_flow(unsigned threads) {
  SurfaceFlow f = make({.size_m = 32, .resolution = 64, .wind_speed_mps = 6, .wind_direction_deg = 200, .threads = threads});
  const marea::WaveDisturbance boat{.x_m = -12, .z_m = -3, .velocity_x_mps = 2, .velocity_z_mps = 0.4, .radius_m = 0.8, .start_s = 0};
  EXPECT_TRUE(f.set_disturbances({&boat, 1}).ok());
  const marea::FlowBody buoy{.x_m = 5, .z_m = 4, .radius_m = 1.0};
  EXPECT_TRUE(f.set_bodies({&buoy, 1}).ok());
  EXPECT_TRUE(f.add_foam({.x_m = 2, .z_m = -2, .radius_m = 1.5, .amount = 1, .time_s = 1.0}).ok());
  const marea::FlowParticle pts[] = {{.x_m = 0, .z_m = 0}, {.x_m = -5, .z_m = 3}};
  EXPECT_TRUE(f.add_debris(pts).ok());
  return f;
}
}  // namespace

TEST(SurfaceFlowTime, CallersAt30_60And144HzGiveTheSameFlow) {
  std::vector<SurfaceFlow> runs;
  for (int hz : {30, 60, 144}) {
    SurfaceFlow f = busy_flow(1);
    for (int s = 0; s < 10 * hz; ++s) EXPECT_TRUE(f.advance(1.0 / hz).ok());
    runs.push_back(std::move(f));
  }
  for (size_t r = 1; r < runs.size(); ++r) {
    EXPECT_EQ(runs[r].steps(), runs[0].steps());
    double d = 0;
    for (size_t p = 0; p < runs[0].fields().velocity_x.size(); ++p)
      d += std::pow(runs[r].fields().velocity_x[p] - runs[0].fields().velocity_x[p], 2);
    EXPECT_LE(std::sqrt(d / static_cast<double>(runs[0].fields().velocity_x.size())),
              0.01 * rms(runs[0].fields().velocity_x));
    EXPECT_EQ(runs[r].fields().foam, runs[0].fields().foam);
  }
  EXPECT_EQ(runs[0].steps(), 600);
}

TEST(SurfaceFlowTime, BitIdenticalForAnyThreadCount) {
  const auto run = [](unsigned threads) {
    SurfaceFlow f = busy_flow(threads);
    for (int s = 0; s < 240; ++s) {
      EXPECT_TRUE(f.advance(1.0 / 60).ok());
      if (s == 100) {
        EXPECT_TRUE(f.follow(3.0, -2.0).ok());
      }
    }
    return f;
  };
  const SurfaceFlow a = run(1);
  for (unsigned t : {2u, 3u}) {
    const SurfaceFlow b = run(t);
    EXPECT_EQ(a.fields().velocity_x, b.fields().velocity_x) << t;
    EXPECT_EQ(a.fields().velocity_z, b.fields().velocity_z) << t;
    EXPECT_EQ(a.fields().foam, b.fields().foam) << t;
    ASSERT_EQ(a.debris().size(), b.debris().size());
    for (size_t k = 0; k < a.debris().size(); ++k) {
      EXPECT_EQ(a.debris()[k].x_m, b.debris()[k].x_m);
      EXPECT_EQ(a.debris()[k].z_m, b.debris()[k].z_m);
    }
  }
  EXPECT_GT(rms(a.fields().foam), 0.0);
  // The AVX2 and portable paths of the advection give the same bits.
  const bool had = marea::detail::flow_use_avx2;
  marea::detail::flow_use_avx2 = false;
  const SurfaceFlow portable = run(1);
  marea::detail::flow_use_avx2 = had;
  EXPECT_EQ(a.fields().velocity_x, portable.fields().velocity_x) << "avx2 " << had;
  EXPECT_EQ(a.fields().velocity_z, portable.fields().velocity_z);
  EXPECT_EQ(a.fields().foam, portable.fields().foam);
}

TEST(SurfaceFlowWindow, FollowingKeepsTheFlowWhereItIs) {
  SurfaceFlow a = busy_flow(1);
  ASSERT_TRUE(a.advance(2.0).ok());
  const double x = 1.3, z = -0.7;
  const auto before = a.sample(x, z);
  ASSERT_TRUE(a.follow(4.0, 2.0).ok());
  // The projection after the move changes the flow only near the entering strips.
  const auto after = a.sample(x, z);
  EXPECT_NEAR(after.velocity_x_mps, before.velocity_x_mps, 0.02);
  EXPECT_NEAR(after.foam, before.foam, 1e-6);
  EXPECT_EQ(a.window().origin_index_x % 1, 0);
}

// --- Scenario -------------------------------------------------------------------

TEST(SurfaceFlowScenario, TheRunnerDrivesTheFlowAndCarriesTheWaves) {
  auto sc = marea::parse_scenario(R"({"waves": {"window_m": 32, "resolution": 64},
    "wind": {"speed_mps": 10, "direction_deg": 270},
    "disturbances": [{"type": "moving", "position_m": [-8, 0], "velocity_mps": [2, 0], "radius_m": 0.5}]})",
                                  "flow.json");
  ASSERT_TRUE(sc.ok()) << sc.error().message;
  auto run = marea::ScenarioRunner::create(*sc);
  ASSERT_TRUE(run.ok());
  ASSERT_TRUE(run->advance_to(4.0).ok());
  const auto drift = run->flow().drift_velocity_mps();
  EXPECT_NEAR(drift[0], -0.3, 1e-9);  // toward azimuth 270 = -x
  EXPECT_NEAR(run->flow().time_s(), 4.0, 1e-9);
  // The waves are carried by the flow's mean (updated at fixed times).
  EXPECT_NEAR(run->field().current_mps()[0], run->flow().mean_velocity_mps()[0], 0.01);
  EXPECT_GT(run->flow().sample(-1, 0).foam, 0.1);  // the boat's wake foam
  // Any caller step gives the same result.
  auto again = marea::ScenarioRunner::create(*sc);
  ASSERT_TRUE(again.ok());
  for (int s = 1; s <= 37; ++s) ASSERT_TRUE(again->advance_to(4.0 * s / 37).ok());
  EXPECT_EQ(again->field().fields().height, run->field().fields().height);
  EXPECT_EQ(again->flow().fields().velocity_x, run->flow().fields().velocity_x);
}

// --- Errors ---------------------------------------------------------------------

TEST(SurfaceFlowErrors, BadInputIsReportedWithAnIdAndNothingChanges) {
  std::vector<std::string> logged;
  marea::Logger log{[&](const marea::LogMessage& m) {
    if (m.level == marea::LogLevel::error) logged.push_back(std::string(m.id) + ": " + std::string(m.text));
  }};
  const auto fails = [&](const SurfaceFlowDesc& d, const char* field) {
    auto r = SurfaceFlow::create(d, log);
    ASSERT_FALSE(r.ok()) << field;
    EXPECT_EQ(r.error().id, "flow.bad_desc");
    EXPECT_NE(r.error().message.find(field), std::string::npos) << r.error().message;
  };
  fails({.size_m = 0}, "size_m");
  fails({.resolution = 48}, "resolution");
  fails({.time_step_s = 2}, "time_step_s");
  fails({.viscosity_m2ps = -1}, "viscosity_m2ps");
  fails({.wind_speed_mps = 80}, "wind_speed_mps");
  fails({.wind_direction_deg = std::nan("")}, "wind_direction_deg");
  fails({.drift_fraction = 0.5}, "drift_fraction");
  fails({.resolution = 32, .margin_texels = 9}, "margin_texels");
  fails({.foam_decay_s = -1}, "foam_decay_s");
  fails({.body_coupling_per_s = std::numeric_limits<double>::infinity()}, "body_coupling_per_s");
  EXPECT_EQ(logged.size(), 10u);
  EXPECT_EQ(logged.front().rfind("flow.bad_desc: size_m = 0", 0), 0u) << logged.front();

  SurfaceFlow f = make({.size_m = 32, .resolution = 32});
  EXPECT_EQ(f.advance(-1).error().id, "flow.bad_time");
  EXPECT_EQ(f.advance(std::nan("")).error().id, "flow.bad_time");
  EXPECT_EQ(f.set_wind(-1, 0).error().id, "flow.bad_wind");
  EXPECT_EQ(f.set_wind(5, std::numeric_limits<double>::infinity()).error().id, "flow.bad_wind");
  const marea::FlowForce bad_force{.radius_m = 0};
  EXPECT_EQ(f.add_force({&bad_force, 1}).error().id, "flow.bad_source");
  const marea::FlowBody bad_body{.velocity_x_mps = std::nan("")};
  EXPECT_EQ(f.set_bodies({&bad_body, 1}).error().id, "flow.bad_source");
  const marea::WaveDisturbance unresolved{};  // start_s = -inf: not from WaveField::disturbances()
  EXPECT_EQ(f.set_disturbances({&unresolved, 1}).error().id, "flow.bad_source");
  EXPECT_EQ(f.add_foam({.amount = 2}).error().id, "flow.bad_source");
  std::vector<float> wrong(10), negative(32 * 32, -1.0f);
  EXPECT_EQ(f.add_foam_rate(wrong).error().id, "flow.bad_span");
  EXPECT_EQ(f.add_foam_rate(negative).error().id, "flow.bad_source");
  const marea::FlowParticle bad_point{.x_m = std::nan("")};
  EXPECT_EQ(f.add_debris({&bad_point, 1}).error().id, "flow.bad_source");
  EXPECT_EQ(f.set_state(wrong, wrong).error().id, "flow.bad_span");
  std::vector<float> nan_field(32 * 32, std::nanf(""));
  EXPECT_EQ(f.set_state(nan_field, nan_field).error().id, "flow.bad_source");
  EXPECT_EQ(f.follow(std::nan(""), 0).error().id, "flow.bad_source");
  EXPECT_EQ(f.steps(), 0);
  EXPECT_TRUE(f.debris().empty());
  for (float v : f.fields().velocity_x) EXPECT_EQ(v, 0.0f);

  auto waves = marea::WaveField::create({.size_m = 32, .resolution = 32});
  ASSERT_TRUE(waves.ok());
  EXPECT_EQ(waves->set_current(std::nan(""), 0).error().id, "waves.bad_current");
  EXPECT_EQ(waves->set_current(200, 0).error().id, "waves.bad_current");
  EXPECT_EQ(waves->current_mps()[0], 0.0);
}

TEST(SurfaceFlowErrors, FallingBehindDropsTimeWithAWarning) {
  std::vector<std::string> warnings;
  marea::Logger log{[&](const marea::LogMessage& m) {
    if (m.level == marea::LogLevel::warning) warnings.emplace_back(m.id);
  }};
  auto f = SurfaceFlow::create({.size_m = 32, .resolution = 32, .max_steps_per_advance = 10}, log);
  ASSERT_TRUE(f.ok());
  ASSERT_TRUE(f->advance(1.0).ok());
  EXPECT_EQ(f->steps(), 10);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], "flow.behind");
}

// The "Usage" lines of marea/surface_flow.hpp, compiled and run.
TEST(SurfaceFlowHeader, UsageCompilesAndRuns) {
  marea::Logger log;
  const double frame_dt_s = 1.0 / 60;
  auto fld = marea::WaveField::create({.size_m = 64, .resolution = 64}, log);
  ASSERT_TRUE(fld.ok());
  marea::WaveField& field = *fld;
  ASSERT_TRUE(field.add_disturbance({.x_m = -20, .velocity_x_mps = 3, .radius_m = 0.4, .strength_m = 0.05}).ok());
  auto flow = marea::SurfaceFlow::create({.size_m = 64, .resolution = 128, .wind_speed_mps = 8, .wind_direction_deg = 90}, log);
  ASSERT_TRUE(flow.ok());
  ASSERT_TRUE(flow->set_disturbances(field.disturbances()).ok());
  ASSERT_TRUE(flow->add_foam({.x_m = 3, .z_m = -2, .radius_m = 0.5, .amount = 1}).ok());
  ASSERT_TRUE(flow->advance(frame_dt_s).ok());
  auto [ux, uz] = flow->mean_velocity_mps();
  ASSERT_TRUE(field.set_current(ux, uz).ok());
  const marea::FlowFields& f = flow->fields();
  std::vector<float> foam(static_cast<size_t>(field.window().resolution * field.window().resolution));
  ASSERT_TRUE(flow->resample_foam(field.window(), foam).ok());
  EXPECT_EQ(f.foam.size(), 128u * 128u);
  EXPECT_NEAR(ux, 0.24, 0.01);
}

namespace {

// Shores and posts: a current of 0.5 m/s along +x toward a shore (dry
// land for 20 <= x < 32 of a 64 m periodic window) stops against it, no
// velocity is left on dry land, foam carried toward it piles up without
// crossing it (its mass kept), and a post stays dry while the flow goes
// round it.
TEST(SurfaceFlowShores, ACurrentStopsAgainstAShoreAndFoamDoesNotCrossIt) {
  const int n = 64;
  const auto shore = [](double x, double) { return (x >= 20.0 && x < 32.0) ? -1.0 : 5.0; };
  SurfaceFlow f = make({.size_m = 64, .resolution = n, .margin_texels = 0, .foam_decay_s = 0, .depth_at_m = shore});
  std::vector<float> u(static_cast<size_t>(n) * n, 0.5f), w(u.size(), 0.0f), foam(u.size(), 0.0f);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      if (tx(f, i) >= 5 && tx(f, i) < 12) foam[static_cast<size_t>(j) * n + i] = 0.5f;
  ASSERT_TRUE(f.set_state(u, w, foam).ok());
  const double m0 = f.foam_area_m2();
  ASSERT_TRUE(f.advance(40.0).ok());
  double on_land = 0, foam_on_land = 0, into_shore = 0;
  int nb = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const size_t p = static_cast<size_t>(j) * n + i;
      const double x = tx(f, i);
      if (shore(x, 0) <= 0) {
        on_land = std::max(on_land, std::hypot(D(f.fields().velocity_x[p]), D(f.fields().velocity_z[p])));
        foam_on_land = std::max(foam_on_land, D(f.fields().foam[p]));
      } else if (x >= 17 && x < 20) {  // the water's last 3 m before the shore
        into_shore += D(f.fields().velocity_x[p]);
        ++nb;
      }
    }
  into_shore /= nb;
  std::printf("[shore] after 40 s: speed on land %.3g, into the shore %.4f m/s (was 0.5), foam mass %.5f of the start\n",
              on_land, into_shore, f.foam_area_m2() / m0);
  EXPECT_EQ(on_land, 0.0);
  EXPECT_EQ(foam_on_land, 0.0);
  EXPECT_LT(std::abs(into_shore), 0.05 * 0.5) << "the current has stopped against the shore";
  EXPECT_NEAR(f.foam_area_m2() / m0, 1.0, 0.01) << "foam piles up, none lost into the land";

  // A post of 1 m radius in a 0.3 m/s current: dry inside, faster beside it.
  SurfaceFlow g = make({.size_m = 32, .resolution = 64, .margin_texels = 0});
  const marea::WaveObstacle post{.x_m = 0, .z_m = 0, .radius_m = 1.0};
  ASSERT_TRUE(g.set_obstacles({&post, 1}).ok());
  std::vector<float> ug(64 * 64, 0.3f), wg(ug.size(), 0.0f);
  ASSERT_TRUE(g.set_state(ug, wg, std::vector<float>(ug.size(), 0.0f)).ok());
  ASSERT_TRUE(g.advance(10.0).ok());
  const marea::FlowSample c = g.sample(0.0, 0.0), b = g.sample(0.0, 1.6);
  const double ux = c.velocity_x_mps, uz = c.velocity_z_mps, bx = b.velocity_x_mps;
  std::printf("[post] speed at its centre %.3g, beside it %.3f m/s (stream 0.3)\n", std::hypot(ux, uz), bx);
  EXPECT_LT(std::hypot(ux, uz), 0.03);
  EXPECT_GT(bx, 0.3) << "the flow speeds up round the post";
  EXPECT_FALSE(g.set_obstacles(std::vector<marea::WaveObstacle>{{.x_m = NAN, .radius_m = 1}}).ok());
}

}  // namespace
