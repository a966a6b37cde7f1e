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
                                 MAREA_STD140(T, u_foam_softness, float_)};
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
          MAREA_STD140(T, u_sun_visible, float_)};
}

#undef MAREA_STD140

}  // namespace marea::gl::detail
