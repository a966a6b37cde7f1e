// The ocean's sky cube map: the Preetham sky (sky/sky_cube.frag's cube map)
// blended toward the CIE standard overcast sky (Moon & Spencer 1942,
// L(theta) = Lz (1 + 2 cos theta) / 3) by the cloud cover, with the lower
// hemisphere replaced by a dim copy of the horizon (the sea, not the
// Preetham model's ground, is what lies below the horizon at sea). The
// water samples this map for reflections and ambient light, and the skybox
// draws it, so sky and water always agree.
in vec3 v_dir;
uniform samplerCube u_clear;       // Preetham radiance, kcd/m^2
// One std140 block at binding 15; its C++ twin is OceanSkyCaptureBlock
// (src/gl/uniform_blocks.hpp).
layout(std140, binding = 15) uniform OceanSkyCapture {
  vec3 u_overcast_tint;            // linear sRGB, luminance 1
  float u_overcast;                // 0..1
  float u_overcast_zenith;         // Lz, kcd/m^2
  float u_below;                   // below-horizon radiance / horizon radiance
};
layout(location = 0) out vec4 o_colour;

vec3 sky(vec3 d) {
  vec3 clear = textureLod(u_clear, d, 0.0).rgb;
  vec3 cloudy = u_overcast_zenith * (1.0 + 2.0 * max(d.y, 0.0)) / 3.0 * u_overcast_tint;
  return mix(clear, cloudy, u_overcast);
}

void main() {
  vec3 d = normalize(v_dir);
  if (d.y >= 0.0) {
    o_colour = vec4(sky(d), 1.0);
  } else {
    vec3 h = vec3(d.x, 0.0, d.z);
    h = dot(h, h) > 1e-8 ? normalize(h + vec3(0.0, 0.01, 0.0)) : vec3(0.0, 1.0, 0.0);
    // Seen from the water, below the horizon lie other waves: mostly their
    // reflection of the low sky, tinted by the blue water body.
    // The first few degrees keep the horizon's radiance: bilinear lookups
    // near the horizon (a texel spans ~90 / face degrees) must not darken it.
    vec3 dim = u_below * vec3(0.6, 0.85, 1.15);
    o_colour = vec4(sky(h) * mix(vec3(1.0), dim, smoothstep(0.0, 0.1, -d.y)), 1.0);
  }
}
