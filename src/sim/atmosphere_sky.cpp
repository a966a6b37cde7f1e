// The physically based clear sky (marea/atmosphere_sky.hpp): Hillaire 2020's
// LUTs computed on the CPU. Frame: the planet's centre at the origin, the
// observer at (0, R_bottom, 0), +Y up; the sky-view LUT is built in a
// frame where the sun's horizontal direction is +X.
#include "marea/atmosphere_sky.hpp"
#include "sky_irradiance.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace marea {
namespace {

constexpr double kPi = std::numbers::pi;

// Rayleigh cross section of air, cm^2, lambda in um: Bucholtz 1995, "Rayleigh-
// scattering calculations for the terrestrial atmosphere", Appl. Opt. 34(15),
// Eq. 8 with the coefficients of Table 3 (0.2-0.5 um, and above 0.5 um).
double bucholtz_cross_section_cm2(double l) {
  const bool shortwave = l < 0.5;
  const double A = shortwave ? 3.01577e-28 : 4.01061e-28;
  const double B = shortwave ? 3.55212 : 3.99668;
  const double C = shortwave ? 1.35579 : 1.10298e-3;
  const double D = shortwave ? 0.11563 : 2.71393e-2;
  return A * std::pow(l, -(B + C * l + D / l));
}

constexpr double kLambdaUm[3] = {0.680, 0.550, 0.440};

// What the air holds at one altitude, per metre.
struct Medium {
  glm::dvec3 rayleigh, mie, extinction;  // scattering, scattering, extinction
};

Medium medium_at(const AtmosphereConstants& k, double altitude_m) {
  const double h = std::max(altitude_m, 0.0);
  const double dr = std::exp(-h / k.rayleigh_scale_height_m);
  const double dm = std::exp(-h / k.mie_scale_height_m);
  const double dozone = std::max(0.0, 1.0 - std::abs(h - k.ozone_peak_m) / k.ozone_half_width_m);
  Medium m;
  m.rayleigh = k.rayleigh_scattering_per_m * dr;
  m.mie = k.mie_scattering_per_m * dm;
  m.extinction = m.rayleigh + k.mie_extinction_per_m * dm + k.ozone_absorption_per_m * dozone;
  return m;
}

// Distance from radius r along zenith cosine mu to the top / bottom sphere
// (Bruneton 2017, DistanceToTopAtmosphereBoundary / ...BottomAtmosphereBoundary).
double distance_to_top(const AtmosphereConstants& k, double r, double mu) {
  const double disc = r * r * (mu * mu - 1.0) + k.top_radius_m * k.top_radius_m;
  return std::max(-r * mu + std::sqrt(std::max(disc, 0.0)), 0.0);
}
bool meets_ground(const AtmosphereConstants& k, double r, double mu) {
  return mu < 0.0 && r * r * (mu * mu - 1.0) + k.bottom_radius_m * k.bottom_radius_m >= 0.0;
}
double distance_to_ground(const AtmosphereConstants& k, double r, double mu) {
  const double disc = r * r * (mu * mu - 1.0) + k.bottom_radius_m * k.bottom_radius_m;
  return std::max(-r * mu - std::sqrt(std::max(disc, 0.0)), 0.0);
}

// Optical depth from radius r along mu over `length` m, `steps` midpoint
// samples placed at t = length s^2 (dense near the start, where the air is
// densest for every ray that leaves the ground).
glm::dvec3 optical_depth(const AtmosphereConstants& k, double r, double mu, double length, int steps) {
  glm::dvec3 tau(0.0);
  for (int i = 0; i < steps; ++i) {
    const double s0 = static_cast<double>(i) / steps, s1 = static_cast<double>(i + 1) / steps;
    const double sm = 0.5 * (s0 + s1);
    const double t = length * sm * sm, dt = length * (s1 * s1 - s0 * s0);
    const double ri = std::sqrt(r * r + t * t + 2.0 * r * mu * t);
    tau += medium_at(k, ri - k.bottom_radius_m).extinction * dt;
  }
  return tau;
}

// Rayleigh phase function, 3 / (16 pi) (1 + cos^2).
double rayleigh_phase(double c) { return 3.0 / (16.0 * kPi) * (1.0 + c * c); }
// Cornette & Shanks 1992 phase function (Bruneton 2008 Eq. 4; Hillaire 2020).
double mie_phase(double c, double g) {
  const double g2 = g * g;
  const double k = 3.0 / (8.0 * kPi) * (1.0 - g2) / (2.0 + g2);
  return k * (1.0 + c * c) / std::pow(std::max(1.0 + g2 - 2.0 * g * c, 1e-12), 1.5);
}

// Bilinear lookup in a grid of w x h values whose (0, 0) and (w-1, h-1)
// samples sit on the unit square's corners.
glm::dvec3 grid_lookup(const std::vector<glm::dvec3>& g, int w, int h, double x, double y) {
  const double fx = std::clamp(x, 0.0, 1.0) * (w - 1), fy = std::clamp(y, 0.0, 1.0) * (h - 1);
  const int x0 = std::min(static_cast<int>(fx), w - 2), y0 = std::min(static_cast<int>(fy), h - 2);
  const double ax = fx - x0, ay = fy - y0;
  const auto at = [&](int i, int j) { return g[static_cast<size_t>(j) * w + i]; };
  return (at(x0, y0) * (1 - ax) + at(x0 + 1, y0) * ax) * (1 - ay) +
         (at(x0, y0 + 1) * (1 - ax) + at(x0 + 1, y0 + 1) * ax) * ay;
}

}  // namespace

namespace detail {

struct AtmosphereLuts {
  AtmosphereConstants k;
  // Transmittance to the top, Bruneton 2017's (x_mu, x_r) mapping: 256 x 64.
  static constexpr int kTw = 256, kTh = 64;
  std::vector<glm::dvec3> transmittance;
  // Psi_ms (Hillaire 2020 Eq. 10) per unit solar illuminance, over
  // (mu_s in -1..1, altitude 0..top): 32 x 32.
  static constexpr int kMs = 32;
  std::vector<glm::dvec3> multiple;

  double H() const { return std::sqrt(k.top_radius_m * k.top_radius_m - k.bottom_radius_m * k.bottom_radius_m); }

  // (r, mu) of a transmittance texel coordinate and back (Bruneton 2017,
  // GetRMuFromTransmittanceTextureUv): x_r = rho / H, x_mu = (d - d_min) / (d_max - d_min).
  void r_mu(double x_mu, double x_r, double& r, double& mu) const {
    const double h = H(), rho = h * x_r;
    r = std::sqrt(rho * rho + k.bottom_radius_m * k.bottom_radius_m);
    const double d_min = k.top_radius_m - r, d_max = rho + h;
    const double d = d_min + x_mu * (d_max - d_min);
    mu = d == 0.0 ? 1.0 : std::clamp((h * h - rho * rho - d * d) / (2.0 * r * d), -1.0, 1.0);
  }
  glm::dvec2 uv(double r, double mu) const {
    const double h = H();
    const double rho = std::sqrt(std::max(r * r - k.bottom_radius_m * k.bottom_radius_m, 0.0));
    const double d = distance_to_top(k, r, mu);
    const double d_min = k.top_radius_m - r, d_max = rho + h;
    return {(d - d_min) / std::max(d_max - d_min, 1e-9), rho / h};
  }
  glm::dvec3 T(double r, double mu) const {
    r = std::clamp(r, k.bottom_radius_m, k.top_radius_m);
    if (meets_ground(k, r, mu)) return glm::dvec3(0.0);
    const glm::dvec2 c = uv(r, mu);
    return grid_lookup(transmittance, kTw, kTh, c.x, c.y);
  }
  glm::dvec3 psi(double r, double mu_s) const {
    const double alt = (r - k.bottom_radius_m) / (k.top_radius_m - k.bottom_radius_m);
    return grid_lookup(multiple, kMs, kMs, 0.5 * (mu_s + 1.0), alt);
  }

  void build_transmittance() {
    transmittance.resize(static_cast<size_t>(kTw) * kTh);
    for (int j = 0; j < kTh; ++j)
      for (int i = 0; i < kTw; ++i) {
        double r = 0, mu = 0;
        r_mu(static_cast<double>(i) / (kTw - 1), static_cast<double>(j) / (kTh - 1), r, mu);
        transmittance[static_cast<size_t>(j) * kTw + i] =
            glm::exp(-optical_depth(k, r, mu, distance_to_top(k, r, mu), 40));
      }
  }

  // Hillaire 2020 Sec. 5.5: from each (altitude, mu_s), march 64 directions
  // to the ground or the top with an isotropic phase; L_2 the second-order
  // radiance (ground bounce included), f_ms the transfer of a unit
  // isotropic source; Psi_ms = L_2 / (1 - f_ms). The directions: 8 bands of
  // equal area (uniform in y) x 8 azimuths, of which the 4 on one side of
  // the sun's vertical plane are marched and counted twice (the sky is
  // symmetric about that plane).
  void build_multiple_scattering() {
    multiple.resize(static_cast<size_t>(kMs) * kMs);
    constexpr int kBands = 8, kAzimuths = 4, kDirs = kBands * kAzimuths, kSteps = 20;
    const double iso = 1.0 / (4.0 * kPi);
    for (int j = 0; j < kMs; ++j)
      for (int i = 0; i < kMs; ++i) {
        const double mu_s = 2.0 * i / (kMs - 1) - 1.0;
        const double r =
            k.bottom_radius_m + std::max(static_cast<double>(j) / (kMs - 1), 1e-4) * (k.top_radius_m - k.bottom_radius_m);
        const glm::dvec3 sun(std::sqrt(std::max(1.0 - mu_s * mu_s, 0.0)), mu_s, 0.0);
        const glm::dvec3 origin(0.0, r, 0.0);
        glm::dvec3 l2(0.0), fms(0.0);
        for (int d = 0; d < kDirs; ++d) {
          const double y = 1.0 - 2.0 * (d / kAzimuths + 0.5) / kBands;
          const double phi = kPi * (d % kAzimuths + 0.5) / kAzimuths;  // 0..pi: one side of the sun's plane
          const double s = std::sqrt(std::max(1.0 - y * y, 0.0));
          const glm::dvec3 dir(s * std::cos(phi), y, s * std::sin(phi));
          const bool ground = meets_ground(k, r, y);
          const double t_max = ground ? distance_to_ground(k, r, y) : distance_to_top(k, r, y);
          glm::dvec3 throughput(1.0), l(0.0), f(0.0);
          for (int st = 0; st < kSteps; ++st) {
            const double dt = t_max / kSteps;
            const glm::dvec3 p = origin + dir * ((st + 0.5) * dt);
            const double rp = glm::length(p);
            const Medium m = medium_at(k, rp - k.bottom_radius_m);
            const glm::dvec3 scat = m.rayleigh + m.mie;
            const glm::dvec3 seg = glm::exp(-m.extinction * dt);
            // Analytic integral of a constant source over the segment: S (1 - T_seg) / sigma_t.
            const glm::dvec3 w = throughput * (glm::dvec3(1.0) - seg) / glm::max(m.extinction, glm::dvec3(1e-20));
            l += w * scat * iso * T(rp, glm::dot(p, sun) / rp);
            f += w * scat;
            throughput *= seg;
          }
          if (ground) {
            const glm::dvec3 p = origin + dir * t_max;
            const double rp = glm::length(p), cos_sun = glm::dot(p, sun) / rp;
            l += throughput * T(rp, cos_sun) * std::max(cos_sun, 0.0) * (k.ground_albedo / kPi);
          }
          // Integrals over the sphere times the isotropic phase: the mean.
          l2 += l / static_cast<double>(kDirs);
          fms += f / static_cast<double>(kDirs);
        }
        multiple[static_cast<size_t>(j) * kMs + i] = l2 / glm::max(glm::dvec3(1.0) - fms, glm::dvec3(1e-3));
      }
  }

  // Radiance seen from sea level along `dir` with the sun along `sun`
  // (both in the planet frame), by Hillaire 2020 Eq. 1 with Psi_ms standing
  // for the orders above one: 32 steps at t = t_max s^2.
  glm::dvec3 march(const glm::dvec3& dir, const glm::dvec3& sun) const {
    const double r0 = k.bottom_radius_m;
    const double mu = std::max(dir.y, 0.0);
    const double t_max = distance_to_top(k, r0, mu);
    const double c = glm::dot(dir, sun);
    const double pr = rayleigh_phase(c), pm = mie_phase(c, k.mie_g);
    const glm::dvec3 origin(0.0, r0, 0.0);
    glm::dvec3 throughput(1.0), l(0.0);
    constexpr int kSteps = 32;
    for (int i = 0; i < kSteps; ++i) {
      const double s0 = static_cast<double>(i) / kSteps, s1 = static_cast<double>(i + 1) / kSteps;
      const double sm = 0.5 * (s0 + s1);
      const double dt = t_max * (s1 * s1 - s0 * s0);
      const glm::dvec3 p = origin + dir * (t_max * sm * sm);
      const double rp = glm::length(p), mu_s = glm::dot(p, sun) / rp;
      const Medium m = medium_at(k, rp - k.bottom_radius_m);
      const glm::dvec3 single = T(rp, mu_s) * (m.rayleigh * pr + m.mie * pm);
      const glm::dvec3 source = (single + psi(rp, mu_s) * (m.rayleigh + m.mie)) * k.solar_irradiance_klux;
      const glm::dvec3 seg = glm::exp(-m.extinction * dt);
      l += throughput * source * (glm::dvec3(1.0) - seg) / glm::max(m.extinction, glm::dvec3(1e-20));
      throughput *= seg;
    }
    return l;
  }

  // Sky-view radiance, kcd/m^2: 192 x 108 as in Hillaire 2020 (Sec. 5.3).
  void build_sky_view(double sun_elevation_rad, SkyViewLut& sky_view) const {
    const glm::dvec3 sun(std::cos(sun_elevation_rad), std::sin(sun_elevation_rad), 0.0);
    sky_view.width = 192;
    sky_view.height = 108;
    sky_view.texels.resize(static_cast<size_t>(sky_view.width) * sky_view.height);
    for (int j = 0; j < sky_view.height; ++j) {
      const double v = (j + 0.5) / sky_view.height;
      const double el = 0.5 * kPi * v * v;
      for (int i = 0; i < sky_view.width; ++i) {
        const double u = (i + 0.5) / sky_view.width;
        const double cos_phi = 1.0 - 2.0 * u * u;
        const double sin_phi = std::sqrt(std::max(1.0 - cos_phi * cos_phi, 0.0));
        const glm::dvec3 dir(std::cos(el) * cos_phi, std::sin(el), std::cos(el) * sin_phi);
        sky_view.texels[static_cast<size_t>(j) * sky_view.width + i] = glm::vec4(glm::vec3(march(dir, sun)), 1.0f);
      }
    }
  }

};

}  // namespace detail

namespace {

glm::dvec3 sky_view_lookup(const SkyViewLut& sky_view, const glm::dvec2& uv) {
    const int w = sky_view.width, h = sky_view.height;
    // GL's bilinear filter with clamp to edge: texel centres at (i + 0.5) / w.
    const double fx = std::clamp(uv.x * w - 0.5, 0.0, w - 1.0), fy = std::clamp(uv.y * h - 0.5, 0.0, h - 1.0);
    const int x0 = std::min(static_cast<int>(fx), w - 2), y0 = std::min(static_cast<int>(fy), h - 2);
    const double ax = fx - x0, ay = fy - y0;
    const auto at = [&](int i, int j) { return glm::dvec3(sky_view.texels[static_cast<size_t>(j) * w + i]); };
    return (at(x0, y0) * (1 - ax) + at(x0 + 1, y0) * ax) * (1 - ay) +
           (at(x0, y0 + 1) * (1 - ax) + at(x0 + 1, y0 + 1) * ax) * ay;
}

}  // namespace

AtmosphereConstants atmosphere_constants(double turbidity, double ground_albedo) {
  AtmosphereConstants k;
  // Number density of air at 288.15 K and 1013.25 hPa, cm^-3 (Bucholtz 1995).
  constexpr double kAirDensity_cm3 = 2.54743e19;
  for (int c = 0; c < 3; ++c)
    k.rayleigh_scattering_per_m[c] = bucholtz_cross_section_cm2(kLambdaUm[c]) * kAirDensity_cm3 * 100.0;
  // Isothermal scale height R T0 / (M g0) at the U.S. Standard Atmosphere
  // 1976's sea-level temperature 288.15 K: 8.43 km (Bruneton's 8 km gives a
  // column 5 % short of Bucholtz's optical depth with these coefficients).
  k.rayleigh_scale_height_m = 8.314462 * 288.15 / (0.0289644 * 9.80665);
  // Aerosols: optical depth (T - 1) tau_R(550 nm) at 550 nm (Preetham et al.
  // 1999 Sec. 3.1: T = (tau_molecules + tau_haze) / tau_molecules), Angstrom
  // exponent 1.3; single-scattering albedo 3.996 / 4.4 (Bruneton 2017).
  const double t = std::isfinite(turbidity) ? std::clamp(turbidity, 1.7, 10.0) : 3.0;
  const double tau_r550 = k.rayleigh_scattering_per_m[1] * k.rayleigh_scale_height_m;
  for (int c = 0; c < 3; ++c) {
    const double tau_a = (t - 1.0) * tau_r550 * std::pow(kLambdaUm[c] / 0.55, -1.3);
    k.mie_extinction_per_m[c] = tau_a / k.mie_scale_height_m;
    k.mie_scattering_per_m[c] = k.mie_extinction_per_m[c] * (3.996 / 4.4);
  }
  k.ground_albedo = std::isfinite(ground_albedo) ? std::clamp(ground_albedo, 0.0, 1.0) : 0.2;
  return k;
}

AtmosphereSky::AtmosphereSky(const SkyModelDesc& desc, const AtmosphereSky* same_air) : desc_(desc) {
  desc_.sun_elevation_deg = std::isfinite(desc.sun_elevation_deg) ? std::clamp(desc.sun_elevation_deg, -10.0, 90.0) : 18.0;
  desc_.sun_azimuth_deg = std::isfinite(desc.sun_azimuth_deg) ? desc.sun_azimuth_deg : 200.0;
  desc_.turbidity = std::isfinite(desc.turbidity) ? std::clamp(desc.turbidity, 1.7, 10.0) : 3.0;
  desc_.ground_albedo = std::isfinite(desc.ground_albedo) ? std::clamp(desc.ground_albedo, 0.0, 1.0) : 0.2;
  desc_.kind = SkyKind::physical;
  sun_ = marea::sun_direction(desc_.sun_elevation_deg, desc_.sun_azimuth_deg);

  // The transmittance and multiple-scattering LUTs depend on the air and
  // the ground alone: shared with `same_air` when those are the same.
  if (same_air && same_air->desc_.turbidity == desc_.turbidity &&
      same_air->desc_.ground_albedo == desc_.ground_albedo) {
    luts_ = same_air->luts_;
  } else {
    auto luts = std::make_shared<detail::AtmosphereLuts>();
    luts->k = atmosphere_constants(desc_.turbidity, desc_.ground_albedo);
    luts->build_transmittance();
    luts->build_multiple_scattering();
    luts_ = luts;
  }
  luts_->build_sky_view(desc_.sun_elevation_deg * kPi / 180.0, sky_view_);

  // The direct sun: the transmittance from sea level toward its centre.
  sun_irradiance_ = luts_->k.solar_irradiance_klux * luts_->T(luts_->k.bottom_radius_m, sun_.y);
  sky_irradiance_ = detail::horizontal_sky_irradiance([this](const glm::dvec3& d) { return sky_radiance(d); });
  ground_ = desc_.ground_albedo / kPi * (sun_irradiance_ * std::max(sun_.y, 0.0) + sky_irradiance_);
}

AtmosphereSky::~AtmosphereSky() = default;
AtmosphereSky::AtmosphereSky(const AtmosphereSky&) = default;
AtmosphereSky& AtmosphereSky::operator=(const AtmosphereSky&) = default;

const AtmosphereConstants& AtmosphereSky::constants() const { return luts_->k; }
const SkyViewLut& AtmosphereSky::sky_view_lut() const { return sky_view_; }

glm::dvec2 AtmosphereSky::sky_view_uv(const glm::dvec3& dir_in, const glm::dvec3& sun) {
  const glm::dvec3 dir = glm::normalize(dir_in);
  const double el = std::asin(std::clamp(dir.y, 0.0, 1.0));
  const double v = std::sqrt(el / (0.5 * kPi));
  const glm::dvec2 dh(dir.x, dir.z), sh(sun.x, sun.z);
  const double ld = glm::length(dh), ls = glm::length(sh);
  const double cos_phi = ld > 1e-9 && ls > 1e-9 ? std::clamp(glm::dot(dh, sh) / (ld * ls), -1.0, 1.0) : 1.0;
  return {std::sqrt(std::max(0.5 - 0.5 * cos_phi, 0.0)), v};
}

glm::dvec3 AtmosphereSky::sky_radiance(const glm::dvec3& dir) const {
  return sky_view_lookup(sky_view_, sky_view_uv(dir, sun_));
}

glm::dvec3 AtmosphereSky::sky_radiance_marched(const glm::dvec3& dir_in) const {
  // Into the LUT's frame: elevation kept, azimuth measured from the sun's.
  const glm::dvec3 dir = glm::normalize(dir_in);
  const glm::dvec2 uv = sky_view_uv(dir, sun_);
  const double cos_phi = 1.0 - 2.0 * uv.x * uv.x, sin_phi = std::sqrt(std::max(1.0 - cos_phi * cos_phi, 0.0));
  const double el = std::asin(std::clamp(dir.y, 0.0, 1.0));
  const double el_s = desc_.sun_elevation_deg * kPi / 180.0;
  return luts_->march({std::cos(el) * cos_phi, std::sin(el), std::cos(el) * sin_phi},
                      {std::cos(el_s), std::sin(el_s), 0.0});
}

glm::dvec3 AtmosphereSky::radiance(const glm::dvec3& dir_in) const {
  const glm::dvec3 dir = glm::normalize(dir_in);
  if (dir.y >= 0) return sky_radiance(dir);
  // Below the horizon: from the horizon haze into the ground over ~3 deg (as PreethamSky).
  const double t = std::clamp(-dir.y / 0.05, 0.0, 1.0);
  return sky_radiance(glm::dvec3(dir.x, 0.0, dir.z) + glm::dvec3(0, 1e-6, 0)) * (1.0 - t) + ground_ * t;
}

SunDisc AtmosphereSky::sun_disc() const {
  return {.radius_deg = 0.2666,
          .limb_u = glm::dvec3(1.0),
          .limb_alpha = {0.397, 0.503, 0.652},
          .conserve_irradiance = true};
}

double AtmosphereSky::visibility_m() const {
  return 3.912 / medium_at(luts_->k, 0.0).extinction.g;
}

glm::dvec3 AtmosphereSky::transmittance(double altitude_m, double cos_zenith) const {
  return luts_->T(luts_->k.bottom_radius_m + altitude_m, cos_zenith);
}

glm::dvec3 optical_depth_to_space(const AtmosphereConstants& k, double altitude_m, double cos_zenith) {
  const double r = k.bottom_radius_m + std::max(altitude_m, 0.0);
  if (meets_ground(k, r, cos_zenith)) return glm::dvec3(std::numeric_limits<double>::infinity());
  return optical_depth(k, r, cos_zenith, distance_to_top(k, r, cos_zenith), 4096);
}

glm::dvec3 AtmosphereSky::transmittance_integrated(double altitude_m, double cos_zenith) const {
  return glm::exp(-optical_depth_to_space(luts_->k, altitude_m, cos_zenith));
}

glm::dvec3 AtmosphereSky::transmittance_along(const glm::dvec3& dir_in, double distance_m) const {
  const glm::dvec3 dir = glm::normalize(dir_in);
  return glm::exp(-optical_depth(luts_->k, luts_->k.bottom_radius_m, dir.y, std::max(distance_m, 0.0), 256));
}

}  // namespace marea
