// The physically based clear sky (Hillaire 2020), the GLSL twin of
// AtmosphereSky::radiance() in src/sim/atmosphere_sky.cpp: the sky-view
// LUT computed there (RGBA32F, kcd/m^2) sampled with the same coordinates,
// u = sqrt((1 - cos phi) / 2) with phi the azimuth from the sun and
// v = sqrt(elevation / 90 deg). One std140 block at binding 13 (shared
// with PreethamSky: the two cube programs are alternatives, never bound
// together); its C++ twin is AtmosphereSkyBlock (src/gl/uniform_blocks.hpp).
layout(std140, binding = 13) uniform AtmosphereSky {
  vec3 u_atmo_sun_dir;  // unit, toward the sun
  vec3 u_atmo_ground;   // ground radiance below the horizon, kcd/m^2 (std140: at offset 16)
};
uniform sampler2D u_sky_view;

vec3 atmosphere_sky(vec3 dir) {
  float el = asin(clamp(dir.y, 0.0, 1.0));
  float v = sqrt(el / 1.5707963267949);
  vec2 dh = dir.xz, sh = u_atmo_sun_dir.xz;
  float ld = length(dh), ls = length(sh);
  float cos_phi = (ld > 1e-6 && ls > 1e-6) ? clamp(dot(dh, sh) / (ld * ls), -1.0, 1.0) : 1.0;
  float u = sqrt(max(0.5 - 0.5 * cos_phi, 0.0));
  return texture(u_sky_view, vec2(u, v)).rgb;
}

// Sky above the horizon; below, the horizon haze fading into the ground over ~3 degrees.
vec3 atmosphere_radiance(vec3 dir) {
  dir = normalize(dir);
  if (dir.y >= 0.0) return atmosphere_sky(dir);
  float t = clamp(-dir.y / 0.05, 0.0, 1.0);
  return mix(atmosphere_sky(normalize(vec3(dir.x, 1e-6, dir.z))), u_atmo_ground, t);
}
