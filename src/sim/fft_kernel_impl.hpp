// The FFT kernels, written once over a vector of MAREA_FFT_LANES floats
// (the lane count, one native register: 16 for AVX-512, 8 for AVX2, 4 for
// SSE2) and compiled three times: fft_portable.cpp (baseline target),
// fft_avx2.cpp and fft_avx512.cpp, each of which defines the lane count,
// sets its target with a pragma and includes this file inside its own
// anonymous namespace. (A vector wider than the target's registers is not
// kept in registers by GCC: 16-float vectors made the AVX2 path 5x slower.)
//
// Rules for this file, because it is compiled under different target
// flags: no standard-library templates or inline functions (the linker
// would merge their AVX-512 and SSE2 instantiations into one), nothing with
// external linkage, only plain loops and GCC/Clang vector extensions.
// Internal linkage also makes the -Wpsabi warning about passing 64-byte
// vectors moot; the including files silence it.
//
// Layout of a lane block and meaning of each kernel: see fft_kernels.hpp.
//
// Not a header to include anywhere else (no include guard on purpose).

// V holds values (naturally aligned: locals, spills); VU is the same vector
// at float alignment, only for loads and stores through data pointers.
// (Locals of the under-aligned type made Clang spill with vmovaps to
// unaligned stack slots.)
typedef float V __attribute__((vector_size(MAREA_FFT_LANES * sizeof(float))));
typedef float VU __attribute__((vector_size(MAREA_FFT_LANES * sizeof(float)), aligned(4)));

constexpr int L = MAREA_FFT_LANES;
constexpr int BS = 2 * L;  // floats per element of a lane block
static_assert(sizeof(V) == L * sizeof(float), "one vector holds the lanes of one element");

// Shuffle masks for this lane count (generated; see the names below).
#if MAREA_FFT_LANES == 16
#define MAREA_M_EVEN 0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30
#define MAREA_M_ODD 1, 3, 5, 7, 9, 11, 13, 15, 17, 19, 21, 23, 25, 27, 29, 31
#define MAREA_M_ILO 0, 16, 1, 17, 2, 18, 3, 19, 4, 20, 5, 21, 6, 22, 7, 23
#define MAREA_M_IHI 8, 24, 9, 25, 10, 26, 11, 27, 12, 28, 13, 29, 14, 30, 15, 31
#define MAREA_M_REV 15, 14, 13, 12, 11, 10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0
#define MAREA_M_T8_LO 0, 1, 2, 3, 4, 5, 6, 7, 16, 17, 18, 19, 20, 21, 22, 23
#define MAREA_M_T8_HI 8, 9, 10, 11, 12, 13, 14, 15, 24, 25, 26, 27, 28, 29, 30, 31
#define MAREA_M_T4_LO 0, 1, 2, 3, 16, 17, 18, 19, 8, 9, 10, 11, 24, 25, 26, 27
#define MAREA_M_T4_HI 4, 5, 6, 7, 20, 21, 22, 23, 12, 13, 14, 15, 28, 29, 30, 31
#define MAREA_M_T2_LO 0, 1, 16, 17, 4, 5, 20, 21, 8, 9, 24, 25, 12, 13, 28, 29
#define MAREA_M_T2_HI 2, 3, 18, 19, 6, 7, 22, 23, 10, 11, 26, 27, 14, 15, 30, 31
#define MAREA_M_T1_LO 0, 16, 2, 18, 4, 20, 6, 22, 8, 24, 10, 26, 12, 28, 14, 30
#define MAREA_M_T1_HI 1, 17, 3, 19, 5, 21, 7, 23, 9, 25, 11, 27, 13, 29, 15, 31
#elif MAREA_FFT_LANES == 8
#define MAREA_M_EVEN 0, 2, 4, 6, 8, 10, 12, 14
#define MAREA_M_ODD 1, 3, 5, 7, 9, 11, 13, 15
#define MAREA_M_ILO 0, 8, 1, 9, 2, 10, 3, 11
#define MAREA_M_IHI 4, 12, 5, 13, 6, 14, 7, 15
#define MAREA_M_REV 7, 6, 5, 4, 3, 2, 1, 0
#define MAREA_M_T4_LO 0, 1, 2, 3, 8, 9, 10, 11
#define MAREA_M_T4_HI 4, 5, 6, 7, 12, 13, 14, 15
#define MAREA_M_T2_LO 0, 1, 8, 9, 4, 5, 12, 13
#define MAREA_M_T2_HI 2, 3, 10, 11, 6, 7, 14, 15
#define MAREA_M_T1_LO 0, 8, 2, 10, 4, 12, 6, 14
#define MAREA_M_T1_HI 1, 9, 3, 11, 5, 13, 7, 15
#elif MAREA_FFT_LANES == 4
#define MAREA_M_EVEN 0, 2, 4, 6
#define MAREA_M_ODD 1, 3, 5, 7
#define MAREA_M_ILO 0, 4, 1, 5
#define MAREA_M_IHI 2, 6, 3, 7
#define MAREA_M_REV 3, 2, 1, 0
#define MAREA_M_T2_LO 0, 1, 4, 5
#define MAREA_M_T2_HI 2, 3, 6, 7
#define MAREA_M_T1_LO 0, 4, 2, 6
#define MAREA_M_T1_HI 1, 5, 3, 7
#else
#error "MAREA_FFT_LANES must be 4, 8 or 16"
#endif

// Helpers are macros, not functions: a function taking or returning a
// 64-byte vector by value draws GCC's -Wpsabi note, which no pragma silences,
// and one taking `const V&` made Clang 14 materialise the argument's
// temporary at a 16-byte aligned stack slot while V needs 64
// (UBSan: "reference binding to misaligned address", scripts/test-sanitizers.sh).
#define MAREA_LD(p) static_cast<V>(*reinterpret_cast<const VU*>(p))
#define MAREA_ST(p, v) (*reinterpret_cast<VU*>(p) = (v))

// Even and odd floats of the 2L in (x, y): real and imaginary parts of L
// interleaved complex numbers, and the inverse interleave.
#define MAREA_EVEN(x, y) __builtin_shufflevector(x, y, MAREA_M_EVEN)
#define MAREA_ODD(x, y) __builtin_shufflevector(x, y, MAREA_M_ODD)
#define MAREA_ILO(re, im) __builtin_shufflevector(re, im, MAREA_M_ILO)
#define MAREA_IHI(re, im) __builtin_shufflevector(re, im, MAREA_M_IHI)
// Reverses the order of L floats.
#define MAREA_REV(x) __builtin_shufflevector(x, x, MAREA_M_REV)

// In-place transpose of an L x L float tile m[row][col] held as L vectors:
// swap the off-diagonal b x b blocks of every 2b x 2b block, b = L/2 .. 1.
inline void transpose_tile(V* m) {
#define MAREA_T_STAGE(b, LO, HI)                    \
  for (int i = 0; i < L; ++i) {                     \
    if (i & (b)) continue;                          \
    const V x = m[i], y = m[i + (b)];               \
    m[i] = __builtin_shufflevector(x, y, LO);       \
    m[i + (b)] = __builtin_shufflevector(x, y, HI); \
  }
#if MAREA_FFT_LANES >= 16
  MAREA_T_STAGE(8, MAREA_M_T8_LO, MAREA_M_T8_HI)
#endif
#if MAREA_FFT_LANES >= 8
  MAREA_T_STAGE(4, MAREA_M_T4_LO, MAREA_M_T4_HI)
#endif
  MAREA_T_STAGE(2, MAREA_M_T2_LO, MAREA_M_T2_HI)
  MAREA_T_STAGE(1, MAREA_M_T1_LO, MAREA_M_T1_HI)
#undef MAREA_T_STAGE
}

// (re, im) *= (wr + i wi), the twiddle broadcast to every lane.
inline void cmul(V& re, V& im, float wr, float wi) {
  const V r = re * wr - im * wi;
  im = re * wi + im * wr;
  re = r;
}

// ---------------------------------------------------------------------------
// Stockham stages (see FftStage). Radix-2 and radix-4 DFTs are the textbook
// butterflies; radix-8 is two radix-4 DFTs (even and odd inputs) joined by
// W8^k = e^{-2 pi i k/8}.

void stage2(const float* in, float* out, int n, int ns, const float* tw) {
  const int q = n / 2;
  for (int blk = 0; blk < n / (2 * ns); ++blk) {
    for (int p = 0; p < ns; ++p) {
      const float* x = in + static_cast<size_t>(blk * ns + p) * BS;
      V a0r = MAREA_LD(x), a0i = MAREA_LD(x + L);
      V a1r = MAREA_LD(x + q * BS), a1i = MAREA_LD(x + q * BS + L);
      if (ns > 1) cmul(a1r, a1i, tw[2 * p], tw[2 * p + 1]);
      float* y = out + static_cast<size_t>(blk * ns * 2 + p) * BS;
      MAREA_ST(y, a0r + a1r), MAREA_ST(y + L, a0i + a1i);
      y += ns * BS;
      MAREA_ST(y, a0r - a1r), MAREA_ST(y + L, a0i - a1i);
    }
  }
}

void stage4(const float* in, float* out, int n, int ns, const float* tw) {
  const size_t q = static_cast<size_t>(n / 4) * BS;
  for (int blk = 0; blk < n / (4 * ns); ++blk) {
    for (int p = 0; p < ns; ++p) {
      const float* x = in + static_cast<size_t>(blk * ns + p) * BS;
      V a0r = MAREA_LD(x), a0i = MAREA_LD(x + L);
      V a1r = MAREA_LD(x + q), a1i = MAREA_LD(x + q + L);
      V a2r = MAREA_LD(x + 2 * q), a2i = MAREA_LD(x + 2 * q + L);
      V a3r = MAREA_LD(x + 3 * q), a3i = MAREA_LD(x + 3 * q + L);
      if (ns > 1) {
        const float* w = tw + 6 * p;
        cmul(a1r, a1i, w[0], w[1]);
        cmul(a2r, a2i, w[2], w[3]);
        cmul(a3r, a3i, w[4], w[5]);
      }
      // y_k = sum_r a_r (-i)^{rk}
      const V t0r = a0r + a2r, t0i = a0i + a2i;
      const V t1r = a0r - a2r, t1i = a0i - a2i;
      const V t2r = a1r + a3r, t2i = a1i + a3i;
      const V t3r = a1i - a3i, t3i = a3r - a1r;  // -i (a1 - a3)
      float* y = out + static_cast<size_t>(blk * ns * 4 + p) * BS;
      const size_t s = static_cast<size_t>(ns) * BS;
      MAREA_ST(y, t0r + t2r), MAREA_ST(y + L, t0i + t2i);
      MAREA_ST(y + s, t1r + t3r), MAREA_ST(y + s + L, t1i + t3i);
      MAREA_ST(y + 2 * s, t0r - t2r), MAREA_ST(y + 2 * s + L, t0i - t2i);
      MAREA_ST(y + 3 * s, t1r - t3r), MAREA_ST(y + 3 * s + L, t1i - t3i);
    }
  }
}

void stage8(const float* in, float* out, int n, int ns, const float* tw) {
  const size_t q = static_cast<size_t>(n / 8) * BS;
  const float h = 0.70710678118654752f;  // 1/sqrt(2)
  for (int blk = 0; blk < n / (8 * ns); ++blk) {
    for (int p = 0; p < ns; ++p) {
      const float* x = in + static_cast<size_t>(blk * ns + p) * BS;
      V ar[8], ai[8];
      for (int r = 0; r < 8; ++r) ar[r] = MAREA_LD(x + r * q), ai[r] = MAREA_LD(x + r * q + L);
      if (ns > 1) {
        const float* w = tw + 14 * p;
        for (int r = 1; r < 8; ++r) cmul(ar[r], ai[r], w[2 * r - 2], w[2 * r - 1]);
      }
      // Radix-4 DFTs of the even (0,2,4,6) and odd (1,3,5,7) inputs.
      V er[4], ei[4], orr[4], oi[4];
      for (int e = 0; e < 2; ++e) {
        const int o = e;  // 0: even inputs, 1: odd inputs
        const V t0r = ar[o] + ar[o + 4], t0i = ai[o] + ai[o + 4];
        const V t1r = ar[o] - ar[o + 4], t1i = ai[o] - ai[o + 4];
        const V t2r = ar[o + 2] + ar[o + 6], t2i = ai[o + 2] + ai[o + 6];
        const V t3r = ai[o + 2] - ai[o + 6], t3i = ar[o + 6] - ar[o + 2];
        V* dr = e ? orr : er;
        V* di = e ? oi : ei;
        dr[0] = t0r + t2r, di[0] = t0i + t2i;
        dr[1] = t1r + t3r, di[1] = t1i + t3i;
        dr[2] = t0r - t2r, di[2] = t0i - t2i;
        dr[3] = t1r - t3r, di[3] = t1i - t3i;
      }
      // O_k *= W8^k: W8 = (1 - i)/sqrt2, W8^2 = -i, W8^3 = -(1 + i)/sqrt2.
      {
        const V r1 = (orr[1] + oi[1]) * h, i1 = (oi[1] - orr[1]) * h;
        orr[1] = r1, oi[1] = i1;
        const V r2 = oi[2], i2 = -orr[2];
        orr[2] = r2, oi[2] = i2;
        const V r3 = (oi[3] - orr[3]) * h, i3 = -(orr[3] + oi[3]) * h;
        orr[3] = r3, oi[3] = i3;
      }
      float* y = out + static_cast<size_t>(blk * ns * 8 + p) * BS;
      const size_t s = static_cast<size_t>(ns) * BS;
      for (int k = 0; k < 4; ++k) {
        MAREA_ST(y + k * s, er[k] + orr[k]), MAREA_ST(y + k * s + L, ei[k] + oi[k]);
        MAREA_ST(y + (k + 4) * s, er[k] - orr[k]), MAREA_ST(y + (k + 4) * s + L, ei[k] - oi[k]);
      }
    }
  }
}

float* transform(const marea::fft_detail::FftPlan1d& plan, float* a, float* b) {
  float* in = a;
  float* out = b;
  for (int s = 0; s < plan.stage_count; ++s) {
    const auto& stage = plan.stages[s];
    switch (stage.radix) {
      case 2:
        stage2(in, out, plan.n, stage.ns, stage.twiddles);
        break;
      case 4:
        stage4(in, out, plan.n, stage.ns, stage.twiddles);
        break;
      default:
        stage8(in, out, plan.n, stage.ns, stage.twiddles);
        break;
    }
    float* t = in;
    in = out;
    out = t;
  }
  return in;
}

// ---------------------------------------------------------------------------
// Column loads and stores: element j of lane l is src[(j * stride + l)].

void load_cols(const float* src, size_t stride, int len, int valid, int blocks, float* block, bool swap) {
  const int ro = swap ? L : 0, io = swap ? 0 : L;
  const size_t bstep = static_cast<size_t>(len) * BS;
  for (int j = 0; j < len; ++j) {
    const float* row = src + 2 * stride * static_cast<size_t>(j);
    for (int b = 0; b < blocks; ++b, row += 2 * L) {
      float* e = block + b * bstep + static_cast<size_t>(j) * BS;
      const int v = valid - b * L;
      if (v >= L) {
        const V x = MAREA_LD(row), y = MAREA_LD(row + L);
        MAREA_ST(e + ro, MAREA_EVEN(x, y));
        MAREA_ST(e + io, MAREA_ODD(x, y));
      } else {
        for (int l = 0; l < L; ++l) {
          e[ro + l] = l < v ? row[2 * l] : 0.0f;
          e[io + l] = l < v ? row[2 * l + 1] : 0.0f;
        }
      }
    }
  }
}

void store_cols(const float* block, float* dst, size_t stride, int len, int valid, int blocks, bool swap) {
  const int ro = swap ? L : 0, io = swap ? 0 : L;
  const size_t bstep = static_cast<size_t>(len) * BS;
  for (int j = 0; j < len; ++j) {
    float* row = dst + 2 * stride * static_cast<size_t>(j);
    for (int b = 0; b < blocks; ++b, row += 2 * L) {
      const float* e = block + b * bstep + static_cast<size_t>(j) * BS;
      const int v = valid - b * L;
      if (v >= L) {
        const V re = MAREA_LD(e + ro), im = MAREA_LD(e + io);
        MAREA_ST(row, MAREA_ILO(re, im));
        MAREA_ST(row + L, MAREA_IHI(re, im));
      } else {
        for (int l = 0; l < v; ++l) row[2 * l] = e[ro + l], row[2 * l + 1] = e[io + l];
      }
    }
  }
}

void load_cols_planes(const float* re, const float* im, size_t stride, int len, int blocks, float* block, bool swap) {
  const size_t bstep = static_cast<size_t>(len) * BS;
  for (int j = 0; j < len; ++j) {
    const float* pr = re + stride * static_cast<size_t>(j);
    const float* pi = im + stride * static_cast<size_t>(j);
    for (int b = 0; b < blocks; ++b) {
      float* e = block + b * bstep + static_cast<size_t>(j) * BS;
      MAREA_ST(e + (swap ? L : 0), MAREA_LD(pr + b * L));
      MAREA_ST(e + (swap ? 0 : L), MAREA_LD(pi + b * L));
    }
  }
}

void store_cols_planes(const float* block, float* re, float* im, size_t stride, int len, int blocks, bool swap) {
  const size_t bstep = static_cast<size_t>(len) * BS;
  for (int j = 0; j < len; ++j) {
    float* pr = re + stride * static_cast<size_t>(j);
    float* pi = im + stride * static_cast<size_t>(j);
    for (int b = 0; b < blocks; ++b) {
      const float* e = block + b * bstep + static_cast<size_t>(j) * BS;
      MAREA_ST(pr + b * L, MAREA_LD(e + (swap ? L : 0)));
      MAREA_ST(pi + b * L, MAREA_LD(e + (swap ? 0 : L)));
    }
  }
}

// ---------------------------------------------------------------------------
// Row loads and stores (transposed): element j of lane r is row r's column
// j. Full L x L tiles go through transpose_tile; a tail narrower than L
// columns (only the 8-point rows of a 16x16 c2r with L = 16) takes the
// scalar path.

void load_rows(const float* src, size_t stride, int len, float* block, bool swap) {
  const int ro = swap ? L : 0, io = swap ? 0 : L;
  const size_t rs = 2 * stride;  // floats between rows
  int j0 = 0;
  for (; j0 + L <= len; j0 += L) {
    V re[L], im[L];  // one read per row, as in load_rows_pack2
    for (int r = 0; r < L; ++r) {
      const float* p = src + r * rs + 2 * j0;
      const V x = MAREA_LD(p), y = MAREA_LD(p + L);
      re[r] = MAREA_EVEN(x, y);
      im[r] = MAREA_ODD(x, y);
    }
    transpose_tile(re);
    transpose_tile(im);
    for (int j = 0; j < L; ++j) {
      MAREA_ST(block + static_cast<size_t>(j0 + j) * BS + ro, re[j]);
      MAREA_ST(block + static_cast<size_t>(j0 + j) * BS + io, im[j]);
    }
  }
  for (; j0 < len; ++j0) {
    for (int r = 0; r < L; ++r) {
      block[static_cast<size_t>(j0) * BS + ro + r] = src[r * rs + 2 * j0];
      block[static_cast<size_t>(j0) * BS + io + r] = src[r * rs + 2 * j0 + 1];
    }
  }
}

void store_rows(const float* block, float* dst, size_t stride, int len, bool swap) {
  const int ro = swap ? L : 0, io = swap ? 0 : L;
  const size_t rs = 2 * stride;
  int j0 = 0;
  for (; j0 + L <= len; j0 += L) {
    V re[L], im[L];
    for (int j = 0; j < L; ++j) {
      re[j] = MAREA_LD(block + static_cast<size_t>(j0 + j) * BS + ro);
      im[j] = MAREA_LD(block + static_cast<size_t>(j0 + j) * BS + io);
    }
    transpose_tile(re);
    transpose_tile(im);
    for (int r = 0; r < L; ++r) {
      float* p = dst + r * rs + 2 * j0;
      MAREA_ST(p, MAREA_ILO(re[r], im[r]));
      MAREA_ST(p + L, MAREA_IHI(re[r], im[r]));
    }
  }
  for (; j0 < len; ++j0) {
    for (int r = 0; r < L; ++r) {
      dst[r * rs + 2 * j0] = block[static_cast<size_t>(j0) * BS + ro + r];
      dst[r * rs + 2 * j0 + 1] = block[static_cast<size_t>(j0) * BS + io + r];
    }
  }
}

void store_rows_planes(const float* block, float* re, float* im, size_t stride, int len, bool swap) {
  const int ro = swap ? L : 0, io = swap ? 0 : L;
  int j0 = 0;
  for (; j0 + L <= len; j0 += L) {
    V mr[L], mi[L];  // both planes' rows written together, once each
    for (int j = 0; j < L; ++j) {
      mr[j] = MAREA_LD(block + static_cast<size_t>(j0 + j) * BS + ro);
      mi[j] = MAREA_LD(block + static_cast<size_t>(j0 + j) * BS + io);
    }
    transpose_tile(mr);
    transpose_tile(mi);
    for (int r = 0; r < L; ++r) {
      MAREA_ST(re + r * stride + j0, mr[r]);
      MAREA_ST(im + r * stride + j0, mi[r]);
    }
  }
  for (; j0 < len; ++j0) {
    for (int r = 0; r < L; ++r) {
      re[r * stride + j0] = block[static_cast<size_t>(j0) * BS + ro + r];
      im[r * stride + j0] = block[static_cast<size_t>(j0) * BS + io + r];
    }
  }
}

// z = A + iB: re(z) = re A - im B, im(z) = im A + re B; stored swapped
// (real part in the imaginary half) for the inverse-by-forward trick.
void load_rows_pack2(const float* a, const float* b, size_t stride, int len, float* block) {
  const size_t rs = 2 * stride;
  int j0 = 0;
  for (; j0 + L <= len; j0 += L) {
    // One read of each row (rows 2^k apart share cache sets, so a second
    // read would miss): both parts first, then both transposes.
    V zr[L], zi[L];
    for (int r = 0; r < L; ++r) {
      const float* pa = a + r * rs + 2 * j0;
      const float* pb = b + r * rs + 2 * j0;
      const V ax = MAREA_LD(pa), ay = MAREA_LD(pa + L), bx = MAREA_LD(pb), by = MAREA_LD(pb + L);
      zr[r] = MAREA_EVEN(ax, ay) - MAREA_ODD(bx, by);
      zi[r] = MAREA_ODD(ax, ay) + MAREA_EVEN(bx, by);
    }
    transpose_tile(zr);
    transpose_tile(zi);
    for (int j = 0; j < L; ++j) {  // swapped
      MAREA_ST(block + static_cast<size_t>(j0 + j) * BS, zi[j]);
      MAREA_ST(block + static_cast<size_t>(j0 + j) * BS + L, zr[j]);
    }
  }
  for (; j0 < len; ++j0) {
    for (int r = 0; r < L; ++r) {
      const float* pa = a + r * rs + 2 * j0;
      const float* pb = b + r * rs + 2 * j0;
      block[static_cast<size_t>(j0) * BS + L + r] = pa[0] - pb[1];
      block[static_cast<size_t>(j0) * BS + r] = pa[1] + pb[0];
    }
  }
}

// Z[k] for k in k0..k0+L-1 of one row, from the L complex G[k0..k0+L-1]
// (gx, gy: interleaved halves) and the L complex G[h-k0-L+1..h-k0]
// (rx, ry), which reversed are G[h-k] for the same k.
inline void c2r_z(const V& gx, const V& gy, const V& rx, const V& ry, const float* tw, V& zr, V& zi) {
  const V gr = MAREA_EVEN(gx, gy), gi = MAREA_ODD(gx, gy);
  const V cr = MAREA_REV(MAREA_EVEN(rx, ry)), ci = -MAREA_REV(MAREA_ODD(rx, ry));  // conj G[h-k]
  const V sr = gr + cr, si = gi + ci;                                              // G[k] + conj G[h-k]
  const V dr = gr - cr, di = gi - ci;                                              // G[k] - conj G[h-k]
  const V tx = MAREA_LD(tw), ty = MAREA_LD(tw + L);
  const V wr = MAREA_EVEN(tx, ty), wi = MAREA_ODD(tx, ty);  // e^{+2 pi i k/n}
  // Z = S + i w D: i (w D) = -im(wD) + i re(wD)
  const V wdr = wr * dr - wi * di, wdi = wr * di + wi * dr;
  zr = sr - wdi;
  zi = si + wdr;
}

void load_rows_c2r(const float* g, const float* nyquist, size_t stride, int h, const float* twiddles, float* block) {
  const size_t rs = 2 * stride;
  int k0 = 0;
  if (h >= L) {
    for (; k0 + L <= h; k0 += L) {
      V zr[L], zi[L];
      for (int r = 0; r < L; ++r) {
        const float* row = g + r * rs;
        const V gx = MAREA_LD(row + 2 * k0), gy = MAREA_LD(row + 2 * k0 + L);
        V rx, ry;
        if (k0 > 0) {
          rx = MAREA_LD(row + 2 * (h - k0 - L + 1));
          ry = MAREA_LD(row + 2 * (h - k0 - L + 1) + L);
        } else {  // G[h-L+1..h]: the last one is the Nyquist bin, kept apart
          float tmp[2 * L];
          __builtin_memcpy(tmp, row + 2 * (h - L + 1), sizeof(float) * 2 * (L - 1));
          tmp[2 * L - 2] = nyquist[2 * r];
          tmp[2 * L - 1] = nyquist[2 * r + 1];
          rx = MAREA_LD(tmp);
          ry = MAREA_LD(tmp + L);
        }
        c2r_z(gx, gy, rx, ry, twiddles + 2 * k0, zr[r], zi[r]);
      }
      transpose_tile(zr);
      transpose_tile(zi);
      for (int j = 0; j < L; ++j) {  // swapped
        MAREA_ST(block + static_cast<size_t>(k0 + j) * BS + L, zr[j]);
        MAREA_ST(block + static_cast<size_t>(k0 + j) * BS, zi[j]);
      }
    }
  }
  for (; k0 < h; ++k0) {
    for (int r = 0; r < L; ++r) {
      const float* row = g + r * rs;
      const float gr = row[2 * k0], gi = row[2 * k0 + 1];
      const float* m = k0 == 0 ? nyquist + 2 * r : row + 2 * (h - k0);
      const float cr = m[0], ci = -m[1];
      const float sr = gr + cr, si = gi + ci, dr = gr - cr, di = gi - ci;
      const float wr = twiddles[2 * k0], wi = twiddles[2 * k0 + 1];
      const float wdr = wr * dr - wi * di, wdi = wr * di + wi * dr;
      block[static_cast<size_t>(k0) * BS + L + r] = sr - wdi;
      block[static_cast<size_t>(k0) * BS + r] = si + wdr;
    }
  }
}

const marea::fft_detail::FftKernels kKernels = {
    L,         transform,  load_cols,         store_cols,      load_cols_planes, store_cols_planes,
    load_rows, store_rows, store_rows_planes, load_rows_pack2, load_rows_c2r,
};

#undef MAREA_LD
#undef MAREA_ST
#undef MAREA_EVEN
#undef MAREA_ODD
#undef MAREA_ILO
#undef MAREA_IHI
#undef MAREA_REV
#undef MAREA_M_EVEN
#undef MAREA_M_ODD
#undef MAREA_M_ILO
#undef MAREA_M_IHI
#undef MAREA_M_REV
