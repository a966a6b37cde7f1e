// ocean_sim/common.glsl -- shared by the ocean simulation's compute passes
// (src/gl/ocean_simulation_gpu.cpp). Layouts (all image2DArray, n x n):
//   spectrum  RGBA32F, layer c:   (a.re, a.im, b.re, b.im), a = a(k),
//             b = conj(a(-k)), metres (marea/ocean_export.hpp)
//   waves     RG32F, layer c:     (f = w / 2 pi in Hz, phi_ref = fract(f t_ref) in cycles)
//   fft       RGBA32F, layers 2c and 2c + 1: two complex numbers per texel,
//             layer 2c = (Z1, Z2), layer 2c + 1 = (Z3, Z4), see evolve.comp
//   foam      R32F, layer c:      accumulated foam in [0, 1]
// Texel (i, j) of a spectrum is the wavevector dk (s(i), s(j)) with
// s(i) = i < n/2 ? i : i - n (FFT order); of a field, rest position
// (i, j) L / n.

const float PI = 3.14159265358979323846;

// Complex arithmetic on vec2 = (re, im).
vec2 cmul(vec2 a, vec2 b) { return vec2(a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x); }
vec2 conj_c(vec2 a) { return vec2(a.x, -a.y); }

int signed_index(int i, int n) { return i < n / 2 ? i : i - n; }

// The Jacobian of x0 -> x0 + lambda D(x0) from the packed FFT results
// (Tessendorf 2001, Eq. 44): J = (1 + dDx/dx)(1 + dDz/dz) - (dDx/dz)^2,
// with Z3 = Sz + i lambda dDx/dx and Z4 = lambda dDz/dz + i lambda dDx/dz.
float jacobian_of(vec4 z34) { return (1.0 + z34.y) * (1.0 + z34.z) - z34.w * z34.w; }
