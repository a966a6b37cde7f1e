// Preetham, Shirley & Smits 1999, "A Practical Analytic Model for Daylight".
// Equation numbers refer to the paper; coefficients from its Appendix A.2.
#include "marea/sky_model.hpp"

#include "marea/atmosphere_sky.hpp"
#include "sky_irradiance.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace marea {
namespace {

constexpr double kPi = std::numbers::pi;

// Perez et al. 1993 luminance distribution (paper Eq. 3):
// F(theta, gamma) = (1 + A e^(B / cos theta)) (1 + C e^(D gamma) + E cos^2 gamma).
double perez(double cos_theta, double gamma, double A, double B, double C, double D, double E) {
  const double ct = std::max(cos_theta, 0.01);  // the fit diverges exactly at the horizon
  const double cg = std::cos(gamma);
  return (1.0 + A * std::exp(B / ct)) * (1.0 + C * std::exp(D * gamma) + E * cg * cg);
}

}  // namespace

const char* to_string(SkyKind k) { return k == SkyKind::preetham ? "preetham" : "physical"; }

std::optional<SkyKind> sky_kind_from_string(std::string_view name) {
  if (name == "physical") return SkyKind::physical;
  if (name == "preetham") return SkyKind::preetham;
  return std::nullopt;
}

glm::dvec3 limb_darkening(const SunDisc& disc, double mu) {
  const double m = std::clamp(mu, 0.0, 1.0);
  glm::dvec3 r;
  for (int c = 0; c < 3; ++c) r[c] = 1.0 - disc.limb_u[c] * (1.0 - std::pow(m, disc.limb_alpha[c]));
  return r;
}

std::unique_ptr<SkyModel> make_sky_model(const SkyModelDesc& desc, const SkyModel* previous) {
  if (desc.kind == SkyKind::preetham) return std::make_unique<PreethamSky>(desc);
  return std::make_unique<AtmosphereSky>(desc, dynamic_cast<const AtmosphereSky*>(previous));
}

glm::dvec3 sun_direction(double elevation_deg, double azimuth_deg) {
  const double el = elevation_deg * kPi / 180.0, az = azimuth_deg * kPi / 180.0;
  return {std::sin(az) * std::cos(el), std::sin(el), -std::cos(az) * std::cos(el)};
}

glm::dvec3 xyY_to_linear_srgb(double x, double y, double Y) {
  if (y <= 1e-9) return glm::dvec3(0);
  const double X = x / y * Y, Z = (1.0 - x - y) / y * Y;
  return {3.2406 * X - 1.5372 * Y - 0.4986 * Z, -0.9689 * X + 1.8758 * Y + 0.0415 * Z,
          0.0557 * X - 0.2040 * Y + 1.0570 * Z};
}

PreethamSky::PreethamSky(const SkyModelDesc& desc) : desc_(desc) {
  // Clamp to the model's domain (NaN becomes the default).
  auto clamp_or = [](double v, double lo, double hi, double fallback) {
    return std::isfinite(v) ? std::clamp(v, lo, hi) : fallback;
  };
  desc_.sun_elevation_deg = clamp_or(desc.sun_elevation_deg, -10.0, 90.0, 18.0);
  desc_.sun_azimuth_deg = std::isfinite(desc.sun_azimuth_deg) ? desc.sun_azimuth_deg : 200.0;
  desc_.turbidity = clamp_or(desc.turbidity, 1.7, 10.0, 3.0);
  desc_.ground_albedo = clamp_or(desc.ground_albedo, 0.0, 1.0, 0.2);
  sun_ = marea::sun_direction(desc_.sun_elevation_deg, desc_.sun_azimuth_deg);

  const double T = desc_.turbidity;
  // The fit holds for the sun above the horizon: evaluate the sky with the
  // sun at most on the horizon, and dim it below (not physics, see header).
  const double elev = std::max(desc_.sun_elevation_deg, 0.0);
  const double theta_s = (90.0 - elev) * kPi / 180.0;  // solar zenith angle
  k_.dim = desc_.sun_elevation_deg < 0 ? std::exp(desc_.sun_elevation_deg / 2.0) : 1.0;

  // Perez coefficients as linear functions of turbidity (Appendix A.2).
  k_.A = {0.1787 * T - 1.4630, -0.0193 * T - 0.2592, -0.0167 * T - 0.2608};
  k_.B = {-0.3554 * T + 0.4275, -0.0665 * T + 0.0008, -0.0950 * T + 0.0092};
  k_.C = {-0.0227 * T + 5.3251, -0.0004 * T + 0.2125, -0.0079 * T + 0.2102};
  k_.D = {0.1206 * T - 2.5771, -0.0641 * T - 0.8989, -0.0441 * T - 1.6537};
  k_.E = {-0.0670 * T + 0.3703, -0.0033 * T + 0.0452, -0.0109 * T + 0.0529};

  // Zenith luminance, kcd/m^2 (Appendix A.2): chi = (4/9 - T/120)(pi - 2 theta_s).
  const double chi = (4.0 / 9.0 - T / 120.0) * (kPi - 2.0 * theta_s);
  const double Yz = (4.0453 * T - 4.9710) * std::tan(chi) - 0.2155 * T + 2.4192;
  // Zenith chromaticity: [T^2 T 1] M [theta^3 theta^2 theta 1]^T.
  const double t1 = theta_s, t2 = t1 * t1, t3 = t2 * t1, T2 = T * T;
  const double xz = (0.00166 * t3 - 0.00375 * t2 + 0.00209 * t1) * T2 +
                    (-0.02903 * t3 + 0.06377 * t2 - 0.03202 * t1 + 0.00394) * T +
                    (0.11693 * t3 - 0.21196 * t2 + 0.06052 * t1 + 0.25886);
  const double yz = (0.00275 * t3 - 0.00610 * t2 + 0.00317 * t1) * T2 +
                    (-0.04214 * t3 + 0.08970 * t2 - 0.04153 * t1 + 0.00516) * T +
                    (0.15346 * t3 - 0.26756 * t2 + 0.06670 * t1 + 0.26688);
  k_.zenith = {std::max(Yz, 0.0), xz, yz};
  for (int c = 0; c < 3; ++c)
    k_.inv_norm[c] = 1.0 / perez(1.0, theta_s, k_.A[c], k_.B[c], k_.C[c], k_.D[c], k_.E[c]);

  // Sun colour after the atmosphere. Relative optical air mass, Kasten &
  // Young 1989: m = 1 / (cos z + 0.50572 (96.07995 - z)^-1.6364), z in deg.
  const double z_deg = 90.0 - std::max(desc_.sun_elevation_deg, -1.0);
  const double m = 1.0 / (std::cos(z_deg * kPi / 180.0) + 0.50572 * std::pow(96.07995 - z_deg, -1.6364));
  // Optical depths at the sRGB primaries' dominant wavelengths (680, 550,
  // 440 nm): Rayleigh tau = 0.008569 l^-4 (1 + 0.0113 l^-2 + 0.00013 l^-4), l
  // in um (Hansen & Travis 1974); aerosol tau = beta l^-1.3 (Angstrom), with
  // beta = 0.04608 T - 0.04586 (Preetham et al., Appendix A.3).
  const double lambda_um[3] = {0.680, 0.550, 0.440};
  const double beta = 0.04608 * T - 0.04586;
  // Extraterrestrial illuminance ~128 klux (Gueymard 2004 solar constant x 93 lm/W),
  // split equally: the sun is close to white (D65-ish) above the atmosphere.
  constexpr double kSunExtraterrestrial_klux = 128.0;
  for (int c = 0; c < 3; ++c) {
    const double l = lambda_um[c], l2 = l * l, l4 = l2 * l2;
    const double tau_r = 0.008569 / l4 * (1.0 + 0.0113 / l2 + 0.00013 / l4);
    const double tau_a = beta * std::pow(l, -1.3);
    sun_irradiance_[c] = kSunExtraterrestrial_klux * std::exp(-m * (tau_r + tau_a)) * k_.dim;
  }

  sky_irradiance_ = detail::horizontal_sky_irradiance([this](const glm::dvec3& d) { return sky_radiance(d); });
  // Lambertian ground: L = albedo / pi * (E_sun cos z + E_sky).
  ground_ = desc_.ground_albedo / kPi * (sun_irradiance_ * std::max(sun_.y, 0.0) + sky_irradiance_);
}

glm::dvec3 PreethamSky::sky_radiance(const glm::dvec3& dir_in) const {
  const glm::dvec3 dir = glm::normalize(dir_in);
  const double cos_theta = dir.y;
  // gamma: angle between the view direction and the sun, with the sun held
  // on or above the horizon like theta_s.
  glm::dvec3 sun = sun_;
  if (sun.y < 0) sun = glm::normalize(glm::dvec3(sun.x, 0.0, sun.z));
  const double gamma = std::acos(std::clamp(glm::dot(dir, sun), -1.0, 1.0));
  double v[3];
  for (int c = 0; c < 3; ++c)
    v[c] = k_.zenith[c] * perez(cos_theta, gamma, k_.A[c], k_.B[c], k_.C[c], k_.D[c], k_.E[c]) * k_.inv_norm[c];
  return glm::max(xyY_to_linear_srgb(v[1], v[2], v[0] * k_.dim), glm::dvec3(0));
}

glm::dvec3 PreethamSky::radiance(const glm::dvec3& dir_in) const {
  const glm::dvec3 dir = glm::normalize(dir_in);
  if (dir.y >= 0) return sky_radiance(dir);
  // Below the horizon: blend from the horizon haze into the ground over ~3 deg.
  const double t = std::clamp(-dir.y / 0.05, 0.0, 1.0);
  const glm::dvec3 horizon = sky_radiance(glm::dvec3(dir.x, 0.0, dir.z) + glm::dvec3(0, 1e-6, 0));
  return horizon * (1.0 - t) + ground_ * t;
}

}  // namespace marea
