// cascade.cpp -- one cascade of the FFT ocean (Tessendorf 2001, sec. 4):
// random amplitudes, time evolution, packed inverse FFTs, unpacking.
#include "cascade.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "cascade_evolve.hpp"
#include "random.hpp"

namespace marea::detail {

namespace {

// Signed frequency index of FFT bin i (standard order).
inline int signed_index(int i, int n) { return i < n / 2 ? i : i - n; }

}  // namespace

Result<Cascade> Cascade::create(const CascadeSetup& setup, const Logger& log) {
  auto fft = Fft2d::create(setup.n, log);
  if (!fft) return fft.error();
  Cascade c(setup, std::move(*fft));
  c.init_amplitudes();
  return c;
}

Cascade::Cascade(const CascadeSetup& setup, Fft2d fft) : setup_(setup), n_(setup.n), fft_(std::move(fft)) {
  const size_t nn = static_cast<size_t>(n_) * static_cast<size_t>(n_);
  a_.assign(nn, {});
  cycles_per_s_.assign(nn, 0.0);
  inv_k_.assign(nn, 0.0f);
  in_band_.assign(nn, 0);
  const int packed_count = setup_.velocity ? 5 : 4;
  for (int f = 0; f < packed_count; ++f) packed_[f].assign(nn, {});
  if (setup_.velocity) half_vz_.assign(static_cast<size_t>(n_ / 2 + 1) * static_cast<size_t>(n_), {});
  auto field = [nn](std::vector<float>& v) { v.assign(nn, 0.0f); };
  field(fields_.height);
  field(fields_.displacement_x);
  field(fields_.displacement_z);
  field(fields_.slope_x);
  field(fields_.slope_z);
  field(fields_.ddx_dx);
  field(fields_.ddz_dz);
  field(fields_.ddx_dz);
  field(fields_.jacobian);
  if (setup_.velocity) {
    field(fields_.velocity_x);
    field(fields_.velocity_y);
    field(fields_.velocity_z);
  }
  band_.patch_size_m = setup_.patch_m;
  band_.dk_rad_per_m = 2.0 * std::numbers::pi / setup_.patch_m;
  band_.k_min_rad_per_m = setup_.k_lo;
  band_.k_max_rad_per_m = setup_.k_hi;
}

void Cascade::init_amplitudes() {
  const int n = n_;
  const double dk = band_.dk_rad_per_m;
  const double d = setup_.spectrum.depth_m;
  // Draw a(k) = (xi_r + i xi_i) / 2 * sqrt(F(k) dk^2) for every bin in the
  // band. E|a|^2 = F dk^2 / 2; the field gets a(k) and conj(a(k)) (through
  // bin -k), so Var(h) = sum over the band of F dk^2 (Parseval).
  int bins = 0;
  for (int j = 0; j < n; ++j) {
    const int sj = signed_index(j, n);
    for (int i = 0; i < n; ++i) {
      const int si = signed_index(i, n);
      const size_t idx = static_cast<size_t>(j) * static_cast<size_t>(n) + static_cast<size_t>(i);
      // Nyquist rows/columns have no Hermitian partner: never in a band.
      const double kx = dk * si, kz = dk * sj;
      const double k = std::hypot(kx, kz);
      if (k > 0.0) inv_k_[idx] = static_cast<float>(1.0 / k);
      if (si == -n / 2 || sj == -n / 2) continue;
      if (k == 0.0 || k < setup_.k_lo || k >= setup_.k_hi) continue;
      ++bins;
      in_band_[idx] = 1;
      const double F = std::max(directional_spectrum_k(setup_.spectrum, kx, kz), 0.0);  // m^4
      const double amp = 0.5 * std::sqrt(F) * dk;
      const GaussianPair g = gaussian_pair(setup_.key, idx);
      a_[idx] = {static_cast<float>(g.a * amp), static_cast<float>(g.b * amp)};
      cycles_per_s_[idx] = dispersion_omega(k, d, setup_.spectrum.capillary) / (2.0 * std::numbers::pi);
      // Var(h) = sum F dk^2; mean-square slope = sum k^2 F dk^2.
      height_variance_m2_ += F * dk * dk;
      slope_variance_ += k * k * F * dk * dk;
    }
  }
  band_.bins = bins;
}

void Cascade::height_spectrum(double time_s, std::complex<float>* out) const {
  const size_t n = static_cast<size_t>(n_), nn = n * n;
  for (size_t idx = 0; idx < nn; ++idx) {
    float c, s;
    phasor(cycles_per_s_[idx], time_s, c, s);
    const std::complex<float> e{c, s};
    out[idx] = a_[idx] * e + std::conj(a_[mirror_bin(idx, n)]) * std::conj(e);
  }
}

void Cascade::evolve_rows(double time_s, size_t row_begin, size_t row_end) {
  // Row pairs: task j handles rows j and (n - j) % n (rows 0 and n/2 are
  // their own mirrors).
  const int n = n_;
  const int half = n / 2 + 1;
  for (size_t j = row_begin; j < row_end; ++j) {
    const size_t jm = (static_cast<size_t>(n) - j) % static_cast<size_t>(n);
    const size_t off = j * static_cast<size_t>(n), offm = jm * static_cast<size_t>(n);
    EvolveRow row;
    row.n = n;
    row.dk = static_cast<float>(band_.dk_rad_per_m);
    // The kernel packs lambda D~ with D~ = -i (k/|k|) h (Tessendorf 2001,
    // Eq. 29 as written). With x = x0 + lambda D that moves a surface point
    // away from the crests (a cosine crest's dDx/dx = +a k): troughs
    // sharpen. Real crests sharpen (the Gerstner trochoid, x = x0 - a sin,
    // Tessendorf's own remark on the sign of lambda), so the kernel takes
    // -lambda: D~ = +i (k/|k|) h, crests compressed (J < 1), troughs
    // stretched -- measured in tests/sim/ocean_validation_test.cpp.
    row.lambda = static_cast<float>(-setup_.lambda);
    row.time_s = time_s;
    row.kz = row.dk * static_cast<float>(signed_index(static_cast<int>(j), n));
    row.a = a_.data() + off;
    row.a_mirror = a_.data() + offm;
    row.cycles_per_s = cycles_per_s_.data() + off;
    row.inv_k = inv_k_.data() + off;
    const int count = setup_.velocity ? 5 : 4;
    for (int f = 0; f < count; ++f) {
      row.z[f] = packed_[f].data() + off;
      if (jm != j) row.zm[f] = packed_[f].data() + offm;
    }
    if (setup_.velocity) {
      row.vz_half = half_vz_.data() + j * static_cast<size_t>(half);
      if (jm != j) row.vzm_half = half_vz_.data() + jm * static_cast<size_t>(half);
    }
    evolve_row(row);
  }
}

void Cascade::unpack_rows(size_t row_begin, size_t row_end) {
  const size_t n = static_cast<size_t>(n_), off = row_begin * n;
  CascadeFields& f = fields_;
  UnpackRange u;
  u.count = (row_end - row_begin) * n;
  for (int p = 0; p < 4; ++p) u.z[p] = packed_[p].data() + off;
  float* outs[] = {f.height.data(),  f.displacement_x.data(), f.displacement_z.data(),
                   f.slope_x.data(), f.slope_z.data(),        f.ddx_dx.data(),
                   f.ddz_dz.data(),  f.ddx_dz.data(),         f.jacobian.data()};
  for (int k = 0; k < 9; ++k) u.out[k] = outs[k] + off;
  if (setup_.velocity) {
    u.z[4] = packed_[4].data() + off;
    u.out[9] = f.velocity_y.data() + off;
    u.out[10] = f.velocity_x.data() + off;
  }
  unpack_range(u);
}

void Cascade::update(double time_s, WorkerPool* pool) {
  const size_t n = static_cast<size_t>(n_);
  // 1. Evolve the spectra and pack them, row by row.
  parallel_for(pool, n / 2 + 1, [&](size_t b, size_t e) { evolve_rows(time_s, b, e); });
  // 2. Inverse transforms in place.
  const int packed_count = setup_.velocity ? 5 : 4;
  for (int p = 0; p < packed_count; ++p) fft_.inverse(packed_[p].data(), pool);
  if (setup_.velocity) fft_.inverse_c2r(half_vz_.data(), fields_.velocity_z.data(), pool);
  // 3. Unpack into the fields and form the Jacobian.
  parallel_for(pool, n, [&](size_t b, size_t e) { unpack_rows(b, e); });
}

}  // namespace marea::detail
