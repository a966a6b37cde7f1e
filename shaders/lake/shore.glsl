// The lake's shores: where the water is only centimetres deep its edge
// fades into what lies under it (no hard line where it meets the terrain
// or an object), and the ripples and waves that reach it break into foam.
// The depth and colour of the shallows need nothing here: they follow from
// the water column (common/water_column.glsl), whose attenuation goes to
// nothing as the depth does.
// Needs common/scene_refraction.glsl (the caller's scene depth),
// common/noise.glsl, reflection/technique.glsl and the ScenePass sun.
#include "common/water_edge.glsl"
#include "object_edge.glsl"
// Depth, m, below which ripples and waves reaching the shore break: the
// breaking depth of waves ~1.3 x their height (McCowan 1894: H / d =
// 0.78) for the lake's ripples and small wind waves, a few centimetres high.
const float kShoreBreakM = 0.12;

// How deep the water is under the surface point p (world m): the terrain's
// depth `bed_depth_m`, or the caller's scene or the lake's own objects
// there where they lie shallower (an object piercing the surface).
// p_rel = p - eye.
float shore_water_depth(vec3 p_rel, float bed_depth_m) {
  return water_before_objects(p_rel + u_eye, water_before_scene(p_rel, bed_depth_m));
}

// The water's coverage of the pixel: 0 at the waterline (common/water_edge.glsl).
float shore_alpha(float depth_m) { return water_edge_alpha(depth_m); }

// Foam coverage 0..1 where the water is shallow enough for the ripples
// and waves to break: bands parallel to the shore that run in with time,
// broken up by noise; `agitation` (0..1) is how rough the water is there.
float shore_foam(vec2 xz, float depth_m, float time_s, float agitation) {
  if (depth_m >= kShoreBreakM || agitation <= 0.0) return 0.0;
  float shallow = 1.0 - smoothstep(0.5 * kShoreBreakM, kShoreBreakM, depth_m);
  // Swash lines: one every ~2.5 cm of depth, running shoreward at ~1.5 cm/s of depth.
  float phase = depth_m / 0.025 + 0.6 * time_s;
  float lines = smoothstep(0.7, 0.97, 0.5 + 0.5 * sin(6.2831853 * phase + 4.0 * fbm3(xz * 0.8)));
  float patches = smoothstep(0.4, 0.8, fbm3(xz * 2.3 + vec2(0.3 * time_s, 0.0)));
  // At most about half covered: a lake's swash is a lace, not a surf zone.
  return clamp(0.8 * agitation * shallow * (0.3 * patches + 0.7 * lines * patches), 0.0, 1.0);
}

// The surface radiance l covered by foam: Lambertian whitewater (albedo
// 0.8, as the lake's wake foam) lit by the sun and the sky straight up.
vec3 shore_foam_shade(vec3 l, vec3 p, vec3 n, float coverage) {
  if (coverage <= 0.0) return l;
  vec3 n_foam = normalize(n + vec3(0.0, 1.0, 0.0));
  vec3 e_sun = u_sun_visible > 0.0 ? u_sun_irradiance * max(dot(n_foam, u_sun_dir), 0.0) : vec3(0.0);
  vec3 l_foam = 0.8 / 3.14159265 * e_sun + 0.8 * reflection_radiance(p, vec3(0.0, 1.0, 0.0), 1.0);
  return mix(l, l_foam, coverage);
}
