// surface_flow_advect.cpp -- what the surface flow carries: its own velocity
// (semi-Lagrangian, Stam 1999), the foam (conservative flux form) and the
// debris points (midpoint RK2). The window is periodic in all three, as the
// spectral step is.
#include <algorithm>
#include <cmath>

#include "surface_flow_impl.hpp"

#if defined(__GNUC__) && defined(__x86_64__) && defined(__linux__)
#include <immintrin.h>
#define MAREA_FLOW_AVX2 1
#else
#define MAREA_FLOW_AVX2 0
#endif

namespace marea {

namespace {

// van Leer's limited slope from the upwind difference a and the local b:
// phi(a / b) b with phi(theta) = (theta + |theta|) / (1 + |theta|).
// Written so both arms are computed and one selected (a + b = 0 only where
// a b <= 0, whose quotient is discarded): the loops that call it vectorise.
inline float van_leer(float a, float b) {
  const float q = 2 * a * b / (a + b);
  return a * b > 0 ? q : 0.0f;
}

// The high-resolution flux through a face, in Courant units (flux dt / h):
// F = c q_up + |c| (1 - |c|) / 2 * limited(dq) (LeVeque 2002, Eq. 6.39 and
// 9.49: Lax-Wendroff's correction limited so the scheme is TVD).
// qm1, q0 | q1, q2 straddle the face between q0 and q1.
inline float face_flux(float c, float qm1, float q0, float q1, float q2) {
  const float d = q1 - q0;
  const float pos = c * q0 + 0.5f * c * (1 - c) * van_leer(q0 - qm1, d);
  const float neg = c * q1 - 0.5f * c * (1 + c) * van_leer(q2 - q1, d);
  return c >= 0 ? pos : neg;
}

}  // namespace

namespace {

// One row of header step 2 (see advect_velocity) on the padded copy uw
// (u and w interleaved: the window's texel (i, j) at 2 [(j + G) P + i + G],
// its w next to its u; periodic ghosts G texels wide), so no index wraps and
// no branch is needed: every coordinate is positive and truncation is the
// floor. This is the portable path; advect_row_avx2 below does the same IEEE
// operations in the same order eight texels at a time (no FMA: ISO C++ mode
// does not contract), so results do not depend on the CPU (tested).
void advect_row(int n, int G, int P, int j, float c, const float* uw_in, float* ur_in, float* wr_in,
                int i_begin = 0) {
  const float* __restrict uw = uw_in;
  float* __restrict ur = ur_in;
  float* __restrict wr = wr_in;
  const auto pu = [uw](int q) { return uw[2 * q]; };
  const auto pw = [uw](int q) { return uw[2 * q + 1]; };
  const float lim = static_cast<float>(G - 3);  // the farthest departure the ghosts hold
  const float yj = static_cast<float>(j + G);
  const int centre = (j + G) * P + G;
  for (int i = i_begin; i < n; ++i) {
    const float xi = static_cast<float>(i + G);
    const float u_c = pu(centre + i), w_c = pw(centre + i);
    // Midpoint of the backtrace, bilinear.
    const float mx = xi - std::min(lim, std::max(-lim, 0.5f * c * u_c));
    const float my = yj - std::min(lim, std::max(-lim, 0.5f * c * w_c));
    const int bx = static_cast<int>(mx), by = static_cast<int>(my);
    const float tx = mx - static_cast<float>(bx), ty = my - static_cast<float>(by);
    const int q = by * P + bx;
    const float um = (pu(q) * (1 - tx) + pu(q + 1) * tx) * (1 - ty) + (pu(q + P) * (1 - tx) + pu(q + P + 1) * tx) * ty;
    const float wm = (pw(q) * (1 - tx) + pw(q + 1) * tx) * (1 - ty) + (pw(q + P) * (1 - tx) + pw(q + P + 1) * tx) * ty;
    // Departure point, Catmull-Rom.
    const float x = xi - std::min(lim, std::max(-lim, c * um));
    const float y = yj - std::min(lim, std::max(-lim, c * wm));
    const int ix = static_cast<int>(x), iy = static_cast<int>(y);
    const float fx = x - static_cast<float>(ix), fy = y - static_cast<float>(iy);
    const float fx2 = fx * fx, fx3 = fx2 * fx, fy2 = fy * fy, fy3 = fy2 * fy;
    const float ax0 = 0.5f * (-fx3 + 2 * fx2 - fx), ax1 = 0.5f * (3 * fx3 - 5 * fx2 + 2);
    const float ax2 = 0.5f * (-3 * fx3 + 4 * fx2 + fx), ax3 = 0.5f * (fx3 - fx2);
    const float ay0 = 0.5f * (-fy3 + 2 * fy2 - fy), ay1 = 0.5f * (3 * fy3 - 5 * fy2 + 2);
    const float ay2 = 0.5f * (-3 * fy3 + 4 * fy2 + fy), ay3 = 0.5f * (fy3 - fy2);
    const int r0 = (iy - 1) * P + ix - 1, r1 = r0 + P, r2 = r1 + P, r3 = r2 + P;
    ur[i] = ay0 * (ax0 * pu(r0) + ax1 * pu(r0 + 1) + ax2 * pu(r0 + 2) + ax3 * pu(r0 + 3)) +
            ay1 * (ax0 * pu(r1) + ax1 * pu(r1 + 1) + ax2 * pu(r1 + 2) + ax3 * pu(r1 + 3)) +
            ay2 * (ax0 * pu(r2) + ax1 * pu(r2 + 1) + ax2 * pu(r2 + 2) + ax3 * pu(r2 + 3)) +
            ay3 * (ax0 * pu(r3) + ax1 * pu(r3 + 1) + ax2 * pu(r3 + 2) + ax3 * pu(r3 + 3));
    wr[i] = ay0 * (ax0 * pw(r0) + ax1 * pw(r0 + 1) + ax2 * pw(r0 + 2) + ax3 * pw(r0 + 3)) +
            ay1 * (ax0 * pw(r1) + ax1 * pw(r1 + 1) + ax2 * pw(r1 + 2) + ax3 * pw(r1 + 3)) +
            ay2 * (ax0 * pw(r2) + ax1 * pw(r2 + 1) + ax2 * pw(r2 + 2) + ax3 * pw(r2 + 3)) +
            ay3 * (ax0 * pw(r3) + ax1 * pw(r3 + 1) + ax2 * pw(r3 + 2) + ax3 * pw(r3 + 3));
  }
}


#if MAREA_FLOW_AVX2
// advect_row, eight texels per iteration with AVX2; every operation
// mirrors the portable line it stands for. The taps are not gathered
// element by element: u and w sit side by side in the copy, so the two
// neighbours along x of both components are one 4-float load per texel
// (u_a w_a u_b w_b), and eight such loads -- texels t and t + 4 in the two
// halves of a register -- transposed in registers give u_a, w_a, u_b, w_b
// of the eight texels (a quarter of the loads of gathers, and no gather:
// they are slow on AMD's cores).
#define MAREA_AVX2 __attribute__((target("avx2"), always_inline)) inline
MAREA_AVX2 __m256 clamp8(__m256 v, __m256 lim, __m256 nlim) { return _mm256_min_ps(lim, _mm256_max_ps(nlim, v)); }

// For the eight texels t with float offsets off[t] (2 q): out[0..3] = u(q),
// w(q), u(q + 1), w(q + 1), texel t in lane t.
MAREA_AVX2 __m256 load2x4(const float* lo, const float* hi) {
  return _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(lo)), _mm_loadu_ps(hi), 1);
}
MAREA_AVX2 void pairs8(const float* uw, const int* off, __m256 out[4]) {
  const __m256 r0 = load2x4(uw + off[0], uw + off[4]), r1 = load2x4(uw + off[1], uw + off[5]);
  const __m256 r2 = load2x4(uw + off[2], uw + off[6]), r3 = load2x4(uw + off[3], uw + off[7]);
  const __m256 t0 = _mm256_unpacklo_ps(r0, r1), t1 = _mm256_unpackhi_ps(r0, r1);
  const __m256 t2 = _mm256_unpacklo_ps(r2, r3), t3 = _mm256_unpackhi_ps(r2, r3);
  out[0] = _mm256_shuffle_ps(t0, t2, 0x44);
  out[1] = _mm256_shuffle_ps(t0, t2, 0xEE);
  out[2] = _mm256_shuffle_ps(t1, t3, 0x44);
  out[3] = _mm256_shuffle_ps(t1, t3, 0xEE);
}

// Bilinear: (f[q](1 - tx) + f[q+1] tx)(1 - ty) + (f[q+P](1 - tx) + f[q+P+1] tx) ty,
// for u and w; a, b, d0, d1 = f[q], f[q+1], f[q+P], f[q+P+1].
MAREA_AVX2 __m256 lerp8(__m256 a, __m256 b, __m256 d0, __m256 d1, __m256 tx, __m256 ty) {
  const __m256 one = _mm256_set1_ps(1.0f);
  const __m256 omx = _mm256_sub_ps(one, tx);
  const __m256 top = _mm256_add_ps(_mm256_mul_ps(a, omx), _mm256_mul_ps(b, tx));
  const __m256 bot = _mm256_add_ps(_mm256_mul_ps(d0, omx), _mm256_mul_ps(d1, tx));
  return _mm256_add_ps(_mm256_mul_ps(top, _mm256_sub_ps(one, ty)), _mm256_mul_ps(bot, ty));
}

// Catmull-Rom weights, as the portable ax0..ax3.
MAREA_AVX2 void weights8(__m256 f, __m256 w[4]) {
  const __m256 half = _mm256_set1_ps(0.5f), two = _mm256_set1_ps(2.0f), three = _mm256_set1_ps(3.0f);
  const __m256 four = _mm256_set1_ps(4.0f), five = _mm256_set1_ps(5.0f), mthree = _mm256_set1_ps(-3.0f);
  const __m256 f2 = _mm256_mul_ps(f, f), f3 = _mm256_mul_ps(f2, f);
  w[0] = _mm256_mul_ps(half, _mm256_sub_ps(_mm256_add_ps(_mm256_xor_ps(f3, _mm256_set1_ps(-0.0f)), _mm256_mul_ps(two, f2)), f));
  w[1] = _mm256_mul_ps(half, _mm256_add_ps(_mm256_sub_ps(_mm256_mul_ps(three, f3), _mm256_mul_ps(five, f2)), two));
  w[2] = _mm256_mul_ps(half, _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(mthree, f3), _mm256_mul_ps(four, f2)), f));
  w[3] = _mm256_mul_ps(half, _mm256_sub_ps(f3, f2));
}

// One row of the cubic for u and w: ax0 f[r] + ax1 f[r+1] + ax2 f[r+2] + ax3
// f[r+3], summed left to right as the portable line is.
MAREA_AVX2 void row8(const float* uw, const int* off, const __m256 ax[4], __m256* su, __m256* sw) {
  __m256 lo[4], hi[4];
  pairs8(uw, off, lo);  // u, w at r and r + 1
  int off2[8];
  for (int t = 0; t < 8; ++t) off2[t] = off[t] + 4;
  pairs8(uw, off2, hi);  // u, w at r + 2 and r + 3
  __m256 u = _mm256_mul_ps(ax[0], lo[0]), w = _mm256_mul_ps(ax[0], lo[1]);
  u = _mm256_add_ps(u, _mm256_mul_ps(ax[1], lo[2]));
  w = _mm256_add_ps(w, _mm256_mul_ps(ax[1], lo[3]));
  u = _mm256_add_ps(u, _mm256_mul_ps(ax[2], hi[0]));
  w = _mm256_add_ps(w, _mm256_mul_ps(ax[2], hi[1]));
  *su = _mm256_add_ps(u, _mm256_mul_ps(ax[3], hi[2]));
  *sw = _mm256_add_ps(w, _mm256_mul_ps(ax[3], hi[3]));
}

__attribute__((target("avx2"))) void advect_row_avx2(int n, int G, int P, int j, float c, const float* uw,
                                                     float* ur, float* wr) {
  const __m256 lim = _mm256_set1_ps(static_cast<float>(G - 3)), nlim = _mm256_set1_ps(-static_cast<float>(G - 3));
  const __m256 yj = _mm256_set1_ps(static_cast<float>(j + G));
  const __m256 half_c = _mm256_set1_ps(0.5f * c), cc = _mm256_set1_ps(c);
  const __m256i vP = _mm256_set1_epi32(P), one_i = _mm256_set1_epi32(1);
  const int centre = (j + G) * P + G;
  alignas(32) int off[8];
  int i = 0;
  for (; i + 8 <= n; i += 8) {
    const __m256 xi = _mm256_cvtepi32_ps(_mm256_add_epi32(_mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7), _mm256_set1_epi32(i + G)));
    // u and w of the eight texels themselves: deinterleave two loads.
    const __m256 c0 = _mm256_loadu_ps(uw + 2 * (centre + i)), c1 = _mm256_loadu_ps(uw + 2 * (centre + i) + 8);
    const __m256 ev = _mm256_shuffle_ps(c0, c1, 0x88), od = _mm256_shuffle_ps(c0, c1, 0xDD);  // lanes 0 1 4 5 | 2 3 6 7
    const __m256 u_c = _mm256_castpd_ps(_mm256_permute4x64_pd(_mm256_castps_pd(ev), 0xD8));
    const __m256 w_c = _mm256_castpd_ps(_mm256_permute4x64_pd(_mm256_castps_pd(od), 0xD8));
    const __m256 mx = _mm256_sub_ps(xi, clamp8(_mm256_mul_ps(half_c, u_c), lim, nlim));
    const __m256 my = _mm256_sub_ps(yj, clamp8(_mm256_mul_ps(half_c, w_c), lim, nlim));
    const __m256i bx = _mm256_cvttps_epi32(mx), by = _mm256_cvttps_epi32(my);
    const __m256 tx = _mm256_sub_ps(mx, _mm256_cvtepi32_ps(bx)), ty = _mm256_sub_ps(my, _mm256_cvtepi32_ps(by));
    const __m256i q = _mm256_add_epi32(_mm256_mullo_epi32(by, vP), bx);
    __m256 top[4], bot[4];
    _mm256_store_si256(reinterpret_cast<__m256i*>(off), _mm256_add_epi32(q, q));
    pairs8(uw, off, top);  // u, w at q and q + 1
    _mm256_store_si256(reinterpret_cast<__m256i*>(off), _mm256_add_epi32(_mm256_add_epi32(q, q), _mm256_add_epi32(vP, vP)));
    pairs8(uw, off, bot);  // at q + P and q + P + 1
    const __m256 um = lerp8(top[0], top[2], bot[0], bot[2], tx, ty), wm = lerp8(top[1], top[3], bot[1], bot[3], tx, ty);
    const __m256 x = _mm256_sub_ps(xi, clamp8(_mm256_mul_ps(cc, um), lim, nlim));
    const __m256 y = _mm256_sub_ps(yj, clamp8(_mm256_mul_ps(cc, wm), lim, nlim));
    const __m256i ix = _mm256_cvttps_epi32(x), iy = _mm256_cvttps_epi32(y);
    __m256 ax[4], ay[4];
    weights8(_mm256_sub_ps(x, _mm256_cvtepi32_ps(ix)), ax);
    weights8(_mm256_sub_ps(y, _mm256_cvtepi32_ps(iy)), ay);
    const __m256i r0 = _mm256_add_epi32(_mm256_mullo_epi32(_mm256_sub_epi32(iy, one_i), vP), _mm256_sub_epi32(ix, one_i));
    // sum_rows ay_r * row_r, left to right as cubic8 did.
    __m256 su, sw, ru, rw;
    __m256i rr = _mm256_add_epi32(r0, r0);
    const __m256i step = _mm256_add_epi32(vP, vP);
    _mm256_store_si256(reinterpret_cast<__m256i*>(off), rr);
    row8(uw, off, ax, &ru, &rw);
    su = _mm256_mul_ps(ay[0], ru);
    sw = _mm256_mul_ps(ay[0], rw);
    for (int r = 1; r < 4; ++r) {
      rr = _mm256_add_epi32(rr, step);
      _mm256_store_si256(reinterpret_cast<__m256i*>(off), rr);
      row8(uw, off, ax, &ru, &rw);
      su = _mm256_add_ps(su, _mm256_mul_ps(ay[r], ru));
      sw = _mm256_add_ps(sw, _mm256_mul_ps(ay[r], rw));
    }
    _mm256_storeu_ps(ur + i, su);
    _mm256_storeu_ps(wr + i, sw);
  }
  if (i < n) advect_row(n, G, P, j, c, uw, ur, wr, i);
}
#undef MAREA_AVX2
#endif

}  // namespace

#if MAREA_FLOW_AVX2
bool detail::flow_use_avx2 = __builtin_cpu_supports("avx2");
#else
bool detail::flow_use_avx2 = false;
#endif

// Header step 2: u(x) <- u0(x - dt u0(x - dt/2 u0(x))) (midpoint
// backtrace, bilinear for the midpoint velocity, Catmull-Rom for the value
// at the departure point). Unconditionally stable: each new value is an
// interpolation of old ones (Stam 1999, sec. 3); the cubic overshoots by a
// bounded amount near sharp gradients but diffuses far less. The old field
// is copied with periodic ghosts n/4 + 3 texels wide; a departure point
// farther than n/4 texels is clamped there (a window could not hold such a
// flow anyway).
void detail::SurfaceFlowState::advect_velocity() {
  const int G = n / 4 + 3, P = n + 2 * G;
  const size_t sP = static_cast<size_t>(P);
  // 8 floats of slack: the last texel's 4-float loads stay inside.
  uw0.resize(2 * sP * sP + 8);
  const int mask = n - 1;
  parallel_for(pool.get(), sP, [&](size_t jb, size_t je) {
    for (size_t jj = jb; jj < je; ++jj) {
      const size_t src = static_cast<size_t>((static_cast<int>(jj) - G) & mask) * static_cast<size_t>(n);
      float* dst = uw0.data() + 2 * jj * sP;
      for (int ii = 0; ii < P; ++ii) {
        const size_t s = src + static_cast<size_t>((ii - G) & mask);
        dst[2 * ii] = fields.velocity_x[s];
        dst[2 * ii + 1] = fields.velocity_z[s];
      }
    }
  });
  const float c = static_cast<float>(desc.time_step_s / texel);  // texels per (m/s)
  parallel_for(pool.get(), static_cast<size_t>(n), [&](size_t jb, size_t je) {
    for (size_t j = jb; j < je; ++j) {
      float* ur = fields.velocity_x.data() + j * static_cast<size_t>(n);
      float* wr = fields.velocity_z.data() + j * static_cast<size_t>(n);
#if MAREA_FLOW_AVX2
      if (detail::flow_use_avx2) {
        advect_row_avx2(n, G, P, static_cast<int>(j), c, uw0.data(), ur, wr);
        continue;
      }
#endif
      advect_row(n, G, P, static_cast<int>(j), c, uw0.data(), ur, wr);
    }
  });
}

// Header step 4: finite volumes, each texel a cell of foam q. Face
// velocities are the mean of the two cells' (so the face fluxes of one
// sweep cancel in pairs: the window's sum of q changes only by rounding).
// Dimension split, x then z on even steps and z then x on odd ones, each
// sub-step at Courant number <= 0.8 (the flux of face_flux is TVD for
// |c| <= 1). Then decay exp(-dt / foam_decay_s) and the margin's
// exp(-sigma dt) (what leaves the window is gone).
void detail::SurfaceFlowState::advect_foam() {
  const size_t sn = static_cast<size_t>(n);
  const float* uu = fields.velocity_x.data();
  const float* ww = fields.velocity_z.data();
  float* q = fields.foam.data();
  const double dt = desc.time_step_s;
  // The largest face Courant number decides the sub-steps.
  std::vector<float> row_max(sn, 0.0f);
  parallel_for(pool.get(), sn, [&](size_t jb, size_t je) {
    for (size_t j = jb; j < je; ++j) {
      float m = 0;
      for (size_t p = j * sn; p < (j + 1) * sn; ++p) m = std::max(m, std::max(std::abs(uu[p]), std::abs(ww[p])));
      row_max[j] = m;
    }
  });
  const double vmax = *std::max_element(row_max.begin(), row_max.end());
  const int subs = std::max(1, static_cast<int>(std::ceil(vmax * dt / texel / 0.8)));
  const float c = static_cast<float>(dt / subs / texel);
  std::vector<float>& flux = foam_tmp;  // flux through the face after each cell (+x or +z)
  const auto sweep_x = [&] {
    parallel_for(pool.get(), sn, [&](size_t jb, size_t je) {
      for (size_t j = jb; j < je; ++j) {
        const float* r = q + j * sn;
        const float* ur = uu + j * sn;
        float* fr = flux.data() + j * sn;
        // The interior without wrapped indices (so it vectorises), then
        // the three faces whose stencil wraps.
        for (int i = 1; i + 2 < n; ++i) fr[i] = face_flux(c * 0.5f * (ur[i] + ur[i + 1]), r[i - 1], r[i], r[i + 1], r[i + 2]);
        for (int i : {0, n - 2, n - 1}) {
          const int im = (i - 1) & (n - 1), i1 = (i + 1) & (n - 1), i2 = (i + 2) & (n - 1);
          fr[i] = face_flux(c * 0.5f * (ur[i] + ur[i1]), r[im], r[i], r[i1], r[i2]);
        }
        if (!open.empty()) {
          const float* o = open.data() + j * sn;
          for (int i = 0; i + 1 < n; ++i) fr[i] *= o[i] * o[i + 1];
          fr[n - 1] *= o[n - 1] * o[0];
        }
      }
    });
    parallel_for(pool.get(), sn, [&](size_t jb, size_t je) {
      for (size_t j = jb; j < je; ++j) {
        float* r = q + j * sn;
        const float* fr = flux.data() + j * sn;
        r[0] -= fr[0] - fr[n - 1];
        for (int i = 1; i < n; ++i) r[i] -= fr[i] - fr[i - 1];
      }
    });
  };
  const auto sweep_z = [&] {
    parallel_for(pool.get(), sn, [&](size_t jb, size_t je) {
      for (size_t j = jb; j < je; ++j) {
        const size_t jm = (j + sn - 1) % sn, j1 = (j + 1) % sn, j2 = (j + 2) % sn;
        const float* rm = q + jm * sn;
        const float* r0 = q + j * sn;
        const float* r1 = q + j1 * sn;
        const float* r2 = q + j2 * sn;
        const float* w0r = ww + j * sn;
        const float* w1r = ww + j1 * sn;
        float* fr = flux.data() + j * sn;
        for (int i = 0; i < n; ++i) fr[i] = face_flux(c * 0.5f * (w0r[i] + w1r[i]), rm[i], r0[i], r1[i], r2[i]);
        if (!open.empty()) {
          const float* o0 = open.data() + j * sn;
          const float* o1 = open.data() + j1 * sn;
          for (int i = 0; i < n; ++i) fr[i] *= o0[i] * o1[i];
        }
      }
    });
    parallel_for(pool.get(), sn, [&](size_t jb, size_t je) {
      for (size_t j = jb; j < je; ++j) {
        float* r = q + j * sn;
        const float* fr = flux.data() + j * sn;
        const float* fm = flux.data() + ((j + sn - 1) % sn) * sn;
        for (int i = 0; i < n; ++i) r[i] -= fr[i] - fm[i];
      }
    });
  };
  for (int s = 0; s < subs; ++s) {
    if (((steps + s) & 1) == 0) {
      sweep_x();
      sweep_z();
    } else {
      sweep_z();
      sweep_x();
    }
  }
  // Decay and the margin.
  const bool decay = desc.foam_decay_s > 0;
  const bool margin = desc.margin_texels > 0;
  if (!decay && !margin) return;
  const float kdecay = decay ? static_cast<float>(std::exp(-dt / desc.foam_decay_s)) : 1.0f;
  parallel_for(pool.get(), sn, [&](size_t jb, size_t je) {
    for (size_t j = jb; j < je; ++j) {
      float* r = q + j * sn;
      for (int i = 0; i < n; ++i) {
        r[i] *= kdecay * sponge[j] * sponge[static_cast<size_t>(i)];
      }
    }
  });
}

// Bilinear velocity at world (x, z): periodic inside the window, the
// background current outside it (the margin relaxes the flow to it).
void detail::SurfaceFlowState::velocity_at(double x_m, double z_m, double& ux, double& uz) const {
  const double ox = static_cast<double>(origin_ix) * texel, oz = static_cast<double>(origin_iz) * texel;
  const double u = (x_m - ox) / texel, v = (z_m - oz) / texel;
  if (!(u >= 0 && v >= 0 && u < n && v < n)) {
    ux = bg_x;
    uz = bg_z;
    return;
  }
  const int i0 = static_cast<int>(u), j0 = static_cast<int>(v);
  const int i1 = (i0 + 1) & (n - 1), j1 = (j0 + 1) & (n - 1);
  const double fu = u - i0, fv = v - j0;
  const auto bil = [&](const std::vector<float>& f) {
    const auto at = [&](int i, int j) { return static_cast<double>(f[static_cast<size_t>(j) * static_cast<size_t>(n) + static_cast<size_t>(i)]); };
    return (at(i0, j0) * (1 - fu) + at(i1, j0) * fu) * (1 - fv) + (at(i0, j1) * (1 - fu) + at(i1, j1) * fu) * fv;
  };
  ux = bil(fields.velocity_x);
  uz = bil(fields.velocity_z);
}

// Header step 5: x' = x + dt u(x + dt/2 u(x)) with the new velocity.
void detail::SurfaceFlowState::move_debris() {
  const double dt = desc.time_step_s;
  for (FlowParticle& p : debris) {
    double ux, uz, mx, mz;
    velocity_at(p.x_m, p.z_m, ux, uz);
    velocity_at(p.x_m + 0.5 * dt * ux, p.z_m + 0.5 * dt * uz, mx, mz);
    const double nx = p.x_m + dt * mx, nz = p.z_m + dt * mz;
    if (!open.empty()) {  // a shore or a post stops it
      const int64_t i = static_cast<int64_t>(std::floor(nx / texel + 0.5)) - origin_ix;
      const int64_t j = static_cast<int64_t>(std::floor(nz / texel + 0.5)) - origin_iz;
      if (i >= 0 && j >= 0 && i < n && j < n && open[static_cast<size_t>(j) * static_cast<size_t>(n) + static_cast<size_t>(i)] == 0.0f)
        continue;
    }
    p.x_m = nx;
    p.z_m = nz;
  }
}

}  // namespace marea
