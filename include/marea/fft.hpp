// marea/fft.hpp -- our own single-precision 2D FFT for power-of-two sizes
// 16..2048, tuned for the ocean's per-frame inverse transforms.
//
// What it does NOT do: no non-power-of-two sizes, no 1D/3D API, no
// forward real-to-complex transform, no scaling (the inverse is the plain
// sum, as Tessendorf's synthesis needs).
//
// How: separable (rows, then columns), each 1D transform a Stockham
// autosort FFT of radix-8 stages (plus one radix-2 or radix-4 stage), run
// on L rows or columns at once with one SIMD lane per transform (L = 16
// with AVX-512, 8 with AVX2+FMA, 4 with SSE2; chosen at run time). The
// inverse is computed as swap(forward(swap(x))), swap(a + ib) = b + ia.
// Twiddles are computed in double and rounded. Accuracy against a double
// DFT (tests/sim/fft_test.cpp): relative RMS error about 1.5e-7 at 256 and
// 2.6e-7 at 2048, maximum error under 1e-6 of the largest output.
//
// Conventions (all transforms):
//   layout     row-major, element (x, y) at data[y * n + x], x fastest
//   frequency  index k in 0..n-1 is the frequency k for k < n/2 and k - n
//              otherwise (the standard FFT order)
//   forward    F(k) = sum_x f(x) e^{-2 pi i k.x / n}
//   inverse    f(x) = sum_k F(k) e^{+2 pi i k.x / n}     (no 1/n^2)
//
// Usage:
//   auto fft = marea::Fft2d::create(256, log);    // Result<Fft2d>
//   if (!fft) return;
//   fft->inverse(spectrum.data(), &pool);          // in place, n*n complex
//   // Two Hermitian spectra -> two real fields in one complex transform:
//   fft->inverse_two_real(H.data(), Dx.data(), height.data(), dx.data(), &pool);
//
// Threads: each transform splits its rows/columns over `pool` (nullptr:
// the calling thread only). The result is bit-identical for any pool size.
//
// Errors: create() is the only fallible call ("fft.bad_size"). The
// transforms take raw pointers: null or overlapping buffers where the docs
// forbid it are programmer errors (asserted in debug builds).
//
// Thread safety: a const Fft2d may be used from several threads at once on
// different data (all scratch is per thread or per call). The WorkerPool
// is the caller's, and one pool serves one transform at a time. Memory:
// each thread that runs a transform keeps its lane-block scratch (up to
// 512 KiB, at n = 2048) until it exits, so steady-state calls allocate
// nothing but c2r's n-element Nyquist column.
#pragma once

#include <complex>
#include <cstdint>
#include <memory>
#include <string>

#include "marea/log.hpp"
#include "marea/result.hpp"
#include "marea/worker_pool.hpp"

namespace marea {

enum class FftIsa { portable, avx2, avx512 };
const char* to_string(FftIsa isa);

namespace detail {
struct Fft2dState;  // src/sim/fft.cpp
}  // namespace detail

class Fft2d {
 public:
  // n must be a power of two in [16, 2048]; otherwise returns (and logs)
  // the error "fft.bad_size" naming n. `isa` caps the instruction set; the
  // best one the CPU has up to it is used (logged as "fft.created", debug).
  // Precomputes twiddles: about 32 KiB at n = 2048.
  static Result<Fft2d> create(int n, const Logger& log = {}, FftIsa isa = FftIsa::avx512);
  Fft2d(Fft2d&&) noexcept;
  Fft2d& operator=(Fft2d&&) noexcept;
  ~Fft2d();

  int size() const;
  FftIsa isa() const;  // the instruction set actually used

  // In-place complex 2D transforms of n*n elements (forward: e^{-...},
  // inverse: e^{+...}, unscaled: inverse(forward(x)) = n^2 x).
  void forward(std::complex<float>* data, WorkerPool* pool = nullptr) const;
  void inverse(std::complex<float>* data, WorkerPool* pool = nullptr) const;

  // Inverse of two Hermitian spectra at once (A(-k) = conj(A(k)), likewise
  // B), packed as A + iB into one complex transform: a = IFFT(A), b = IFFT(B),
  // both real, n*n floats each. A and B are n*n full spectra in the layout
  // above and are not modified; a and b must not overlap A, B or each other
  // (they also serve as the intermediate between the row and column
  // passes, so no scratch beyond the per-thread blocks is needed). If A or
  // B is not Hermitian, a and b receive the real and imaginary parts of
  // IFFT(A + iB), i.e. the fields leak into each other.
  void inverse_two_real(const std::complex<float>* A, const std::complex<float>* B, float* a, float* b,
                        WorkerPool* pool = nullptr) const;

  // Complex-to-real inverse from the half spectrum: `half` holds n rows of
  // (n/2 + 1) bins, element (kx, ky) at half[ky * (n/2+1) + kx] for
  // kx in 0..n/2; the missing bins follow from Hermitian symmetry. Writes
  // n*n floats to `out`, which must not overlap `half`. `half` is not
  // modified. Columns kx = 0 and kx = n/2 must themselves be Hermitian in
  // ky (as any real field's spectrum is); their anti-Hermitian part has no
  // real inverse and is not reproduced (as in FFTW's c2r).
  // Cost: n/2+1 column transforms and n half-length row transforms, about
  // half of a complex transform.
  void inverse_c2r(const std::complex<float>* half, float* out, WorkerPool* pool = nullptr) const;

 private:
  explicit Fft2d(std::unique_ptr<detail::Fft2dState> impl);
  std::unique_ptr<detail::Fft2dState> impl_;
};

}  // namespace marea
