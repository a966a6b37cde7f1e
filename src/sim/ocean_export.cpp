// ocean_export.cpp -- a cascade's initial spectrum as plain arrays
// (marea/ocean_export.hpp), for the GPU path to upload.
//
// The Ocean keeps its amplitudes inside detail::Cascade without an accessor,
// so they are drawn again here exactly as cascade.cpp draws them: the same
// counter-based generator keyed by (seed, cascade, bin), the same spectrum
// and dispersion calls in double, the same rounding to float. The bits are
// therefore the Ocean's; tests/sim/ocean_export_test.cpp guards that by
// synthesising the height from these arrays and comparing with
// Ocean::fields() at two times.
#include "marea/ocean_export.hpp"

#include <cassert>
#include <cmath>
#include <numbers>

#include "random.hpp"

namespace marea {

namespace {

// Signed frequency index of FFT bin i (standard order).
int signed_index(int i, int n) { return i < n / 2 ? i : i - n; }

}  // namespace

CascadeSpectrumData cascade_spectrum(const Ocean& ocean, int cascade) {
  assert(cascade >= 0 && cascade < ocean.cascade_count() && "cascade_spectrum: cascade out of range");
  const OceanDesc& desc = ocean.desc();
  const CascadeBand& band = ocean.band(cascade);
  const int n = ocean.resolution();
  const size_t nn = static_cast<size_t>(n) * static_cast<size_t>(n);

  CascadeSpectrumData out;
  out.n = n;
  out.patch_size_m = band.patch_size_m;
  out.dk_rad_per_m = band.dk_rad_per_m;
  out.k_min_rad_per_m = band.k_min_rad_per_m;
  out.k_max_rad_per_m = band.k_max_rad_per_m;
  out.lambda = desc.choppiness;
  out.a.assign(nn, {});
  out.b.assign(nn, {});
  out.cycles_per_s.assign(nn, 0.0);
  out.in_band.assign(nn, 0);

  const uint64_t key = detail::stream_key(desc.seed, static_cast<uint64_t>(cascade));
  const double dk = band.dk_rad_per_m;
  const double depth_m = desc.spectrum.depth_m;
  // Draw a(k) = (xi_r + i xi_i) / 2 * sqrt(F(k) dk^2) for each bin of the
  // band (ocean.hpp's model; the Nyquist row and column have no Hermitian
  // partner and are never in a band).
  for (int j = 0; j < n; ++j) {
    const int sj = signed_index(j, n);
    for (int i = 0; i < n; ++i) {
      const int si = signed_index(i, n);
      if (si == -n / 2 || sj == -n / 2) continue;
      const size_t idx = static_cast<size_t>(j) * static_cast<size_t>(n) + static_cast<size_t>(i);
      const double kx = dk * si, kz = dk * sj;
      const double k = std::hypot(kx, kz);
      if (k == 0.0 || k < band.k_min_rad_per_m || k >= band.k_max_rad_per_m) continue;
      const double F = std::max(directional_spectrum_k(desc.spectrum, kx, kz), 0.0);  // m^4
      const double amp = 0.5 * std::sqrt(F) * dk;
      const detail::GaussianPair g = detail::gaussian_pair(key, idx);
      out.a[idx] = {static_cast<float>(g.a * amp), static_cast<float>(g.b * amp)};
      out.cycles_per_s[idx] = dispersion_omega(k, depth_m, desc.spectrum.capillary) / (2.0 * std::numbers::pi);
      out.in_band[idx] = 1;
      ++out.bins;
      // Band statistics: Var(h) = sum F dk^2, mean-square slope = sum k^2 F dk^2.
      out.height_variance_m2 += F * dk * dk;
      out.slope_variance += k * k * F * dk * dk;
    }
  }
  // b(k) = conj(a(-k)).
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const size_t idx = static_cast<size_t>(j) * static_cast<size_t>(n) + static_cast<size_t>(i);
      const size_t mirror =
          static_cast<size_t>((n - j) % n) * static_cast<size_t>(n) + static_cast<size_t>((n - i) % n);
      out.b[idx] = std::conj(out.a[mirror]);
    }
  }
  return out;
}

}  // namespace marea
