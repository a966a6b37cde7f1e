// cascade_evolve.hpp (internal) -- the per-frame spectral kernel of a
// cascade: for each bin of one row, the phasor e^{-i w t} (phase reduced in
// double, sin/cos by polynomial so the loop vectorises), the evolved
// h~(k,t), and the packed spectra of the 8 (or 11) real fields.
//
// Rows j and (n - j) % n are done together: bin -k has the same w (one
// phasor for two bins) and h~(-k,t) = conj(h~(k,t)).
// Buffers, n = resolution (<= 2048), one row of n bins:
//   a, a_mirror     n complex<float>   a(k) of row j and of the mirror row
//   cycles_per_s    n double           w(|k|) / (2 pi)
//   inv_k           n float            1/|k| (0 at k = 0)
//   z, zm[0..3]     n complex<float>   packed outputs, [4] with velocity
//   vz_half         n/2+1 complex      half-spectrum row of the z velocity
#pragma once

#include <complex>
#include <cstddef>

namespace marea::detail {

struct EvolveRow {
  int n = 0;
  float dk = 0;      // rad/m
  float kz = 0;      // rad/m, this row's wavenumber
  float lambda = 1;  // choppiness
  double time_s = 0;
  const std::complex<float>* a = nullptr;         // row j
  const std::complex<float>* a_mirror = nullptr;  // row (n - j) % n: a(-k) lives there
  const double* cycles_per_s = nullptr;
  const float* inv_k = nullptr;
  std::complex<float>* z[5] = {};           // outputs, row j
  std::complex<float>* zm[5] = {};          // outputs, mirror row; null when it is row j itself
  std::complex<float>* vz_half = nullptr;   // null: no velocity fields
  std::complex<float>* vzm_half = nullptr;  // mirror row of the half spectrum
};

void evolve_row(const EvolveRow& row);

// Splits the transformed packed spectra of `count` texels into the fields
// and forms the Jacobian (Tessendorf 2001, Eq. 44):
//   z[0] -> out[0] h, out[1] lambda Dx     z[1] -> out[2] lambda Dz, out[3] dh/dx
//   z[2] -> out[4] dh/dz, out[5] ddx_dx    z[3] -> out[6] ddz_dz, out[7] ddx_dz
//   out[8] = (1 + out[5])(1 + out[6]) - out[7]^2
//   z[4] (optional) -> out[9] v_y, out[10] v_x
struct UnpackRange {
  size_t count = 0;
  const std::complex<float>* z[5] = {};
  float* out[11] = {};
};
void unpack_range(const UnpackRange& u);

// e^{-i 2 pi frac(f t)} as (cos, sin of the negative phase): the same
// arithmetic evolve_row uses, for tests.
void phasor(double cycles_per_s, double time_s, float& c, float& s);

}  // namespace marea::detail
