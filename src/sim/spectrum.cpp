// Wind-sea and swell spectra: Phillips (thesis Eq. 7-10, Tessendorf 2001
// Eq. 40-42), Pierson-Moskowitz (1964), JONSWAP (Hasselmann et al. 1973),
// TMA (Bouws et al. 1985), and the directional k-spectrum built from them.
#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>

#include "marea/spectrum.hpp"
#include "spectrum_internal.hpp"

namespace marea {

using detail::kPi;

const char* to_string(SpectrumType t) {
  switch (t) {
    case SpectrumType::phillips:
      return "phillips";
    case SpectrumType::pierson_moskowitz:
      return "pierson-moskowitz";
    case SpectrumType::jonswap:
      return "jonswap";
    case SpectrumType::tma:
      return "tma";
  }
  return "?";
}

const char* to_string(Spreading s) {
  switch (s) {
    case Spreading::cos2s:
      return "cos2s";
    case Spreading::donelan_banner:
      return "donelan-banner";
    case Spreading::hasselmann:
      return "hasselmann";
  }
  return "?";
}

namespace detail {

double jonswap_shape(double x, double gamma) {
  if (!(x > 0)) return 0.0;
  // Hasselmann et al. (1973) Eq. 2.4 with alpha g^2 = 1 and omega_p = 1:
  //   x^-5 exp(-5/4 x^-4) gamma^{exp(-(x-1)^2 / (2 sigma^2))}.
  const double sigma = x <= 1.0 ? kJonswapSigmaBelow : kJonswapSigmaAbove;
  const double r = std::exp(-(x - 1.0) * (x - 1.0) / (2.0 * sigma * sigma));
  // In log form so that x^4 underflowing (a vanishing wind pushes omega_p
  // to ~1e300) gives exp(-inf) = 0, not 0/0.
  const double x4 = x * x * x * x;
  return std::exp(-1.25 / x4 - 5.0 * std::log(x)) * std::pow(gamma, r);
}

namespace {

// I(gamma) by composite Simpson in ln x over [0.3, 30] (the shape is < 1e-50
// below 0.3), plus the analytic tail int_30^inf x^-5 dx = 30^-4 / 4 where
// gamma^r = 1. 2000 intervals: ~30 points across the 0.07-wide peak.
double integrate_shape(double gamma) {
  constexpr int kIntervals = 2000;
  const double a = std::log(0.3);
  const double b = std::log(30.0);
  const double h = (b - a) / kIntervals;
  double sum = 0.0;
  for (int i = 0; i <= kIntervals; ++i) {
    const double x = std::exp(a + i * h);
    const double w = (i == 0 || i == kIntervals) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    sum += w * jonswap_shape(x, gamma) * x;  // dx = x d(ln x)
  }
  return sum * h / 3.0 + std::pow(30.0, -4.0) / 4.0;
}

constexpr double kGammaMin = 1.0;
constexpr double kGammaMax = 20.0;
constexpr double kGammaStep = 0.05;
constexpr int kGammaEntries = 381;  // (20 - 1) / 0.05 + 1

}  // namespace

double jonswap_shape_integral(double gamma) {
  assert(gamma >= kGammaMin && gamma <= kGammaMax && "jonswap_shape_integral: gamma in [1, 20]");
  // Built once; a function-local static is initialised thread-safely.
  static const std::array<double, kGammaEntries> table = [] {
    std::array<double, kGammaEntries> t{};
    for (int i = 0; i < kGammaEntries; ++i) t[static_cast<size_t>(i)] = integrate_shape(kGammaMin + i * kGammaStep);
    return t;
  }();
  // Linear interpolation: I is smooth and nearly linear in gamma; the error
  // at a step of 0.05 is below 1e-5 relative.
  const double u = (std::clamp(gamma, kGammaMin, kGammaMax) - kGammaMin) / kGammaStep;
  const int i = std::min(static_cast<int>(u), kGammaEntries - 2);
  const double f = u - i;
  return (1.0 - f) * table[static_cast<size_t>(i)] + f * table[static_cast<size_t>(i + 1)];
}

}  // namespace detail

namespace {

// Length scale of the largest Phillips waves, L = V^2 / g (Tessendorf Eq. 40).
double phillips_length(const SpectrumDesc& d) { return d.wind_speed_mps * d.wind_speed_mps / kGravity; }
double phillips_cutoff(const SpectrumDesc& d) {
  return d.small_wave_cutoff_m > 0 ? d.small_wave_cutoff_m : 1e-3 * phillips_length(d);
}

// Omnidirectional Phillips k-spectrum, m^3: k int F(k, theta) dtheta
// = A exp(-1/(kL)^2) k^-3 exp(-k^2 l^2) (pi/2)(1 + f).
double phillips_omni_k(const SpectrumDesc& d, double k) {
  const double L = phillips_length(d);
  if (!(L > 0) || !(k > 0)) return 0.0;
  const double l = phillips_cutoff(d);
  const double kl = k * L;
  return d.phillips_amplitude * std::exp(-1.0 / (kl * kl)) / (k * k * k) * std::exp(-k * k * l * l) * 0.5 * kPi *
         (1.0 + d.against_wind_factor);
}

// Pierson & Moskowitz (1964): S = alpha g^2 omega^-5 exp(-beta (g/(U19.5 omega))^4),
// alpha = 8.1e-3, beta = 0.74, U19.5 = 1.026 U10.
double pierson_moskowitz(double u10, double omega) {
  if (!(u10 > 0) || !(omega > 0)) return 0.0;
  const double omega0 = kGravity / (detail::kU195OverU10 * u10);
  const double q = omega0 / omega;
  const double q2 = q * q;
  const double w2 = omega * omega;
  return detail::kPmAlpha * kGravity * kGravity / (w2 * w2 * omega) * std::exp(-detail::kPmBeta * q2 * q2);
}

struct JonswapParams {
  double alpha;
  double omega_p;
};
// Hasselmann et al. (1973), Eq. 2.5-2.6 (fit to the JONSWAP data):
//   alpha = 0.076 (U10^2 / (F g))^0.22,  omega_p = 22 (g^2 / (U10 F))^(1/3),
// in the dimensionless fetch x = g F / U10^2, capped at the fully developed
// (PM) limit where omega_p reaches 0.855 g/U10.
JonswapParams jonswap_params(const SpectrumDesc& d) {
  const double u = d.wind_speed_mps;
  const double fetch_m = d.fetch_km * 1000.0;
  const double x = std::min(kGravity * fetch_m / (u * u), detail::kJonswapFullyDevelopedFetch);
  return {0.076 * std::pow(x, -0.22), 22.0 * kGravity / u * std::pow(x, -1.0 / 3.0)};
}

double jonswap(const SpectrumDesc& d, double omega) {
  if (!(d.wind_speed_mps > 0) || !(omega > 0)) return 0.0;
  const auto [alpha, omega_p] = jonswap_params(d);
  // alpha g^2 omega^-5 ... = alpha g^2 omega_p^-5 shape(omega / omega_p).
  const double wp2 = omega_p * omega_p;
  return alpha * kGravity * kGravity / (wp2 * wp2 * omega_p) * detail::jonswap_shape(omega / omega_p, d.jonswap_gamma);
}

}  // namespace

double tma_depth_factor(double omega, double depth_m) {
  if (!(omega > 0)) return 0.0;
  // Kitaigorodskii et al. (1975), as used by Bouws et al. (1985):
  //   Phi = [k^-3 dk/domega]_depth / [k^-3 dk/domega]_deep,
  // deep: k = omega^2/g, k^-3 dk/domega = 2 g^2 / omega^5, so
  //   Phi = omega^5 / (2 g^2 k^3 c_g)   (gravity waves only).
  const double k = dispersion_k(omega, depth_m, false);
  const double cg = dispersion_group_velocity(k, depth_m, false);
  const double w2 = omega * omega;
  return w2 * w2 * omega / (2.0 * kGravity * kGravity * k * k * k * cg);
}

double tma_depth_factor_thompson_vincent(double omega, double depth_m) {
  // Thompson & Vincent (1983): piecewise in omega_h = omega sqrt(d/g).
  const double wh = omega * std::sqrt(depth_m / kGravity);
  if (wh <= 1.0) return 0.5 * wh * wh;
  if (wh <= 2.0) return 1.0 - 0.5 * (2.0 - wh) * (2.0 - wh);
  return 1.0;
}

double wind_sea_peak_omega(const SpectrumDesc& d) {
  if (!(d.wind_speed_mps > 0)) return 0.0;
  switch (d.type) {
    case SpectrumType::phillips: {
      // d/dk [exp(-1/(kL)^2) k^-3] = 0 at k = sqrt(2/3) / L.
      const double k = std::sqrt(2.0 / 3.0) / phillips_length(d);
      return dispersion_omega(k, d.depth_m, d.capillary);
    }
    case SpectrumType::pierson_moskowitz:
      // dS/domega = 0 at omega = (4 beta / 5)^(1/4) g / U19.5.
      return std::pow(0.8 * detail::kPmBeta, 0.25) * kGravity / (detail::kU195OverU10 * d.wind_speed_mps);
    case SpectrumType::jonswap:
    case SpectrumType::tma:
      return jonswap_params(d).omega_p;
  }
  return 0.0;
}

double wind_sea_frequency_spectrum(const SpectrumDesc& d, double omega) {
  if (!(omega > 0) || !(d.wind_speed_mps > 0)) return 0.0;
  switch (d.type) {
    case SpectrumType::phillips: {
      // S(omega) domega = F_omni(k) dk  =>  S = F_omni(k(omega)) / c_g.
      const double k = dispersion_k(omega, d.depth_m, d.capillary);
      const double cg = dispersion_group_velocity(k, d.depth_m, d.capillary);
      return phillips_omni_k(d, k) / cg;
    }
    case SpectrumType::pierson_moskowitz:
      return pierson_moskowitz(d.wind_speed_mps, omega);
    case SpectrumType::jonswap:
      return jonswap(d, omega);
    case SpectrumType::tma:
      return jonswap(d, omega) * tma_depth_factor(omega, d.depth_m);
  }
  return 0.0;
}

double swell_frequency_spectrum(const SpectrumDesc& d, double omega) {
  const SwellDesc& s = d.swell;
  if (!s.enabled || !(s.height_m > 0) || !(omega > 0)) return 0.0;
  // JONSWAP shape around omega_s = 2 pi / Tp, scaled so that its integral is
  // m0 = (Hs / 4)^2:  S = m0 / (omega_s I(gamma)) shape(omega / omega_s).
  const double omega_s = 2.0 * kPi / s.period_s;
  const double m0 = s.height_m * s.height_m / 16.0;
  return m0 / (omega_s * detail::jonswap_shape_integral(s.peak_gamma)) *
         detail::jonswap_shape(omega / omega_s, s.peak_gamma);
}

double frequency_spectrum(const SpectrumDesc& d, double omega) {
  return wind_sea_frequency_spectrum(d, omega) + swell_frequency_spectrum(d, omega);
}

double directional_spectrum_k(const SpectrumDesc& d, double kx, double kz) {
  const double k = std::hypot(kx, kz);
  if (!(k > 0)) return 0.0;
  const double theta = std::atan2(kz, kx);
  const double theta_wind = theta - d.wind_direction_deg * detail::kDegToRad;
  double F = 0.0;
  if (d.type == SpectrumType::phillips) {
    // Phillips directly in k (thesis Eq. 7-10):
    //   A exp(-1/(kL)^2) / k^4 |k^.w^|^2 exp(-k^2 l^2), times f against the wind.
    const double L = phillips_length(d);
    if (L > 0) {
      const double c = std::cos(theta_wind);
      const double l = phillips_cutoff(d);
      const double kL = k * L;
      const double k2 = k * k;
      F = d.phillips_amplitude * std::exp(-1.0 / (kL * kL)) / (k2 * k2) * c * c * std::exp(-k2 * l * l) *
          (c < 0.0 ? d.against_wind_factor : 1.0);
    }
  }
  // Measured spectra: F(k, theta) = S(omega) D(theta) (d omega / d k) / k,
  // the 1/k from the area element k dk dtheta.
  const double omega = dispersion_omega(k, d.depth_m, d.capillary);
  const double jacobian = dispersion_group_velocity(k, d.depth_m, d.capillary) / k;
  if (d.type != SpectrumType::phillips) {
    const double S = wind_sea_frequency_spectrum(d, omega);
    if (S > 0) F += S * directional_spreading(d, omega, theta_wind) * jacobian;
  }
  const double Ss = swell_frequency_spectrum(d, omega);
  if (Ss > 0) {
    const double theta_swell = theta - d.swell.direction_deg * detail::kDegToRad;
    F += Ss * swell_spreading(d, theta_swell) * jacobian;
  }
  return F;
}

}  // namespace marea
