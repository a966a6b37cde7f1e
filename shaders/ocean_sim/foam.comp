// ocean_sim/foam.comp -- stage 3: foam accumulation, per texel in rest
// coordinates, from the Jacobian of the choppy displacement (Tessendorf
// 2001, sec. 4.6: J < 1 where crests crowd, < 0 where they fold).
//   coverage c = saturate((J_threshold - J) / softness)
//   foam <- min(1, foam * exp(-dt / tau) + rate * c * dt)
// (an explicit step of dfoam/dt = -foam / tau + rate c; the CPU computes
// u_decay = exp(-dt / tau) and u_gain = rate * dt in double).
// Dispatch: (n/8, n/8, cascades).
#include "common.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(rgba32f, binding = 0) readonly uniform image2DArray u_fft;
layout(r32f, binding = 1) uniform image2DArray u_foam;

uniform int u_n;
uniform float u_decay;      // exp(-dt / tau)
uniform float u_gain;       // rate * dt
uniform float u_threshold;  // J below which foam forms
uniform float u_softness;   // width of the coverage ramp in J

void main() {
  const ivec3 id = ivec3(gl_GlobalInvocationID);
  if (id.x >= u_n || id.y >= u_n) return;
  const float J = jacobian_of(imageLoad(u_fft, ivec3(id.xy, 2 * id.z + 1)));
  const float coverage = clamp((u_threshold - J) / u_softness, 0.0, 1.0);
  const float foam = imageLoad(u_foam, id).x;
  imageStore(u_foam, id, vec4(min(1.0, foam * u_decay + u_gain * coverage), 0.0, 0.0, 0.0));
}
