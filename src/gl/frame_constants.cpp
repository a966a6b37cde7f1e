// The renderers' per-frame constants (frame_constants.hpp). GL-free.
#include "frame_constants.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

#include "marea/spectrum.hpp"

namespace marea::gl::detail {
namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

float visibility_from_turbidity(float turbidity) { return 75000.0f / turbidity; }

optics::WaterOptics water_optics_of(float water_turbidity) {
  // Settings arrive clamped to 0..10 (settings_clamp.cpp); a value that
  // still fails (not possible after clamping) falls back to pure water.
  const double t = std::clamp(static_cast<double>(water_turbidity), 0.0, optics::kMaxTurbidity);
  Result<optics::WaterOptics> w = optics::water_optics({.turbidity = std::isfinite(t) ? t : 0.0});
  return w ? *w : optics::WaterOptics{};
}

optics::Downwelling downwelling(const SkyModel& sky, double ior) {
  return {.sun_irradiance = sky.sun_irradiance(),
          .sun_cos = sky.sun_direction().y,
          .sky_irradiance = sky.sky_irradiance(),
          .ior = ior};
}

LakeRadiometry lake_radiometry(const LakeSettings& st, const SkyModel& sky, int sky_mip_levels) {
  LakeRadiometry r;
  r.exposure = st.exposure * kLakeBaseExposure;
  r.sun_dir = glm::vec3(sky.sun_direction());
  r.sun_irradiance = glm::vec3(sky.sun_irradiance());
  r.sky_ambient_lod = static_cast<float>(std::max(0, sky_mip_levels - 2));
  // Aerial perspective from the sky's own atmosphere (75 km / T for Preetham's).
  r.visibility_m = static_cast<float>(sky.visibility_m());
  // The water's optics from its turbidity (marea/water_optics.hpp): beam
  // attenuation c = a + b for Beer-Lambert, the deep body's radiance
  // r_rs E_d(0-) / n^2 under the sun and sky, the light that enters.
  const optics::WaterOptics water = water_optics_of(st.water_turbidity);
  const optics::Downwelling light = downwelling(sky, st.ior);
  r.extinction_per_m = glm::vec3(water.extinction_per_m);
  r.water_radiance = glm::vec3(optics::body_radiance(water, light));
  r.down_transmission = static_cast<float>(optics::downwelling_transmittance(light).g);
  return r;
}

ScenePassBlock scene_pass_block(const ScenePass& pass) {
  ScenePassBlock b;
  b.u_view_proj = pass.view_proj;
  b.u_clip_plane = pass.clip_plane;
  b.u_eye = pass.eye;
  b.u_sky_ambient_lod = pass.sky_ambient_lod;
  b.u_sun_dir = pass.sun_dir;
  b.u_visibility_m = pass.visibility_m;
  b.u_sun_irradiance = pass.sun_irradiance;
  return b;
}

ScenePassBlock lake_surface_pass_block(const LakeDrawParams& p) {
  ScenePassBlock b;  // no clip plane; ambient and haze are not the water's
  b.u_view_proj = p.view_proj;
  b.u_eye = p.eye;
  b.u_sun_dir = p.sun_dir;
  b.u_sun_irradiance = p.sun_irradiance;
  return b;
}

LakeWaterBlock lake_water_block(const LakeDrawParams& p) {
  LakeWaterBlock b;
  b.u_heightmap_rect = p.heightmap_rect;
  b.u_water_level = p.water_level_m;
  b.u_extinction = p.extinction_per_m;
  b.u_ior = p.ior;
  b.u_fresnel_exact = p.exact_fresnel ? 1 : 0;
  b.u_water_radiance = p.water_radiance;
  b.u_wind_dir = p.wind_dir;
  b.u_ripple_strength = p.ripple_strength;
  // Ripple phases need seconds modulo a long period in float: 2^-10 s
  // resolution up to ~4.6 h is plenty; wrap at an hour.
  b.u_time = static_cast<float>(std::fmod(p.time_s, 3600.0));
  b.u_sun_visible = p.sun_glint ? 1.0f : 0.0f;
  b.u_down_transmission = p.down_transmission;
  return b;
}

optics::Downwelling ocean_downwelling(const OceanRadiometry& light, double ior) {
  return {.sun_irradiance = light.e_sun, .sun_cos = light.sun_dir.y, .sky_irradiance = light.e_sky, .ior = ior};
}

OceanRadiometry ocean_radiometry(const OceanRenderSettings& st, const SkyModel& sky,
                                 const glm::dvec3& overcast_irradiance) {
  OceanRadiometry r;
  r.sun_dir = sky.sun_direction();
  const double clear = 1.0 - static_cast<double>(st.overcast);
  // Light reaching the sea: the direct sun is cut by the cloud deck; the
  // overcast sky's own light is what OceanSky put in the cube map.
  r.e_sun = sky.sun_irradiance() * clear;
  r.e_sky = sky.sky_irradiance() * clear + overcast_irradiance * (1.0 - clear);
  r.e_down = r.e_sun * std::max(r.sun_dir.y, 0.0) + r.e_sky;
  r.exposure = st.exposure * kOceanBaseExposure;
  r.sun_disc = st.overcast < 0.5f;
  r.visibility_m = sky.visibility_m();
  return r;
}

glm::mat4 camera_relative_view_proj(const FrameView& view) {
  // Positions arrive as P - eye, so the view's own translation cancels:
  // V (P - eye) + (V eye + t). The residual V eye + t is computed in double;
  // for a view built from `eye` it is rounding alone (|eye| times float
  // epsilon: 0.6 m at 10^7 m, which would shift the whole sea) and is
  // dropped; a caller's view from elsewhere keeps its offset.
  const glm::dmat4 v(view.view);
  const glm::dvec3 eye(view.eye);
  const glm::dvec3 residual = glm::dmat3(v) * eye + glm::dvec3(v[3]);
  const double rounding = 4.0 * 1.2e-7 * (glm::length(eye) + glm::length(glm::dvec3(v[3])));
  glm::mat4 rel = glm::mat4(glm::mat3(view.view));
  if (glm::length(residual) > rounding) rel[3] = glm::vec4(glm::vec3(residual), 1.0f);
  return view.projection * rel;
}

OceanFrameConstants ocean_frame_constants(const OceanRenderSettings& st, const FrameView& view,
                                          const OceanRadiometry& light, const OceanSimStats& sim,
                                          const OceanMeshDesc& mesh, const OceanSkyCube& sky, double time_s) {
  OceanFrameConstants k;
  OceanFrameBlock& f = k.frame;
  // Camera and mesh.
  f.u_view_proj_rel = camera_relative_view_proj(view);
  f.u_half2 = 2.0f * static_cast<float>(mesh.ring_half_cells);
  f.u_skirt_scale = static_cast<float>(mesh.skirt_scale);

  // Band constants of each cascade: the texture mapping (uv = x / L_c), the
  // longest wave (geometry fade), the slope variance and the band's width
  // in ln k (the roughness its mips average away).
  const int cascades = std::min(static_cast<int>(sim.cascades.size()), kMaxCascades);
  const int n = std::max(sim.resolution, 1);
  f.u_cascades = cascades;
  f.u_resolution = static_cast<float>(n);
  f.u_max_lod = static_cast<float>(std::log2(static_cast<double>(n)));
  double m0 = 0;
  for (int c = 0; c < cascades; ++c) {
    const CascadeStats& cs = sim.cascades[static_cast<size_t>(c)];
    const double patch = cs.patch_m;
    double k_lo = 2 * kPi / patch, k_hi = kPi * n / patch;
    if (cs.has_band) {
      k_lo = std::max(cs.k_min_rad_per_m, 2 * kPi / patch);
      k_hi = std::max(cs.k_max_rad_per_m, k_lo * 1.0001);
    }
    OceanCascadeStd140& b = f.u_cascade[c];
    b.inv_patch = static_cast<float>(1.0 / patch);
    b.texel_m = static_cast<float>(patch / n);
    b.longest_m = static_cast<float>(2 * kPi / k_lo);
    b.slope_var = static_cast<float>(cs.slope_variance);
    b.log_band = static_cast<float>(std::log(k_hi / k_lo));
    k.resolved_mss += cs.slope_variance;
    m0 += cs.height_variance_m2;
  }
  // The sub-cascade (capillary) band: integrated from a spectrum with a
  // short-wave end (Elfouhaily), so resolved + unresolved is its total; for
  // the others Cox & Munk's clean-surface mean-square slope stands for the
  // whole sea's and the cascades' part is taken off it.
  k.sub_cascade_mss = sim.has_unresolved_mss
                          ? std::max(sim.unresolved_mss, 0.0)
                          : std::max(cox_munk_mean_square_slope(sim.wind_speed_mps) - k.resolved_mss, 0.0);
  f.u_sub_mss = static_cast<float>(k.sub_cascade_mss);
  f.u_hs = static_cast<float>(4.0 * std::sqrt(m0));  // Hs = 4 sqrt(m0)

  // Light and optics: the water's from its turbidity (marea/water_optics.hpp),
  // the body's radiance r_rs E_d(0-) / n^2 under this sun and sky.
  f.u_sky_irradiance = glm::vec3(light.e_sky);
  f.u_ior = st.ior;
  f.u_fresnel_exact = st.fresnel == FresnelModel::exact ? 1 : 0;
  const optics::WaterOptics water = water_optics_of(st.water_turbidity);
  const optics::Downwelling down = ocean_downwelling(light, st.ior);
  f.u_body_radiance = glm::vec3(optics::body_radiance(water, down));
  f.u_absorption = glm::vec3(water.extinction_per_m);
  f.u_down_transmission = static_cast<float>(optics::downwelling_transmittance(down).g);
  f.u_subsurface = st.subsurface;
  f.u_foam_intensity = st.foam_intensity;
  f.u_foam_albedo = st.foam_albedo;
  f.u_foam_threshold = st.foam_jacobian_threshold;
  f.u_foam_softness = st.foam_softness;
  f.u_time = static_cast<float>(std::fmod(time_s, 3600.0));
  f.u_flags = (st.sun_specular ? 1 : 0) | (st.sky_reflection ? 2 : 0) | (st.body_colour ? 4 : 0) |
              (st.subsurface_scattering ? 8 : 0) | (st.foam ? 16 : 0) | (st.aerial_perspective ? 32 : 0) |
              (st.pixel_normals ? 64 : 0) | (st.unresolved_roughness ? 128 : 0);

  // The pass: eye, sun, ambient and haze (common/lighting.glsl).
  ScenePassBlock& p = k.pass;
  p.u_view_proj = view.projection * view.view;
  p.u_eye = view.eye;
  p.u_sky_ambient_lod = static_cast<float>(std::max(0, sky.mip_levels - 2));
  p.u_sun_dir = glm::vec3(light.sun_dir);
  // 0: the haze of the sky's own atmosphere (SkyModel::visibility_m), or
  // 75 km / T where no sky set it.
  p.u_visibility_m = st.visibility_m > 0      ? st.visibility_m
                     : light.visibility_m > 0 ? static_cast<float>(light.visibility_m)
                                              : visibility_from_turbidity(st.turbidity);
  p.u_sun_irradiance = glm::vec3(light.e_sun);
  return k;
}

}  // namespace marea::gl::detail
