// The lake's fragment stage (R14, R15, R18): the reflection technique's
// lookups of the reflection and the refraction (shaders/reflection/),
// mixed by the Fresnel term, with animated
// ripple normals, a sun glint, and Beer-Lambert depth darkening of what is
// seen through the water.
// The eye and the sun (u_sun_dir, u_sun_irradiance, klux) come from the
// ScenePass block, the water's constants from LakeWater (lake_water.glsl).
#include "common/noise.glsl"
#include "common/optics.glsl"
#include "common/scene.glsl"
#include "common/tonemap.glsl"
#include "lake_water.glsl"
#include "reflection/technique.glsl"
#include "common/surface_layers.glsl"
#include "common/scene_refraction.glsl"
#include "common/gusts.glsl"
#include "common/water_column.glsl"
#include "shore.glsl"
#include "ripples.glsl"
#include "common/underwater_surface.glsl"
#include "common/underwater_mirror.glsl"
in vec3 v_world;
in vec2 v_rest;
in vec3 v_incident;
in vec3 v_normal;
in float v_fresnel;
in vec3 v_reflect;
in vec3 v_refract;

uniform sampler2D u_heightmap;       // terrain height, m, over the square below (u_heightmap_rect)
uniform int u_reflection_roughness = 0;  // 1: reflection_radiance gets the unresolved roughness (set by PlanarReflection::bind)
layout(location = 0) out vec4 o_colour;

void main() {
  bool above = u_eye.y >= u_water_level;
  float n1 = above ? 1.0 : u_ior, n2 = above ? u_ior : 1.0;
  vec3 i = normalize(v_incident);
  vec3 n = v_normal;
  float fresnel = v_fresnel;
  vec3 r = v_reflect;
  vec3 t = v_refract;
  float rough_var = 0.0;
  float gust_var_calm = -1.0;  // the ripples' unresolved variance without the gust (< 0: no gust here)
  // Extra layers' slopes (dynamic waves), filtered by the pixel's footprint.
  vec2 rest_dx = dFdx(v_rest), rest_dy = dFdy(v_rest);
  vec2 layer_slope = u_layer_count > 0 ? layers_slope(v_rest, rest_dx, rest_dy) : vec2(0.0);
  bool layered = u_layer_count > 0;
  if (u_ripple_strength > 0.0 || layered) {
    vec3 rn = vec3(0.0, 1.0, 0.0);
    if (u_ripple_strength > 0.0) {
      // Per-pixel footprint of the surface, m, for the ripples' filtering.
      float footprint = max(length(dFdx(v_world.xz)), length(dFdy(v_world.xz)));
      rn = ripple_normal(v_world.xz, footprint, rough_var);
      if (u_gust_on != 0) {
        // Wind gusts: the ripples' slope variance, drawn and unresolved,
        // grows by Cox & Munk's mss(U F) / mss(U) (marea/gusts.hpp).
        float m = max(gust_at(v_world.xz).g, 0.0);
        rn = normalize(vec3(rn.x * sqrt(m), rn.y, rn.z * sqrt(m)));
        gust_var_calm = rough_var;
        rough_var *= m;
      }
    }
    // Slopes add (both small-slope fields): n ~ (-sx, 1, -sz).
    if (layered) rn = normalize(vec3(rn.x / rn.y - layer_slope.x, 1.0, rn.z / rn.y - layer_slope.y));
    n = above ? rn : -rn;
    // A normal tilted away from the eye would light the back of a wave.
    if (dot(-i, n) < 0.02) n = normalize(n + (0.02 - dot(-i, n)) * -i);
    fresnel = fresnel_term(dot(-i, n), n1, n2, u_fresnel_exact);
    r = reflect(i, n);
    t = refract(i, n, n1 / n2);
  }
  // Reflection: keep the ray above the plane (a rippled normal can send it below).
  if (above) r.y = max(r.y, 0.003);
  // The ripples' unresolved roughness blurs the reflection for a technique
  // that asks for it (planar); the cube map techniques keep their sharp look.
  vec3 l_reflect = reflection_radiance(v_world, normalize(r), u_reflection_roughness != 0 ? sqrt(rough_var) : 0.0);

  // Refraction: what lies at the end of t, darkened by the water it crosses.
  vec3 l_refract = vec3(0.0);
  float bed_depth = 1e4;  // m of water over the terrain here (shore.glsl)
  if (dot(t, t) > 0.0 && above) {
    vec2 uv = (v_world.xz - u_heightmap_rect.xy) * u_heightmap_rect.zw;
    float depth = max(u_water_level - texture(u_heightmap, uv).r, 0.0);  // m
    bed_depth = depth;
    float cos_t = max(-t.y, 0.05);
    float path_up = depth / cos_t;                    // bed -> surface along the refracted ray
    // The sun's light reaches the bed along its own refracted direction.
    float sin_s = sqrt(max(1.0 - u_sun_dir.y * u_sun_dir.y, 0.0)) / u_ior;
    float path_down = depth / sqrt(max(1.0 - sin_s * sin_s, 0.05));
    vec3 bed = refraction_radiance(v_world, normalize(t), path_up);
    if (u_uw_dispersion != 0) bed = dispersed_refraction(v_world, i, n, path_up);  // per channel (underwater_surface.glsl)
    // The caller's scene under the water (FrameTarget's scene textures),
    // where it lies in front of the lake's own bed along the ray.
    vec3 l_scene;
    float scene_path, scene_depth;
    if (scene_refracted(v_world - u_eye, normalize(t), l_scene, scene_path, scene_depth) && scene_path < path_up) {
      bed = l_scene;
      path_up = scene_path;
      path_down = scene_depth / sqrt(max(1.0 - sin_s * sin_s, 0.05));
    }
    l_refract = water_column(bed, path_up, path_down, u_extinction, u_water_radiance, u_down_transmission);
  } else if (!above) {
    l_refract = reflection_radiance(v_world, normalize(t), 0.0);
  }

  // Sun glint: normalised Blinn-Phong lobe whose width follows the slope
  // variance the ripples could not draw (Beckmann: exponent ~ 2 / sigma^2 - 2).
  vec3 glint = vec3(0.0);
  if (above && u_sun_visible > 0.0 && u_sun_dir.y > 0.0) {
    vec3 h = normalize(u_sun_dir - i);
    float var = 0.0006 + rough_var;
    float s = 2.0 / var - 2.0;
    float ndh = max(dot(n, h), 0.0);
    float f_sun = fresnel_term(max(dot(u_sun_dir, h), 0.0), n1, n2, u_fresnel_exact);
    glint = u_sun_irradiance * f_sun * (s + 8.0) / (8.0 * 3.14159265) * pow(ndh, s) * max(dot(n, u_sun_dir), 0.0);
  }

  // Inside a gust its rougher facets hide more of the reflection at grazing
  // views (common/gusts.glsl; 0.0006 is the glint's floor above): the patch darkens.
  if (gust_var_calm >= 0.0 && rough_var > gust_var_calm)
    l_reflect *= gust_masking_change(dot(-i, n), 0.0006 + gust_var_calm, 0.0006 + rough_var);
  vec3 l = mix(l_refract, l_reflect, fresnel) + glint;
  // From below: Snell's window, per channel with dispersion (common/underwater_surface.glsl).
  // It mirrors the caller's scene under the water, else the deep body (common/underwater_mirror.glsl).
  if (!above) {
    vec3 i_eye = normalize(v_world - u_eye);
    vec3 below = underwater_below(v_world - u_eye, reflect(i_eye, n), 0.0, vec3(0.0));
    l = underwater_surface_over(v_world, i_eye, n, u_fresnel_exact, below);
  }

  // Foam the layers bring (wake, splash): Lambertian whitewater (albedo
  // 0.8, as the ocean's default) lit by the sun and the sky the reflection
  // technique sees straight up, broken into patches near the eye as the
  // ocean's foam is (shaders/ocean/ocean.frag).
  if (layered && above) {
    float coverage = clamp(layers_foam(v_rest), 0.0, 1.0);
    if (coverage > 0.0) {
      float footprint = max(length(rest_dx), length(rest_dy));
      float detail = clamp(footprint / 0.5, 0.0, 1.0);
      float pattern = mix(fbm3(v_rest * 1.3), 0.5, detail);
      float f = max(smoothstep(0.3, 0.7, coverage * (0.4 + 1.2 * pattern)), coverage * detail);
      vec3 n_foam = normalize(n + vec3(0.0, 1.0, 0.0));
      vec3 e_sun = u_sun_visible > 0.0 ? u_sun_irradiance * max(dot(n_foam, u_sun_dir), 0.0) : vec3(0.0);
      vec3 l_foam = 0.8 / 3.14159265 * e_sun + 0.8 * reflection_radiance(v_world, vec3(0.0, 1.0, 0.0), 1.0);
      l = mix(l, l_foam, clamp(f, 0.0, 1.0));
    }
  }
  // Shores (shore.glsl): foam where ripples and waves break in the
  // shallows, and the edge faded into what lies under it.
  float shore_depth = above ? shore_water_depth(v_world - u_eye, bed_depth) : 1e4;
  float agitation = min(u_ripple_strength + 8.0 * length(layer_slope), 1.0);
  if (above) l = shore_foam_shade(l, v_world, n, shore_foam(v_world.xz, shore_depth, u_time, agitation));
  // The water between an eye under it and the surface (underwater fog).
  o_colour = vec4(encode_output(underwater_fog(l, v_world)).rgb, shore_alpha(shore_depth));
}
