// The JONSWAP peak's shape against published relations that do not come
// from the code's formula: Goda's (1988) fit of the spectrum's normalisation
// over gamma, DNV's normalising factor, and the peak widths sigma_a = 0.07,
// sigma_b = 0.09 of Hasselmann et al. (1973) measured as half-power points
// of the peak enhancement found by root finding on the spectrum itself.
#include <gtest/gtest.h>

#include <cmath>

#include "marea/spectrum.hpp"
#include "sim/spectrum_internal.hpp"

namespace marea {
namespace {

SpectrumDesc jonswap(double gamma) {
  return {.type = SpectrumType::jonswap, .wind_speed_mps = 12, .fetch_km = 50, .jonswap_gamma = gamma};
}

// m0 = int S(omega) d omega by composite Simpson on a fine grid, 0.3..12 omega_p
// (the omega^-5 tail beyond adds < 1e-5 of m0, the same for every gamma).
double m0(const SpectrumDesc& d) {
  const double wp = wind_sea_peak_omega(d);
  constexpr int kN = 20000;
  const double a = 0.3 * wp, b = 12.0 * wp, h = (b - a) / kN;
  double s = 0;
  for (int i = 0; i <= kN; ++i) {
    const double w = (i == 0 || i == kN) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    s += w * wind_sea_frequency_spectrum(d, a + i * h);
  }
  return s * h / 3.0;
}

// Goda (1988; also in Goda, Random Seas and Design of Maritime Structures,
// 2000, ch. 2): the JONSWAP spectrum written with Hs and Tp has the factor
//   beta_J = 0.0624 / (0.230 + 0.0336 gamma - 0.185 / (1.9 + gamma)) * (1.094 - 0.01915 ln gamma),
// the last factor converting Goda's H_1/3 into 4 sqrt(m0). Without it,
// 1 / (16 I(gamma)) = 0.0624 / (...), so I(gamma) / I(1) is the ratio of the
// denominators. The fit is for sigma_a = 0.07, sigma_b = 0.09 and
// 1 <= gamma <= 7; against a brute-force integral of the JONSWAP form it is
// within 0.35 % (at gamma = 2; 0.2 % at 3.3). Narrowing the peak to
// exp(-(x-1)^2 / sigma^2) moves I(3.3)/I(1) from 1.525 to 1.380.
double goda_energy_ratio(double gamma) {
  const auto den = [](double g) { return 0.230 + 0.0336 * g - 0.185 / (1.9 + g); };
  return den(gamma) / den(1.0);
}

TEST(JonswapPublished, EnergyOverGammaFollowsGoda) {
  // The wind sea's m0 at fixed alpha and omega_p grows with gamma as I(gamma).
  const double flat = m0(jonswap(1.0));
  for (double g : {2.0, 3.3, 5.0, 7.0}) {
    const double ratio = m0(jonswap(g)) / flat;
    EXPECT_NEAR(ratio / goda_energy_ratio(g), 1.0, 0.005) << "gamma " << g << ": " << ratio;
    // DNV-RP-C205 (2010), 3.5.5.2: S_J = A_gamma S_PM gamma^r with the
    // normalising factor A_gamma = 1 - 0.287 ln gamma, i.e. I(gamma)/I(1) =
    // 1 / A_gamma (a coarser fit: ~2 % at gamma = 7).
    EXPECT_NEAR(ratio * (1.0 - 0.287 * std::log(g)), 1.0, 0.02) << "gamma " << g;
  }
}

TEST(JonswapPublished, ShapeIntegralTableFollowsGoda) {
  // The table the swell is normalised with: I(1) = 1/5 in closed form
  // (int x^-5 exp(-5/4 x^-4) dx = 1/5), and Goda's ratio above it.
  EXPECT_NEAR(detail::jonswap_shape_integral(1.0), 0.2, 1e-6);
  for (double g : {1.5, 2.0, 3.3, 5.0, 7.0})
    EXPECT_NEAR(detail::jonswap_shape_integral(g) / 0.2 / goda_energy_ratio(g), 1.0, 0.005) << "gamma " << g;
}

// Where S(gamma) / S(gamma = 1) = sqrt(gamma) on one side of the peak
// (the enhancement is half its log-maximum), by bisection on the spectrum.
double half_enhancement(double side) {
  const double gamma = 3.3;
  const SpectrumDesc d = jonswap(gamma), flat = jonswap(1.0);
  const double wp = wind_sea_peak_omega(d);
  const auto excess = [&](double x) {
    return frequency_spectrum(d, x * wp) / frequency_spectrum(flat, x * wp) - std::sqrt(gamma);
  };
  double lo = 1.0, hi = 1.0 + side * 0.5;  // excess > 0 at the peak, < 0 far away
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (excess(mid) > 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(JonswapPublished, PeakWidthsAreHasselmannsSigmas) {
  // Hasselmann et al. (1973) fitted the peak enhancement as a Gaussian in
  // f with standard deviations sigma_a f_p = 0.07 f_p below the peak and
  // sigma_b f_p = 0.09 f_p above it; a Gaussian falls to half its log-height
  // sqrt(2 ln 2) sigma from its centre.
  const double k = std::sqrt(2.0 * std::log(2.0));
  EXPECT_NEAR((1.0 - half_enhancement(-1.0)) / k, 0.07, 1e-4);
  EXPECT_NEAR((half_enhancement(+1.0) - 1.0) / k, 0.09, 1e-4);
  // That is, at 0.918 and 1.106 f_p.
  EXPECT_NEAR(half_enhancement(-1.0), 0.9176, 5e-4);
  EXPECT_NEAR(half_enhancement(+1.0), 1.1060, 5e-4);
}

}  // namespace
}  // namespace marea
