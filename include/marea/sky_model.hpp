// marea/sky_model.hpp -- an analytic daylight sky: Preetham, Shirley & Smits
// 1999, "A Practical Analytic Model for Daylight" (SIGGRAPH), driven by the
// sun direction and the atmosphere's turbidity, plus the sun's colour after
// the atmosphere and the ground below the horizon.
//
// What it is for: the sky-model interface the renderers take (SkyModel,
// make_sky_model) and Preetham's analytic sky, the alternative to the
// default physical sky (marea/atmosphere_sky.hpp). The GL sky
// (marea/gl/sky.hpp) evaluates Preetham per texel in
// shaders/sky/preetham.glsl from the coefficients computed here, so this CPU
// version is both the reference for tests and a GL-free query for tools.
//
// What it does NOT do: no night sky, no multiple scattering beyond what the
// fit contains, no clouds. Below the horizon (sun elevation < 0) the model
// is outside its domain: the sky is evaluated with the sun on the horizon
// and dimmed by exp(elevation / 2 deg) -- a plausible dusk, not physics.
//
// Units: radiance in kcd/m^2 (the model's zenith luminance unit), split into
// linear sRGB (Rec. 709 primaries, D65) by the CIE xy chromaticity of the
// model; irradiance in klux (kcd sr / m^2), same split.
//
// Usage:
//   marea::PreethamSky sky({.sun_elevation_deg = 20, .sun_azimuth_deg = 200, .turbidity = 3});
//   glm::dvec3 zenith = sky.radiance({0, 1, 0});
//
// Thread safety: immutable after construction; const members are thread-safe.
#pragma once

#include <glm/vec3.hpp>

#include <memory>
#include <optional>
#include <string_view>

namespace marea {

// Which clear-sky model: `physical` (marea/atmosphere_sky.hpp: Rayleigh,
// Mie and ozone integrated over the atmosphere, the default) or Preetham's
// analytic fit (this file).
enum class SkyKind { physical, preetham };
const char* to_string(SkyKind k);
std::optional<SkyKind> sky_kind_from_string(std::string_view name);  // "physical", "preetham"

struct SkyModelDesc {
  double sun_elevation_deg = 18.0;  // -10..90 (clamped)
  double sun_azimuth_deg = 200.0;   // clockwise from north (-Z) seen from above; 90 = east (+X)
  double turbidity = 3.0;           // 1.7..10 (clamped; the model's fitted range)
  double ground_albedo = 0.2;       // 0..1, of the ground seen below the horizon
  SkyKind kind = SkyKind::physical;  // for make_sky_model(); the classes' constructors ignore it
};

// The sun's disc as a model draws it: angular radius and the limb
// darkening I(mu) / I(1) = 1 - u (1 - mu^alpha) per channel, with mu the
// cosine of the angle between the line of sight and the normal of the
// sun's surface (mu = sqrt(1 - (r / R)^2) at a fraction r / R of the radius).
// alpha = 1 is the linear law.
struct SunDisc {
  double radius_deg = 0.0;  // 0: the drawer's own radius (SkyDrawParams)
  glm::dvec3 limb_u{0.6};
  glm::dvec3 limb_alpha{1.0};
  // Centre radiance = irradiance / (solid angle x mean of the law over the
  // disc), so the disc carries the irradiance; false: irradiance / solid
  // angle (Preetham's disc, as the goldens were made).
  bool conserve_irradiance = false;
};
// I(mu) / I(1) of `disc`'s law, per channel.
glm::dvec3 limb_darkening(const SunDisc& disc, double mu);

// What the renderers need of a clear sky, whichever the model. Radiance in
// kcd/m^2, irradiance in klux, linear sRGB (Rec. 709, D65).
class SkyModel {
 public:
  virtual ~SkyModel() = default;
  virtual SkyKind kind() const = 0;
  virtual const SkyModelDesc& desc() const = 0;
  virtual glm::dvec3 sun_direction() const = 0;
  // Radiance along unit `dir`; below the horizon the ground.
  virtual glm::dvec3 radiance(const glm::dvec3& dir) const = 0;
  // The sky alone, for dir.y >= 0.
  virtual glm::dvec3 sky_radiance(const glm::dvec3& dir) const = 0;
  // Direct solar irradiance on a surface facing the sun, after the atmosphere.
  virtual glm::dvec3 sun_irradiance() const = 0;
  // Sky irradiance on a horizontal surface.
  virtual glm::dvec3 sky_irradiance() const = 0;
  virtual glm::dvec3 ground_radiance() const = 0;
  virtual SunDisc sun_disc() const = 0;
  // Meteorological range (Koschmieder: 3.912 / extinction at 550 nm) that
  // aerial perspective uses, m.
  virtual double visibility_m() const = 0;
};

// The model `desc.kind` names, built from `desc`. Never null. `previous`:
// the sky this one replaces, whose precomputation is reused where it holds.
std::unique_ptr<SkyModel> make_sky_model(const SkyModelDesc& desc, const SkyModel* previous = nullptr);

// Sun direction (unit, toward the sun) in marea's frame: +Y up, north -Z, east +X.
glm::dvec3 sun_direction(double elevation_deg, double azimuth_deg);

class PreethamSky final : public SkyModel {
 public:
  explicit PreethamSky(const SkyModelDesc& desc = {});

  SkyKind kind() const override { return SkyKind::preetham; }
  const SkyModelDesc& desc() const override { return desc_; }
  glm::dvec3 sun_direction() const override { return sun_; }

  // Sky radiance seen along unit direction `dir`, linear sRGB, kcd/m^2.
  // Directions below the horizon see the ground (Lambertian, lit by sun and sky).
  glm::dvec3 radiance(const glm::dvec3& dir) const override;
  // Radiance of the sky alone (no ground), for dir.y >= 0.
  glm::dvec3 sky_radiance(const glm::dvec3& dir) const override;
  // Direct solar irradiance on a surface facing the sun, after extinction by
  // Rayleigh scattering and aerosols along the relative air mass (Kasten &
  // Young 1989); linear sRGB, klux.
  glm::dvec3 sun_irradiance() const override { return sun_irradiance_; }
  // Sky irradiance on a horizontal surface, integral of L cos(theta) d(omega)
  // over the upper hemisphere (numerical, 64x16 cells); linear sRGB, klux.
  glm::dvec3 sky_irradiance() const override { return sky_irradiance_; }
  // Radiance of the ground seen below the horizon.
  glm::dvec3 ground_radiance() const override { return ground_; }
  // A 0.6 deg disc (drawn larger than the sun's 0.27 deg to read on
  // screen) with the linear law u = 0.6, as before the physical sky.
  SunDisc sun_disc() const override { return {}; }
  // 75 km / T, the renderers' rule for this model.
  double visibility_m() const override { return 75000.0 / desc_.turbidity; }

  // The terms of the model as the GLSL twin takes them: for each of the
  // three channels Y, x, y of the model, the Perez coefficients A..E, the
  // zenith value, and 1 / F(0, theta_s) (the normaliser of Eq. 3).
  struct Coefficients {
    glm::dvec3 A, B, C, D, E;  // .x for Y, .y for x, .z for y
    glm::dvec3 zenith;         // Y_z (kcd/m^2), x_z, y_z
    glm::dvec3 inv_norm;       // 1 / F(0, theta_s) per channel
    double dim = 1;            // dusk dimming factor (1 for the sun above the horizon)
  };
  const Coefficients& coefficients() const { return k_; }

 private:
  SkyModelDesc desc_;
  glm::dvec3 sun_{0, 1, 0};
  Coefficients k_{};
  glm::dvec3 sun_irradiance_{0}, sky_irradiance_{0}, ground_{0};
};

// CIE xyY (Y in any unit) to linear sRGB (IEC 61966-2-1 matrix, D65).
glm::dvec3 xyY_to_linear_srgb(double x, double y, double Y);

}  // namespace marea
