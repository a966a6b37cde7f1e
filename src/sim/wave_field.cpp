// wave_field.cpp -- the dynamic wave field of marea/waves.hpp: creation,
// validation, the internal step (spectral rotation of every mode, spatial
// mask and margin), the refresh of the output fields, sampling and energy.
// Sources and the moving window are in wave_field_sources.cpp.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>

#include "logged_error.hpp"
#include "marea/spectrum.hpp"
#include "wave_field_impl.hpp"

namespace marea {

using detail::logged_error;

namespace {

bool finite(double v) { return std::isfinite(v); }

using detail::num;

Error bad(const char* field, double value, const char* why) {
  return Error{"waves.bad_desc", std::string(field) + " = " + num(value) + ": " + why};
}

}  // namespace

Result<void> validate(const WaveFieldDesc& d) {
  if (!finite(d.size_m) || !(d.size_m >= 1e-3) || d.size_m > 1e5) return bad("size_m", d.size_m, "must be in [1e-3, 1e5] m");
  const int n = d.resolution;
  if (n < 16 || n > 2048 || (n & (n - 1)) != 0)
    return bad("resolution", n, "must be a power of two in [16, 2048]");
  if (!finite(d.center_x_m) || std::abs(d.center_x_m) > 1e9) return bad("center_x_m", d.center_x_m, "must be finite, |.| <= 1e9 m");
  if (!finite(d.center_z_m) || std::abs(d.center_z_m) > 1e9) return bad("center_z_m", d.center_z_m, "must be finite, |.| <= 1e9 m");
  if (!finite(d.depth_m) || !(d.depth_m > 0) || d.depth_m > 11000) return bad("depth_m", d.depth_m, "must be in (0, 11000] m");
  if (d.depth_bands_m.size() > static_cast<size_t>(kMaxWaveDepthBands))
    return bad("depth_bands_m.size()", static_cast<double>(d.depth_bands_m.size()), "at most 8 bands");
  for (size_t b = 0; b < d.depth_bands_m.size(); ++b) {
    const double v = d.depth_bands_m[b];
    const std::string f = "depth_bands_m[" + std::to_string(b) + "]";
    if (!finite(v) || !(v > 0) || v > 11000) return Error{"waves.bad_desc", f + " = " + num(v) + ": must be in (0, 11000] m"};
    if (b > 0 && !(v > d.depth_bands_m[b - 1]))
      return Error{"waves.bad_desc", f + " = " + num(v) + ": bands must be strictly increasing"};
  }
  if (!finite(d.time_step_s) || !(d.time_step_s > 0) || d.time_step_s > 1) return bad("time_step_s", d.time_step_s, "must be in (0, 1] s");
  if (!finite(d.viscosity_m2ps) || d.viscosity_m2ps < 0 || d.viscosity_m2ps > 1) return bad("viscosity_m2ps", d.viscosity_m2ps, "must be in [0, 1] m^2/s");
  if (!finite(d.extra_damping_per_s) || d.extra_damping_per_s < 0 || d.extra_damping_per_s > 100)
    return bad("extra_damping_per_s", d.extra_damping_per_s, "must be in [0, 100] 1/s");
  if (d.margin_texels != -1 && (d.margin_texels < 0 || d.margin_texels > n / 4))
    return bad("margin_texels", d.margin_texels, "must be -1 (default) or in [0, resolution/4]");
  if (!finite(d.margin_absorption_per_s) || d.margin_absorption_per_s < 0 || d.margin_absorption_per_s > 1e4)
    return bad("margin_absorption_per_s", d.margin_absorption_per_s, "must be in [0, 1e4] 1/s (0 = default)");
  if (!finite(d.choppiness) || d.choppiness < 0 || d.choppiness > 10) return bad("choppiness", d.choppiness, "must be in [0, 10]");
  if (!finite(d.density_kgm3) || !(d.density_kgm3 > 0) || d.density_kgm3 > 1e5) return bad("density_kgm3", d.density_kgm3, "must be in (0, 1e5] kg/m^3");
  if (d.threads > 256) return bad("threads", d.threads, "must be in [0, 256]");
  if (d.max_steps_per_advance < 1) return bad("max_steps_per_advance", d.max_steps_per_advance, "must be >= 1");
  return {};
}

// --- Creation ---------------------------------------------------------------

Result<WaveField> WaveField::create(const WaveFieldDesc& desc_in, const Logger& log) {
  if (auto ok = validate(desc_in); !ok) return logged_error(log, ok.error().id.c_str(), ok.error().message);
  auto fft = Fft2d::create(desc_in.resolution, log);
  if (!fft) return fft.error();

  auto impl = std::make_unique<detail::WaveFieldState>(std::move(*fft));
  detail::WaveFieldState& m = *impl;
  m.log = log;
  m.desc = desc_in;
  WaveFieldDesc& d = m.desc;
  const int n = d.resolution;
  m.n = n;
  m.texel = d.size_m / n;
  if (d.depth_bands_m.empty()) d.depth_bands_m = {d.depth_m};
  if (d.margin_texels < 0) d.margin_texels = std::max(4, n / 16);
  if (d.margin_absorption_per_s == 0 && d.margin_texels > 0) {
    // Default absorption: the angular frequency of a wave as long as the
    // margin is wide, at the deepest band; such a wave crossing the margin
    // and back is damped by about exp(-omega W / c_g) = exp(-4 pi) in
    // deep water (docs/interaction.md measures what really comes back).
    const double k_margin = 2 * kWavePi / (d.margin_texels * m.texel);
    d.margin_absorption_per_s = dispersion_omega(k_margin, d.depth_bands_m.back(), d.capillary);
  }
  if (d.threads != 1) m.pool = std::make_unique<WorkerPool>(d.threads);
  // The origin: whole texels, the centre as near as they allow.
  m.origin_ix = static_cast<int64_t>(std::llround(d.center_x_m / m.texel)) - n / 2;
  m.origin_iz = static_cast<int64_t>(std::llround(d.center_z_m / m.texel)) - n / 2;

  const size_t nn = static_cast<size_t>(n) * n;
  m.state.assign(nn, {});
  m.spec.assign(nn, {});
  m.pending_height.assign(nn, 0.0f);
  m.rate.assign(nn, 0.0f);
  m.scratch_a.assign(nn, {});
  m.scratch_b.assign(nn, {});
  m.band_out.resize(d.depth_bands_m.size() - 1);
  for (auto& b : m.band_out) b.assign(nn, {});
  m.fields.height.assign(nn, 0.0f);
  m.fields.vertical_velocity.assign(nn, 0.0f);
  if (d.slopes) {
    m.fields.slope_x.assign(nn, 0.0f);
    m.fields.slope_z.assign(nn, 0.0f);
  }
  if (d.choppiness > 0) {
    m.fields.displacement_x.assign(nn, 0.0f);
    m.fields.displacement_z.assign(nn, 0.0f);
  }
  m.build_mode_tables();
  m.build_sponge();
  m.world_mask.assign(nn, 1.0f);
  m.band_lo.assign(nn, 0);
  m.band_t.assign(nn, 0.0f);
  m.update_world_texels(0, 0, n, n);
  m.update_attenuation();
  m.spec_valid = true;  // the spectrum of the zero state is zero
  log.debug("waves.created", "wave field " + std::to_string(n) + "^2 over " + num(d.size_m) + " m, " +
                                 std::to_string(d.depth_bands_m.size()) + " depth band(s), margin " +
                                 std::to_string(d.margin_texels) + " texels at " + num(d.margin_absorption_per_s) +
                                 " 1/s");
  return WaveField(std::move(impl));
}

WaveField::WaveField(std::unique_ptr<detail::WaveFieldState> impl) : impl_(std::move(impl)) {}
WaveField::WaveField(WaveField&&) noexcept = default;
WaveField& WaveField::operator=(WaveField&&) noexcept = default;
WaveField::~WaveField() = default;

const WaveFieldDesc& WaveField::desc() const { return impl_->desc; }
WaveWindow WaveField::window() const { return impl_->window(); }
double WaveField::time_s() const { return static_cast<double>(impl_->steps) * impl_->desc.time_step_s; }
int64_t WaveField::steps() const { return impl_->steps; }
int WaveField::margin_texels() const { return impl_->desc.margin_texels; }
double WaveField::margin_absorption_per_s() const { return impl_->desc.margin_absorption_per_s; }
const WaveFields& WaveField::fields() const { return impl_->fields; }

WaveWindow detail::WaveFieldState::window() const {
  WaveWindow w;
  w.texel_m = texel;
  w.size_m = desc.size_m;
  w.resolution = n;
  w.origin_index_x = origin_ix;
  w.origin_index_z = origin_iz;
  w.origin_x_m = static_cast<double>(origin_ix) * texel;
  w.origin_z_m = static_cast<double>(origin_iz) * texel;
  return w;
}

// Wavenumber of FFT index i (standard order), rad/m.
double detail::WaveFieldState::wavenumber(int i) const {
  const int f = i < n / 2 ? i : i - n;
  return 2 * kWavePi * f / desc.size_m;
}

// Per-mode coefficients of the exact rotation (header, step 3) for each
// depth band, with the damping folded in:
//   c  = D cos(omega dt), sw = D sin(omega dt) / omega, ws = D omega sin(omega dt),
//   D  = exp(-(2 nu k^2 + extra) dt)   (Lamb 1932, sec. 348: the amplitude
//        of a free wave decays as exp(-2 nu k^2 t))
// and the equilibrium factor of the pressure head, g / (g + sigma/rho k^2)
// (1 without capillarity): a static pressure head s depresses mode k by
// s g / (g + sigma k^2 / rho).
// The tables depend on |k| only, and k_z of row j and of row n - j differ in
// sign only (wavenumber() negates exactly), so the coefficient planes and
// the equilibrium factor hold rows 0 .. n/2 alone (coef_rows()); row j
// reads row min(j, n - j).
void detail::WaveFieldState::build_mode_tables() {
  const size_t nn = static_cast<size_t>(n) * n;
  const size_t nh = coef_rows() * static_cast<size_t>(n);
  const double dt = desc.time_step_s;
  const size_t bands = desc.depth_bands_m.size();
  coef.assign(bands, {});
  for (auto& b : coef) b.assign(nh * 3, 0.0f);  // planes: c, sw, ws
  equilibrium.assign(nh, 1.0f);
  kx_table.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) kx_table[static_cast<size_t>(i)] = static_cast<float>(wavenumber(i));
  inv_k_table.assign(nn, 0.0f);
  for (int j = 0; j < n; ++j) {
    const double kz = wavenumber(j);
    for (int i = 0; i < n; ++i) {
      const double kx = wavenumber(i);
      const double k = std::sqrt(kx * kx + kz * kz);
      const size_t p = static_cast<size_t>(j) * n + i;
      if (k > 0) inv_k_table[p] = static_cast<float>(1.0 / k);
      if (static_cast<size_t>(j) >= coef_rows()) continue;
      const double damp = std::exp(-(2 * desc.viscosity_m2ps * k * k + desc.extra_damping_per_s) * dt);
      if (desc.capillary) equilibrium[p] = static_cast<float>(kGravity / (kGravity + kWaveCapillaryCoeff * k * k));
      for (size_t b = 0; b < bands; ++b) {
        const double w = dispersion_omega(k, desc.depth_bands_m[b], desc.capillary);
        const double c = std::cos(w * dt), s = std::sin(w * dt);
        const double sw = w > 0 ? s / w : dt;  // sin(w dt)/w -> dt as w -> 0
        coef[b][p] = static_cast<float>(damp * c);
        coef[b][nh + p] = static_cast<float>(damp * sw);
        coef[b][2 * nh + p] = static_cast<float>(damp * w * s);
      }
    }
  }
}

// The margin's per-step factor exp(-sigma dt), sigma = A (ramp(dx) +
// ramp(dz)), ramp(d) = sin^2(pi/2 (W - d) / W) for d < W texels from the
// edge, else 0: smooth at its inner edge so the ramp itself reflects little
// (Israeli & Orszag 1981, "Approximation of radiation boundary conditions").
void detail::WaveFieldState::build_sponge() {
  sponge_1d.assign(static_cast<size_t>(n), 0.0f);
  const int W = desc.margin_texels;
  for (int i = 0; i < n; ++i) {
    const int d = std::min(i, n - 1 - i);
    double r = 0;
    if (d < W) {
      const double s = std::sin(0.5 * kWavePi * (W - d) / W);
      r = s * s;
    }
    sponge_1d[static_cast<size_t>(i)] = static_cast<float>(r * desc.margin_absorption_per_s);
  }
  const double dt = desc.time_step_s;
  sponge_factor.resize(static_cast<size_t>(n) * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      sponge_factor[static_cast<size_t>(j) * n + i] = static_cast<float>(
          std::exp(-(static_cast<double>(sponge_1d[static_cast<size_t>(i)]) + static_cast<double>(sponge_1d[static_cast<size_t>(j)])) * dt));
}

void detail::WaveFieldState::update_attenuation() {
  const size_t nn = static_cast<size_t>(n) * n;
  atten.resize(nn);
  bool identity = desc.depth_bands_m.size() == 1;
  for (size_t p = 0; p < nn; ++p) {
    const float a = sponge_factor[p] * world_mask[p];
    atten[p] = a;
    if (a != 1.0f) identity = false;
  }
  spatial_identity = identity;
  fields.mask = world_mask;
}

// Mask and depth-band weights of the texels [i0, i1) x [j0, j1) from the
// world: the obstacles and depth_at_m.
void detail::WaveFieldState::update_world_texels(int i0, int j0, int i1, int j1) {
  const WaveWindow w = window();
  const auto& bands = desc.depth_bands_m;
  for (int j = j0; j < j1; ++j) {
    const double z = w.origin_z_m + j * texel;
    for (int i = i0; i < i1; ++i) {
      const double x = w.origin_x_m + i * texel;
      const size_t p = static_cast<size_t>(j) * n + i;
      double depth = desc.depth_m;
      if (desc.depth_at_m) depth = desc.depth_at_m(x, z);
      bool wet = std::isfinite(depth) && depth > 0;
      for (const WaveObstacle& o : obstacles) {
        const double dx = x - o.x_m, dz = z - o.z_m;
        if (dx * dx + dz * dz < o.radius_m * o.radius_m) wet = false;
      }
      world_mask[p] = wet ? 1.0f : 0.0f;
      // Linear blend in depth between the bands around the local depth.
      uint8_t lo = 0;
      float t = 0;
      if (bands.size() > 1 && wet) {
        if (depth >= bands.back()) {
          lo = static_cast<uint8_t>(bands.size() - 2);
          t = 1;
        } else if (depth > bands.front()) {
          size_t b = 0;
          while (depth >= bands[b + 1]) ++b;
          lo = static_cast<uint8_t>(b);
          t = static_cast<float>((depth - bands[b]) / (bands[b + 1] - bands[b]));
        }
      }
      band_lo[p] = lo;
      band_t[p] = t;
    }
  }
}

// --- The step ---------------------------------------------------------------

// The rotation of header step 3 for rows [j_begin, j_end). Z = FFT(eta +
// i w) gives, with Zm = conj(Z(-k)) (both fields are real),
//   eta^ = (Z + Zm) / 2,  w^ = (Z - Zm) / (2 i);
// the rotated pair is written as Z'(k) = eta' + i w'. Each k reads its
// partner -k (row n - j, column n - i: a reversed row) and writes only
// itself, so the loop has no scatter and vectorises. `prow` is row j of
// FFT(s) (read only with kPressure); co holds the planes c, sw, ws of one
// band (nn apart), row_offset picks the table row; with kShift each output
// is multiplied by the current's shift (az_j given, ax per column).
// Vectorised at run time like cascade_evolve.cpp: an AVX2 clone where the
// CPU has it; both clones do the same IEEE operations in the same order (no
// FMA contraction in ISO C++ mode), so results do not depend on the CPU.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define MAREA_WAVES_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define MAREA_WAVES_CLONES
#endif

namespace {
template <bool kPressure, bool kShift>
MAREA_WAVES_CLONES void rotate_row(int n, const float* co, size_t nn, const float* eq, const float* zrow_in, const float* mrow_in,
                const float* prow_in, float* orow_in, size_t row_offset, float* rev, const float* shift_x_in,
                float shift_zr, float shift_zi) {
  const float* __restrict xs = shift_x_in;
  const float* __restrict c = co + row_offset;
  const float* __restrict sw = co + nn + row_offset;
  const float* __restrict ws = co + 2 * nn + row_offset;
  const float* __restrict e = eq + row_offset;
  const float* __restrict zrow = zrow_in;
  const float* __restrict prow = prow_in;
  float* __restrict orow = orow_in;
  // The partner row, reversed into `rev` (n complex): rev[i] = Z(-k) for
  // column i, so the main loop reads everything forward.
  float* __restrict m = rev;
  m[0] = mrow_in[0];
  m[1] = mrow_in[1];
  for (int i = 1; i < n; ++i) {
    m[2 * i] = mrow_in[2 * (n - i)];
    m[2 * i + 1] = mrow_in[2 * (n - i) + 1];
  }
  for (int i = 0; i < n; ++i) {
    const float zr = zrow[2 * i], zi = zrow[2 * i + 1];
    const float mr = m[2 * i], mi = -m[2 * i + 1];  // conj(Z(-k))
    const float er = 0.5f * (zr + mr), ei = 0.5f * (zi + mi);
    const float wr = 0.5f * (zi - mi), wi = -0.5f * (zr - mr);  // -i (Z - Zm) / 2
    float sr = 0, si = 0;
    if constexpr (kPressure) {
      sr = prow[2 * i] * e[i];
      si = prow[2 * i + 1] * e[i];
    }
    const float ar = er + sr, ai = ei + si;  // deviation from the equilibrium -s
    const float er2 = -sr + ar * c[i] + wr * sw[i], ei2 = -si + ai * c[i] + wi * sw[i];
    const float wr2 = -ar * ws[i] + wr * c[i], wi2 = -ai * ws[i] + wi * c[i];
    const float outr = er2 - wi2, outi = ei2 + wr2;  // eta' + i w'
    if constexpr (kShift) {
      // The current's shift exp(-i k.U dt) = az(kz) ax(kx) (wave_field_current.cpp).
      const float fr = shift_zr * xs[2 * i] - shift_zi * xs[2 * i + 1];
      const float fi = shift_zr * xs[2 * i + 1] + shift_zi * xs[2 * i];
      orow[2 * i] = outr * fr - outi * fi;
      orow[2 * i + 1] = outr * fi + outi * fr;
    } else {
      orow[2 * i] = outr;
      orow[2 * i + 1] = outi;
    }
  }
}
}  // namespace

// Rows p and n - p for p in [p_begin, p_end) (p = 0 and n/2 are their own
// partners) of every band: each row reads its partner, so the pair is
// done together while both are in cache, and both read the same row of
// the coefficient tables (build_mode_tables). The pressure head's
// spectrum is a sum of separable Gaussians (fill_pressure): its row j is
// built here into a row buffer, once for all bands, instead of an n^2
// spectrum written before the rotation and read back by it. Every element
// is computed as it would be row by row, so the order does not change a bit.
void detail::WaveFieldState::rotate_rows(size_t p_begin, size_t p_end, bool has_pressure) {
  const size_t sn = static_cast<size_t>(n);
  const size_t nh = coef_rows() * sn;
  const float* z = reinterpret_cast<const float*>(spec.data());
  std::vector<float> rev(2 * sn), prow(has_pressure ? 2 * sn : 0);
  const float* eq = equilibrium.data();
  for (size_t pr_index = p_begin; pr_index < p_end; ++pr_index) {
    const size_t rows[2] = {pr_index, sn - pr_index};
    const size_t count = pr_index == 0 || pr_index == sn / 2 ? 1 : 2;
    const size_t coef_off = pr_index * sn;  // the shared row of the tables
    for (size_t r = 0; r < count; ++r) {
      const size_t j = rows[r];
      const size_t jm = (sn - j) % sn;
      const size_t off = j * sn;
      const float* zrow = z + 2 * off;
      const float* mrow = z + 2 * jm * sn;
      if (has_pressure) {
        // sum over sources s of (a_s az_s(kz)) ax_s(kx), in the order added.
        float* __restrict pr = prow.data();
        for (size_t src = 0; src < pressure_count; ++src) {
          const float* __restrict xs = reinterpret_cast<const float*>(pressure_x.data() + src * sn);
          const cf zc = pressure_z[src * sn + j];
          const float zr = zc.real(), zi = zc.imag();
          if (src == 0) {
            for (size_t i = 0; i < sn; ++i) {
              pr[2 * i] = zr * xs[2 * i] - zi * xs[2 * i + 1];
              pr[2 * i + 1] = zr * xs[2 * i + 1] + zi * xs[2 * i];
            }
          } else {
            for (size_t i = 0; i < sn; ++i) {
              pr[2 * i] += zr * xs[2 * i] - zi * xs[2 * i + 1];
              pr[2 * i + 1] += zr * xs[2 * i + 1] + zi * xs[2 * i];
            }
          }
        }
      }
      const float* ps = has_pressure ? prow.data() : zrow;
      for (size_t b = 0; b < coef.size(); ++b) {
        const float* co = coef[b].data();
        float* orow = reinterpret_cast<float*>(b == 0 ? state.data() : band_out[b - 1].data()) + 2 * off;
        if (current_on) {
          const float* xs = reinterpret_cast<const float*>(current_ax.data());
          const float zr = current_az[j].real(), zi = current_az[j].imag();
          if (has_pressure) {
            rotate_row<true, true>(n, co, nh, eq, zrow, mrow, ps, orow, coef_off, rev.data(), xs, zr, zi);
          } else {
            rotate_row<false, true>(n, co, nh, eq, zrow, mrow, ps, orow, coef_off, rev.data(), xs, zr, zi);
          }
        } else if (has_pressure) {
          rotate_row<true, false>(n, co, nh, eq, zrow, mrow, ps, orow, coef_off, rev.data(), nullptr, 0, 0);
        } else {
          rotate_row<false, false>(n, co, nh, eq, zrow, mrow, ps, orow, coef_off, rev.data(), nullptr, 0, 0);
        }
      }
    }
  }
}

void detail::WaveFieldState::run_step() {
  const int64_t nn = static_cast<int64_t>(n) * n;
  const double t0 = static_cast<double>(steps) * desc.time_step_s;
  const double t_mid = t0 + 0.5 * desc.time_step_s;

  // 1. Sources in space: due impulses and the queued volume.
  if (apply_due_sources(t0)) spec_valid = false;

  // 2. The spectrum of the pressure head of this step (disturbances at
  // mid-step and the bodies' pressure sources), as separable factors per
  // source. With a current, fill_pressure puts each source where the water
  // is at mid-step (wave_field_current.cpp).
  const bool has_pressure = fill_pressure(t_mid);
  if (!spec_valid) {
    std::memcpy(static_cast<void*>(spec.data()), state.data(), sizeof(cf) * static_cast<size_t>(nn));
    fft.forward(spec.data(), pool.get());
  }

  // 3. Rotate every mode, one output per depth band; the current's shift
  // of the step is applied to each output in the same pass.
  const size_t bands = coef.size();
  parallel_for(pool.get(), coef_rows(), [&](size_t pb, size_t pe) { rotate_rows(pb, pe, has_pressure); });
  // Without a spatial pass the rotated spectrum is the next state's.
  if (spatial_identity) std::memcpy(static_cast<void*>(spec.data()), state.data(), sizeof(cf) * static_cast<size_t>(nn));
  spec_valid = spatial_identity;

  // 4. Back to space (one inverse per band), 5. blend the bands, mask and
  // absorb; the 1/n^2 of the unscaled inverse is folded in.
  fft.inverse(state.data(), pool.get());
  for (auto& b : band_out) fft.inverse(b.data(), pool.get());
  const float scale = 1.0f / static_cast<float>(nn);
  parallel_for(pool.get(), static_cast<size_t>(n), [&](size_t jb, size_t je) {
    for (size_t j = jb; j < je; ++j) {
      cf* row = state.data() + j * static_cast<size_t>(n);
      const float* at = atten.data() + j * static_cast<size_t>(n);
      float* hrow = fields.height.data() + j * static_cast<size_t>(n);
      float* wrow = fields.vertical_velocity.data() + j * static_cast<size_t>(n);
      if (bands == 1) {
        for (int i = 0; i < n; ++i) {
          const float f = at[i] * scale;
          const float re = row[i].real() * f, im = row[i].imag() * f;
          row[i] = cf(re, im);
          hrow[i] = re;
          wrow[i] = im;
        }
      } else {
        const uint8_t* lo = band_lo.data() + j * static_cast<size_t>(n);
        const float* tt = band_t.data() + j * static_cast<size_t>(n);
        for (int i = 0; i < n; ++i) {
          const size_t p = j * static_cast<size_t>(n) + static_cast<size_t>(i);
          const cf a = lo[i] == 0 ? row[i] : band_out[lo[i] - 1][p];
          const cf b = band_out[lo[i]][p];
          row[i] = (a * (1.0f - tt[i]) + b * tt[i]) * (at[i] * scale);
          hrow[i] = row[i].real();
          wrow[i] = row[i].imag();
        }
      }
    }
  });
  heights_current = true;
  ++steps;
}

namespace {
// Row j of A = i f_x eta^, B = i f_z eta^ (f = k, or -lambda k/|k| when
// lambda != 0), eta^ = (Z(k) + conj Z(-k)) / (2 n^2); the partner row is
// reversed into `rev` first so the loop reads forward and vectorises.
MAREA_WAVES_CLONES void odd_products(int n, const float* zrow_in, const float* mrow_in, const float* kx_in, float kz,
                                     const float* inv_k_in, float lambda, float half_scale, float* arow_in,
                                     float* brow_in, float* rev) {
  const float* __restrict zrow = zrow_in;
  const float* __restrict kx = kx_in;
  const float* __restrict inv_k = inv_k_in;
  float* __restrict arow = arow_in;
  float* __restrict brow = brow_in;
  float* __restrict m = rev;
  m[0] = mrow_in[0];
  m[1] = mrow_in[1];
  for (int i = 1; i < n; ++i) {
    m[2 * i] = mrow_in[2 * (n - i)];
    m[2 * i + 1] = mrow_in[2 * (n - i) + 1];
  }
  for (int i = 0; i < n; ++i) {
    const float er = half_scale * (zrow[2 * i] + m[2 * i]);
    const float ei = half_scale * (zrow[2 * i + 1] - m[2 * i + 1]);
    const float s = lambda != 0.0f ? lambda * inv_k[i] : 1.0f;
    const float fx = kx[i] * s, fz = kz * s;
    arow[2 * i] = -fx * ei;
    arow[2 * i + 1] = fx * er;
    brow[2 * i] = -fz * ei;
    brow[2 * i + 1] = fz * er;
  }
}
}  // namespace

void detail::WaveFieldState::odd_products_row(int nn_side, size_t j, size_t jm, float lambda, float* rev) {
  const size_t off = j * static_cast<size_t>(nn_side);
  const size_t nn = static_cast<size_t>(nn_side) * static_cast<size_t>(nn_side);
  float* arow = reinterpret_cast<float*>(scratch_a.data() + off);
  float* brow = reinterpret_cast<float*>(scratch_b.data() + off);
  odd_products(nn_side, reinterpret_cast<const float*>(spec.data() + off),
               reinterpret_cast<const float*>(spec.data() + jm * static_cast<size_t>(nn_side)), kx_table.data(),
               kx_table[j], inv_k_table.data() + off, lambda, 0.5f / static_cast<float>(nn), arow, brow, rev);
  // The Nyquist row and column have no Hermitian partner for i k.
  if (j == static_cast<size_t>(nn_side / 2)) {
    std::fill(arow, arow + 2 * nn_side, 0.0f);
    std::fill(brow, brow + 2 * nn_side, 0.0f);
  }
  arow[nn_side] = arow[nn_side + 1] = brow[nn_side] = brow[nn_side + 1] = 0.0f;
}

// Height and vertical velocity from the state; slopes and displacement
// from the height's spectrum: slope = IFFT(i k eta^), D = IFFT(+i k/|k|
// eta^) (Tessendorf 2001, Eq. 37 and 29 with the sign that sharpens crests), two real fields per complex
// inverse. The Nyquist row and column are left out of these odd fields
// (their i k has no Hermitian partner).
void detail::WaveFieldState::refresh() {
  const size_t nn = static_cast<size_t>(n) * n;
  if (!heights_current) {
    for (size_t p = 0; p < nn; ++p) {
      fields.height[p] = state[p].real();
      fields.vertical_velocity[p] = state[p].imag();
    }
    heights_current = true;
  }
  const bool chop = desc.choppiness > 0;
  const bool spectral_slopes = desc.slopes && desc.slope_method == WaveSlopeMethod::spectral;
  if (desc.slopes && !spectral_slopes) finite_difference_slopes();
  if (!spectral_slopes && !chop) return;
  if (!spec_valid) {
    std::memcpy(static_cast<void*>(spec.data()), state.data(), sizeof(cf) * nn);
    fft.forward(spec.data(), pool.get());
    spec_valid = true;
  }
  // Both products at once: A = i f_x eta^, B = i f_z eta^ with f = k
  // (slopes) or f = lambda k/|k| (displacement: D^ = i lambda k/|k| eta^,
  // so x0 + D moves points toward the crests and the crests sharpen, as
  // the Gerstner trochoid's; see src/sim/cascade.cpp); eta^ = (Z(k) + conj
  // Z(-k)) / 2 / n^2. Plain float arithmetic (no std::complex operators)
  // so the row loop vectorises.
  const auto build = [&](bool displacement) {
    parallel_for(pool.get(), static_cast<size_t>(n), [&](size_t jb, size_t je) {
      std::vector<float> rev(2 * static_cast<size_t>(n));
      for (size_t jj = jb; jj < je; ++jj) {
        const size_t jm = (static_cast<size_t>(n) - jj) % static_cast<size_t>(n);
        odd_products_row(n, jj, jm, displacement ? static_cast<float>(desc.choppiness) : 0.0f, rev.data());
      }
    });
  };
  if (spectral_slopes) {
    build(false);
    fft.inverse_two_real(scratch_a.data(), scratch_b.data(), fields.slope_x.data(), fields.slope_z.data(), pool.get());
  }
  if (chop) {
    build(true);
    fft.inverse_two_real(scratch_a.data(), scratch_b.data(), fields.displacement_x.data(), fields.displacement_z.data(),
                         pool.get());
  }
}

// d eta/dx and d eta/dz by fourth-order central differences on the
// periodic grid: f' = (8 (f[+1] - f[-1]) - (f[+2] - f[-2])) / (12 h).
// Each element from the same five inputs in the same order: bit-identical
// for any thread count.
void detail::WaveFieldState::finite_difference_slopes() {
  const size_t side = static_cast<size_t>(n), mask_i = side - 1;
  const float inv12h = static_cast<float>(1.0 / (12.0 * texel));
  const float* h = fields.height.data();
  float* sx = fields.slope_x.data();
  float* sz = fields.slope_z.data();
  parallel_for(pool.get(), side, [&](size_t jb, size_t je) {
    for (size_t j = jb; j < je; ++j) {
      const float* r = h + j * side;
      const float* up1 = h + ((j + 1) & mask_i) * side;
      const float* up2 = h + ((j + 2) & mask_i) * side;
      const float* dn1 = h + ((j + side - 1) & mask_i) * side;
      const float* dn2 = h + ((j + side - 2) & mask_i) * side;
      float* ox = sx + j * side;
      float* oz = sz + j * side;
      // Across rows: no wrap inside a row, so the loop vectorises.
      for (size_t i = 0; i < side; ++i) oz[i] = (8.0f * (up1[i] - dn1[i]) - (up2[i] - dn2[i])) * inv12h;
      // Along the row: the interior without wrap, then the four edge texels.
      for (size_t i = 2; i + 2 < side; ++i) ox[i] = (8.0f * (r[i + 1] - r[i - 1]) - (r[i + 2] - r[i - 2])) * inv12h;
      for (size_t i : {size_t{0}, size_t{1}, side - 2, side - 1}) {
        const size_t ip1 = (i + 1) & mask_i, ip2 = (i + 2) & mask_i;
        const size_t im1 = (i + side - 1) & mask_i, im2 = (i + side - 2) & mask_i;
        ox[i] = (8.0f * (r[ip1] - r[im1]) - (r[ip2] - r[im2])) * inv12h;
      }
    }
  });
}

void WaveField::step() {
  impl_->caller_time_s += impl_->desc.time_step_s;  // keeps advance()'s clock in step
  impl_->queue_rates(impl_->desc.time_step_s);
  impl_->run_step();
  impl_->refresh();
}

Result<void> WaveField::advance(double dt_s) {
  detail::WaveFieldState& m = *impl_;
  if (!std::isfinite(dt_s) || dt_s < 0)
    return logged_error(m.log, "waves.bad_time", "advance(dt_s = " + num(dt_s) + "): must be finite and >= 0 s");
  const double dt = m.desc.time_step_s;
  m.caller_time_s += dt_s;
  // Whole steps due by the caller's clock; the 1e-6 step of slack keeps a
  // sum of 1/144 s steps that rounds just below a step boundary from
  // losing that step (so 30, 60 and 144 Hz callers run the same steps).
  int64_t target = static_cast<int64_t>(std::floor(m.caller_time_s / dt + 1e-6));
  int64_t todo = target - m.steps;
  if (todo > m.desc.max_steps_per_advance) {
    const int64_t dropped = todo - m.desc.max_steps_per_advance;
    m.log.warning("waves.behind", "advance(" + num(dt_s) + " s) would run " + std::to_string(todo) +
                                      " steps; dropped " + std::to_string(dropped) + " (" +
                                      num(static_cast<double>(dropped) * dt) + " s of caller time)");
    m.caller_time_s -= static_cast<double>(dropped) * dt;
    todo = m.desc.max_steps_per_advance;
  }
  m.queue_rates(dt_s);
  for (int64_t s = 0; s < todo; ++s) m.run_step();
  if (todo > 0) m.refresh();
  return {};
}

// --- Queries ----------------------------------------------------------------

WaveSample WaveField::sample(double x_m, double z_m) const {
  const detail::WaveFieldState& m = *impl_;
  WaveSample s;
  const WaveWindow w = m.window();
  const double u = (x_m - w.origin_x_m) / m.texel, v = (z_m - w.origin_z_m) / m.texel;
  if (!(u >= 0 && v >= 0 && u <= m.n - 1 && v <= m.n - 1)) return s;
  const int i0 = std::min(static_cast<int>(u), m.n - 2), j0 = std::min(static_cast<int>(v), m.n - 2);
  const double fu = u - i0, fv = v - j0;
  const auto bil = [&](const std::vector<float>& f) {
    if (f.empty()) return 0.0;
    const size_t p = static_cast<size_t>(j0) * m.n + i0;
    const double a = f[p], b = f[p + 1], c = f[p + m.n], d = f[p + m.n + 1];
    return (a * (1 - fu) + b * fu) * (1 - fv) + (c * (1 - fu) + d * fu) * fv;
  };
  s.inside = true;
  s.height_m = bil(m.fields.height);
  s.vertical_velocity_mps = bil(m.fields.vertical_velocity);
  s.slope_x = bil(m.fields.slope_x);
  s.slope_z = bil(m.fields.slope_z);
  s.displacement_x_m = bil(m.fields.displacement_x);
  s.displacement_z_m = bil(m.fields.displacement_z);
  return s;
}

double WaveField::energy_J() const {
  const detail::WaveFieldState& m = *impl_;
  const size_t nn = static_cast<size_t>(m.n) * m.n;
  std::vector<detail::WaveFieldState::cf> z(m.state);
  m.fft.forward(z.data(), nullptr);  // not the pool: const calls may run concurrently
  const double depth = m.desc.depth_bands_m.front();
  double sum = 0;
  for (int j = 0; j < m.n; ++j) {
    const double kz = m.wavenumber(j);
    const int jm = (m.n - j) % m.n;
    for (int i = 0; i < m.n; ++i) {
      const double kx = m.wavenumber(i);
      const double k = std::sqrt(kx * kx + kz * kz);
      const size_t p = static_cast<size_t>(j) * m.n + i;
      const size_t q = static_cast<size_t>(jm) * m.n + static_cast<size_t>((m.n - i) % m.n);
      const std::complex<double> zp(z[p]), zm = std::conj(std::complex<double>(z[q]));
      const std::complex<double> eta = 0.5 * (zp + zm), w = (zp - zm) / std::complex<double>(0, 2);
      const double restoring = kGravity + (m.desc.capillary ? kWaveCapillaryCoeff * k * k : 0.0);
      double e = std::norm(eta);
      const double omega = dispersion_omega(k, depth, m.desc.capillary);
      if (omega > 0) e += std::norm(w) / (omega * omega);
      sum += restoring * e;
    }
  }
  // Parseval: sum_x |f|^2 = sum_k |F|^2 / n^2; energy density times texel area.
  return 0.5 * m.desc.density_kgm3 * sum / static_cast<double>(nn) * m.texel * m.texel;
}

}  // namespace marea
