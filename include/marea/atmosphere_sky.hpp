// marea/atmosphere_sky.hpp -- a physically based clear sky: single and
// multiple scattering by air molecules (Rayleigh) and aerosols (Mie) with
// ozone absorption, integrated through a spherical atmosphere, after
// Hillaire 2020, "A Scalable and Production Ready Sky and Atmosphere
// Rendering Technique" (EGSR; CGF 39(4)): a transmittance LUT, a
// multiple-scattering LUT (his Eq. 5-10: the isotropic second-order
// luminance times 1 / (1 - f_ms)) and a sky-view LUT ray marched from them.
// The transmittance LUT's parameterisation is Bruneton & Neyret 2008,
// "Precomputed Atmospheric Scattering" (EGSR), as in Bruneton's 2017
// reimplementation.
//
// What it is for: the default sky (SkyKind::physical). All of it is computed
// here, on the CPU, from the physical constants in AtmosphereConstants; the
// GL sky (marea/gl/sky.hpp) uploads the sky-view LUT and samples it in
// shaders/sky/atmosphere.glsl exactly as sky_radiance() does.
//
// What it does NOT do: no spectral rendering (three wavelengths, 680, 550
// and 440 nm, stand for the sRGB primaries), no polarisation, no clouds,
// no night sky; the observer is at sea level. Below the horizon the ground
// is a Lambertian plane (as PreethamSky's).
//
// Units: radiance kcd/m^2, irradiance klux, linear sRGB: the sun above the
// atmosphere is white, 128 klux in each channel (IES RP-21 1984's solar
// illuminance constant; the sun's colour temperature ~5800 K is within a
// few % of D65's white), so a channel's value is what 550 nm-like light
// of that channel's wavelength does to it.
//
// Usage:
//   marea::AtmosphereSky sky({.sun_elevation_deg = 30, .turbidity = 2.5});
//   glm::dvec3 zenith = sky.radiance({0, 1, 0});        // kcd/m^2
//   glm::dvec3 t = sky.transmittance(0.0, 1.0);         // sea level to space, at the zenith
//
// Cost: see the constructor; sky_view_lut() holds the GL twin's LUT.
// Thread safety: immutable after construction; const members are thread-safe.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <memory>
#include <vector>

#include "marea/sky_model.hpp"

namespace marea {

// The atmosphere, per channel (.r 680 nm, .g 550 nm, .b 440 nm), SI units.
struct AtmosphereConstants {
  double bottom_radius_m = 6360e3;  // Bruneton 2017
  double top_radius_m = 6460e3;
  // Rayleigh: Bucholtz 1995's cross section times the number density of air
  // at 288.15 K, 1013.25 hPa; exponential with the isothermal scale height.
  glm::dvec3 rayleigh_scattering_per_m{0.0};
  double rayleigh_scale_height_m = 0.0;
  // Mie (aerosols): extinction and scattering at sea level, exponential.
  glm::dvec3 mie_extinction_per_m{0.0};
  glm::dvec3 mie_scattering_per_m{0.0};
  double mie_scale_height_m = 1200.0;  // Bruneton 2017
  double mie_g = 0.8;                  // Cornette-Shanks asymmetry (Hillaire 2020)
  // Ozone: absorption at the peak of a tent 25 +- 15 km (Bruneton 2017, 300 DU).
  glm::dvec3 ozone_absorption_per_m{0.650e-6, 1.881e-6, 0.085e-6};
  double ozone_peak_m = 25e3, ozone_half_width_m = 15e3;
  glm::dvec3 solar_irradiance_klux{128.0};  // above the atmosphere
  double ground_albedo = 0.2;
};
// The constants for Preetham's turbidity T (aerosol optical depth
// (T - 1) x the Rayleigh optical depth at 550 nm, Preetham et al. 1999's
// definition of T, with Angstrom exponent 1.3) and ground albedo.
AtmosphereConstants atmosphere_constants(double turbidity, double ground_albedo);

// Optical depth of `k`'s air from `altitude_m` to the top along zenith
// cosine `cos_zenith` (numerical, 4096 samples); infinite where the ray
// meets the ground.
glm::dvec3 optical_depth_to_space(const AtmosphereConstants& k, double altitude_m, double cos_zenith);

// A LUT of radiance, row-major, texel (i, j) at row j; RGBA32F-ready (a = 1).
struct SkyViewLut {
  int width = 0, height = 0;
  std::vector<glm::vec4> texels;
};

namespace detail {
struct AtmosphereLuts;  // src/sim/atmosphere_sky.cpp
}  // namespace detail

class AtmosphereSky final : public SkyModel {
 public:
  // `same_air`: a sky whose transmittance and multiple-scattering LUTs are
  // reused when its turbidity and ground albedo equal desc's (a new sun
  // then costs only the sky-view LUT).
  explicit AtmosphereSky(const SkyModelDesc& desc = {}, const AtmosphereSky* same_air = nullptr);
  ~AtmosphereSky() override;
  AtmosphereSky(const AtmosphereSky&);
  AtmosphereSky& operator=(const AtmosphereSky&);

  SkyKind kind() const override { return SkyKind::physical; }
  const SkyModelDesc& desc() const override { return desc_; }
  glm::dvec3 sun_direction() const override { return sun_; }
  glm::dvec3 radiance(const glm::dvec3& dir) const override;
  // The sky-view LUT, bilinear (what the GL sky samples).
  glm::dvec3 sky_radiance(const glm::dvec3& dir) const override;
  glm::dvec3 sun_irradiance() const override { return sun_irradiance_; }
  glm::dvec3 sky_irradiance() const override { return sky_irradiance_; }
  glm::dvec3 ground_radiance() const override { return ground_; }
  // 0.2666 deg (the sun's mean semi-diameter, 959.6 arcsec) with the
  // power law I(mu) / I(1) = mu^alpha, alpha = 0.397, 0.503, 0.652 at 680,
  // 550, 440 nm: the power law of Hestroffer & Magnan 1998 ("Wavelength
  // dependency of the Solar limb darkening", A&A 333) with u = 1, as used in
  // Hillaire 2016 "Physically Based Sky, Atmosphere and Cloud Rendering in
  // Frostbite"; the disc carries sun_irradiance().
  SunDisc sun_disc() const override;
  // 3.912 / (the sea-level extinction at 550 nm): Rayleigh + Mie + ozone.
  double visibility_m() const override;

  const AtmosphereConstants& constants() const;
  // Transmittance from altitude `altitude_m` to the top of the atmosphere
  // along a ray of zenith cosine `cos_zenith` (the LUT, bilinear); zero
  // where the ray meets the ground.
  glm::dvec3 transmittance(double altitude_m, double cos_zenith) const;
  // The same by direct numerical integration (the LUT's reference).
  glm::dvec3 transmittance_integrated(double altitude_m, double cos_zenith) const;
  // Transmittance over `distance_m` from sea level along unit `dir`
  // (numerical integration of the extinction along the segment): what
  // aerial perspective dims a far object by.
  glm::dvec3 transmittance_along(const glm::dvec3& dir, double distance_m) const;
  // Sky radiance along `dir` (dir.y >= 0) ray marched from the LUTs
  // (the sky-view LUT's source, for tests).
  glm::dvec3 sky_radiance_marched(const glm::dvec3& dir) const;
  // The sky-view LUT and its texture coordinates: u = sqrt((1 - cos phi) / 2)
  // with phi the azimuth from the sun (0..pi, the sky is symmetric about the
  // sun's vertical plane); v = sqrt(elevation / 90 deg) (dense at the horizon).
  const SkyViewLut& sky_view_lut() const;
  static glm::dvec2 sky_view_uv(const glm::dvec3& dir, const glm::dvec3& sun);

 private:
  SkyModelDesc desc_;
  glm::dvec3 sun_{0, 1, 0};
  std::shared_ptr<const detail::AtmosphereLuts> luts_;
  SkyViewLut sky_view_;
  glm::dvec3 sun_irradiance_{0}, sky_irradiance_{0}, ground_{0};
};

}  // namespace marea
