// The water surface seen from below (src/gl/underwater.hpp): Snell's window.
// A ray from the eye meets the surface at cos_i; light from the sky above
// comes through along the refracted ray t (n_w sin_i = sin_t), weighted by
// the transmittance 1 - F; beyond the critical angle asin(1 / n_w) (48.6
// degrees for n_w = 1.333) all is reflected (F = 1) and the surface mirrors
// the water below it (underwater_surface_over: what the reflected ray meets;
// underwater_surface: the deep body's in-scattered radiance). With
// dispersion each channel has its own n_w (Quan & Fry 1995, marea/
// water_ior.hpp): red's window is wider than blue's, its rim coloured.
// Needs the water's reflection technique (reflection/technique.glsl).
#include "underwater.glsl"
#include "optics.glsl"
#include "../reflection/technique.glsl"

// One channel: transmitted sky plus the reflected water below, for index eta.
float underwater_channel(vec3 p, vec3 i, vec3 n, float cos_i, float eta, int c, int exact, vec3 below) {
  float f = fresnel_term(cos_i, eta, 1.0, exact);
  vec3 t = refract(i, n, eta);
  float sky = dot(t, t) > 0.0 ? reflection_radiance(p, normalize(t), 0.0)[c] : 0.0;
  return (1.0 - f) * sky + f * below[c];
}

// Radiance leaving the surface point p toward an eye under the water: i the
// unit ray from the eye to p, n the unit normal on the water's side (toward
// the eye), exact 1 for the exact Fresnel equations, `below` the radiance
// the reflected ray reflect(i, n) brings up from the water under the
// surface (common/underwater_mirror.glsl: the bed or the scene it meets
// through the water between, else the deep body's in-scattered light).
vec3 underwater_surface_over(vec3 p, vec3 i, vec3 n, int exact, vec3 below) {
  float cos_i = clamp(dot(-i, n), 0.0, 1.0);
  if (u_uw_dispersion == 0) {
    float eta = u_uw_ior_rgb.g;
    float f = fresnel_term(cos_i, eta, 1.0, exact);
    vec3 t = refract(i, n, eta);
    vec3 sky = dot(t, t) > 0.0 ? reflection_radiance(p, normalize(t), 0.0) : vec3(0.0);
    return (1.0 - f) * sky + f * below;
  }
  return vec3(underwater_channel(p, i, n, cos_i, u_uw_ior_rgb.r, 0, exact, below),
              underwater_channel(p, i, n, cos_i, u_uw_ior_rgb.g, 1, exact, below),
              underwater_channel(p, i, n, cos_i, u_uw_ior_rgb.b, 2, exact, below));
}

// The same over infinitely deep water: the body's in-scattered radiance below.
vec3 underwater_surface(vec3 p, vec3 i, vec3 n, int exact) { return underwater_surface_over(p, i, n, exact, u_uw_radiance); }

// Seen from above, the bed and what stands in the water through the
// surface, per channel: each channel's refracted ray (n_w = u_uw_ior_rgb),
// so a bright edge under the water gets red and blue fringes. i the unit
// ray from the eye to p, n the unit normal toward the eye (the air).
vec3 dispersed_refraction(vec3 p, vec3 i, vec3 n, float path_m) {
  vec3 l = vec3(0.0);
  for (int c = 0; c < 3; ++c) {
    vec3 t = refract(i, n, 1.0 / u_uw_ior_rgb[c]);
    if (dot(t, t) > 0.0) l[c] = refraction_radiance(p, normalize(t), path_m)[c];
  }
  return l;
}
