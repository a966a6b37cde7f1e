// Small-scale ripples: a sum of kWaves capillary-gravity plane waves with
// wavelengths 3 cm .. 1.2 m (log-spaced) travelling within +-70 degrees of
// the wind, each obeying the dispersion relation
//   omega^2 = g k + (sigma / rho) k^3   (Lamb 1932, sec. 267),
// g = 9.81 m/s^2, sigma / rho = 7.28e-5 m^3/s^2 (clean water, 20 C).
// Every wave has the same slope amplitude: in the saturation range the slope
// spectrum is flat per log-wavenumber (Phillips 1958). The total RMS slope
// is 0.1 * strength; Cox & Munk (1954) measured sigma^2 = 0.003 + 5.12e-3 U
// (U in m/s at 12.5 m), so strength 1 is a light breeze of ~1.5 m/s.
// Waves shorter than ~3 pixels are faded out (they would alias into noise)
// and their slope variance is handed to the sun glint as roughness.
// u_ripple_strength, u_time (s) and u_wind_dir come from the LakeWater block.
#include "lake_water.glsl"

const int kWaves = 24;
const float kG = 9.81;
const float kSigmaOverRho = 7.28e-5;

float ripple_hash(float n) { return fract(sin(n * 12.9898 + 4.1414) * 43758.5453); }

// Returns the perturbed unit normal at world (x, z) for a pixel footprint of
// `footprint_m` metres; `unresolved_var` receives the slope variance of the
// waves too small to draw.
vec3 ripple_normal(vec2 xz, float footprint_m, out float unresolved_var) {
  vec2 slope = vec2(0.0);
  unresolved_var = 0.0;
  float wind_angle = atan(u_wind_dir.y, u_wind_dir.x);
  float s_amp = 0.1 * u_ripple_strength * sqrt(2.0 / float(kWaves));  // per-wave slope amplitude a k
  for (int i = 0; i < kWaves; ++i) {
    float fi = float(i);
    float lambda = 0.03 * pow(1.2 / 0.03, fi / float(kWaves - 1));  // m
    float k = 6.2831853 / lambda;
    float omega = sqrt(kG * k + kSigmaOverRho * k * k * k);
    float ang = wind_angle + (ripple_hash(fi) - 0.5) * 2.44;
    vec2 d = vec2(cos(ang), sin(ang));
    float phase = ripple_hash(fi + 37.0) * 6.2831853;
    // Pixels per wavelength below ~2 cannot be shown: fade from 4 to 2.
    float fade = smoothstep(2.0, 4.0, lambda / max(footprint_m, 1e-4));
    // h = a sin(k d.x - omega t + phase); grad h = a k cos(...) d.
    slope += fade * s_amp * cos(k * dot(d, xz) - omega * u_time + phase) * d;
    unresolved_var += (1.0 - fade * fade) * 0.5 * s_amp * s_amp;
  }
  return normalize(vec3(-slope.x, 1.0, -slope.y));
}
