// Display encoding. Scene radiance is in kcd/m^2 (the sky model's unit);
// u_display = 1 maps it to the screen: exposure, ACES filmic tone curve
// (Narkowicz 2015 fit of the ACES RRT+ODT), sRGB transfer (IEC 61966-2-1).
// u_display = 0 writes linear radiance, for the float cube maps the lake
// samples (reflection captures); u_display = 2 writes linear radiance times
// the exposure, before the tone curve (OutputEncoding::linear_hdr: the
// engine tone-maps). marea/display.hpp is the same curve on the CPU.
// One std140 block at binding 11, filled before each draw that encodes its
// output; its C++ twin is DisplayBlock (src/gl/uniform_blocks.hpp), checked
// by tests/gl/uniform_blocks_gl_test.cpp.
layout(std140, binding = 11) uniform Display {
  int u_display;       // 0 linear, 1 display sRGB, 2 linear HDR times exposure
  float u_exposure;    // display value per kcd/m^2 before the tone curve
};

vec3 aces_narkowicz(vec3 x) {
  const float a = 2.51, b = 0.03, c = 2.43, d = 0.59, e = 0.14;
  return clamp((x * (a * x + b)) / (x * (c * x + d) + e), 0.0, 1.0);
}

vec3 linear_to_srgb(vec3 c) {
  bvec3 lo = lessThanEqual(c, vec3(0.0031308));
  vec3 hi = 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055;
  return mix(hi, 12.92 * c, vec3(lo));
}

vec4 encode_output(vec3 radiance) {
  if (u_display == 0) return vec4(radiance, 1.0);
  if (u_display == 2) return vec4(max(radiance, vec3(0.0)) * u_exposure, 1.0);
  return vec4(linear_to_srgb(aces_narkowicz(max(radiance, vec3(0.0)) * u_exposure)), 1.0);
}
