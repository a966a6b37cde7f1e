// ocean_sim/fft_stage.glsl -- one radix-2 Stockham stage of the inverse FFT
// along rows (FFT_VERTICAL 0) or columns (FFT_VERTICAL 1), included by
// fft_horizontal.comp and fft_vertical.comp.
//
// Stockham autosort (Stockham 1966; the formulation of E. Bainville's
// "OpenCL Fast Fourier Transform"): stage s, p = 2^s, for i in [0, n/2):
//   k = i mod p,  u0 = x[i],  u1 = w_s(i) x[i + n/2],  w = e^{+i pi k / p}
//   y[2i - k] = u0 + u1,  y[2i - k + p] = u0 - u1
// After log2(n) stages y is the unscaled inverse DFT in natural order,
// f(x) = sum_k F(k) e^{+2 pi i k x / n}, the CPU core's convention
// (marea/fft.hpp). No bit reversal, no in-place hazards: stages ping-pong
// between two images.
// Twiddles: u_twiddle is an RG32F image of (n/2) x log2(n) texels, texel
// (i, s) = e^{+i pi (i mod 2^s) / 2^s}, computed in double on the CPU
// (more exact than float sin/cos of a large argument).
// Each texel holds two complex numbers (vec4), transformed alike.
// Dispatch: (n/2/8, n/8, 2 * cascades); invocation (i, line, layer).
#include "common.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(rgba32f, binding = 0) readonly uniform image2DArray u_src;
layout(rgba32f, binding = 1) writeonly uniform image2DArray u_dst;
layout(rg32f, binding = 2) readonly uniform image2D u_twiddle;

uniform int u_n;      // transform length
uniform int u_stage;  // s, 0 .. log2(n) - 1

ivec3 at(int index, int line, int layer) {
#if FFT_VERTICAL
  return ivec3(line, index, layer);
#else
  return ivec3(index, line, layer);
#endif
}

void main() {
  const int half_n = u_n / 2;
  const int i = int(gl_GlobalInvocationID.x);
  const int line = int(gl_GlobalInvocationID.y);
  const int layer = int(gl_GlobalInvocationID.z);
  if (i >= half_n || line >= u_n) return;
  const int p = 1 << u_stage;
  const int k = i & (p - 1);
  const vec2 w = imageLoad(u_twiddle, ivec2(i, u_stage)).xy;
  const vec4 u0 = imageLoad(u_src, at(i, line, layer));
  const vec4 x1 = imageLoad(u_src, at(i + half_n, line, layer));
  // Twiddle both complex numbers of the texel.
  const vec4 u1 = vec4(cmul(w, x1.xy), cmul(w, x1.zw));
  const int j = 2 * i - k;
  imageStore(u_dst, at(j, line, layer), u0 + u1);
  imageStore(u_dst, at(j + p, line, layer), u0 - u1);
}
