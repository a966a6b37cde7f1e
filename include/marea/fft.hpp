// marea/fft.hpp -- our own single-precision 2D FFT for power-of-two sizes
// 16..2048, tuned for the ocean's per-frame inverse transforms.
//
// What it does NOT do: no non-power-of-two sizes, no 1D/3D API, no plans
// shared between threads' concurrent calls on the same data, no scaling
// (the inverse is the plain sum, as Tessendorf's synthesis needs).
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
// Thread safety: a const Fft2d may be used from several threads on
// different data. The WorkerPool is the caller's.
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

class Fft2d {
 public:
  // n must be a power of two in [16, 2048]; otherwise "fft.bad_size".
  // `isa` caps the instruction set; the best available up to it is used.
  static Result<Fft2d> create(int n, const Logger& log = {}, FftIsa isa = FftIsa::avx512);
  Fft2d(Fft2d&&) noexcept;
  Fft2d& operator=(Fft2d&&) noexcept;
  ~Fft2d();

  int size() const;
  FftIsa isa() const;  // the instruction set actually used

  // In-place complex 2D transforms of n*n elements.
  void forward(std::complex<float>* data, WorkerPool* pool = nullptr) const;
  void inverse(std::complex<float>* data, WorkerPool* pool = nullptr) const;

  // Inverse of two Hermitian spectra at once (A(-k) = conj(A(k)), likewise
  // B), packed as A + iB into one complex transform: a = IFFT(A), b = IFFT(B),
  // both real, n*n floats each. A and B are n*n full spectra in the layout
  // above and are not modified. Uses internal scratch (one call at a time per
  // Fft2d object).
  void inverse_two_real(const std::complex<float>* A, const std::complex<float>* B, float* a, float* b,
                        WorkerPool* pool = nullptr) const;

  // Complex-to-real inverse from the half spectrum: `half` holds n rows of
  // (n/2 + 1) bins, element (kx, ky) at half[ky * (n/2+1) + kx] for
  // kx in 0..n/2; the missing bins follow from Hermitian symmetry. Writes
  // n*n floats to `out`. `half` is not modified.
  void inverse_c2r(const std::complex<float>* half, float* out, WorkerPool* pool = nullptr) const;

 private:
  struct Impl;
  explicit Fft2d(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace marea
