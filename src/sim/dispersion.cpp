// Dispersion relation of linear surface waves, gravity and capillary, at
// finite depth: omega^2 = (g k + sigma/rho k^3) tanh(k d)
// (Lamb, Hydrodynamics 1932, sec. 228 (finite depth) and 267 (capillarity)).
// The thesis prints tan^-1; it is tanh (see shared/BRIEF.md).
#include <cassert>
#include <cmath>

#include "marea/spectrum.hpp"

namespace marea {
namespace {

constexpr double kCapillaryCoeff = kSurfaceTension / kWaterDensity;  // sigma/rho, m^3/s^2

// tanh(x) and sech^2(x) for x >= 0 without overflow: cosh(x) overflows past
// x ~ 710, so sech^2 is formed from e^{-2x}, which just underflows to 0.
struct TanhSech2 {
  double tanh;
  double sech2;
};
TanhSech2 tanh_sech2(double x) {
  const double e = std::exp(-2.0 * x);  // in (0, 1]
  const double t = (1.0 - e) / (1.0 + e);
  const double s = 4.0 * e / ((1.0 + e) * (1.0 + e));
  // For small x, (1 - e) loses digits; std::tanh is exact there.
  return {x < 0.5 ? std::tanh(x) : t, s};
}

}  // namespace

double dispersion_omega(double k, double depth_m, bool capillary) {
  assert(k >= 0 && depth_m > 0 && "dispersion_omega: k >= 0 and depth > 0 required");
  if (!(k > 0)) return 0.0;
  // Restoring force per unit wavenumber: gravity plus surface tension.
  const double restoring = kGravity * k + (capillary ? kCapillaryCoeff * k * k * k : 0.0);
  return std::sqrt(restoring * std::tanh(k * depth_m));
}

double dispersion_group_velocity(double k, double depth_m, bool capillary) {
  assert(k >= 0 && depth_m > 0 && "dispersion_group_velocity: k >= 0 and depth > 0 required");
  // Shallow-water limit at k = 0: omega ~ k sqrt(g d).
  if (!(k > 0)) return std::sqrt(kGravity * depth_m);
  const double s = capillary ? kCapillaryCoeff : 0.0;
  const double kd = k * depth_m;
  const auto [th, sech2] = tanh_sech2(kd);
  // omega^2 = R(k) T(k) with R = g k + s k^3, T = tanh(k d):
  // 2 omega omega' = R' T + R T' = (g + 3 s k^2) T + (g k + s k^3) d sech^2(k d).
  const double r = kGravity * k + s * k * k * k;
  const double dr = kGravity + 3.0 * s * k * k;
  const double omega = std::sqrt(r * th);
  // For tiny kd both terms are ~g kd and omega ~ k sqrt(g d): the ratio stays
  // finite; divide the numerator and omega by k first to keep it so.
  const double num_over_k = (dr * th + r * depth_m * sech2) / k;
  return num_over_k / (2.0 * omega / k);
}

double dispersion_phase_speed(double k, double depth_m, bool capillary) {
  if (!(k > 0)) return std::sqrt(kGravity * depth_m);
  return dispersion_omega(k, depth_m, capillary) / k;
}

double dispersion_k(double omega, double depth_m, bool capillary) {
  assert(depth_m > 0 && "dispersion_k: depth > 0 required");
  if (!(omega > 0)) return 0.0;
  // Initial guess, gravity only: Eckart's (1952) approximation
  // k d ~ k0 d / sqrt(tanh(k0 d)), k0 = omega^2 / g (deep water).
  const double k0 = omega * omega / kGravity;
  double k = k0 / std::sqrt(std::tanh(k0 * depth_m));
  // Bracket the root; omega(k) is strictly increasing, so expand the upper
  // end until it passes the target. Capillarity only makes k smaller.
  double lo = 0.0;
  double hi = k;
  while (dispersion_omega(hi, depth_m, capillary) < omega) {
    lo = hi;
    hi *= 2.0;
  }
  if (k > hi || k < lo) k = 0.5 * (lo + hi);
  // Safeguarded Newton on f(k) = omega(k) - omega, f' = c_g(k); fall back to
  // bisection whenever a step leaves the bracket.
  for (int iter = 0; iter < 100; ++iter) {
    const double f = dispersion_omega(k, depth_m, capillary) - omega;
    if (f == 0.0) return k;
    if (f > 0) {
      hi = k;
    } else {
      lo = k;
    }
    const double step = f / dispersion_group_velocity(k, depth_m, capillary);
    double next = k - step;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - k) <= 1e-14 * k) return next;
    k = next;
  }
  return k;
}

}  // namespace marea
