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

namespace detail {

double log_gamma(double x) {
  assert(x >= 0.5 && "log_gamma: x >= 0.5 required");
  // Lanczos (1964), coefficients for g = 7, n = 9 (as in Press et al.,
  // Numerical Recipes, and Godfrey's table):
  //   Gamma(x) = sqrt(2 pi) t^(x - 1/2) e^-t A(x),  t = x + g - 1/2.
  static constexpr double kG = 7.0;
  static constexpr double kCoeff[9] = {0.99999999999980993,  676.5203681218851,     -1259.1392167224028,
                                       771.32342877765313,   -176.61502916214059,   12.507343278686905,
                                       -0.13857109526572012, 9.9843695780195716e-6, 1.5056327351493116e-7};
  const double z = x - 1.0;
  double a = kCoeff[0];
  for (int i = 1; i < 9; ++i) a += kCoeff[i] / (z + i);
  const double t = z + kG + 0.5;
  return 0.5 * std::log(2.0 * kPi) + (z + 0.5) * std::log(t) - t + std::log(a);
}

double cos2s_log_norm(double s) { return log_gamma(s + 1.0) - log_gamma(s + 0.5) - std::log(2.0 * std::sqrt(kPi)); }

}  // namespace detail

double spreading_cos2s(double s, double theta) {
  assert(s >= 0 && "spreading_cos2s: s >= 0 required");
  // Longuet-Higgins, Cartwright & Smith (1963): D = N(s) cos^{2s}(theta/2).
  // Normalisation: int_{-pi}^{pi} cos^{2s}(theta/2) dtheta
  //   = 2 int_{-pi/2}^{pi/2} cos^{2s}(u) du = 2 sqrt(pi) Gamma(s+1/2) / Gamma(s+1),
  // evaluated in logs so that large s (narrow swell) cannot overflow.
  const double log_norm = detail::cos2s_log_norm(s);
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
  return detail::evaluator_for(desc).directional_spreading(omega, theta);
}

double swell_spreading(const SpectrumDesc& desc, double theta) {
  return detail::evaluator_for(desc).swell_spreading(theta);
}

}  // namespace marea
