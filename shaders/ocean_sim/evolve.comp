// ocean_sim/evolve.comp -- stage 1: the spectra at time t, packed two
// Hermitian spectra per complex transform (as src/sim/cascade.cpp does).
//
// h~(k,t) = a(k) e^{-i w t} + conj(a(-k)) e^{+i w t}   (marea/ocean.hpp,
// the brief's corrected Eq. 12 of Tessendorf 2001). The phase is
// 2 pi fract(phi_ref + f (t - t_ref)): phi_ref = fract(f t_ref) was reduced
// in double on the CPU and t - t_ref is a few seconds, so the float product
// stays exact at t = 1e6 s.
//
// Outputs, for u = k / |k| and lambda the choppiness:
//   Z1 = h + i lambda Dx      = (1 + lambda ux) h          (Dx~ = -i ux h)
//   Z2 = lambda Dz + i Sx     = -(kx + i lambda uz) h      (Sx~ = i kx h)
//   Z3 = Sz + i lambda dDx/dx = i (kz + lambda kx ux) h
//   Z4 = lambda dDz/dz + i lambda dDx/dz = lambda (kz uz + i kx uz) h
// Dispatch: (n/8, n/8, cascades), one bin per invocation.
#include "common.glsl"
#include "sim_frame.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(rgba32f, binding = 0) readonly uniform image2DArray u_spectrum;
layout(rg32f, binding = 1) readonly uniform image2DArray u_waves;
layout(rgba32f, binding = 2) writeonly uniform image2DArray u_fft;

// u_n, u_dt_ref_s, u_dk, u_lambda: the OceanSim block (sim_frame.glsl).

void main() {
  const ivec3 id = ivec3(gl_GlobalInvocationID);
  if (id.x >= u_n || id.y >= u_n) return;
  const int c = id.z;
  // Wavevector of this bin (rad/m) and its direction.
  const float dk = u_dk[c];
  const float kx = dk * float(signed_index(id.x, u_n));
  const float kz = dk * float(signed_index(id.y, u_n));
  const float k2 = kx * kx + kz * kz;
  const float inv_k = k2 > 0.0 ? inversesqrt(k2) : 0.0;
  const float ux = kx * inv_k, uz = kz * inv_k;

  // Phase of e^{-i w t}, reduced to one cycle.
  const vec4 ab = imageLoad(u_spectrum, id);
  const vec2 wave = imageLoad(u_waves, id).xy;
  const float cycles = fract(wave.y + wave.x * u_dt_ref_s);
  const float phase = 2.0 * PI * cycles;
  const vec2 e = vec2(cos(phase), -sin(phase));
  const vec2 h = cmul(ab.xy, e) + cmul(ab.zw, conj_c(e));

  const float l = u_lambda;
  const vec2 z1 = (1.0 + l * ux) * h;
  const vec2 z2 = cmul(vec2(-kx, -l * uz), h);
  const vec2 z3 = cmul(vec2(0.0, kz + l * kx * ux), h);
  const vec2 z4 = cmul(vec2(l * kz * uz, l * kx * uz), h);
  imageStore(u_fft, ivec3(id.xy, 2 * c), vec4(z1, z2));
  imageStore(u_fft, ivec3(id.xy, 2 * c + 1), vec4(z3, z4));
}
