// ocean_sim/pack.comp -- stage 4: the inverse-FFT results (real and
// imaginary parts of the packed spectra, evolve.comp) into the textures the
// renderer samples (marea/gl/ocean_simulation.hpp):
//   displacement = (lambda Dx, h, lambda Dz, 0)         = (Z1.im, Z1.re, Z2.re, 0)
//   slope_foam   = (dh/dx0, dh/dz0, J, foam)            = (Z2.im, Z3.re, J, foam)
// foam: the one foam state (one layer) in layer u_foam_cascade, 0 in the others.
// Dispatch: (n/8, n/8, cascades).
#include "common.glsl"
#include "sim_frame.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(rgba32f, binding = 0) readonly uniform image2DArray u_fft;
layout(r32f, binding = 1) readonly uniform image2DArray u_foam;
layout(DISPLACEMENT_FORMAT, binding = 2) writeonly uniform image2DArray u_displacement;
layout(SLOPE_FORMAT, binding = 3) writeonly uniform image2DArray u_slope_foam;

// u_n, u_foam_cascade: the OceanSim block (sim_frame.glsl).

void main() {
  const ivec3 id = ivec3(gl_GlobalInvocationID);
  if (id.x >= u_n || id.y >= u_n) return;
  const vec4 z12 = imageLoad(u_fft, ivec3(id.xy, 2 * id.z));
  const vec4 z34 = imageLoad(u_fft, ivec3(id.xy, 2 * id.z + 1));
  const float foam = id.z == u_foam_cascade ? imageLoad(u_foam, ivec3(id.xy, 0)).x : 0.0;
  imageStore(u_displacement, id, vec4(z12.y, z12.x, z12.z, 0.0));
  imageStore(u_slope_foam, id, vec4(z12.w, z34.x, jacobian_of(z34), foam));
}
