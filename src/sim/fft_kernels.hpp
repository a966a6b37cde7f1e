// Internal interface between the 2D FFT driver (fft.cpp) and its
// per-instruction-set kernels (fft_portable.cpp, fft_avx2.cpp,
// fft_avx512.cpp). Not installed.
//
// Every kernel works on a "lane block": L = lanes independent 1D
// transforms of the same length (L = 16 for AVX-512, 8 for AVX2, 4 for the
// portable SSE2 path: one register of floats), stored split and
// interleaved by element,
//   block[j * 2L + l]       real part of element j, lane l
//   block[j * 2L + L + l]   imaginary part
// so that one butterfly applies the same (broadcast) twiddle to L
// transforms with plain vector arithmetic: the lanes are L rows or L
// columns of the 2D array, copied in and out by the load/store kernels
// below (rows are transposed on the way, columns are not).
//
// Only the forward transform exists: the inverse is swap(FFT(swap(x))),
// swap(a + ib) = b + ia, and in the split layout a swap is free (the load
// and store kernels take a `swap` flag that exchanges the two halves).
//
// Interleaved complex data are passed as float* (re, im pairs), which
// std::complex<float> arrays may be reinterpreted as ([complex.numbers]).
#pragma once

#include <cstddef>

namespace marea::fft_detail {

inline constexpr int kMaxLanes = 16;
inline constexpr int kMaxStages = 12;

// One Stockham stage (Govindaraju et al. 2008, "High performance discrete
// Fourier transforms on graphics processors", Fig. 2): with Ns the length
// of the sub-transforms already combined, output j = blk * Ns + p reads
// inputs j + r * n / R, multiplies them by w^(r p), w = e^{-2 pi i/(Ns R)},
// takes a radix-R DFT and writes (blk * Ns * R + p) + r * Ns.
struct FftStage {
  int radix = 0;
  int ns = 0;
  // Twiddles for p in 0..ns-1, r in 1..radix-1, as (re, im) pairs at
  // twiddles[2 * (p * (radix - 1) + r - 1)]; computed in double, rounded.
  const float* twiddles = nullptr;
};

struct FftPlan1d {
  int n = 0;
  int stage_count = 0;
  FftStage stages[kMaxStages];
};

struct FftKernels {
  int lanes;  // L: transforms per lane block; n is always a multiple of it
  // Forward transform of one lane block of length plan.n held in `a`;
  // `b` is scratch of the same size. Returns whichever holds the result.
  float* (*transform)(const FftPlan1d& plan, float* a, float* b);

  // Columns, `blocks` lane blocks side by side (a panel of blocks * L
  // columns; block b at block + b * len * 2L): lane l of block b <- column
  // b * L + l of rows 0..len-1, rows `stride` complex elements apart. Only
  // the first `valid` columns are read (the other lanes are zeroed) or
  // written. Wide panels keep whole cache lines and long runs per row.
  void (*load_cols)(const float* src, size_t stride, int len, int valid, int blocks, float* block, bool swap);
  void (*store_cols)(const float* block, float* dst, size_t stride, int len, int valid, int blocks, bool swap);
  // Columns whose real and imaginary parts live in two float planes.
  void (*load_cols_planes)(const float* re, const float* im, size_t stride, int len, int blocks, float* block,
                           bool swap);
  void (*store_cols_planes)(const float* block, float* re, float* im, size_t stride, int len, int blocks, bool swap);

  // Rows (transposed): lane r <- row r, element j <- column j, rows
  // `stride` complex elements apart, L rows.
  void (*load_rows)(const float* src, size_t stride, int len, float* block, bool swap);
  void (*store_rows)(const float* block, float* dst, size_t stride, int len, bool swap);
  void (*store_rows_planes)(const float* block, float* re, float* im, size_t stride, int len, bool swap);
  // Rows of z = A + iB (two spectra packed into one), loaded swapped.
  void (*load_rows_pack2)(const float* a, const float* b, size_t stride, int len, float* block);
  // Rows for the half-length complex-to-real trick: from G[0..h] (G[h] in
  // `nyquist`, one per row, rows 1 complex apart) builds, swapped,
  //   Z[k] = (G[k] + conj G[h-k]) + i e^{+2 pi i k/n} (G[k] - conj G[h-k]),
  // k in 0..h-1, whose inverse h-point transform z gives the real row
  // f[2m] = Re z[m], f[2m+1] = Im z[m]. `twiddles` holds e^{+2 pi i k/n}.
  void (*load_rows_c2r)(const float* g, const float* nyquist, size_t stride, int h, const float* twiddles,
                        float* block);
};

const FftKernels& kernels_portable();
const FftKernels& kernels_avx2();    // only call where the CPU has AVX2+FMA
const FftKernels& kernels_avx512();  // only call where the CPU has AVX-512F

}  // namespace marea::fft_detail
