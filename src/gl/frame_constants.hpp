// Per-frame constants of the renderers, computed by plain functions from
// the (clamped) settings, the caller's view, the sky model and the
// simulation's band statistics (internal to marea::gl; GL-free: no GL
// header, no GL call -- tests/gl/frame_constants_test.cpp runs them
// without a context). The renderers upload what these return as the
// std140 blocks of uniform_blocks.hpp.
//
// Units: radiance kcd/m^2, irradiance klux (the sky model's,
// marea/sky_model.hpp); exposure is display value per kcd/m^2.
#pragma once

#include <glm/glm.hpp>

#include <cmath>

#include <vector>

#include "marea/gl/frame.hpp"
#include "marea/gl/lake.hpp"
#include "marea/gl/ocean_renderer.hpp"
#include "marea/gl/renderer.hpp"
#include "marea/gl/scene.hpp"
#include "marea/ocean_mesh.hpp"
#include "marea/sky_model.hpp"
#include "marea/view.hpp"
#include "marea/water_optics.hpp"
#include "uniform_blocks.hpp"

namespace marea::gl::detail {

// The output encoding of a draw, the Display block (common/tonemap.glsl):
// mode 0 linear radiance (captures), 1 display sRGB, 2 linear radiance
// times exposure (OutputEncoding::linear_hdr).
inline DisplayBlock display_block(bool display, OutputEncoding output, float exposure) {
  return {.u_display = !display ? 0 : output == OutputEncoding::linear_hdr ? 2 : 1, .u_exposure = exposure};
}

// Display value per kcd/m^2 at exposure 1, per scene; the settings'
// `exposure` multiplies it. The lake's 0.06 puts a clear sky's ~5-10
// kcd/m^2 in the middle of the tone curve over its bright sand and grass.
// The ocean's 0.08 was written "as the lake's" but never was: the darker
// open sea and its time-of-day presets' exposure multipliers
// (marea/ocean_presets.hpp) were tuned at 0.08. They stay two constants
// because each scene's golden images (tests/data/golden) were made with
// its own; unifying them changes every golden of one scene.
// frac(v / period) for the eye's x and z, in double: the offset of a
// camera-relative lookup into a texture that repeats every `period` metres,
// so it keeps full precision at any distance from the origin
// (shaders/ocean/surface.glsl, u_eye_phase).
inline glm::vec2 eye_phase(double x, double z, double period) {
  auto f = [period](double v) {
    const double q = v / period;
    return static_cast<float>(q - std::floor(q));
  };
  return {f(x), f(z)};
}

inline constexpr float kLakeBaseExposure = 0.06f;
inline constexpr float kOceanBaseExposure = 0.08f;

// Koschmieder visibility from turbidity, m: ~25 km at T = 3 (clear), ~8 km at T = 10.
float visibility_from_turbidity(float turbidity);

// The water's optics for a (clamped) water turbidity, 0..10.
optics::WaterOptics water_optics_of(float water_turbidity);
// The sun and sky over the water as the optics model takes them.
optics::Downwelling downwelling(const SkyModel& sky, double ior);

// ---- The lake ----

struct LakeRadiometry {
  float exposure = 0;             // settings.exposure * kLakeBaseExposure
  glm::vec3 sun_dir{0, 1, 0};     // unit, toward the sun
  glm::vec3 sun_irradiance{0};    // klux, at normal incidence
  float visibility_m = 0;         // haze of terrain and objects
  float sky_ambient_lod = 0;      // the sky cube map's mip for ambient light
  glm::vec3 water_radiance{0};    // deep body's radiance through the surface before (1 - F), kcd/m^2
  glm::vec3 extinction_per_m{0};  // beam attenuation c = a + b of the water, 1/m
  float down_transmission = 1;    // E_d(0-) / E_d(0+)
};

// `st` clamped (settings_clamp.hpp); `sky_mip_levels` of the sky cube map.
LakeRadiometry lake_radiometry(const LakeSettings& st, const SkyModel& sky, int sky_mip_levels);

// The ScenePass block of a terrain/objects pass (marea/gl/scene.hpp).
ScenePassBlock scene_pass_block(const ScenePass& pass);

// The lake surface's draw: its ScenePass (camera, eye, sun) and its
// LakeWater block (the reflection technique binds its own maps and
// constants, marea/gl/reflection.hpp).
ScenePassBlock lake_surface_pass_block(const LakeDrawParams& p);
LakeWaterBlock lake_water_block(const LakeDrawParams& p);

// ---- The ocean ----

// What the ocean's constants need of one cascade of the simulation.
struct CascadeStats {
  double patch_m = 1;          // L_c
  bool has_band = false;       // the CPU core's band is known (else the patch's own: 2 pi / L .. pi n / L)
  double k_min_rad_per_m = 0;  // the band, when has_band
  double k_max_rad_per_m = 0;
  double slope_variance = 0;  // mean-square slope of the band (both axes)
  double height_variance_m2 = 0;
};

struct OceanSimStats {
  int resolution = 1;                  // n texels per side
  std::vector<CascadeStats> cascades;  // the layers drawn (empty: a flat sea); at most kMaxCascades used
  double wind_speed_mps = 0;           // U10 of the spectrum (Cox & Munk's sub-cascade slopes)
  bool has_unresolved_mss = false;     // the spectrum's own sub-cascade slope variance is known
  double unresolved_mss = 0;           // it (marea/unresolved_slope.hpp)
};

struct OceanRadiometry {
  glm::dvec3 sun_dir{0, 1, 0};  // unit, toward the sun
  glm::dvec3 e_sun{0};          // direct sun through the cloud deck, at normal incidence
  glm::dvec3 e_sky{0};          // sky on a horizontal surface (clear and overcast parts)
  glm::dvec3 e_down{0};         // downwelling on a horizontal surface, E_sun cos(z) + E_sky
  float exposure = 0;           // settings.exposure * kOceanBaseExposure
  bool sun_disc = true;         // the disc is drawn (less than half overcast)
  double visibility_m = 0;      // the sky model's (SkyModel::visibility_m), for aerial perspective
};

// The sun and sky over the sea as the optics model takes them (the sun
// through the cloud deck, the clear and overcast sky).
optics::Downwelling ocean_downwelling(const OceanRadiometry& light, double ior);

// `overcast_irradiance`: the fully overcast sky's horizontal irradiance (OceanSky).
OceanRadiometry ocean_radiometry(const OceanRenderSettings& st, const SkyModel& sky,
                                 const glm::dvec3& overcast_irradiance);

struct OceanFrameConstants {
  OceanFrameBlock frame;       // binding kOceanFrameBinding
  ScenePassBlock pass;         // binding kScenePassBinding (view_proj absolute, no clip plane)
  double resolved_mss = 0;     // sum of the cascades' slope variance
  double sub_cascade_mss = 0;  // slope variance not held by the cascades (the spectrum's, or Cox & Munk's)
};

// The ocean's sky cube map (ambient light reads a low mip of it; the
// reflection lookups are the reflection technique's, marea/gl/reflection.hpp).
struct OceanSkyCube {
  int mip_levels = 8;
};

// Everything the ocean program reads per frame: camera-relative transform,
// band constants of each cascade, the radiometry and the shading terms.
OceanFrameConstants ocean_frame_constants(const OceanRenderSettings& st, const FrameView& view,
                                          const OceanRadiometry& light, const OceanSimStats& sim,
                                          const OceanMeshDesc& mesh, const OceanSkyCube& sky, double time_s);

// projection * view * translate(eye): the transform of positions given
// relative to the eye (P - eye), whose translation cancels.
glm::mat4 camera_relative_view_proj(const FrameView& view);

}  // namespace marea::gl::detail
