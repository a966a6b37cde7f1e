// The dynamic waves' own foam (marea/wave_foam.hpp), measured against what
// it claims: a plane wave reads its own steepness ak both ways (Jacobian
// with choppiness, slopes without) and makes foam only past the one
// threshold, the Jacobian's foam on the crests; a steep stone makes foam
// near its impact and nowhere far, a gentle one none; a still field none;
// the scenario runner feeds it to its flow; bad input errors. Figures
// quoted in docs/interaction.md come from the lines this test prints.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <vector>

#include "marea/scenario.hpp"
#include "marea/surface_flow.hpp"
#include "marea/wave_foam.hpp"
#include "marea/waves.hpp"

namespace {

using marea::WaveField;
using marea::WaveFieldDesc;
using marea::WaveFoamDesc;
constexpr double kPi = std::numbers::pi;

WaveField make(const WaveFieldDesc& d) {
  auto f = WaveField::create(d);
  EXPECT_TRUE(f.ok()) << (f.ok() ? "" : f.error().message);
  return std::move(*f);
}

size_t nn(const WaveField& f) {
  const auto n = static_cast<size_t>(f.window().resolution);
  return n * n;
}

// A plane wave eta = a cos(k x) along x, 4 m long (16 texels of 0.25 m),
// whole periods in the 32 m window.
WaveField plane_wave(double ak, double choppiness) {
  WaveField f = make({.size_m = 32, .resolution = 128, .choppiness = choppiness});
  const int n = f.window().resolution;
  const double k = 2 * kPi / 4.0, a = ak / k;
  std::vector<float> h(nn(f)), w(nn(f), 0.0f);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      h[static_cast<size_t>(j) * n + i] = static_cast<float>(a * std::cos(k * (f.window().origin_x_m + i * f.window().texel_m)));
  EXPECT_TRUE(f.set_state(h, w).ok());
  return f;
}

TEST(WaveFoam, PlaneWaveOneThresholdBothWays) {
  for (double lambda : {0.0, 1.0, 2.0})
    for (double ak : {0.38, 0.50}) {
      WaveField f = plane_wave(ak, lambda);
      std::vector<float> s(nn(f)), rate(nn(f));
      ASSERT_TRUE(marea::wave_steepness(f, s).ok());
      ASSERT_TRUE(marea::wave_foam_rate(f, {}, rate).ok());
      const double smax = *std::max_element(s.begin(), s.end());
      // Where the foam is: mean height of the foaming texels over a.
      const double a = ak / (2 * kPi / 4.0);
      // With choppiness, how crowded the displaced points are there: the
      // spacing of x' = x + lambda Dx over two texels, against 2 h (the
      // wave runs along x; the row's ends are left out).
      const int n = f.window().resolution;
      const double h2 = 2 * f.window().texel_m;
      double hsum = 0, worst_spacing = 0;
      int count = 0;
      for (size_t p = 0; p < rate.size(); ++p)
        if (rate[p] > 0) {
          hsum += static_cast<double>(f.fields().height[p]);
          ++count;
          const int i = static_cast<int>(p % static_cast<size_t>(n));
          if (lambda > 0 && i > 0 && i < n - 1)
            worst_spacing = std::max(worst_spacing, (h2 + static_cast<double>(f.fields().displacement_x[p + 1]) -
                                                     static_cast<double>(f.fields().displacement_x[p - 1])) /
                                                        h2);
        }
      std::printf("[plane] lambda %.0f ak %.2f: steepness max %.4f (%.1f %%), foaming texels %d, mean eta/a there %.2f, "
                  "largest spacing of the displaced points there %.3f of the rest spacing\n",
                  lambda, ak, smax, 100 * (smax / ak - 1), count, count ? hsum / count / a : 0.0, worst_spacing);
      // Central differences over 1/16 of a wavelength: sin(kh)/kh = 0.974.
      EXPECT_NEAR(smax, ak, 0.04 * ak);
      if (ak < WaveFoamDesc{}.breaking_steepness) {
        EXPECT_EQ(count, 0);
      } else {
        EXPECT_GT(count, 0);
        if (lambda > 0) {
          // The Jacobian's foam: where the displaced surface crowds (the
          // spacing at most 1 - lambda * threshold, with the differences'
          // 2.6 %). With the field's sign (x + lambda D, D = IFFT(+i k/|k|
          // eta^): crests crowd, as the Gerstner trochoid's) that is the
          // crests: measured, not assumed.
          EXPECT_LT(worst_spacing, 1 - lambda * WaveFoamDesc{}.breaking_steepness * 0.97);
          EXPECT_GT(hsum / count / a, 0.9);  // on the crests, not on the faces or in the troughs
        } else {
          EXPECT_LT(std::abs(hsum / count / a), 0.5);  // the slope's: on the faces
        }
      }
    }
}

TEST(WaveFoam, StillFieldMakesNone) {
  for (double lambda : {0.0, 1.0}) {
    WaveField f = make({.size_m = 16, .resolution = 64, .choppiness = lambda});
    f.step();
    std::vector<float> rate(nn(f), -1.0f);
    ASSERT_TRUE(marea::wave_foam_rate(f, {}, rate).ok());
    EXPECT_EQ(*std::max_element(rate.begin(), rate.end()), 0.0f);
    EXPECT_EQ(*std::min_element(rate.begin(), rate.end()), 0.0f);
  }
}

// Foam made over 3 s after a stone of `strength` m, radius 0.3 m, at
// (4, -3): the largest rate anywhere, and beyond 4 m of the impact.
struct StoneFoam {
  double max_rate = 0, max_rate_far = 0, max_dist = 0;
};
StoneFoam stone(double strength_m, double choppiness, bool slopes = true) {
  WaveField f = make({.size_m = 32, .resolution = 256, .choppiness = choppiness, .slopes = slopes});
  EXPECT_TRUE(f.add_impulse({.x_m = 4, .z_m = -3, .radius_m = 0.3, .strength_m = strength_m}).ok());
  StoneFoam out;
  std::vector<float> rate(nn(f));
  const int n = f.window().resolution;
  for (int frame = 0; frame < 90; ++frame) {
    EXPECT_TRUE(f.advance(1.0 / 30).ok());
    EXPECT_TRUE(marea::wave_foam_rate(f, {}, rate).ok());
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double r = rate[static_cast<size_t>(j) * n + i];
        if (r <= 0) continue;
        const double d = std::hypot(f.window().origin_x_m + i * f.window().texel_m - 4,
                                    f.window().origin_z_m + j * f.window().texel_m + 3);
        out.max_rate = std::max(out.max_rate, r);
        out.max_dist = std::max(out.max_dist, d);
        if (d > 4) out.max_rate_far = std::max(out.max_rate_far, r);
      }
  }
  return out;
}

TEST(WaveFoam, SteepStoneFoamsNearItsImpactGentleNone) {
  for (double lambda : {1.0, 0.0}) {
    const StoneFoam steep = stone(0.4, lambda), gentle = stone(0.03, lambda);
    std::printf("[stone] lambda %.0f: steep (0.4 m deep, R 0.3 m): max rate %.2f /s, farthest foam %.2f m; "
                "gentle (0.03 m): max rate %.3f /s\n",
                lambda, steep.max_rate, steep.max_dist, gentle.max_rate);
    EXPECT_GT(steep.max_rate, 1.0);
    EXPECT_EQ(steep.max_rate_far, 0.0);
    EXPECT_LT(steep.max_dist, 4.0);
    EXPECT_EQ(gentle.max_rate, 0.0);
  }
  // Without slope fields the height's central differences stand in.
  const StoneFoam no_slopes = stone(0.4, 0.0, false);
  EXPECT_GT(no_slopes.max_rate, 1.0);
  EXPECT_EQ(no_slopes.max_rate_far, 0.0);
}

TEST(WaveFoam, ResampledOntoACoarserWindowKeepsTheCrest) {
  WaveField f = plane_wave(0.5, 1.0);
  std::vector<float> rate(nn(f));
  ASSERT_TRUE(marea::wave_foam_rate(f, {}, rate).ok());
  double fine = 0;
  for (float r : rate) fine += static_cast<double>(r);
  fine *= f.window().texel_m * f.window().texel_m;
  // The flow's window: the same square at half the resolution, and one
  // shifted half outside the field.
  auto flow = marea::SurfaceFlow::create({.size_m = 32, .resolution = 64});
  ASSERT_TRUE(flow.ok());
  std::vector<float> coarse(64 * 64);
  ASSERT_TRUE(marea::wave_foam_rate_on(f, flow->window(), {}, coarse).ok());
  double sum = 0;
  for (float r : coarse) sum += static_cast<double>(r);
  sum *= flow->window().texel_m * flow->window().texel_m;
  std::printf("[resample] integral of the rate: field %.3f m^2/s, flow's window %.3f m^2/s\n", fine, sum);
  // A band a few texels wide on texels twice as wide keeps its integral to
  // within where it falls on them (measured 5.5 % at the crests).
  EXPECT_NEAR(sum, fine, 0.1 * fine);
  marea::WaveWindow away = flow->window();
  away.origin_x_m += 64;  // wholly outside the field
  ASSERT_TRUE(marea::wave_foam_rate_on(f, away, {}, coarse).ok());
  EXPECT_EQ(*std::max_element(coarse.begin(), coarse.end()), 0.0f);
}

// The resampling is computed separably; it must still be what its header
// says: each target texel the mean of m x m bilinear samples of the field's
// rate, 0 outside the field. Checked against that definition written out,
// on a target overhanging the field, with a texel of 2.3 field texels (m = 3).
TEST(WaveFoam, ResampledIsTheMeanOfBilinearSamples) {
  WaveField f = plane_wave(0.5, 1.0);
  const marea::WaveWindow w = f.window();
  const int n = w.resolution;
  std::vector<float> rate(nn(f));
  ASSERT_TRUE(marea::wave_foam_rate(f, {}, rate).ok());
  const auto bil = [&](double x, double z) {
    const double u = (x - w.origin_x_m) / w.texel_m, v = (z - w.origin_z_m) / w.texel_m;
    if (!(u >= 0 && v >= 0 && u <= n - 1 && v <= n - 1)) return 0.0;
    const int i0 = std::min(static_cast<int>(u), n - 2), j0 = std::min(static_cast<int>(v), n - 2);
    const double fu = u - i0, fv = v - j0;
    const auto r = [&](int i, int j) { return static_cast<double>(rate[static_cast<size_t>(j) * n + i]); };
    return (r(i0, j0) * (1 - fu) + r(i0 + 1, j0) * fu) * (1 - fv) + (r(i0, j0 + 1) * (1 - fu) + r(i0 + 1, j0 + 1) * fu) * fv;
  };
  const int tn = 24, m = 3;
  const marea::WaveWindow target{.origin_x_m = w.origin_x_m - 7.1, .origin_z_m = w.origin_z_m + 3.3,
                                 .texel_m = 2.3 * w.texel_m, .size_m = 24 * 2.3 * w.texel_m, .resolution = tn};
  std::vector<float> out(static_cast<size_t>(tn * tn));
  ASSERT_TRUE(marea::wave_foam_rate_on(f, target, {}, out).ok());
  double worst = 0, peak = 0;
  int zeros = 0;
  for (int j = 0; j < tn; ++j)
    for (int i = 0; i < tn; ++i) {
      const double cx = target.origin_x_m + i * target.texel_m, cz = target.origin_z_m + j * target.texel_m;
      double sum = 0;
      for (int b = 0; b < m; ++b)
        for (int a = 0; a < m; ++a)
          sum += bil(cx + ((a + 0.5) / m - 0.5) * target.texel_m, cz + ((b + 0.5) / m - 0.5) * target.texel_m);
      const double want = sum / (m * m), got = out[static_cast<size_t>(j * tn + i)];
      worst = std::max(worst, std::abs(got - want));
      peak = std::max(peak, want);
      zeros += want == 0 && got == 0;
    }
  EXPECT_GT(peak, 0.1);
  EXPECT_GT(zeros, 0);  // some target texels are outside the field
  EXPECT_LE(worst, 1e-6 * peak);
}

TEST(WaveFoam, ScenarioRunnerFeedsItToTheFlow) {
  // The same splash foam (add_foam at the impulse) for both stones; only the
  // steep one's crests add the waves' own foam.
  auto foam_at = [](double strength, double caller_step_s = 2.0) {
    marea::Scenario s;
    s.waves.window_m = 32;
    s.waves.resolution = 128;
    s.disturbances.push_back({.type = marea::DisturbanceType::impulse,
                              .t_s = 0.0,
                              .position_m = {2, 1},
                              .radius_m = 0.3,
                              .strength_m = strength});
    auto run = marea::ScenarioRunner::create(s);
    EXPECT_TRUE(run.ok()) << (run.ok() ? "" : run.error().message);
    for (int k = 1; k * caller_step_s <= 2.0 + 1e-9; ++k) EXPECT_TRUE(run->advance_to(k * caller_step_s).ok());
    return run->flow().foam_area_m2();
  };
  const double steep = foam_at(0.4), gentle = foam_at(0.03);
  // Held between coupling times: the same for any caller steps.
  EXPECT_EQ(foam_at(0.4, 0.1), steep);
  EXPECT_EQ(foam_at(0.4, 1.0 / 30), steep);
  std::printf("[runner] foam area at 2 s: steep stone %.4f m^2, gentle %.4f m^2\n", steep, gentle);
  EXPECT_GT(steep, 1.2 * gentle);
}

TEST(WaveFoam, BadInputErrors) {
  WaveField f = make({.size_m = 16, .resolution = 64});
  std::vector<float> rate(nn(f));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const WaveFoamDesc& d : {WaveFoamDesc{.breaking_steepness = 0}, WaveFoamDesc{.breaking_steepness = nan},
                                WaveFoamDesc{.softness = -1}, WaveFoamDesc{.rate_per_s = -1},
                                WaveFoamDesc{.rate_per_s = 1e4}}) {
    auto r = marea::wave_foam_rate(f, d, rate);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().id, "wave_foam.bad_desc");
    EXPECT_NE(r.error().message.find("WaveFoamDesc: "), std::string::npos) << r.error().message;
  }
  std::vector<float> short_buf(nn(f) - 1);
  auto r = marea::wave_foam_rate(f, {}, short_buf);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().id, "wave_foam.bad_span");
  EXPECT_NE(r.error().message.find("4095 values"), std::string::npos) << r.error().message;
  EXPECT_FALSE(marea::wave_steepness(f, short_buf).ok());
  marea::WaveWindow w = f.window();
  w.resolution = 0;
  EXPECT_EQ(marea::wave_foam_rate_on(f, w, {}, rate).error().id, "wave_foam.bad_span");
  w = f.window();
  w.texel_m = 0;
  EXPECT_EQ(marea::wave_foam_rate_on(f, w, {}, rate).error().id, "wave_foam.bad_span");
  EXPECT_TRUE(marea::validate(WaveFoamDesc{}).ok());
}

}  // namespace
