// The renderers' per-frame constants without a GL context (issue 7):
// radiometry (exposure, sun and sky irradiance through the cloud deck, the
// water body's radiance), the band constants of the cascades, the
// camera-relative transform and the shading switches, each against its
// definition computed here independently.
#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

#include "gl/frame_constants.hpp"
#include "marea/optics.hpp"
#include "marea/spectrum.hpp"
#include "marea/water_optics.hpp"

namespace marea::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

PreethamSky sky(float elevation = 30, float turbidity = 2.5f) {
  return PreethamSky(
      {.sun_elevation_deg = elevation, .sun_azimuth_deg = 120, .turbidity = turbidity, .ground_albedo = 0.2});
}

void expect_near(const glm::vec3& a, const glm::dvec3& b, double rel) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], rel * std::abs(b[i]) + 1e-12) << "component " << i;
}

TEST(LakeConstants, RadiometryFollowsItsDefinitions) {
  gl::LakeSettings st;
  st.exposure = 2.5f;
  st.turbidity = 5.0f;
  st.water_turbidity = 2.0f;
  const PreethamSky m = sky(25, 5);
  const gl::detail::LakeRadiometry r = gl::detail::lake_radiometry(st, m, 8);
  EXPECT_FLOAT_EQ(r.exposure, 2.5f * gl::detail::kLakeBaseExposure);
  EXPECT_FLOAT_EQ(r.visibility_m, 75000.0f / 5.0f);
  EXPECT_FLOAT_EQ(r.sky_ambient_lod, 6.0f);
  EXPECT_FLOAT_EQ(gl::detail::lake_radiometry(st, m, 1).sky_ambient_lod, 0.0f) << "never a negative mip";
  expect_near(r.sun_dir, m.sun_direction(), 1e-6);
  expect_near(r.sun_irradiance, m.sun_irradiance(), 1e-6);
  // The water (marea/water_optics.hpp): L_body = r_rs E_d(0-) / n^2 with
  // E_d(0-) = E_sun (1 - F(sun)) sin(elevation) + E_sky (1 - 0.066).
  const optics::WaterOptics w = *optics::water_optics({.turbidity = 2.0});
  const double f_sun = optics::fresnel_dielectric(std::sin(glm::radians(25.0)), 1.0, st.ior);
  const glm::dvec3 e_d = m.sun_irradiance() * std::sin(glm::radians(25.0)) * (1.0 - f_sun) +
                         m.sky_irradiance() * (1.0 - optics::kUniformSkyReflectance);
  expect_near(r.water_radiance, w.subsurface_rrs_per_sr * e_d / (1.333 * 1.333), 1e-4);
  expect_near(r.extinction_per_m, w.extinction_per_m, 1e-6);
  const glm::dvec3 e_above = m.sun_irradiance() * std::sin(glm::radians(25.0)) + m.sky_irradiance();
  EXPECT_NEAR(r.down_transmission, e_d.g / e_above.g, 1e-5);
}

TEST(LakeConstants, WaterAndPassBlocksCarryTheDrawParameters) {
  gl::LakeDrawParams p;
  p.view_proj = glm::mat4(2.0f);
  p.eye = {1, 2, 3};
  p.water_level_m = 0.5f;
  p.ior = 1.4f;
  p.exact_fresnel = true;
  p.ripple_strength = 0.25f;
  p.wind_dir = {0, 1};
  p.time_s = 7200.0 + 3.0;
  p.heightmap_rect = {1, 2, 3, 4};
  p.extinction_per_m = {0.5f, 0.25f, 0.125f};
  p.water_radiance = {7, 8, 9};
  p.sun_dir = {0, 0.6f, 0.8f};
  p.sun_irradiance = {40, 41, 42};
  p.sun_glint = false;
  const gl::detail::LakeWaterBlock w = gl::detail::lake_water_block(p);
  EXPECT_EQ(w.u_water_level, 0.5f);
  EXPECT_EQ(w.u_ior, 1.4f);
  EXPECT_EQ(w.u_fresnel_exact, 1);
  EXPECT_EQ(w.u_ripple_strength, 0.25f);
  EXPECT_EQ(w.u_wind_dir, glm::vec2(0, 1));
  EXPECT_FLOAT_EQ(w.u_time, 3.0f) << "time wraps at an hour";
  EXPECT_EQ(w.u_heightmap_rect, glm::vec4(1, 2, 3, 4));
  EXPECT_EQ(w.u_extinction, p.extinction_per_m);
  EXPECT_EQ(w.u_water_radiance, p.water_radiance);
  EXPECT_EQ(w.u_sun_visible, 0.0f);
  const gl::detail::ScenePassBlock pass = gl::detail::lake_surface_pass_block(p);
  EXPECT_EQ(pass.u_view_proj, p.view_proj);
  EXPECT_EQ(pass.u_eye, p.eye);
  EXPECT_EQ(pass.u_sun_dir, p.sun_dir);
  EXPECT_EQ(pass.u_sun_irradiance, p.sun_irradiance);
  EXPECT_EQ(pass.u_clip_plane, glm::vec4(0, 0, 0, 1)) << "the water keeps everything";
  gl::ScenePass sp;
  sp.clip_plane = {0, -1, 0, 0.25f};
  sp.visibility_m = 1234;
  sp.sky_ambient_lod = 3;
  const gl::detail::ScenePassBlock b = gl::detail::scene_pass_block(sp);
  EXPECT_EQ(b.u_clip_plane, sp.clip_plane);
  EXPECT_EQ(b.u_visibility_m, 1234.0f);
  EXPECT_EQ(b.u_sky_ambient_lod, 3.0f);
}

TEST(OceanConstants, CloudDeckMovesTheLightFromTheSunToTheSky) {
  const PreethamSky m = sky(40);
  const glm::dvec3 overcast(3.0, 3.1, 3.3);
  gl::OceanRenderSettings st;
  st.exposure = 0.5f;
  st.overcast = 0.0f;
  const gl::detail::OceanRadiometry clear = gl::detail::ocean_radiometry(st, m, overcast);
  EXPECT_EQ(clear.e_sun, m.sun_irradiance());
  EXPECT_EQ(clear.e_sky, m.sky_irradiance());
  EXPECT_FLOAT_EQ(clear.exposure, 0.5f * gl::detail::kOceanBaseExposure);
  EXPECT_TRUE(clear.sun_disc);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(clear.e_down[i], m.sun_irradiance()[i] * std::sin(glm::radians(40.0)) + m.sky_irradiance()[i], 1e-9);
  st.overcast = 1.0f;
  const gl::detail::OceanRadiometry closed = gl::detail::ocean_radiometry(st, m, overcast);
  EXPECT_EQ(closed.e_sun, glm::dvec3(0));
  EXPECT_EQ(closed.e_sky, overcast);
  EXPECT_EQ(closed.e_down, overcast);
  EXPECT_FALSE(closed.sun_disc);
  st.overcast = 0.25f;
  const gl::detail::OceanRadiometry part = gl::detail::ocean_radiometry(st, m, overcast);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(part.e_sun[i], 0.75 * m.sun_irradiance()[i], 1e-9);
    EXPECT_NEAR(part.e_sky[i], 0.75 * m.sky_irradiance()[i] + 0.25 * overcast[i], 1e-9);
  }
}

gl::detail::OceanFrameConstants constants(const gl::detail::OceanSimStats& sim, const gl::OceanRenderSettings& st = {},
                                          double time_s = 0) {
  FrameView v;
  v.eye = {3, 7, -2};
  v.view = glm::lookAt(v.eye, v.eye + glm::vec3(0.3f, -0.1f, -1.0f), glm::vec3(0, 1, 0));
  v.projection = perspective(glm::radians(55.0f), 1.5f, 0.1f, kInfiniteFar, {});
  const gl::detail::OceanRadiometry light = gl::detail::ocean_radiometry(st, sky(), glm::dvec3(0));
  return gl::detail::ocean_frame_constants(st, v, light, sim, OceanMeshDesc{}, {.mip_levels = 8}, time_s);
}

TEST(OceanConstants, BandConstantsOfEachCascade) {
  gl::detail::OceanSimStats sim;
  sim.resolution = 256;
  sim.wind_speed_mps = 10;
  // A cascade with the CPU core's band, one without (its patch's own band).
  sim.cascades.push_back({.patch_m = 500,
                          .has_band = true,
                          .k_min_rad_per_m = 0.05,
                          .k_max_rad_per_m = 0.9,
                          .slope_variance = 0.01,
                          .height_variance_m2 = 0.3});
  sim.cascades.push_back({.patch_m = 50, .has_band = false, .slope_variance = 0.004, .height_variance_m2 = 0.01});
  const gl::detail::OceanFrameConstants k = constants(sim);
  const gl::detail::OceanFrameBlock& f = k.frame;
  EXPECT_EQ(f.u_cascades, 2);
  EXPECT_FLOAT_EQ(f.u_resolution, 256.0f);
  EXPECT_FLOAT_EQ(f.u_max_lod, 8.0f);
  EXPECT_FLOAT_EQ(f.u_cascade[0].inv_patch, 1.0f / 500);
  EXPECT_FLOAT_EQ(f.u_cascade[0].texel_m, 500.0f / 256);
  // k_lo = max(k_min, 2 pi / L): 0.05 > 0.01257.
  EXPECT_FLOAT_EQ(f.u_cascade[0].longest_m, static_cast<float>(2 * kPi / 0.05));
  EXPECT_FLOAT_EQ(f.u_cascade[0].log_band, static_cast<float>(std::log(0.9 / 0.05)));
  EXPECT_FLOAT_EQ(f.u_cascade[0].slope_var, 0.01f);
  // Without a band: 2 pi / L .. pi n / L, the longest wave is the patch.
  EXPECT_FLOAT_EQ(f.u_cascade[1].longest_m, 50.0f);
  EXPECT_FLOAT_EQ(f.u_cascade[1].log_band, static_cast<float>(std::log(256.0 / 2)));
  // Hs = 4 sqrt(m0); Cox & Munk's slopes the cascades do not hold.
  EXPECT_FLOAT_EQ(f.u_hs, static_cast<float>(4 * std::sqrt(0.31)));
  EXPECT_DOUBLE_EQ(k.resolved_mss, 0.014);
  EXPECT_DOUBLE_EQ(k.sub_cascade_mss, cox_munk_mean_square_slope(10) - 0.014);
  EXPECT_FLOAT_EQ(f.u_sub_mss, static_cast<float>(k.sub_cascade_mss));
  EXPECT_EQ(f.u_cascade[2].inv_patch, 0.0f) << "unused cascades stay zero";
}

TEST(OceanConstants, FlatSeaTooManyCascadesAndTooMuchSlope) {
  gl::detail::OceanSimStats flat;
  flat.wind_speed_mps = 5;
  const gl::detail::OceanFrameConstants k = constants(flat);
  EXPECT_EQ(k.frame.u_cascades, 0);
  EXPECT_EQ(k.frame.u_hs, 0.0f);
  EXPECT_FLOAT_EQ(k.frame.u_resolution, 1.0f) << "resolution at least 1";
  EXPECT_DOUBLE_EQ(k.sub_cascade_mss, cox_munk_mean_square_slope(5));
  gl::detail::OceanSimStats many;
  many.resolution = 64;
  for (int c = 0; c < 11; ++c) many.cascades.push_back({.patch_m = 100.0 / (c + 1), .slope_variance = 0.05});
  const gl::detail::OceanFrameConstants m = constants(many);
  EXPECT_EQ(m.frame.u_cascades, gl::detail::kMaxCascades);
  EXPECT_DOUBLE_EQ(m.resolved_mss, 0.05 * gl::detail::kMaxCascades);
  EXPECT_EQ(m.sub_cascade_mss, 0.0) << "never negative when the cascades hold more than Cox & Munk";
}

TEST(OceanConstants, TheSpectrumsUnresolvedSlopeReplacesCoxAndMunk) {
  // With the spectrum's sub-cascade slope variance known, the uniform block
  // carries it, so resolved + unresolved is the spectrum's total rather than
  // Cox & Munk's.
  gl::detail::OceanSimStats sim;
  sim.resolution = 64;
  sim.wind_speed_mps = 10;
  sim.cascades.push_back({.patch_m = 100, .slope_variance = 0.02});
  sim.cascades.push_back({.patch_m = 10, .slope_variance = 0.015});
  sim.has_unresolved_mss = true;
  sim.unresolved_mss = 0.012;
  const gl::detail::OceanFrameConstants k = constants(sim);
  EXPECT_DOUBLE_EQ(k.sub_cascade_mss, 0.012);
  EXPECT_FLOAT_EQ(k.frame.u_sub_mss, 0.012f);
  EXPECT_DOUBLE_EQ(k.resolved_mss + k.sub_cascade_mss, 0.047);
  EXPECT_NE(k.sub_cascade_mss, cox_munk_mean_square_slope(10) - 0.035);
}

TEST(OceanConstants, CameraRelativeTransformEqualsTheAbsoluteOne) {
  const gl::detail::OceanFrameConstants k = constants({});
  const glm::vec3 eye(3, 7, -2);
  EXPECT_EQ(k.pass.u_eye, eye);
  for (const glm::vec3 p : {glm::vec3(0, 0, -50), glm::vec3(40, -1, -300), glm::vec3(-9, 2, 10)}) {
    const glm::vec4 rel = k.frame.u_view_proj_rel * glm::vec4(p - eye, 1.0f);
    const glm::vec4 abs = k.pass.u_view_proj * glm::vec4(p, 1.0f);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(rel[i], abs[i], 1e-3f * (std::abs(abs[i]) + 1.0f)) << i;
  }
}

TEST(OceanConstants, SettingsReachTheirMembers) {
  gl::OceanRenderSettings st;
  st.ior = 1.5f;
  st.fresnel = gl::FresnelModel::exact;
  st.foam_softness = 0.5f;
  st.visibility_m = 0;
  st.turbidity = 3;
  EXPECT_EQ(constants({}, st).frame.u_flags, 255);
  const gl::detail::OceanFrameConstants k = constants({}, st, 3600.0 + 12.5);
  EXPECT_EQ(k.frame.u_ior, 1.5f);
  EXPECT_EQ(k.frame.u_fresnel_exact, 1);
  EXPECT_EQ(k.frame.u_foam_softness, 0.5f);
  EXPECT_FLOAT_EQ(k.frame.u_time, 12.5f) << "time wraps at an hour";
  EXPECT_FLOAT_EQ(k.pass.u_visibility_m, static_cast<float>(sky().visibility_m())) << "0 = the sky's own air";
  EXPECT_FLOAT_EQ(k.pass.u_sky_ambient_lod, 6.0f);
  st.visibility_m = 5000;
  EXPECT_FLOAT_EQ(constants({}, st).pass.u_visibility_m, 5000.0f);
  // Each toggle is one bit.
  bool gl::OceanRenderSettings::*toggles[] = {
      &gl::OceanRenderSettings::sun_specular,  &gl::OceanRenderSettings::sky_reflection,
      &gl::OceanRenderSettings::body_colour,   &gl::OceanRenderSettings::subsurface_scattering,
      &gl::OceanRenderSettings::foam,          &gl::OceanRenderSettings::aerial_perspective,
      &gl::OceanRenderSettings::pixel_normals, &gl::OceanRenderSettings::unresolved_roughness};
  for (int bit = 0; bit < 8; ++bit) {
    gl::OceanRenderSettings off;
    off.*toggles[bit] = false;
    EXPECT_EQ(constants({}, off).frame.u_flags, 255 & ~(1 << bit)) << bit;
  }
  // The water's optics from its turbidity (marea/water_optics.hpp): the
  // body radiance is r_rs E_d(0-) / n^2 under the sun and sky that reach
  // the sea, the attenuation the beam's c.
  const gl::detail::OceanRadiometry light = gl::detail::ocean_radiometry(st, sky(), glm::dvec3(0));
  st.water_turbidity = 3.0f;
  const optics::WaterOptics w = *optics::water_optics({.turbidity = 3.0});
  const optics::Downwelling down{
      .sun_irradiance = light.e_sun, .sun_cos = light.sun_dir.y, .sky_irradiance = light.e_sky, .ior = st.ior};
  const double t_in = optics::downwelling_transmittance(down).g;
  const double e_d = light.e_down.g * t_in;  // E_d(0-), green
  EXPECT_NEAR(constants({}, st).frame.u_body_radiance.g,
              w.subsurface_rrs_per_sr.g * e_d / static_cast<double>(st.ior * st.ior), 1e-5 * e_d);
  expect_near(constants({}, st).frame.u_absorption, w.extinction_per_m, 1e-6);
  EXPECT_FLOAT_EQ(constants({}, st).frame.u_down_transmission, static_cast<float>(t_in));
  EXPECT_GT(t_in, 0.9);
  EXPECT_LT(t_in, 0.98);
}

}  // namespace
}  // namespace marea::test

namespace marea::test {
namespace {

// Far from the origin (surface.glsl): the eye's phase in each cascade's
// period is computed in double, and the camera-relative transform of a
// camera 10^7 m out equals the same camera's at the origin.
TEST(FarOrigin, EyePhaseIsTheDoublePrecisionFraction) {
  const glm::vec2 p = gl::detail::eye_phase(1e7 + 3.25, -1e7 - 0.5, 15.625);
  EXPECT_NEAR(p.x, 3.25 / 15.625, 1e-6);
  EXPECT_NEAR(p.y, 1.0 - 0.5 / 15.625, 1e-6);
  // A float division there would be off by a large part of a period.
  const float naive = static_cast<float>(1e7 + 3.25) / 15.625f;
  EXPECT_GT(std::abs((naive - std::floor(naive)) - p.x), 0.01);
}

TEST(FarOrigin, CameraRelativeTransformDoesNotDependOnTheDistance) {
  Camera c;
  c.yaw_deg = 213.0f;
  c.pitch_deg = -8.0f;
  c.position = {0.0f, 10.0f, 0.0f};
  const glm::mat4 near_vp = gl::detail::camera_relative_view_proj(gl::OceanRenderer::frame_view(c, 16.0f / 9.0f));
  for (const float far : {1e6f, 1e7f}) {
    c.position = {far, 10.0f, -far};
    const glm::mat4 far_vp = gl::detail::camera_relative_view_proj(gl::OceanRenderer::frame_view(c, 16.0f / 9.0f));
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) EXPECT_NEAR(far_vp[i][j], near_vp[i][j], 1e-5) << far << " m, [" << i << "][" << j << "]";
  }
}

}  // namespace
}  // namespace marea::test
