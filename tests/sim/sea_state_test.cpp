// Sea state from the spectra against the oceanographic relations they were
// fitted to: PM's Hs-wind law, JONSWAP's fetch laws, Cox & Munk's slopes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "marea/spectrum.hpp"

namespace {

using namespace marea;
constexpr double kPi = std::numbers::pi;

TEST(SeaState, PiersonMoskowitzHsFollowsTheWindLaw) {
  // Pierson & Moskowitz (1964): fully developed Hs = 0.21 U19.5^2 / g
  // (Stewart, Introduction to Physical Oceanography, ch. 16; U19.5 = 1.026 U10).
  // The closed form of the spectrum gives 2 sqrt(alpha/beta) = 0.2092.
  for (double u = 5; u <= 25; u += 2.5) {
    const SeaState s = sea_state({.type = SpectrumType::pierson_moskowitz, .wind_speed_mps = u});
    const double u195 = 1.026 * u;
    const double law = 0.21 * u195 * u195 / kGravity;
    std::printf("  PM U10 = %4.1f m/s: Hs = %6.3f m (law %6.3f, ratio %.4f), Tp = %6.3f s\n", u, s.hs_m, law,
                s.hs_m / law, s.peak_period_s);
    EXPECT_NEAR(s.hs_m / law, 1.0, 0.05) << "U10 = " << u;
    // The quadrature itself: within 1e-4 of the closed form 0.2092.
    EXPECT_NEAR(s.hs_m / (2 * std::sqrt(8.1e-3 / 0.74) * u195 * u195 / kGravity), 1.0, 1e-4);
    // Peak: omega_p = 0.855 g / U10 (= 0.877 g / U19.5); deep-water wavelength g Tp^2 / (2 pi).
    EXPECT_NEAR(s.peak_period_s / (2 * kPi / (0.855 * kGravity / u)), 1.0, 0.01) << "U10 = " << u;
    EXPECT_NEAR(s.peak_wavelength_m / (kGravity * s.peak_period_s * s.peak_period_s / (2 * kPi)), 1.0, 1e-3);
    // Mean period, closed form: Tm01 = 2 pi / (omega0 beta^(1/4) Gamma(3/4)), omega0 = g / U19.5.
    const double tm01 = 2 * kPi / (kGravity / u195 * std::pow(0.74, 0.25) * std::tgamma(0.75));
    EXPECT_NEAR(s.mean_period_s / tm01, 1.0, 5e-3) << "U10 = " << u;
  }
}

TEST(SeaState, JonswapPeakPeriodFollowsItsFetchRelation) {
  // Hasselmann et al. (1973): omega_p = 22 (g^2 / (U10 F))^(1/3), measured
  // here as the maximum of the numerically sampled spectrum.
  for (double u : {5.0, 10.0, 20.0})
    for (double fetch_km : {2.0, 10.0, 50.0}) {
      const SeaState s = sea_state({.type = SpectrumType::jonswap, .wind_speed_mps = u, .fetch_km = fetch_km});
      const double omega_p = 22 * std::cbrt(kGravity * kGravity / (u * fetch_km * 1000));
      const double fetch_dimless = kGravity * fetch_km * 1000 / (u * u);
      if (fetch_dimless > 1.7e4) continue;  // beyond the fully developed cap
      EXPECT_NEAR(s.peak_period_s / (2 * kPi / omega_p), 1.0, 0.01) << "U = " << u << " F = " << fetch_km;
    }
}

TEST(SeaState, JonswapHsFollowsTheFetchLawForShortFetches) {
  // Hasselmann et al. (1973), fetch law of the dimensionless energy:
  // g^2 m0 / U10^4 = 1.6e-7 g F / U10^2, i.e. Hs = 4 sqrt(m0) = 1.6e-3 U10 sqrt(F / g)
  // (the constant 1.6e-3 is 4 sqrt(1.6e-7); the CERC Shore Protection Manual 1984 uses it too).
  // The spectral parameters alpha ~ x^-0.22 and omega_p ~ x^-1/3 imply
  // m0 ~ x^1.11 instead of x^1: the two fits agree within 10% only for
  // short fetches, x = g F / U10^2 up to ~350 (measured: 0.95 at x = 30, 1.02 at
  // 100, 1.06 at 200, 1.08 at 300, 1.10 at 400; 1.16 at 1e3, 1.32 at 1e4).
  for (double u : {8.0, 12.0, 20.0})
    for (double fetch_dimless : {30.0, 100.0, 200.0, 300.0}) {
      const double fetch_m = fetch_dimless * u * u / kGravity;
      const SeaState s = sea_state({.type = SpectrumType::jonswap, .wind_speed_mps = u, .fetch_km = fetch_m / 1000});
      const double law = 1.6e-3 * u * std::sqrt(fetch_m / kGravity);
      std::printf("  JONSWAP U10 = %4.1f m/s, gF/U^2 = %5.0f (F = %6.2f km): Hs = %.3f m, law %.3f m, ratio %.3f\n", u,
                  fetch_dimless, fetch_m / 1000, s.hs_m, law, s.hs_m / law);
      EXPECT_NEAR(s.hs_m / law, 1.0, 0.10) << "U = " << u << " gF/U^2 = " << fetch_dimless;
    }
  // The growth exponent of Hs with fetch is 1.11 / 2 in the spectral form.
  const auto hs = [](double fetch_km) {
    return sea_state({.type = SpectrumType::jonswap, .wind_speed_mps = 10, .fetch_km = fetch_km}).hs_m;
  };
  EXPECT_NEAR(std::log(hs(10.0) / hs(1.0)) / std::log(10.0), (4.0 / 3.0 - 0.22) / 2, 0.01);
}

TEST(SeaState, JonswapIsCappedAtTheFullyDevelopedSea) {
  // Past g F / U10^2 = (22 / 0.855)^3 = 1.7e4 the sea stops growing: the
  // peak period is PM's and Hs no longer depends on the fetch.
  const SeaState pm = sea_state({.type = SpectrumType::pierson_moskowitz, .wind_speed_mps = 10});
  const SeaState a = sea_state({.type = SpectrumType::jonswap, .wind_speed_mps = 10, .fetch_km = 2000});
  const SeaState b = sea_state({.type = SpectrumType::jonswap, .wind_speed_mps = 10, .fetch_km = 10000});
  EXPECT_NEAR(a.peak_period_s / pm.peak_period_s, 1.0, 0.01);
  EXPECT_DOUBLE_EQ(a.hs_m, b.hs_m);
  std::printf("  fully developed U10 = 10: JONSWAP(gamma 3.3) Hs = %.3f m, PM Hs = %.3f m\n", a.hs_m, pm.hs_m);
}

TEST(SeaState, MeanSquareSlopeAgainstCoxMunk) {
  // Cox & Munk (1954), clean sea: mss = 0.003 + 5.12e-3 U12.5. Our mss is
  // integrated over the band a simulation resolves, waves longer than 1 cm
  // (k_max = 628 rad/m). Measured ratio to Cox & Munk for PM + Donelan-Banner:
  // 1.37 at 3 m/s, 1.02 at 5, 0.64 at 10, 0.48 at 15, 0.38 at 20 m/s. Why: PM's omega^-5 tail
  // (k^-3 in k) gives mss ~ alpha ln(k_max / k_p), which grows only
  // logarithmically with U, while the sun glitter saw the gravity-capillary
  // waves shorter than 1 cm, whose slopes grow with the wind (they need a
  // short-wave spectrum such as Elfouhaily et al. 1997, which marea does not
  // model). At 3 m/s Cox & Munk's 0.003 intercept (their fit's floor) is
  // the larger term. The test bounds the ratio and its trend.
  double previous_mss = 0, previous_ratio = 2;
  for (double u : {3.0, 5.0, 10.0, 15.0, 20.0}) {
    const SeaState s = sea_state({.type = SpectrumType::pierson_moskowitz, .wind_speed_mps = u});
    const double cm = cox_munk_mean_square_slope(u);
    const double ratio = s.mean_square_slope / cm;
    std::printf(
        "  PM U10 = %4.1f: mss (k < 628 rad/m) = %.4f, Cox-Munk %.4f, ratio %.2f; up/cross %.2f (Cox-Munk %.2f)\n", u,
        s.mean_square_slope, cm, ratio, s.mss_upwind / s.mss_crosswind, 3.16e-3 * u / (0.003 + 1.92e-3 * u));
    EXPECT_GT(ratio, 0.3) << "U = " << u;
    EXPECT_LT(ratio, 1.5) << "U = " << u;
    EXPECT_GT(s.mean_square_slope, previous_mss) << "mss must grow with the wind";
    EXPECT_LT(ratio, previous_ratio) << "the unresolved share grows with the wind";
    // Slopes are larger along the wind than across it, as Cox & Munk saw;
    // their ratio is 1.2..1.6 over these winds, ours 1.1..1.2.
    EXPECT_GT(s.mss_upwind / s.mss_crosswind, 1.05);
    EXPECT_LT(s.mss_upwind / s.mss_crosswind, 2.0);
    previous_mss = s.mean_square_slope;
    previous_ratio = ratio;
  }
  // Resolving shorter waves adds slope variance.
  const SpectrumDesc d{.type = SpectrumType::pierson_moskowitz, .wind_speed_mps = 10};
  EXPECT_GT(sea_state(d, 2 * kPi / 0.001).mean_square_slope, 1.1 * sea_state(d, 2 * kPi / 0.01).mean_square_slope);
}

TEST(SeaState, SlopeComponentsFromTheThetaQuadrature) {
  // For cos-2s, int D cos^2(theta) = (1 + s(s-1)/((s+1)(s+2))) / 2 exactly
  // (Longuet-Higgins et al. 1963): check the periodic theta quadrature.
  for (double s : {2.0, 10.0, 40.0}) {
    const SeaState st = sea_state(
        {.type = SpectrumType::jonswap, .wind_speed_mps = 12, .spreading = Spreading::cos2s, .spreading_s = s});
    const double expected = 0.5 * (1 + s * (s - 1) / ((s + 1) * (s + 2)));
    EXPECT_NEAR(st.mss_upwind / st.mean_square_slope, expected, 1e-6) << "s = " << s;
    EXPECT_NEAR((st.mss_upwind + st.mss_crosswind) / st.mean_square_slope, 1.0, 1e-12);
  }
  // A swell crossing at 90 degrees adds to the crosswind slopes only.
  SpectrumDesc d{.type = SpectrumType::jonswap, .wind_speed_mps = 12, .spreading = Spreading::cos2s};
  d.wind_direction_deg = 90;  // toward +x
  const SeaState base = sea_state(d);
  d.swell = {.enabled = true, .height_m = 3, .period_s = 10, .direction_deg = 180, .spreading_s = 1000};  // toward +z
  const SeaState crossed = sea_state(d);
  EXPECT_GT(crossed.mss_crosswind - base.mss_crosswind, 50 * (crossed.mss_upwind - base.mss_upwind));
}

TEST(SeaState, FiniteDepthShortensThePeakWavelength) {
  SpectrumDesc d{.type = SpectrumType::tma, .wind_speed_mps = 12, .fetch_km = 100, .depth_m = 5};
  const SeaState shallow = sea_state(d);
  d.depth_m = 5000;
  const SeaState deep = sea_state(d);
  EXPECT_LT(shallow.peak_wavelength_m, 0.8 * deep.peak_wavelength_m);
  EXPECT_LT(shallow.hs_m, deep.hs_m);
  // Deep: lambda = g Tp^2 / (2 pi); shallow: lambda = 2 pi / k(omega_p, d).
  EXPECT_NEAR(deep.peak_wavelength_m / (kGravity * deep.peak_period_s * deep.peak_period_s / (2 * kPi)), 1.0, 1e-3);
  EXPECT_NEAR(shallow.peak_wavelength_m / (2 * kPi / dispersion_k(2 * kPi / shallow.peak_period_s, 5.0)), 1.0, 1e-9);
}

}  // namespace
