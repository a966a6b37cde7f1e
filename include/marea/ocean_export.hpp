// marea/ocean_export.hpp -- the initial spectrum of one cascade of a
// marea::Ocean as plain arrays, for a renderer that synthesises the same sea
// elsewhere (the GPU compute path of marea::gl::OceanSimulation uploads it).
//
// What it does NOT do: no GPU, no time evolution, no FFT. It reads what the
// Ocean drew at creation (same seed -> the same numbers, bit for bit) and
// the frequencies the CPU core evolves with, so another implementation of
// the ocean.hpp model (h~(k,t) = a e^{-iwt} + conj(a(-k)) e^{+iwt}) gives
// the same fields.
//
// Usage:
//   auto ocean = marea::Ocean::create(desc, log);
//   marea::CascadeSpectrumData s = marea::cascade_spectrum(*ocean, 0);
//   upload(s.a, s.b, s.cycles_per_s);      // n*n each, FFT order
//
// Thread safety: any thread, as long as nobody update()s the Ocean at the
// same time (it only reads creation-time data).
#pragma once

#include <complex>
#include <cstdint>
#include <vector>

#include "marea/ocean.hpp"

namespace marea {

// One cascade's spectrum in FFT order: bin (i, j) at [j * n + i] has the
// wavevector (kx, kz) = dk * (s(i), s(j)), s(i) = i < n/2 ? i : i - n.
// Bins outside the band (and the Nyquist row/column, k = 0) hold a = b = 0.
struct CascadeSpectrumData {
  int n = 0;                   // resolution
  double patch_size_m = 0;     // L
  double dk_rad_per_m = 0;     // 2 pi / L
  double k_min_rad_per_m = 0;  // kept: k_min <= |k| < k_max
  double k_max_rad_per_m = 0;
  double lambda = 1;                   // choppiness of the Ocean
  int bins = 0;                        // bins inside the band
  std::vector<std::complex<float>> a;  // a(k), metres (amplitude of e^{-iwt})
  std::vector<std::complex<float>> b;  // conj(a(-k)), metres (amplitude of e^{+iwt})
  std::vector<double> cycles_per_s;    // w(|k|) / (2 pi), Hz, 0 outside the band
  std::vector<uint8_t> in_band;        // 1 where the bin is kept
  // Statistics of the band (from the discrete bins, same sums the CPU
  // synthesis realises in expectation):
  double height_variance_m2 = 0;  // m0 = sum F(k) dk^2
  double slope_variance = 0;      // mean-square slope = sum k^2 F(k) dk^2 (dimensionless)
};

// The spectrum of cascade `cascade` (0 <= cascade < ocean.cascade_count(),
// asserted). The amplitudes equal those the Ocean evolves (the GL test and
// tests/sim/ocean_export_test.cpp check that a + b reproduces the Ocean's
// h~(k, 0) exactly): they are copied from the Ocean's cascade, not drawn
// again. Cost: a copy of the n*n arrays plus one pass forming b.
// @thread_safety see the file comment.
CascadeSpectrumData cascade_spectrum(const Ocean& ocean, int cascade);

}  // namespace marea
