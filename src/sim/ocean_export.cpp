// ocean_export.cpp -- a cascade's initial spectrum as plain arrays
// (marea/ocean_export.hpp), for the GPU path to upload.
//
// Everything is copied from what detail::Cascade drew at creation
// (cascade.cpp, the one place the amplitude formula lives): a(k), the
// frequencies, the band mask and the band statistics. Only b(k) =
// conj(a(-k)) is formed here, from those same a. The bits are therefore the
// Ocean's; tests/sim/ocean_export_test.cpp checks it by synthesising the
// height from these arrays and comparing with Ocean::fields() at two times.
#include "marea/ocean_export.hpp"

#include <cassert>

#include "ocean_impl.hpp"

namespace marea {

CascadeSpectrumData cascade_spectrum(const Ocean& ocean, int cascade) {
  assert(cascade >= 0 && cascade < ocean.cascade_count() && "cascade_spectrum: cascade out of range");
  const detail::Cascade& c = ocean.impl_->cascades[static_cast<size_t>(cascade)];
  const CascadeBand& band = c.band();
  const int n = c.size();
  const size_t nn = static_cast<size_t>(n) * static_cast<size_t>(n);

  CascadeSpectrumData out;
  out.n = n;
  out.patch_size_m = band.patch_size_m;
  out.dk_rad_per_m = band.dk_rad_per_m;
  out.k_min_rad_per_m = band.k_min_rad_per_m;
  out.k_max_rad_per_m = band.k_max_rad_per_m;
  out.lambda = c.lambda();
  out.bins = band.bins;
  out.height_variance_m2 = c.height_variance_m2();
  out.slope_variance = c.slope_variance();
  const auto a = c.amplitudes();
  const auto cycles = c.cycles_per_s();
  const auto mask = c.in_band();
  out.a.assign(a.begin(), a.end());
  out.cycles_per_s.assign(cycles.begin(), cycles.end());
  out.in_band.assign(mask.begin(), mask.end());
  out.b.resize(nn);
  for (size_t idx = 0; idx < nn; ++idx) out.b[idx] = std::conj(out.a[detail::mirror_bin(idx, static_cast<size_t>(n))]);
  return out;
}

}  // namespace marea
