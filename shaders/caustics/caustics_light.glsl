// The caustics' light on the bed and on what stands in the water
// (marea/gl/caustics.hpp): the factor the direct sun is multiplied by under
// the water, 1 above it, outside the caustics' square and with caustics
// off. Included by terrain.frag and objects.frag; set by LakeScene::draw.
// Objects sample the bed's pattern at their (x, z): an approximation for
// what stands above the bed.
layout(binding = 1) uniform sampler2D u_caustics;  // E / E_flat on the bed per channel, RGBA32F; unit 1 (unit 0 is the sky cube)
uniform vec4 u_caustics_rect;    // x0, z0, 1/side_x, 1/side_z
uniform float u_caustics_level;  // water level, m
uniform int u_caustics_on;       // 0: no caustics

// Call in uniform control flow: the pixel's footprint on the texture picks
// its mip level (the mean irradiance over the footprint: no aliasing). Per
// RGB channel (coloured fringes with dispersion; equal channels without):
// shade_lambert's vec3 overload takes it (common/lighting.glsl).
vec3 caustics_factor(vec3 p) {
  vec2 uv = (p.xz - u_caustics_rect.xy) * u_caustics_rect.zw;
  vec2 uv_dx = dFdx(uv), uv_dy = dFdy(uv);
  if (u_caustics_on == 0 || p.y >= u_caustics_level) return vec3(1.0);
  vec2 edge = min(uv, 1.0 - uv);
  if (edge.x <= 0.0 || edge.y <= 0.0) return vec3(1.0);
  // Fade to none over the outer eighth of the square (the beams from
  // outside it are not drawn there) and over the first centimetres of depth.
  float w = smoothstep(0.0, 0.125, edge.x) * smoothstep(0.0, 0.125, edge.y);
  w *= smoothstep(0.0, 0.05, u_caustics_level - p.y);
  return mix(vec3(1.0), textureGrad(u_caustics, uv, uv_dx, uv_dy).rgb, w);
}
