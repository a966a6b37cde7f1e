// Spectra: spreading normalisation, the Phillips shape and its variance,
// the k-plane integral against the omega integral, TMA against JONSWAP,
// swell, the calm sea, and validate().
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

#include "marea/spectrum.hpp"
#include "sim/spectrum_internal.hpp"

namespace {

using namespace marea;
constexpr double kPi = std::numbers::pi;

// Periodic trapezoid over theta in (-pi, pi], 8192 points (they resolve
// cos^2000(theta/2)). It converges exponentially for smooth periodic
// integrands, but cos^{2s}(theta/2) with non-integer s (~|pi - theta|^{2s})
// and sech^2(beta theta) have a kink at +-pi, where the rule is only
// algebraic: hence the 1e-5 tolerance (measured errors <= 1.5e-6).
template <class F>
double integrate_theta(F&& f, int n = 8192) {
  double sum = 0;
  for (int j = 0; j < n; ++j) sum += f(-kPi + (j + 0.5) * 2 * kPi / n);
  return sum * 2 * kPi / n;
}

// Integral of directional_spectrum_k over the k-plane, in polar form
// k dk dtheta with k on a log grid (Simpson in ln k) and theta periodic.
double k_plane_integral(const SpectrumDesc& d) {
  const double a = std::log(1e-4), b = std::log(2 * kPi / 1e-3);
  const int nk = 4000;  // d(ln k) = 0.004: the peak (width ~0.14 in ln k) gets ~35 points
  const int nt = 256;
  const double h = (b - a) / nk;
  double sum = 0;
  for (int i = 0; i <= nk; ++i) {
    const double k = std::exp(a + i * h);
    const double w = (i == 0 || i == nk) ? 1 : (i % 2 ? 4 : 2);
    double ring = 0;
    for (int j = 0; j < nt; ++j) {
      const double t = -kPi + (j + 0.5) * 2 * kPi / nt;
      ring += directional_spectrum_k(d, k * std::cos(t), k * std::sin(t));
    }
    sum += w * ring * (2 * kPi / nt) * k * k;  // k dk = k^2 d(ln k)
  }
  return sum * h / 3;
}

TEST(Spreading, Cos2sIntegratesToOne) {
  for (double s : {0.0, 0.5, 1.0, 2.0, 5.0, 10.0, 40.0, 200.0, 1000.0}) {
    EXPECT_NEAR(integrate_theta([&](double t) { return spreading_cos2s(s, t); }), 1.0, 1e-5) << "s = " << s;
  }
  // Peaked in the mean direction, symmetric, zero straight against it.
  EXPECT_GT(spreading_cos2s(10, 0), spreading_cos2s(10, 0.3));
  EXPECT_DOUBLE_EQ(spreading_cos2s(10, 0.3), spreading_cos2s(10, -0.3));
  EXPECT_NEAR(spreading_cos2s(10, kPi), 0.0, 1e-300);
}

TEST(Spreading, LogGammaMatchesTheLibrary) {
  // Our thread-safe Lanczos ln Gamma against std::lgamma (single thread here).
  for (double x : {0.5, 0.75, 1.0, 1.5, 2.0, 3.7, 10.5, 41.0, 170.5, 1000.5}) {
    EXPECT_NEAR(marea::detail::log_gamma(x), std::lgamma(x), 1e-12 * std::max(1.0, std::abs(std::lgamma(x))))
        << "x = " << x;
  }
}

TEST(Spreading, DonelanBannerIntegratesToOne) {
  for (double r : {0.0, 0.3, 0.56, 0.8, 0.95, 1.0, 1.3, 1.6, 2.5, 5.0, 20.0}) {
    EXPECT_NEAR(integrate_theta([&](double t) { return spreading_donelan_banner(r, t); }), 1.0, 1e-5) << "r = " << r;
  }
  // Narrowest at the peak (beta ~ 2.4), broadening on both sides; the
  // branches of Donelan et al. (1985) and Banner (1990) join within 0.5%.
  EXPECT_GT(donelan_banner_beta(0.95), donelan_banner_beta(0.6));
  EXPECT_GT(donelan_banner_beta(0.95), donelan_banner_beta(2.0));
  EXPECT_NEAR(donelan_banner_beta(0.9499999) / donelan_banner_beta(0.95), 1.0, 5e-3);
  EXPECT_NEAR(donelan_banner_beta(1.5999999) / donelan_banner_beta(1.6), 1.0, 5e-3);
}

TEST(Spreading, HasselmannIntegratesToOne) {
  for (double u_cp : {0.83, 1.17, 2.0, 4.0})
    for (double r : {0.2, 0.5, 0.9, 1.0, 1.5, 3.0, 8.0}) {
      EXPECT_NEAR(integrate_theta([&](double t) { return spreading_hasselmann(r, u_cp, t); }), 1.0, 1e-5)
          << "r = " << r << " U/cp = " << u_cp;
    }
  // Hasselmann et al. (1980): s peaks at the spectral peak, 9.77 for r = 1
  // (6.97 just below it).
  EXPECT_NEAR(hasselmann_s(1.0, 1.17), 9.77, 1e-12);
  EXPECT_NEAR(hasselmann_s(0.999999, 1.17), 6.97, 1e-4);
}

TEST(Spreading, DescChoosesAndNormalises) {
  SpectrumDesc d;
  for (Spreading s : {Spreading::cos2s, Spreading::donelan_banner, Spreading::hasselmann})
    for (double w : {0.3, 0.9, 2.0, 6.0}) {
      d.spreading = s;
      EXPECT_NEAR(integrate_theta([&](double t) { return directional_spreading(d, w, t); }), 1.0, 1e-5)
          << to_string(s) << " omega = " << w;
    }
  // Phillips: cos^2 with the against-wind factor, normalised too.
  for (double f : {0.0, 0.07, 1.0}) {
    SpectrumDesc p{.type = SpectrumType::phillips, .against_wind_factor = f};
    EXPECT_NEAR(integrate_theta([&](double t) { return directional_spreading(p, 1.0, t); }), 1.0, 1e-5) << f;
  }
}

TEST(Phillips, ShapeIsTessendorfs) {
  // F(k) = A exp(-1/(kL)^2) / k^4 |k.w|^2 exp(-k^2 l^2) (Tessendorf 2001, Eq. 40-41).
  // Compass azimuth 120 is 30 degrees from +x toward +z (marea/azimuth.hpp).
  SpectrumDesc d{.type = SpectrumType::phillips, .wind_speed_mps = 10, .wind_direction_deg = 120};
  const double L = 100.0 / kGravity, l = 1e-3 * L, A = d.phillips_amplitude;
  const double wd = 30 * kPi / 180;
  for (double k : {0.05, 0.3, 2.0}) {
    const double expected = A * std::exp(-1 / (k * L * k * L)) / std::pow(k, 4) * std::exp(-k * k * l * l);
    EXPECT_NEAR(directional_spectrum_k(d, k * std::cos(wd), k * std::sin(wd)) / expected, 1.0, 1e-12);
    // Directional exponent 2: 60 degrees off the wind keeps cos^2 = 1/4.
    const double off = wd + kPi / 3;
    EXPECT_NEAR(directional_spectrum_k(d, k * std::cos(off), k * std::sin(off)) / expected, 0.25, 1e-12);
    // Against the wind: the same times against_wind_factor.
    EXPECT_NEAR(directional_spectrum_k(d, -k * std::cos(wd), -k * std::sin(wd)) / expected, 0.07, 1e-12);
  }
  // Small-wave suppression: with l = 0.1 m, the k = 20 rad/m wave keeps exp(-4).
  SpectrumDesc cut = d;
  cut.small_wave_cutoff_m = 0.1;
  const double ratio = directional_spectrum_k(cut, 20 * std::cos(wd), 20 * std::sin(wd)) /
                       directional_spectrum_k(d, 20 * std::cos(wd), 20 * std::sin(wd));
  EXPECT_NEAR(ratio, std::exp(-4.0) / std::exp(-400 * l * l), 1e-9);
}

TEST(Phillips, VarianceMatchesClosedForm) {
  // With our convention (F in m^4, A dimensionless) the k-plane integral is
  // m0 = A L^2 (pi/4) (1 + f) (docs/spectra.md), less a ~1e-5 share cut by l = 1e-3 L.
  for (double u : {5.0, 15.0}) {
    SpectrumDesc d{.type = SpectrumType::phillips, .wind_speed_mps = u, .phillips_amplitude = 2e-3};
    const double L = u * u / kGravity;
    const double closed = 2e-3 * L * L * kPi / 4 * (1 + 0.07);
    const double ratio = k_plane_integral(d) / closed;
    std::printf("  Phillips U = %g: k-plane integral / closed form = %.6f\n", u, ratio);
    EXPECT_NEAR(ratio, 1.0, 1e-3) << "U = " << u;
    EXPECT_NEAR(sea_state(d).m0_m2 / closed, 1.0, 1e-3) << "U = " << u;
  }
}

TEST(DirectionalSpectrum, KPlaneIntegralEqualsOmegaIntegral) {
  // The Jacobian (d omega/d k)/k must carry the variance from omega to the
  // k-plane exactly: compare a 2D quadrature of F(kx, kz) with m0 = int S domega.
  std::vector<SpectrumDesc> cases;
  cases.push_back({.type = SpectrumType::pierson_moskowitz, .wind_speed_mps = 8});
  cases.push_back(
      {.type = SpectrumType::jonswap, .wind_speed_mps = 12, .fetch_km = 100, .spreading = Spreading::hasselmann});
  cases.push_back(
      {.type = SpectrumType::tma, .wind_speed_mps = 15, .fetch_km = 300, .depth_m = 8, .spreading = Spreading::cos2s});
  SpectrumDesc swell{.type = SpectrumType::jonswap, .wind_speed_mps = 6, .fetch_km = 20, .capillary = true};
  swell.swell = {.enabled = true, .height_m = 1.5, .period_s = 11, .direction_deg = 70, .spreading_s = 60};
  cases.push_back(swell);
  for (const SpectrumDesc& d : cases) {
    const double m0 = sea_state(d).m0_m2;
    ASSERT_GT(m0, 0);
    const double ratio = k_plane_integral(d) / m0;
    std::printf("  %-18s k-plane integral / omega integral = %.6f\n", to_string(d.type), ratio);
    EXPECT_NEAR(ratio, 1.0, 0.01) << to_string(d.type);
  }
}

TEST(DirectionalSpectrum, PointwiseIsSTimesDTimesJacobian) {
  // F(k, theta) = S(omega) D(theta) (d omega/d k) / k, checked at single k
  // for every measured spectrum and spreading, at finite depth (TMA takes a
  // shortcut through the known gravity k there), with and without capillarity.
  for (SpectrumType t : {SpectrumType::pierson_moskowitz, SpectrumType::jonswap, SpectrumType::tma})
    for (Spreading sp : {Spreading::cos2s, Spreading::donelan_banner, Spreading::hasselmann})
      for (bool cap : {false, true}) {
        const SpectrumDesc d{.type = t,
                             .wind_speed_mps = 11,
                             .wind_direction_deg = 110,  // compass: 20 deg from +x toward +z
                             .fetch_km = 40,
                             .depth_m = 6,
                             .spreading = sp,
                             .capillary = cap};
        const SpectrumEvaluator ev(d);
        for (double k : {0.05, 0.2, 1.0, 30.0}) {
          const double theta = 0.7;
          const double w = dispersion_omega(k, 6, cap);
          const double expected = frequency_spectrum(d, w) * directional_spreading(d, w, theta - 20 * kPi / 180) *
                                  dispersion_group_velocity(k, 6, cap) / k;
          const double got = ev.directional_spectrum_k(k * std::cos(theta), k * std::sin(theta));
          EXPECT_NEAR(got / expected, 1.0, 1e-9) << to_string(t) << " " << to_string(sp) << " k = " << k;
          EXPECT_EQ(got, directional_spectrum_k(d, k * std::cos(theta), k * std::sin(theta)));
        }
      }
}

TEST(DirectionalSpectrum, FreeFunctionsNeverReturnAStaleDesc) {
  // The free functions cache this thread's last evaluator: alternating descs,
  // or changing one field of the same object, must give fresh values.
  SpectrumDesc a{.wind_speed_mps = 10};
  const SpectrumDesc b{.wind_speed_mps = 12};
  const double fa = SpectrumEvaluator(a).directional_spectrum_k(0.3, 0.1);
  const double fb = SpectrumEvaluator(b).directional_spectrum_k(0.3, 0.1);
  ASSERT_NE(fa, fb);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(directional_spectrum_k(a, 0.3, 0.1), fa);
    EXPECT_EQ(directional_spectrum_k(b, 0.3, 0.1), fb);
  }
  a.spreading = Spreading::cos2s;
  EXPECT_EQ(directional_spectrum_k(a, 0.3, 0.1), SpectrumEvaluator(a).directional_spectrum_k(0.3, 0.1));
  EXPECT_NE(directional_spectrum_k(a, 0.3, 0.1), fa);
  // Threads with different descs at once: each gets its own values.
  std::vector<double> got(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&got, t] {
      const SpectrumDesc d{.wind_speed_mps = 6.0 + t};
      double last = 0;
      for (int i = 0; i < 2000; ++i) last = directional_spectrum_k(d, 0.5, 0.05 * (i % 3));
      got[static_cast<size_t>(t)] = last;
    });
  for (auto& th : threads) th.join();
  for (int t = 0; t < 4; ++t) {
    const SpectrumDesc d{.wind_speed_mps = 6.0 + t};
    EXPECT_EQ(got[static_cast<size_t>(t)], SpectrumEvaluator(d).directional_spectrum_k(0.5, 0.05 * (1999 % 3)));
  }
}

TEST(Jonswap, PeakEnhancementIsGamma) {
  // At omega_p, gamma^r = gamma: S / S(gamma = 1) = gamma.
  SpectrumDesc d{.type = SpectrumType::jonswap, .wind_speed_mps = 12, .fetch_km = 50, .jonswap_gamma = 3.3};
  SpectrumDesc flat = d;
  flat.jonswap_gamma = 1.0;
  const double wp = wind_sea_peak_omega(d);
  EXPECT_NEAR(frequency_spectrum(d, wp) / frequency_spectrum(flat, wp), 3.3, 1e-12);
  // Far from the peak the enhancement vanishes.
  EXPECT_NEAR(frequency_spectrum(d, 3 * wp) / frequency_spectrum(flat, 3 * wp), 1.0, 1e-9);
}

TEST(Tma, DepthFactorLimits) {
  // Kitaigorodskii's Phi: -> 1 in deep water, -> omega_h^2 / 2 in shallow water.
  for (double w : {0.5, 1.0, 3.0}) EXPECT_NEAR(tma_depth_factor(w, 5000.0), 1.0, 1e-9);
  const double d = 2.0, w = 0.05;  // omega_h = 0.0226
  const double wh = w * std::sqrt(d / kGravity);
  EXPECT_NEAR(tma_depth_factor(w, d) / (0.5 * wh * wh), 1.0, 1e-3);
  // Thompson & Vincent's (1983) piecewise fit stays within 0.06 of the exact
  // function, and neither exceeds 1.
  double worst = 0;
  for (double x = 0.05; x < 3.0; x += 0.01) {
    const double omega = x / std::sqrt(10.0 / kGravity);
    const double exact = tma_depth_factor(omega, 10.0);
    worst = std::max(worst, std::abs(exact - tma_depth_factor_thompson_vincent(omega, 10.0)));
    EXPECT_LE(exact, 1.0 + 1e-12);
  }
  EXPECT_LT(worst, 0.06);
}

TEST(Tma, LessThanJonswapInShallowWaterEqualInDeep) {
  SpectrumDesc j{.type = SpectrumType::jonswap, .wind_speed_mps = 15, .fetch_km = 200};
  SpectrumDesc t = j;
  t.type = SpectrumType::tma;
  double previous = 0;
  for (double depth : {3.0, 10.0, 30.0}) {
    t.depth_m = depth;
    const double ratio = sea_state(t).m0_m2 / sea_state(j).m0_m2;
    std::printf("  TMA/JONSWAP variance at depth %g m: %.4f\n", depth, ratio);
    EXPECT_LT(ratio, 0.95) << "depth " << depth;
    EXPECT_GT(ratio, previous) << "TMA variance must grow with depth";
    previous = ratio;
  }
  t.depth_m = 2000;
  EXPECT_NEAR(sea_state(t).m0_m2 / sea_state(j).m0_m2, 1.0, 1e-6);
}

TEST(Swell, HasItsOwnHeightPeriodAndDirection) {
  for (double gamma : {1.0, 3.3, 7.0, 15.0}) {
    SpectrumDesc d{.wind_speed_mps = 0};
    d.swell = {.enabled = true, .height_m = 2.0, .period_s = 14, .direction_deg = 45, .peak_gamma = gamma};
    const SeaState s = sea_state(d);
    EXPECT_NEAR(s.hs_m / 2.0, 1.0, 5e-3) << "gamma " << gamma;
    EXPECT_NEAR(s.peak_period_s / 14.0, 1.0, 0.01) << "gamma " << gamma;
  }
  // The swell's energy travels along its direction, spread by cos-2s.
  SpectrumDesc d{.wind_speed_mps = 0};
  d.swell = {.enabled = true, .height_m = 2.0, .period_s = 14, .direction_deg = 45};  // compass: north-east
  const double k = dispersion_k(2 * kPi / 14, d.depth_m);
  const double a = -45 * kPi / 180;  // the same direction from +x toward +z: (x, z) = (0.71, -0.71)
  const double along = directional_spectrum_k(d, k * std::cos(a), k * std::sin(a));
  const double side = directional_spectrum_k(d, k * std::cos(a + 0.5), k * std::sin(a + 0.5));
  EXPECT_NEAR(side / along, std::pow(std::cos(0.25), 80.0), 1e-9);
}

TEST(CalmSea, ZeroWindGivesZeroEnergyNeverNan) {
  for (SpectrumType t :
       {SpectrumType::phillips, SpectrumType::pierson_moskowitz, SpectrumType::jonswap, SpectrumType::tma})
    for (Spreading s : {Spreading::cos2s, Spreading::donelan_banner, Spreading::hasselmann})
      for (double u : {0.0, 1e-300, 1e-9}) {
        SpectrumDesc d{.type = t, .wind_speed_mps = u, .depth_m = 20, .spreading = s};
        ASSERT_TRUE(validate(d).ok());
        for (double k : {1e-6, 0.01, 1.0, 100.0}) {
          const double F = directional_spectrum_k(d, k, 0.3 * k);
          EXPECT_TRUE(std::isfinite(F) && F >= 0) << to_string(t) << " U = " << u;
          if (u == 0) {
            EXPECT_EQ(F, 0.0);
          }
          const double S = frequency_spectrum(d, k);
          EXPECT_TRUE(std::isfinite(S) && S >= 0);
          EXPECT_TRUE(std::isfinite(directional_spreading(d, k, 0.2)));
        }
        const SeaState st = sea_state(d);
        EXPECT_TRUE(std::isfinite(st.hs_m) && std::isfinite(st.mean_square_slope));
        if (u == 0) {
          EXPECT_EQ(st.hs_m, 0.0);
        }
      }
}

// validate(): each bad value gives spectrum.bad_parameter naming the field.
struct BadCase {
  const char* field;
  void (*apply)(SpectrumDesc&, double);
  std::vector<double> bad;
};

TEST(Validate, RejectsEachBadValueNamingTheField) {
  const double nan = std::nan(""), inf = INFINITY;
  const std::vector<BadCase> cases = {
      {"wind_speed_mps", [](SpectrumDesc& d, double v) { d.wind_speed_mps = v; }, {nan, inf, -1, 75.01, 1e6}},
      {"wind_direction_deg", [](SpectrumDesc& d, double v) { d.wind_direction_deg = v; }, {nan, -inf}},
      {"fetch_km", [](SpectrumDesc& d, double v) { d.fetch_km = v; }, {nan, 0, -5, 10001}},
      {"depth_m", [](SpectrumDesc& d, double v) { d.depth_m = v; }, {nan, 0, -1, 11001}},
      {"spreading_s", [](SpectrumDesc& d, double v) { d.spreading_s = v; }, {nan, 0, -2, 1e4}},
      {"jonswap_gamma", [](SpectrumDesc& d, double v) { d.jonswap_gamma = v; }, {nan, 0.99, 0, 21}},
      {"phillips_amplitude", [](SpectrumDesc& d, double v) { d.phillips_amplitude = v; }, {nan, -1e-3, 2}},
      {"small_wave_cutoff_m", [](SpectrumDesc& d, double v) { d.small_wave_cutoff_m = v; }, {nan, -0.1, 1e3}},
      {"against_wind_factor", [](SpectrumDesc& d, double v) { d.against_wind_factor = v; }, {nan, -0.1, 1.5}},
      {"swell.height_m",
       [](SpectrumDesc& d, double v) { d.swell.enabled = true, d.swell.height_m = v; },
       {nan, -1, 31}},
      {"swell.period_s",
       [](SpectrumDesc& d, double v) { d.swell.enabled = true, d.swell.period_s = v; },
       {nan, 0, 1, 41}},
      {"swell.direction_deg",
       [](SpectrumDesc& d, double v) { d.swell.enabled = true, d.swell.direction_deg = v; },
       {nan, inf}},
      {"swell.spreading_s",
       [](SpectrumDesc& d, double v) { d.swell.enabled = true, d.swell.spreading_s = v; },
       {nan, 0, -1, 2000}},
      {"swell.peak_gamma",
       [](SpectrumDesc& d, double v) { d.swell.enabled = true, d.swell.peak_gamma = v; },
       {nan, 0.5, 25}},
  };
  for (const BadCase& c : cases)
    for (double v : c.bad) {
      SpectrumDesc d;
      c.apply(d, v);
      const Result<void> r = validate(d);
      ASSERT_FALSE(r.ok()) << c.field << " = " << v;
      EXPECT_EQ(r.error().id, "spectrum.bad_parameter");
      EXPECT_EQ(r.error().message.rfind(std::string(c.field) + " = ", 0), 0u) << r.error().message;
      EXPECT_NE(r.error().message.find("valid range"), std::string::npos) << r.error().message;
    }
}

TEST(Validate, RejectsEnumValuesOutsideTheEnum) {
  SpectrumDesc d;
  d.type = static_cast<SpectrumType>(7);
  Result<void> r = validate(d);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().id, "spectrum.bad_parameter");
  EXPECT_EQ(r.error().message.rfind("type = 7", 0), 0u) << r.error().message;
  d = SpectrumDesc{};
  d.spreading = static_cast<Spreading>(-1);
  r = validate(d);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message.rfind("spreading = -1", 0), 0u) << r.error().message;
}

TEST(Validate, AcceptsDefaultsAndTheEdgesOfEachRange) {
  EXPECT_TRUE(validate(SpectrumDesc{}).ok());
  EXPECT_TRUE(validate(SpectrumDesc{.wind_speed_mps = 0}).ok());
  EXPECT_TRUE(validate(SpectrumDesc{.wind_speed_mps = 75, .fetch_km = 10000, .depth_m = 11000}).ok());
  EXPECT_TRUE(validate(SpectrumDesc{.jonswap_gamma = 1}).ok());
  // A disabled swell is not checked; an enabled one with defaults is valid.
  SpectrumDesc d;
  d.swell.height_m = std::nan("");
  EXPECT_TRUE(validate(d).ok());
  d.swell = {.enabled = true};
  EXPECT_TRUE(validate(d).ok());
  // The message carries the value and the range.
  const Result<void> r = validate(SpectrumDesc{.wind_speed_mps = -3});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("-3"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("[0, 75] m/s"), std::string::npos) << r.error().message;
}

}  // namespace
