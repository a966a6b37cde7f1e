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
  const float* __restrict am = reinterpret_cast<const float*>(row.a_mirror);
  const double* __restrict freq = row.cycles_per_s;
  const float* __restrict inv_k = row.inv_k;
  float* __restrict z1 = reinterpret_cast<float*>(row.z[0]);
  float* __restrict z2 = reinterpret_cast<float*>(row.z[1]);
  float* __restrict z3 = reinterpret_cast<float*>(row.z[2]);
  float* __restrict z4 = reinterpret_cast<float*>(row.z[3]);
  const bool mirror = row.zm[0] != nullptr;
  const float dk = row.dk, kz = row.kz, lambda = row.lambda;
  const double t = row.time_s;
  const int half = n / 2;
  // 1. The row's phasors (a loop of its own: mixed double/float in one loop
  //    with the interleaved stores below defeats GCC's vectoriser). Bin -k
  //    has the same w, hence the same phasor.
  alignas(32) float cbuf[2048], sbuf[2048];
  for (int i = 0; i < n; ++i) phasor_inline(freq[i], t, cbuf[i], sbuf[i]);
  // 2. a(-k) for each bin of the row: bin ((n - i) % n) of the mirror row.
  alignas(32) float a2r[2048], a2i[2048];
  a2r[0] = am[0];
  a2i[0] = am[1];
  for (int i = 1; i < n; ++i) {
    a2r[i] = am[2 * (n - i)];
    a2i[i] = am[2 * (n - i) + 1];
  }
  // 3. h~(k,t) = a(k) e^{-iwt} + conj(a(-k)) e^{+iwt}  (brief, corrected
  //    Eq. 12), and h~(-k,t) = conj(h~(k,t)) for the mirror row. Short loops
  //    over row buffers (L1-resident), each of which GCC vectorises.
  alignas(32) float hr[2048], hi[2048], kxb[2048], uxb[2048], uzb[2048];
  for (int i = 0; i < n; ++i) {
    const float c = cbuf[i], s = sbuf[i];
    const float ar = a[2 * i], ai = a[2 * i + 1];
    hr[i] = (ar * c - ai * s) + (a2r[i] * c - a2i[i] * s);  // Re(a e) + Re(conj(a(-k) e))
    hi[i] = (ar * s + ai * c) - (a2r[i] * s + a2i[i] * c);  // Im(a e) + Im(conj(a(-k) e))
  }
  for (int i = 0; i < n; ++i) {
    const float kx = dk * static_cast<float>(i < half ? i : i - n);
    kxb[i] = kx;
    uxb[i] = kx * inv_k[i];
    uzb[i] = kz * inv_k[i];
  }
  // 4. Two Hermitian spectra per complex transform, Z = A + iB (cascade.cpp):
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
  // 5. The mirror row at -k: h -> conj(h), (kx, kz, ux, uz) -> -(...), so
  //   Z1 = (1 - lambda ux) conj(h),  Z2 = (kx + i lambda uz) conj(h),
  //   Z3 = i (-kz + lambda kx ux) conj(h),  Z4 = lambda (kz uz + i kx uz) conj(h).
  //   Written at bin (n - i) % n of the mirror row.
  if (mirror) {
    float* __restrict m1 = reinterpret_cast<float*>(row.zm[0]);
    float* __restrict m2 = reinterpret_cast<float*>(row.zm[1]);
    float* __restrict m3p = reinterpret_cast<float*>(row.zm[2]);
    float* __restrict m4 = reinterpret_cast<float*>(row.zm[3]);
    alignas(32) float o[8][2048];
    for (int i = 0; i < n; ++i) {
      const float r = hr[i], im = -hi[i];  // conj(h)
      const float f1 = 1.0f - lambda * uxb[i];
      o[0][i] = f1 * r;
      o[1][i] = f1 * im;
      const float p2 = kxb[i], q2 = lambda * uzb[i];
      o[2][i] = p2 * r - q2 * im;
      o[3][i] = p2 * im + q2 * r;
      const float m3 = -kz + lambda * kxb[i] * uxb[i];
      o[4][i] = -m3 * im;
      o[5][i] = m3 * r;
      const float p4 = lambda * kz * uzb[i], q4 = lambda * kxb[i] * uzb[i];
      o[6][i] = p4 * r - q4 * im;
      o[7][i] = p4 * im + q4 * r;
    }
    m1[0] = o[0][0], m1[1] = o[1][0], m2[0] = o[2][0], m2[1] = o[3][0];
    m3p[0] = o[4][0], m3p[1] = o[5][0], m4[0] = o[6][0], m4[1] = o[7][0];
    for (int j = 1; j < n; ++j) {  // bin j of the mirror row is -k of bin n - j
      m1[2 * j] = o[0][n - j];
      m1[2 * j + 1] = o[1][n - j];
      m2[2 * j] = o[2][n - j];
      m2[2 * j + 1] = o[3][n - j];
      m3p[2 * j] = o[4][n - j];
      m3p[2 * j + 1] = o[5][n - j];
      m4[2 * j] = o[6][n - j];
      m4[2 * j + 1] = o[7][n - j];
    }
  }
  if (!row.vz_half) return;
  // 6. Velocity: dh~/dt = -i w (a e^{-iwt} - conj(a(-k)) e^{+iwt}), and
  //    its conjugate at -k.
  //   Z5 = (1 + lambda ux) dh/dt      v_y, v_x;   Vz = -i lambda uz dh/dt (half spectrum)
  constexpr double kTwoPi = 6.283185307179586476925;
  alignas(32) float vr[2048], vi[2048];
  for (int i = 0; i < n; ++i) {
    const float c = cbuf[i], s = sbuf[i];
    const float ar = a[2 * i], ai = a[2 * i + 1];
    const float dr = (ar * c - ai * s) - (a2r[i] * c - a2i[i] * s);
    const float di = (ar * s + ai * c) + (a2r[i] * s + a2i[i] * c);
    const float w = static_cast<float>(kTwoPi * freq[i]);
    vr[i] = w * di;  // -i w (dr + i di)
    vi[i] = -w * dr;
  }
  float* __restrict z5 = reinterpret_cast<float*>(row.z[4]);
  float* __restrict vz = reinterpret_cast<float*>(row.vz_half);
  for (int i = 0; i < n; ++i) {
    const float f1 = 1.0f + lambda * uxb[i];
    z5[2 * i] = f1 * vr[i];
    z5[2 * i + 1] = f1 * vi[i];
  }
  // Vz = (0 + i g)(vr + i vi), g = -lambda uz; at -k: conj of it.
  alignas(32) float wr[2048], wi[2048];
  for (int i = 0; i < n; ++i) {
    const float g = -lambda * uzb[i];
    wr[i] = -g * vi[i];
    wi[i] = g * vr[i];
  }
  for (int i = 0; i <= half; ++i) {
    vz[2 * i] = wr[i];
    vz[2 * i + 1] = wi[i];
  }
  if (mirror) {
    float* __restrict m5 = reinterpret_cast<float*>(row.zm[4]);
    float* __restrict vzm = reinterpret_cast<float*>(row.vzm_half);
    m5[0] = (1.0f - lambda * uxb[0]) * vr[0];
    m5[1] = -(1.0f - lambda * uxb[0]) * vi[0];
    for (int j = 1; j < n; ++j) {
      const int i = n - j;
      const float f1 = 1.0f - lambda * uxb[i];
      m5[2 * j] = f1 * vr[i];
      m5[2 * j + 1] = -f1 * vi[i];
    }
    vzm[0] = wr[0];
    vzm[1] = -wi[0];
    for (int j = 1; j <= half; ++j) {
      vzm[2 * j] = wr[n - j];
      vzm[2 * j + 1] = -wi[n - j];
    }
  }
}

MAREA_EVOLVE_CLONES void unpack_range(const UnpackRange& u) {
  const size_t count = u.count;
  const float* __restrict z1 = reinterpret_cast<const float*>(u.z[0]);
  const float* __restrict z2 = reinterpret_cast<const float*>(u.z[1]);
  const float* __restrict z3 = reinterpret_cast<const float*>(u.z[2]);
  const float* __restrict z4 = reinterpret_cast<const float*>(u.z[3]);
  float* __restrict h = u.out[0];
  float* __restrict dx = u.out[1];
  float* __restrict dz = u.out[2];
  float* __restrict sx = u.out[3];
  float* __restrict sz = u.out[4];
  float* __restrict dxx = u.out[5];
  float* __restrict dzz = u.out[6];
  float* __restrict dxz = u.out[7];
  float* __restrict jac = u.out[8];
  // One complex array per loop (GCC 12 vectorises these, not a fused loop).
  auto split = [count](const float* __restrict z, float* __restrict re, float* __restrict im) {
    for (size_t i = 0; i < count; ++i) {
      re[i] = z[2 * i];
      im[i] = z[2 * i + 1];
    }
  };
  split(z1, h, dx);
  split(z2, dz, sx);
  split(z3, sz, dxx);
  split(z4, dzz, dxz);
  for (size_t i = 0; i < count; ++i) jac[i] = (1.0f + dxx[i]) * (1.0f + dzz[i]) - dxz[i] * dxz[i];
  if (!u.z[4]) return;
  const float* __restrict z5 = reinterpret_cast<const float*>(u.z[4]);
  split(z5, u.out[9], u.out[10]);
}

}  // namespace marea::detail
