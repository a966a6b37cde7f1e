// cascade.hpp (internal) -- one cascade of the FFT ocean: its random
// amplitudes, its band of wavenumbers, and the per-frame synthesis
// (evolve + packed inverse FFTs + unpacking). marea::Ocean owns several.
//
// Sizes: n = resolution. Per bin (n*n): a(k) as complex<float> (8 B), the
// wave frequency w/(2 pi) as double (8 B), 1/|k| as float (4 B). Per
// frame: 4 (or 5 with velocity) packed n*n complex<float> spectra plus one
// (n/2+1)*n half spectrum for the last velocity field, transformed in place.
#pragma once

#include <complex>
#include <cstdint>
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
  std::vector<std::complex<float>> packed_[5];
  std::vector<std::complex<float>> half_vz_;  // (n/2+1) * n
  CascadeFields fields_;
};

}  // namespace marea::detail
