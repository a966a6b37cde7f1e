// Preetham, Shirley & Smits 1999 sky radiance, the GLSL twin of
// PreethamSky::radiance() in src/sim/sky_model.cpp; the coefficients come
// from there (channel .x = Y, .y = x, .z = y of CIE xyY). One std140 block
// at binding 13 (src/gl/sky_blocks.cpp fills it); its C++ twin is
// PreethamSkyBlock (src/gl/uniform_blocks.hpp).
layout(std140, binding = 13) uniform PreethamSky {
  vec3 u_perez_a;
  float u_dim;           // dusk dimming
  vec3 u_perez_b, u_perez_c, u_perez_d, u_perez_e;
  vec3 u_zenith;         // Y_z (kcd/m^2), x_z, y_z
  vec3 u_inv_norm;       // 1 / F(0, theta_s)
  vec3 u_sky_sun_dir;    // sun direction held on or above the horizon
  vec3 u_ground;         // ground radiance below the horizon
};

// Perez et al. 1993: F = (1 + A e^(B / cos theta)) (1 + C e^(D gamma) + E cos^2 gamma).
vec3 perez(float cos_theta, float gamma) {
  float ct = max(cos_theta, 0.01);
  float cg = cos(gamma);
  return (1.0 + u_perez_a * exp(u_perez_b / ct)) * (1.0 + u_perez_c * exp(u_perez_d * gamma) + u_perez_e * cg * cg);
}

vec3 xyY_to_linear_srgb(float x, float y, float Y) {
  if (y <= 1e-9) return vec3(0.0);
  float X = x / y * Y, Z = (1.0 - x - y) / y * Y;
  return vec3(3.2406 * X - 1.5372 * Y - 0.4986 * Z, -0.9689 * X + 1.8758 * Y + 0.0415 * Z,
              0.0557 * X - 0.2040 * Y + 1.0570 * Z);
}

vec3 preetham_sky(vec3 dir) {
  float gamma = acos(clamp(dot(dir, u_sky_sun_dir), -1.0, 1.0));
  vec3 v = u_zenith * perez(dir.y, gamma) * u_inv_norm;
  return max(xyY_to_linear_srgb(v.y, v.z, v.x * u_dim), vec3(0.0));
}

// Sky above the horizon; below, the horizon haze fading into the ground over ~3 degrees.
vec3 preetham_radiance(vec3 dir) {
  dir = normalize(dir);
  if (dir.y >= 0.0) return preetham_sky(dir);
  float t = clamp(-dir.y / 0.05, 0.0, 1.0);
  vec3 horizon = preetham_sky(normalize(vec3(dir.x, 1e-6, dir.z)));
  return mix(horizon, u_ground, t);
}
