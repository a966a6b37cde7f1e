// ocean_sim/foam.comp -- stage 3: foam accumulation, per texel of the ONE
// foam state (the texels of cascade u_foam_cascade, marea::foam_state_cascade;
// not one copy per cascade), in rest coordinates, from the Jacobian of the
// SUMMED choppy displacement
// (Tessendorf 2001, sec. 4.6: J < 1 where crests crowd, < 0 where they fold).
// The cascades add their displacements, so to first order in the
// displacement gradients the Jacobian of the sum is
//   J_sum(x) = 1 + sum_c' (J_c'(x) - 1),
// each J_c' sampled at the same world rest position x (bilinear, periodic:
// texel (i, j) of cascade c is x = (i, j) L_c / n, i.e. texel coordinates
// (i, j) L_c / L_c' in cascade c'). The same J_sum is what
// shaders/ocean/ocean.frag uses for "crests breaking now".
//   coverage c = saturate((J_threshold - J_sum) / softness)
//   foam <- min(1, foam * exp(-dt / tau) + rate * c * dt)
// (an explicit step of dfoam/dt = -foam / tau + rate c; the CPU computes
// u_decay = exp(-dt / tau) and u_gain = rate * dt in double). The CPU path
// (src/sim/foam.cpp, summed_jacobian) does the same sums.
// Dispatch: (n/8, n/8, 1); u_foam has one layer.
#include "common.glsl"
#include "sim_frame.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(rgba32f, binding = 0) readonly uniform image2DArray u_fft;
layout(r32f, binding = 1) uniform image2DArray u_foam;

// u_n, u_cascades, u_patch_m, u_decay, u_gain, u_threshold, u_softness:
// the OceanSim block (sim_frame.glsl).

float jacobian_texel(ivec2 i, int c) { return jacobian_of(imageLoad(u_fft, ivec3(i, 2 * c + 1))); }

// J of cascade c at texel coordinates p >= 0: bilinear, periodic.
float jacobian_bilinear(vec2 p, int c) {
  const vec2 p0 = floor(p);
  const vec2 f = p - p0;
  const ivec2 i0 = ivec2(p0) % u_n;
  const ivec2 i1 = (i0 + 1) % u_n;
  const float a = mix(jacobian_texel(i0, c), jacobian_texel(ivec2(i1.x, i0.y), c), f.x);
  const float b = mix(jacobian_texel(ivec2(i0.x, i1.y), c), jacobian_texel(i1, c), f.x);
  return mix(a, b, f.y);
}

void main() {
  const ivec2 id = ivec2(gl_GlobalInvocationID.xy);
  if (id.x >= u_n || id.y >= u_n) return;
  const int f = u_foam_cascade;
  // The window (marea::FoamWindow): this texel holds the world point
  // (i0 + m) h, m = (id - i0) mod n; it held (i0_prev + m_prev) h before.
  const ivec2 m = (id - ivec2(u_foam_r0x, u_foam_r0z) + u_n) % u_n;
  const ivec2 m_prev = (id - ivec2(u_foam_p0x, u_foam_p0z) + u_n) % u_n;
  const bool moved = any(notEqual(ivec2(u_foam_shift_x, u_foam_shift_z) + m - m_prev, ivec2(0)));
  float J = 1.0;
  for (int c = 0; c < u_cascades; ++c) {
    // The state's own cascade repeats with the tile: the texel itself. The
    // others at the world point, texel coordinates base_c + m L_f / L_c.
    const float ratio = u_patch_m[f] / u_patch_m[c];
    J += (c == f ? jacobian_texel(id, c) : jacobian_bilinear(u_foam_base[c] + vec2(m) * ratio, c)) - 1.0;
  }
  const float coverage = clamp((u_threshold - J) / u_softness, 0.0, 1.0);
  // A texel that now holds another place starts without foam.
  const float foam = moved ? 0.0 : imageLoad(u_foam, ivec3(id, 0)).x;
  imageStore(u_foam, ivec3(id, 0), vec4(min(1.0, foam * u_decay + u_gain * coverage), 0.0, 0.0, 0.0));
}
