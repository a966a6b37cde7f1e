// Member tables of the std140 blocks (uniform_blocks.hpp). GL-free.
#include "uniform_blocks.hpp"

namespace marea::gl::detail {

#define MAREA_STD140(T, member, type) \
  Std140Member { #member, offsetof(T, member), Std140Type::type }

std::vector<Std140Member> std140_members(const ScenePassBlock*) {
  using T = ScenePassBlock;
  return {MAREA_STD140(T, u_view_proj, mat4),     MAREA_STD140(T, u_clip_plane, vec4),
          MAREA_STD140(T, u_eye, vec3),           MAREA_STD140(T, u_sky_ambient_lod, float_),
          MAREA_STD140(T, u_sun_dir, vec3),       MAREA_STD140(T, u_visibility_m, float_),
          MAREA_STD140(T, u_sun_irradiance, vec3)};
}

std::vector<Std140Member> std140_members(const OceanFrameBlock*) {
  using T = OceanFrameBlock;
  std::vector<Std140Member> m = {MAREA_STD140(T, u_view_proj_rel, mat4),
                                 MAREA_STD140(T, u_sky_irradiance, vec3),
                                 MAREA_STD140(T, u_sub_mss, float_),
                                 MAREA_STD140(T, u_body_radiance, vec3),
                                 MAREA_STD140(T, u_hs, float_),
                                 MAREA_STD140(T, u_absorption, vec3),
                                 MAREA_STD140(T, u_ior, float_),
                                 MAREA_STD140(T, u_half2, float_),
                                 MAREA_STD140(T, u_skirt_scale, float_),
                                 MAREA_STD140(T, u_resolution, float_),
                                 MAREA_STD140(T, u_max_lod, float_),
                                 MAREA_STD140(T, u_cascades, int_),
                                 MAREA_STD140(T, u_fresnel_exact, int_),
                                 MAREA_STD140(T, u_flags, int_),
                                 MAREA_STD140(T, u_time, float_),
                                 MAREA_STD140(T, u_subsurface, float_),
                                 MAREA_STD140(T, u_foam_intensity, float_),
                                 MAREA_STD140(T, u_foam_albedo, float_),
                                 MAREA_STD140(T, u_foam_threshold, float_),
                                 MAREA_STD140(T, u_foam_softness, float_),
                                 MAREA_STD140(T, u_down_transmission, float_)};
  using C = OceanCascadeStd140;
  const Std140Member fields[] = {MAREA_STD140(C, inv_patch, float_), MAREA_STD140(C, texel_m, float_),
                                 MAREA_STD140(C, longest_m, float_), MAREA_STD140(C, slope_var, float_),
                                 MAREA_STD140(C, log_band, float_)};
  for (int c = 0; c < kMaxCascades; ++c)
    for (const Std140Member& f : fields)
      m.push_back({"u_cascade[" + std::to_string(c) + "]." + f.name,
                   offsetof(T, u_cascade) + static_cast<size_t>(c) * sizeof(C) + f.offset, f.type});
  return m;
}

std::vector<Std140Member> std140_members(const LakeWaterBlock*) {
  using T = LakeWaterBlock;
  return {MAREA_STD140(T, u_heightmap_rect, vec4),
          MAREA_STD140(T, u_extinction, vec3),
          MAREA_STD140(T, u_water_level, float_),
          MAREA_STD140(T, u_water_radiance, vec3),
          MAREA_STD140(T, u_ior, float_),
          MAREA_STD140(T, u_wind_dir, vec2),
          MAREA_STD140(T, u_ripple_strength, float_),
          MAREA_STD140(T, u_time, float_),
          MAREA_STD140(T, u_fresnel_exact, int_),
          MAREA_STD140(T, u_sun_visible, float_),
          MAREA_STD140(T, u_down_transmission, float_)};
}

std::vector<Std140Member> std140_members(const DisplayBlock*) {
  using T = DisplayBlock;
  return {MAREA_STD140(T, u_display, int_), MAREA_STD140(T, u_exposure, float_)};
}

std::vector<Std140Member> std140_members(const SkyViewBlock*) {
  using T = SkyViewBlock;
  return {MAREA_STD140(T, u_inv_view_proj, mat4), MAREA_STD140(T, u_far_z, float_),
          MAREA_STD140(T, u_near_z, float_)};
}

std::vector<Std140Member> std140_members(const PreethamSkyBlock*) {
  using T = PreethamSkyBlock;
  return {MAREA_STD140(T, u_perez_a, vec3),  MAREA_STD140(T, u_dim, float_),    MAREA_STD140(T, u_perez_b, vec3),
          MAREA_STD140(T, u_perez_c, vec3),  MAREA_STD140(T, u_perez_d, vec3),  MAREA_STD140(T, u_perez_e, vec3),
          MAREA_STD140(T, u_zenith, vec3),   MAREA_STD140(T, u_inv_norm, vec3), MAREA_STD140(T, u_sky_sun_dir, vec3),
          MAREA_STD140(T, u_ground, vec3)};
}

std::vector<Std140Member> std140_members(const SkyboxBlock*) {
  using T = SkyboxBlock;
  return {MAREA_STD140(T, u_sun_dir, vec3), MAREA_STD140(T, u_sun_cos_radius, float_),
          MAREA_STD140(T, u_sun_radiance, vec3), MAREA_STD140(T, u_env_scale, float_),
          MAREA_STD140(T, u_draw_sun, int_), MAREA_STD140(T, u_limb_u, float_),
          MAREA_STD140(T, u_limb_alpha, vec3)};
}

std::vector<Std140Member> std140_members(const AtmosphereSkyBlock*) {
  using T = AtmosphereSkyBlock;
  return {MAREA_STD140(T, u_atmo_sun_dir, vec3), MAREA_STD140(T, u_atmo_ground, vec3)};
}

std::vector<Std140Member> std140_members(const OceanSkyCaptureBlock*) {
  using T = OceanSkyCaptureBlock;
  return {MAREA_STD140(T, u_overcast_tint, vec3),     MAREA_STD140(T, u_overcast, float_),
          MAREA_STD140(T, u_overcast_zenith, float_), MAREA_STD140(T, u_sea_mss, float_),
          MAREA_STD140(T, u_sea_ior, float_),         MAREA_STD140(T, u_sea_fresnel_exact, int_),
          MAREA_STD140(T, u_sea_body, vec3)};
}

std::vector<Std140Member> std140_members(const OceanSimBlock*) {
  using T = OceanSimBlock;
  std::vector<Std140Member> m = {MAREA_STD140(T, u_n, int_),          MAREA_STD140(T, u_cascades, int_),
                                 MAREA_STD140(T, u_dt_ref_s, float_), MAREA_STD140(T, u_lambda, float_),
                                 MAREA_STD140(T, u_decay, float_),    MAREA_STD140(T, u_gain, float_),
                                 MAREA_STD140(T, u_threshold, float_), MAREA_STD140(T, u_softness, float_)};
  m.push_back({"u_dk[0]", offsetof(T, u_dk), Std140Type::float_, kMaxCascades});
  m.push_back({"u_patch_m[0]", offsetof(T, u_patch_m), Std140Type::float_, kMaxCascades});
  m.push_back(MAREA_STD140(T, u_foam_cascade, int_));
  for (Std140Member e : {MAREA_STD140(T, u_foam_r0x, int_), MAREA_STD140(T, u_foam_r0z, int_),
                         MAREA_STD140(T, u_foam_p0x, int_), MAREA_STD140(T, u_foam_p0z, int_),
                         MAREA_STD140(T, u_foam_shift_x, int_), MAREA_STD140(T, u_foam_shift_z, int_)})
    m.push_back(e);
  m.push_back({"u_foam_base[0]", offsetof(T, u_foam_base), Std140Type::vec2, kMaxCascades});
  return m;
}

std::vector<Std140Member> std140_members(const SceneRefractionBlock*) {
  using T = SceneRefractionBlock;
  return {MAREA_STD140(T, u_scene_view_proj_rel, mat4),     MAREA_STD140(T, u_scene_inv_view_proj_rel, mat4),
          MAREA_STD140(T, u_scene_inv_size, vec2),          MAREA_STD140(T, u_scene_refraction, int_),
          MAREA_STD140(T, u_scene_depth_zero_to_one, int_), MAREA_STD140(T, u_scene_far_depth, float_)};
}

std::vector<Std140Member> std140_members(const SurfaceLayersBlock*) {
  using T = SurfaceLayersBlock;
  return {MAREA_STD140(T, u_layer_count, int_),
          {"u_layer_rect[0]", offsetof(T, u_layer_rect), Std140Type::vec4, kMaxLayers},
          {"u_layer_fade[0]", offsetof(T, u_layer_fade), Std140Type::vec2, kMaxLayers},
          {"u_layer_weight[0]", offsetof(T, u_layer_weight), Std140Type::float_, kMaxLayers},
          {"u_layer_has_slopes[0]", offsetof(T, u_layer_has_slopes), Std140Type::int_, kMaxLayers}};
}

std::vector<Std140Member> std140_members(const UnderwaterBlock*) {
  using T = UnderwaterBlock;
  return {MAREA_STD140(T, u_uw_extinction, vec3), MAREA_STD140(T, u_uw_level, float_),
          MAREA_STD140(T, u_uw_radiance, vec3),   MAREA_STD140(T, u_uw_on, int_),
          MAREA_STD140(T, u_uw_ior_rgb, vec3),    MAREA_STD140(T, u_uw_sun_cos_t, float_),
          MAREA_STD140(T, u_uw_eye, vec3),        MAREA_STD140(T, u_uw_dispersion, int_)};
}

#undef MAREA_STD140

}  // namespace marea::gl::detail
