// Directional spreading functions D(theta), each normalised so that the
// integral over theta in (-pi, pi] is 1, and the wind sea's choice of one.
#include <cassert>
#include <cmath>
#include <numbers>

#include "marea/spectrum.hpp"
#include "spectrum_internal.hpp"

namespace marea {
namespace {

constexpr double kPi = std::numbers::pi;

// Wrap an angle to [-pi, pi].
double wrap_angle(double theta) { return std::remainder(theta, 2.0 * kPi); }

}  // namespace

double spreading_cos2s(double s, double theta) {
  assert(s >= 0 && "spreading_cos2s: s >= 0 required");
  // Longuet-Higgins, Cartwright & Smith (1963): D = N(s) cos^{2s}(theta/2).
  // Normalisation: int_{-pi}^{pi} cos^{2s}(theta/2) dtheta
  //   = 2 int_{-pi/2}^{pi/2} cos^{2s}(u) du = 2 sqrt(pi) Gamma(s+1/2) / Gamma(s+1),
  // evaluated through lgamma so that large s (narrow swell) cannot overflow.
  const double log_norm = std::lgamma(s + 1.0) - std::lgamma(s + 0.5) - std::log(2.0 * std::sqrt(kPi));
  const double c = std::abs(std::cos(0.5 * wrap_angle(theta)));
  if (c == 0.0) return s == 0.0 ? std::exp(log_norm) : 0.0;
  return std::exp(log_norm + 2.0 * s * std::log(c));
}

double donelan_banner_beta(double r) {
  assert(r >= 0 && "donelan_banner_beta: omega/omega_p >= 0 required");
  // Donelan, Hamilton & Hui (1985), fitted for 0.56 < r < 1.6; the
  // low branch is extended below 0.56 (little energy there). Above 1.6 the
  // extension of Banner (1990), continuous with the middle branch at 1.6.
  if (r < 0.95) return 2.61 * std::pow(r, 1.3);
  if (r < 1.6) return 2.28 * std::pow(r, -1.3);
  const double epsilon = -0.4 + 0.8393 * std::exp(-0.567 * std::log(r * r));
  return std::pow(10.0, epsilon);
}

double spreading_donelan_banner(double r, double theta) {
  const double beta = donelan_banner_beta(r);
  const double t = wrap_angle(theta);
  // D = beta / (2 tanh(beta pi)) sech^2(beta theta); its integral over
  // (-pi, pi] is exactly 1. As beta -> 0 the prefactor -> 1/(2 pi).
  const double prefactor = beta < 1e-8 ? 1.0 / (2.0 * kPi) : beta / (2.0 * std::tanh(beta * kPi));
  const double ch = std::cosh(beta * t);  // beta |t| <= ~10: no overflow
  return prefactor / (ch * ch);
}

double hasselmann_s(double r, double u_over_cp) {
  assert(r >= 0 && "hasselmann_s: omega/omega_p >= 0 required");
  // Hasselmann, Dunckel & Ewing (1980), as used by Horvath (2015):
  //   s = 6.97 r^4.06                              r < 1
  //   s = 9.77 r^{-2.33 - 1.45 (U/c_p - 1.17)}     r >= 1
  if (r < 1.0) return 6.97 * std::pow(r, 4.06);
  const double mu = -2.33 - 1.45 * (u_over_cp - 1.17);
  return 9.77 * std::pow(r, mu);
}

double spreading_hasselmann(double r, double u_over_cp, double theta) {
  return spreading_cos2s(hasselmann_s(r, u_over_cp), theta);
}

double directional_spreading(const SpectrumDesc& desc, double omega, double theta) {
  return SpectrumEvaluator(desc).directional_spreading(omega, theta);
}

double swell_spreading(const SpectrumDesc& desc, double theta) {
  return SpectrumEvaluator(desc).swell_spreading(theta);
}

}  // namespace marea
