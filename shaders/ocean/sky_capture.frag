// The ocean's sky cube map: the Preetham sky (sky/sky_cube.frag's cube map)
// blended toward the CIE standard overcast sky (Moon & Spencer 1942,
// L(theta) = Lz (1 + 2 cos theta) / 3) by the cloud cover, with the lower
// hemisphere replaced by the sea's own radiance seen along each downward
// ray (ocean/sea_below_horizon.glsl: the sea, not the Preetham model's
// ground, is what lies below the horizon at sea). The
// water samples this map for reflections and ambient light, and the skybox
// draws it, so sky and water always agree.
#include "../common/optics.glsl"
#include "sea_below_horizon.glsl"
in vec3 v_dir;
uniform samplerCube u_clear;       // Preetham radiance, kcd/m^2
// One std140 block at binding 15; its C++ twin is OceanSkyCaptureBlock
// (src/gl/uniform_blocks.hpp).
layout(std140, binding = 15) uniform OceanSkyCapture {
  vec3 u_overcast_tint;            // linear sRGB, luminance 1
  float u_overcast;                // 0..1
  float u_overcast_zenith;         // Lz, kcd/m^2
  float u_sea_mss;                 // the sea's total mean-square slope (both axes)
  float u_sea_ior;                 // refractive index of the water
  int u_sea_fresnel_exact;         // 0 Schlick, 1 exact
  vec3 u_sea_body;                 // the water body's radiance before (1 - F), kcd/m^2
};
layout(location = 0) out vec4 o_colour;

vec3 sky(vec3 d) {
  vec3 clear = textureLod(u_clear, d, 0.0).rgb;
  vec3 cloudy = u_overcast_zenith * (1.0 + 2.0 * max(d.y, 0.0)) / 3.0 * u_overcast_tint;
  return mix(clear, cloudy, u_overcast);
}

vec3 below_horizon_sky(vec3 dir) { return sky(dir); }

void main() {
  vec3 d = normalize(v_dir);
  if (d.y >= 0.0) {
    o_colour = vec4(sky(d), 1.0);
  } else {
    o_colour = vec4(sea_below_horizon(d, u_sea_mss, u_sea_body, u_sea_ior, u_sea_fresnel_exact), 1.0);
  }
}
