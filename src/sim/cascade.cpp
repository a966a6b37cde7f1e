// cascade.cpp -- one cascade of the FFT ocean (Tessendorf 2001, sec. 4):
// random amplitudes, time evolution, packed inverse FFTs, unpacking.
#include "cascade.hpp"

#include <cmath>
#include <numbers>
#include <utility>

#include "random.hpp"

namespace marea::detail {

namespace {

// Signed frequency index of FFT bin i (standard order).
inline int signed_index(int i, int n) { return i < n / 2 ? i : i - n; }

}  // namespace

Phasor phasor_cycles(double cycles_per_s, double time_s) {
  // Reduce w t modulo 2 pi in cycles, in double: f t has ~1e-16 relative
  // error, so at t = 1e6 s and f = 2 Hz the phase is off by ~1e-9 rad; a
  // float product would be off by radians.
  const double cycles = cycles_per_s * time_s;
  const double frac = cycles - std::floor(cycles);  // [0, 1)
  const float phase = static_cast<float>(2.0 * std::numbers::pi * frac);
  // e^{-i phase}
  return {std::cos(phase), -std::sin(phase)};
}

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
  b_.assign(nn, {});
  cycles_per_s_.assign(nn, 0.0);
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
      if (si == -n / 2 || sj == -n / 2) continue;
      const double kx = dk * si, kz = dk * sj;
      const double k = std::hypot(kx, kz);
      if (k == 0.0 || k < setup_.k_lo || k >= setup_.k_hi) continue;
      ++bins;
      const double F = directional_spectrum_k(setup_.spectrum, kx, kz);  // m^4
      const double amp = 0.5 * std::sqrt(std::max(F, 0.0)) * dk;
      const GaussianPair g = gaussian_pair(setup_.key, idx);
      a_[idx] = {static_cast<float>(g.a * amp), static_cast<float>(g.b * amp)};
      cycles_per_s_[idx] = dispersion_omega(k, d, setup_.spectrum.capillary) / (2.0 * std::numbers::pi);
    }
  }
  band_.bins = bins;
  // b(k) = conj(a(-k)).
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const size_t idx = static_cast<size_t>(j) * static_cast<size_t>(n) + static_cast<size_t>(i);
      const size_t mirror =
          static_cast<size_t>((n - j) % n) * static_cast<size_t>(n) + static_cast<size_t>((n - i) % n);
      b_[idx] = std::conj(a_[mirror]);
    }
  }
}

void Cascade::height_spectrum(double time_s, std::complex<float>* out) const {
  const size_t nn = static_cast<size_t>(n_) * static_cast<size_t>(n_);
  for (size_t idx = 0; idx < nn; ++idx) {
    const Phasor e = phasor_cycles(cycles_per_s_[idx], time_s);
    const std::complex<float> ph{e.c, e.s};
    out[idx] = a_[idx] * ph + b_[idx] * std::conj(ph);
  }
}

void Cascade::evolve_rows(double time_s, size_t row_begin, size_t row_end) {
  const int n = n_;
  const float dk = static_cast<float>(band_.dk_rad_per_m);
  const float lambda = static_cast<float>(setup_.lambda);
  const bool vel = setup_.velocity;
  const int half = n / 2 + 1;
  for (size_t j = row_begin; j < row_end; ++j) {
    const float kz = dk * static_cast<float>(signed_index(static_cast<int>(j), n));
    const size_t row = j * static_cast<size_t>(n);
    std::complex<float>* z1 = packed_[0].data() + row;
    std::complex<float>* z2 = packed_[1].data() + row;
    std::complex<float>* z3 = packed_[2].data() + row;
    std::complex<float>* z4 = packed_[3].data() + row;
    for (int i = 0; i < n; ++i) {
      const size_t idx = row + static_cast<size_t>(i);
      const float kx = dk * static_cast<float>(signed_index(i, n));
      const float k2 = kx * kx + kz * kz;
      const float inv_k = k2 > 0.0f ? 1.0f / std::sqrt(k2) : 0.0f;
      // h~(k,t) = a e^{-iwt} + conj(a(-k)) e^{+iwt}  (brief, corrected Eq. 12)
      const Phasor e = phasor_cycles(cycles_per_s_[idx], time_s);
      const std::complex<float> a = a_[idx] * std::complex<float>{e.c, e.s};
      const std::complex<float> b = b_[idx] * std::complex<float>{e.c, -e.s};
      const std::complex<float> h = a + b;
      const float ux = kx * inv_k, uz = kz * inv_k;
      // Pack two Hermitian spectra per complex transform, Z = A + iB, so
      // IFFT(Z) = IFFT(A) + i IFFT(B) with both parts real:
      //   Z1 = h + i(lambda Dx),  lambda Dx~ = -i lambda ux h  -> (1 + lambda ux) h
      //   Z2 = lambda Dz + i Sx,  Sx~ = i kx h                 -> -(kx + i lambda uz) h
      //   Z3 = Sz + i lambda dDx/dx, (lambda kx^2/k) h          -> i (kz + lambda kx ux) h
      //   Z4 = lambda dDz/dz + i lambda dDx/dz                 -> lambda (kz uz + i kx uz) h
      z1[i] = (1.0f + lambda * ux) * h;
      z2[i] = std::complex<float>{-kx, -lambda * uz} * h;
      z3[i] = std::complex<float>{0.0f, kz + lambda * kx * ux} * h;
      z4[i] = std::complex<float>{lambda * kz * uz, lambda * kx * uz} * h;
      if (vel) {
        // dh~/dt = -i w (a e^{-iwt} - conj(a(-k)) e^{+iwt}).
        const float w = static_cast<float>(2.0 * std::numbers::pi * cycles_per_s_[idx]);
        const std::complex<float> hv = std::complex<float>{0.0f, -w} * (a - b);
        packed_[4][idx] = (1.0f + lambda * ux) * hv;  // Vy + i Vx
        if (i < half)
          half_vz_[j * static_cast<size_t>(half) + static_cast<size_t>(i)] =
              std::complex<float>{0.0f, -lambda * uz} * hv;  // Vz
      }
    }
  }
}

void Cascade::unpack_rows(size_t row_begin, size_t row_end) {
  const size_t n = static_cast<size_t>(n_);
  CascadeFields& f = fields_;
  const bool vel = setup_.velocity;
  for (size_t idx = row_begin * n; idx < row_end * n; ++idx) {
    const std::complex<float> z1 = packed_[0][idx], z2 = packed_[1][idx];
    const std::complex<float> z3 = packed_[2][idx], z4 = packed_[3][idx];
    f.height[idx] = z1.real();
    f.displacement_x[idx] = z1.imag();
    f.displacement_z[idx] = z2.real();
    f.slope_x[idx] = z2.imag();
    f.slope_z[idx] = z3.real();
    f.ddx_dx[idx] = z3.imag();
    f.ddz_dz[idx] = z4.real();
    f.ddx_dz[idx] = z4.imag();
    // Jacobian of x0 -> x0 + lambda D(x0) (Tessendorf 2001, Eq. 44).
    f.jacobian[idx] = (1.0f + z3.imag()) * (1.0f + z4.real()) - z4.imag() * z4.imag();
    if (vel) {
      f.velocity_y[idx] = packed_[4][idx].real();
      f.velocity_x[idx] = packed_[4][idx].imag();
    }
  }
}

void Cascade::update(double time_s, WorkerPool* pool) {
  const size_t n = static_cast<size_t>(n_);
  // 1. Evolve the spectra and pack them, row by row.
  parallel_for(pool, n, [&](size_t b, size_t e) { evolve_rows(time_s, b, e); });
  // 2. Inverse transforms in place.
  const int packed_count = setup_.velocity ? 5 : 4;
  for (int p = 0; p < packed_count; ++p) fft_.inverse(packed_[p].data(), pool);
  if (setup_.velocity) fft_.inverse_c2r(half_vz_.data(), fields_.velocity_z.data(), pool);
  // 3. Unpack into the fields and form the Jacobian.
  parallel_for(pool, n, [&](size_t b, size_t e) { unpack_rows(b, e); });
}

}  // namespace marea::detail
