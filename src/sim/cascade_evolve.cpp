// cascade_evolve.cpp -- the per-row spectral kernel of a cascade (see
// cascade_evolve.hpp). Written as plain float/double arithmetic on arrays,
// without std::complex operators (whose NaN-recovery path blocks
// vectorisation) and without libm sin/cos, so that the compiler
// vectorises it; an AVX2 clone is picked at run time where the CPU has it.
// Both clones perform the same IEEE operations in the same order (no FMA
// contraction in ISO C++ mode), so the fields are bit-identical either way.
#include "cascade_evolve.hpp"

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define MAREA_EVOLVE_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define MAREA_EVOLVE_CLONES
#endif

namespace marea::detail {

namespace {

// e^{-i phi}, phi = 2 pi frac(f t). The reduction is in double: f t carries
// ~1e-16 relative error, so at t = 1e6 s and f = 2 Hz the phase is good to
// ~1e-9 rad (a float product would be off by radians). Then phi = q pi/2 +
// theta with |theta| <= pi/4 and Taylor polynomials to theta^9 (sin, error
// < 2e-9) and theta^8 (cos, < 3e-8), rotated by the quadrant q.
// Rounding to an integer by adding and subtracting 1.5 * 2^52 (exact for
// |x| < 2^51, i.e. f t below 2e15 turns) instead of std::floor, which GCC
// does not vectorise unless trapping math is off.
constexpr double kRoundMagic = 6755399441055744.0;  // 1.5 * 2^52

inline void phasor_inline(double f, double t, float& c, float& s) {
  const double cycles = f * t;
  const double turns = cycles - ((cycles + kRoundMagic) - kRoundMagic);  // [-0.5, 0.5]
  const double r4 = turns * 4.0;                                         // quarter turns, [-2, 2]
  const double q = (r4 + kRoundMagic) - kRoundMagic;                     // nearest quarter
  const float y = static_cast<float>(r4 - q);                            // [-0.5, 0.5]
  const int qi = static_cast<int>(q) & 3;                                // -1 -> 3, -2 -> 2
  const float th = y * 1.57079632679489662f;
  const float t2 = th * th;
  const float sn =
      th * (1.0f + t2 * (-1.0f / 6.0f + t2 * (1.0f / 120.0f + t2 * (-1.0f / 5040.0f + t2 * (1.0f / 362880.0f)))));
  const float cs = 1.0f + t2 * (-0.5f + t2 * (1.0f / 24.0f + t2 * (-1.0f / 720.0f + t2 * (1.0f / 40320.0f))));
  // cos/sin(q pi/2 + theta): q = 1 -> (-sin, cos), 2 -> (-cos, -sin), 3 -> (sin, -cos).
  const bool odd = (qi & 1) != 0;
  float cv = odd ? sn : cs;
  float sv = odd ? cs : sn;
  cv = (qi == 1 || qi == 2) ? -cv : cv;
  sv = (qi >= 2) ? -sv : sv;
  c = cv;
  s = -sv;  // e^{-i phi}
}

}  // namespace

void phasor(double cycles_per_s, double time_s, float& c, float& s) { phasor_inline(cycles_per_s, time_s, c, s); }

MAREA_EVOLVE_CLONES void evolve_row(const EvolveRow& row) {
  const int n = row.n;
  // Locals with __restrict: the outputs alias neither the inputs nor `row`.
  const float* __restrict a = reinterpret_cast<const float*>(row.a);
  const float* __restrict b = reinterpret_cast<const float*>(row.b);
  const double* __restrict freq = row.cycles_per_s;
  const float* __restrict inv_k = row.inv_k;
  float* __restrict z1 = reinterpret_cast<float*>(row.z[0]);
  float* __restrict z2 = reinterpret_cast<float*>(row.z[1]);
  float* __restrict z3 = reinterpret_cast<float*>(row.z[2]);
  float* __restrict z4 = reinterpret_cast<float*>(row.z[3]);
  const float dk = row.dk, kz = row.kz, lambda = row.lambda;
  const double t = row.time_s;
  const int half = n / 2;
  // 1. The row's phasors (a loop of its own: mixed double/float in one loop
  //    with the interleaved stores below defeats GCC's vectoriser).
  alignas(32) float cbuf[2048], sbuf[2048];
  for (int i = 0; i < n; ++i) phasor_inline(freq[i], t, cbuf[i], sbuf[i]);
  // 2. h~(k,t) = a e^{-iwt} + conj(a(-k)) e^{+iwt}  (brief, corrected Eq. 12),
  //    and the unit wavevector. Short loops over row buffers (L1-resident)
  //    each of which GCC vectorises; one fused loop it does not.
  alignas(32) float hr[2048], hi[2048], kxb[2048], uxb[2048], uzb[2048];
  for (int i = 0; i < n; ++i) {
    const float c = cbuf[i], s = sbuf[i];
    const float ar = a[2 * i], ai = a[2 * i + 1], br = b[2 * i], bi = b[2 * i + 1];
    hr[i] = (ar * c - ai * s) + (br * c + bi * s);  // Re(a e + b conj(e))
    hi[i] = (ar * s + ai * c) + (bi * c - br * s);  // Im
  }
  for (int i = 0; i < n; ++i) {
    const float kx = dk * static_cast<float>(i < half ? i : i - n);
    kxb[i] = kx;
    uxb[i] = kx * inv_k[i];
    uzb[i] = kz * inv_k[i];
  }
  // 3. Two Hermitian spectra per complex transform, Z = A + iB (cascade.cpp):
  //   Z1 = (1 + lambda ux) h                 h, lambda Dx
  //   Z2 = -(kx + i lambda uz) h             lambda Dz, dh/dx
  //   Z3 = i (kz + lambda kx ux) h           dh/dz, lambda dDx/dx
  //   Z4 = lambda (kz uz + i kx uz) h        lambda dDz/dz, lambda dDx/dz
  for (int i = 0; i < n; ++i) {
    const float f1 = 1.0f + lambda * uxb[i];
    z1[2 * i] = f1 * hr[i];
    z1[2 * i + 1] = f1 * hi[i];
    const float p2 = -kxb[i], q2 = -lambda * uzb[i];
    z2[2 * i] = p2 * hr[i] - q2 * hi[i];
    z2[2 * i + 1] = p2 * hi[i] + q2 * hr[i];
  }
  for (int i = 0; i < n; ++i) {
    const float m3 = kz + lambda * kxb[i] * uxb[i];
    z3[2 * i] = -m3 * hi[i];
    z3[2 * i + 1] = m3 * hr[i];
    const float p4 = lambda * kz * uzb[i], q4 = lambda * kxb[i] * uzb[i];
    z4[2 * i] = p4 * hr[i] - q4 * hi[i];
    z4[2 * i + 1] = p4 * hi[i] + q4 * hr[i];
  }
  if (!row.vz_half) return;
  // Velocity: dh~/dt = -i w (a e^{-iwt} - conj(a(-k)) e^{+iwt}).
  //   Z5 = (1 + lambda ux) dh/dt      v_y, v_x;   Vz = -i lambda uz dh/dt (half spectrum)
  float* __restrict z5 = reinterpret_cast<float*>(row.z[4]);
  float* __restrict vz = reinterpret_cast<float*>(row.vz_half);
  constexpr double kTwoPi = 6.283185307179586476925;
  for (int i = 0; i < n; ++i) {
    const float c = cbuf[i], s = sbuf[i];
    const float ar = a[2 * i], ai = a[2 * i + 1], br = b[2 * i], bi = b[2 * i + 1];
    const float dr = (ar * c - ai * s) - (br * c + bi * s);
    const float di = (ar * s + ai * c) - (bi * c - br * s);
    const float w = static_cast<float>(kTwoPi * freq[i]);
    const float vr = w * di, vi = -w * dr;  // -i w (dr + i di)
    const float kx = dk * static_cast<float>(i < half ? i : i - n);
    const float ik = inv_k[i];
    const float f1 = 1.0f + lambda * kx * ik;
    z5[2 * i] = f1 * vr;
    z5[2 * i + 1] = f1 * vi;
  }
  for (int i = 0; i <= half; ++i) {
    const float c = cbuf[i], s = sbuf[i];
    const float ar = a[2 * i], ai = a[2 * i + 1], br = b[2 * i], bi = b[2 * i + 1];
    const float dr = (ar * c - ai * s) - (br * c + bi * s);
    const float di = (ar * s + ai * c) - (bi * c - br * s);
    const float w = static_cast<float>(kTwoPi * freq[i]);
    const float vr = w * di, vi = -w * dr;
    const float g = -lambda * kz * inv_k[i];  // (0 + i g)(vr + i vi)
    vz[2 * i] = -g * vi;
    vz[2 * i + 1] = g * vr;
  }
}

}  // namespace marea::detail
