// cascade.hpp (internal) -- one cascade of the FFT ocean: its random
// amplitudes, its band of wavenumbers, and the per-frame synthesis
// (evolve + packed inverse FFTs + unpacking). marea::Ocean owns several.
//
// Sizes: n = resolution. Per bin (n*n): a(k) as complex<float> (8 B), the
// wave frequency w/(2 pi) as double (8 B), 1/|k| as float (4 B), the band
// mask (1 B). Per
// frame: 4 (or 5 with velocity) packed n*n complex<float> spectra plus one
// (n/2+1)*n half spectrum for the last velocity field, transformed in place.
#pragma once

#include <complex>
#include <cstdint>
#include <span>
#include <vector>

#include "marea/fft.hpp"
#include "marea/ocean.hpp"
#include "marea/worker_pool.hpp"

namespace marea::detail {

struct CascadeSetup {
  SpectrumDesc spectrum = {};
  int n = 256;
  double patch_m = 1000;
  double k_lo = 0;  // rad/m, kept: k_lo <= |k| < k_hi
  double k_hi = 0;
  double lambda = 1;
  uint64_t key = 0;  // random stream key of this cascade
  bool velocity = true;
};

// Bin -k of FFT bin idx = j * n + i: ((n - i) % n, (n - j) % n).
inline size_t mirror_bin(size_t idx, size_t n) { return ((n - idx / n) % n) * n + (n - idx % n) % n; }

class Cascade {
 public:
  static Result<Cascade> create(const CascadeSetup& setup, const Logger& log);

  // Synthesises all fields at time t (s).
  void update(double time_s, WorkerPool* pool);

  // The evolved height spectrum h~(k, t) (n*n, FFT order), for tests that
  // measure how real the synthesis is.
  void height_spectrum(double time_s, std::complex<float>* out) const;

  const CascadeFields& fields() const { return fields_; }
  const CascadeBand& band() const { return band_; }
  int size() const { return n_; }
  double patch_m() const { return setup_.patch_m; }
  double lambda() const { return setup_.lambda; }

  // Creation-time data, n*n each in FFT order, read by cascade_spectrum()
  // (ocean_export.cpp) so the GPU path uploads the very numbers evolved here.
  std::span<const std::complex<float>> amplitudes() const { return a_; }  // a(k), m
  std::span<const double> cycles_per_s() const { return cycles_per_s_; }  // Hz, 0 outside
  std::span<const uint8_t> in_band() const { return in_band_; }           // 1 where kept
  // Band statistics over the kept bins: m0 = sum F dk^2 (m^2) and the
  // mean-square slope sum k^2 F dk^2 (dimensionless).
  double height_variance_m2() const { return height_variance_m2_; }
  double slope_variance() const { return slope_variance_; }

 private:
  Cascade(const CascadeSetup& setup, Fft2d fft);
  void init_amplitudes();
  void evolve_rows(double time_s, size_t row_begin, size_t row_end);
  void unpack_rows(size_t row_begin, size_t row_end);

  CascadeSetup setup_;
  int n_ = 0;
  Fft2d fft_;
  CascadeBand band_;
  std::vector<std::complex<float>> a_;  // a(k)
  std::vector<double> cycles_per_s_;    // w(|k|) / (2 pi), Hz
  std::vector<float> inv_k_;            // 1 / |k|, 0 at k = 0
  std::vector<uint8_t> in_band_;        // 1 where k_lo <= |k| < k_hi (no Nyquist)
  double height_variance_m2_ = 0;
  double slope_variance_ = 0;
  std::vector<std::complex<float>> packed_[5];
  std::vector<std::complex<float>> half_vz_;  // (n/2+1) * n
  CascadeFields fields_;
};

}  // namespace marea::detail
