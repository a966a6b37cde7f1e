// Sun and sky light shared by terrain and objects: Lambertian sun, sky
// ambient from a low mip of the sky cube map (its average over a wide cone,
// a cheap stand-in for the irradiance integral), and aerial perspective
// (Koschmieder: extinction 3.912 / visibility). The sun, the eye, the
// ambient mip and the visibility come from the ScenePass block.
#include "scene.glsl"
#include "underwater.glsl"
uniform samplerCube u_sky;      // sky radiance, kcd/m^2, mipmapped

const float PI = 3.14159265358979;

// Outgoing radiance of a Lambertian surface, L = albedo / pi * E.
vec3 shade_lambert(vec3 albedo, vec3 n, float sun_visibility) {
  float cos_sun = max(dot(n, u_sun_dir), 0.0);
  vec3 e_sun = u_sun_irradiance * cos_sun * sun_visibility;
  // The sky seen by the normal: radiance averaged over the hemisphere ~ E / pi.
  vec3 l_sky = textureLod(u_sky, n, u_sky_ambient_lod).rgb;
  return albedo / PI * e_sun + albedo * l_sky;
}

// The same with the sun's visibility per channel (the caustics' coloured
// fringes under dispersion, caustics/caustics_light.glsl).
vec3 shade_lambert(vec3 albedo, vec3 n, vec3 sun_visibility) {
  float cos_sun = max(dot(n, u_sun_dir), 0.0);
  vec3 e_sun = u_sun_irradiance * cos_sun * sun_visibility;
  vec3 l_sky = textureLod(u_sky, n, u_sky_ambient_lod).rgb;
  return albedo / PI * e_sun + albedo * l_sky;
}

// Haze toward the horizon colour with distance; then the water the view
// crosses to the point, when it looks under the surface (underwater.glsl).
vec3 aerial_perspective(vec3 radiance, vec3 world_pos) {
  vec3 to = world_pos - u_eye;
  float d = length(to);
  float t = exp(-3.912 * d / u_visibility_m);
  vec3 dir = to / max(d, 1e-3);
  vec3 haze = textureLod(u_sky, normalize(vec3(dir.x, max(dir.y, 0.02), dir.z)), 2.0).rgb;
  return underwater_fog(radiance * t + haze * (1.0 - t), world_pos);
}
