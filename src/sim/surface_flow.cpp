// surface_flow.cpp -- the surface flow of marea/surface_flow.hpp: creation,
// validation, the internal step, its spectral part (viscosity, projection,
// the mean relaxing toward the wind's drift) and the queries. Advection is
// in surface_flow_advect.cpp, sources and the moving window in
// surface_flow_sources.cpp.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "logged_error.hpp"
#include "marea/azimuth.hpp"
#include "surface_flow_impl.hpp"

namespace marea {

using detail::logged_error;

namespace {

bool finite(double v) { return std::isfinite(v); }

using detail::num;

Error bad(const char* field, double value, const char* why) {
  return Error{"flow.bad_desc", std::string(field) + " = " + num(value) + ": " + why};
}

// Densities of air and sea water, kg/m^3, and the depth of the surface
// layer the drift current is spun up in, m (a modelling choice: the 3 %
// drift is a surface value, sheared over the top centimetres; Wu 1975).
constexpr double kAirDensity = 1.225;
constexpr double kSeaDensity = 1025.0;
constexpr double kDriftLayerM = 0.05;

// Neutral 10 m drag coefficient, Large & Pond 1981 (J. Phys. Oceanogr. 11,
// "Open ocean momentum flux measurements in moderate to strong winds"):
// 1.2e-3 below 11 m/s, (0.49 + 0.065 U10) 1e-3 above.
double drag_coefficient(double u10) { return u10 < 11 ? 1.2e-3 : (0.49 + 0.065 * u10) * 1e-3; }

}  // namespace

Result<void> validate(const SurfaceFlowDesc& d) {
  if (!finite(d.size_m) || !(d.size_m >= 1e-3) || d.size_m > 1e5) return bad("size_m", d.size_m, "must be in [1e-3, 1e5] m");
  const int n = d.resolution;
  if (n < 16 || n > 2048 || (n & (n - 1)) != 0) return bad("resolution", n, "must be a power of two in [16, 2048]");
  if (!finite(d.center_x_m) || std::abs(d.center_x_m) > 1e9) return bad("center_x_m", d.center_x_m, "must be finite, |.| <= 1e9 m");
  if (!finite(d.center_z_m) || std::abs(d.center_z_m) > 1e9) return bad("center_z_m", d.center_z_m, "must be finite, |.| <= 1e9 m");
  if (!finite(d.time_step_s) || !(d.time_step_s > 0) || d.time_step_s > 1) return bad("time_step_s", d.time_step_s, "must be in (0, 1] s");
  if (!finite(d.viscosity_m2ps) || d.viscosity_m2ps < 0 || d.viscosity_m2ps > 100)
    return bad("viscosity_m2ps", d.viscosity_m2ps, "must be in [0, 100] m^2/s");
  if (!finite(d.wind_speed_mps) || d.wind_speed_mps < 0 || d.wind_speed_mps > 75)
    return bad("wind_speed_mps", d.wind_speed_mps, "must be in [0, 75] m/s");
  if (!finite(d.wind_direction_deg)) return bad("wind_direction_deg", d.wind_direction_deg, "must be finite");
  if (!finite(d.drift_fraction) || d.drift_fraction < 0 || d.drift_fraction > 0.2)
    return bad("drift_fraction", d.drift_fraction, "must be in [0, 0.2]");
  if (!finite(d.drift_relaxation_s) || d.drift_relaxation_s < 0 || d.drift_relaxation_s > 1e6)
    return bad("drift_relaxation_s", d.drift_relaxation_s, "must be in [0, 1e6] s (0 = default)");
  if (d.margin_texels != -1 && (d.margin_texels < 0 || d.margin_texels > n / 4))
    return bad("margin_texels", d.margin_texels, "must be -1 (default) or in [0, resolution/4]");
  if (!finite(d.margin_rate_per_s) || !(d.margin_rate_per_s > 0) || d.margin_rate_per_s > 1e4)
    return bad("margin_rate_per_s", d.margin_rate_per_s, "must be in (0, 1e4] 1/s");
  if (!finite(d.foam_decay_s) || d.foam_decay_s < 0 || d.foam_decay_s > 1e6)
    return bad("foam_decay_s", d.foam_decay_s, "must be in [0, 1e6] s (0 = no decay)");
  if (!finite(d.body_coupling_per_s) || d.body_coupling_per_s < 0 || d.body_coupling_per_s > 1e4)
    return bad("body_coupling_per_s", d.body_coupling_per_s, "must be in [0, 1e4] 1/s");
  if (!finite(d.wake_foam_per_s) || d.wake_foam_per_s < 0 || d.wake_foam_per_s > 1e3)
    return bad("wake_foam_per_s", d.wake_foam_per_s, "must be in [0, 1e3] 1/s");
  if (d.threads > 256) return bad("threads", d.threads, "must be in [0, 256]");
  if (d.max_steps_per_advance < 1) return bad("max_steps_per_advance", d.max_steps_per_advance, "must be >= 1");
  return {};
}

// --- Creation ---------------------------------------------------------------

void detail::SurfaceFlowState::set_drift(double speed, double direction_deg) {
  desc.wind_speed_mps = speed;
  desc.wind_direction_deg = direction_deg;
  const glm::dvec2 dir = azimuth_direction(direction_deg);
  drift_x = desc.drift_fraction * speed * dir.x;
  drift_z = desc.drift_fraction * speed * dir.y;
  if (desc.drift_relaxation_s > 0) {
    drift_tau_s = desc.drift_relaxation_s;
  } else if (speed <= 0) {
    drift_tau_s = 3600;
  } else {
    // A layer of depth h at rest accelerates at tau_wind / (rho_w h), tau_wind
    // = rho_a C_D U10^2; T is the time that takes to reach the drift, so
    // the linear relaxation (drift - u) / T starts at the stress's push.
    const double t = desc.drift_fraction * kSeaDensity * kDriftLayerM / (kAirDensity * drag_coefficient(speed) * speed);
    drift_tau_s = std::clamp(t, 1.0, 3600.0);
  }
}

Result<SurfaceFlow> SurfaceFlow::create(const SurfaceFlowDesc& desc_in, const Logger& log) {
  if (auto ok = validate(desc_in); !ok) return logged_error(log, ok.error().id.c_str(), ok.error().message);
  auto fft = Fft2d::create(desc_in.resolution, log);
  if (!fft) return fft.error();
  auto impl = std::make_unique<detail::SurfaceFlowState>(std::move(*fft));
  detail::SurfaceFlowState& m = *impl;
  m.log = log;
  m.desc = desc_in;
  SurfaceFlowDesc& d = m.desc;
  const int n = d.resolution;
  m.n = n;
  m.texel = d.size_m / n;
  if (d.margin_texels < 0) d.margin_texels = std::max(2, n / 16);
  if (d.threads != 1) m.pool = std::make_unique<WorkerPool>(d.threads);
  m.origin_ix = static_cast<int64_t>(std::llround(d.center_x_m / m.texel)) - n / 2;
  m.origin_iz = static_cast<int64_t>(std::llround(d.center_z_m / m.texel)) - n / 2;
  m.set_drift(d.wind_speed_mps, d.wind_direction_deg);
  m.bg_x = m.drift_x;
  m.bg_z = m.drift_z;

  const size_t nn = static_cast<size_t>(n) * n;
  // The wind has blown for long: the flow starts at the drift current.
  m.fields.velocity_x.assign(nn, static_cast<float>(m.drift_x));
  m.fields.velocity_z.assign(nn, static_cast<float>(m.drift_z));
  m.fields.foam.assign(nn, 0.0f);
  m.foam_tmp.assign(nn, 0.0f);
  m.spec.assign(nn, {});
  m.spec_out.assign(nn, {});
  m.force_u.assign(nn, 0.0f);
  m.force_w.assign(nn, 0.0f);
  m.inc_u.assign(nn, 0.0f);
  m.inc_w.assign(nn, 0.0f);
  m.foam_queue.assign(nn, 0.0f);
  m.foam_rate.assign(nn, 0.0f);
  m.rebuild_mask();
  m.kx.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) m.kx[static_cast<size_t>(i)] = static_cast<float>(m.wavenumber(i));
  // Per mode: the viscous factor of one step and 1 / k^2 (0 at k = 0).
  m.visc.assign(nn, 1.0f);
  m.inv_k2.assign(nn, 0.0f);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double k2 = m.wavenumber(i) * m.wavenumber(i) + m.wavenumber(j) * m.wavenumber(j);
      const size_t p = static_cast<size_t>(j) * n + i;
      m.visc[p] = static_cast<float>(std::exp(-d.viscosity_m2ps * k2 * d.time_step_s));
      if (k2 > 0) m.inv_k2[p] = static_cast<float>(1.0 / k2);
    }
  // The margin's rate: sin^2 ramp from 0 at its inner edge to the full rate
  // at the window's edge (smooth, as the wave field's sponge), stored as the
  // per-step factor exp(-sigma dt); 2D factors are products of two.
  m.sponge.assign(static_cast<size_t>(n), 1.0f);
  const int W = d.margin_texels;
  for (int i = 0; i < n && W > 0; ++i) {
    const int e = std::min(i, n - 1 - i);
    if (e < W) {
      const double s = std::sin(0.5 * kFlowPi * (W - e) / W);
      m.sponge[static_cast<size_t>(i)] = static_cast<float>(std::exp(-s * s * d.margin_rate_per_s * d.time_step_s));
    }
  }
  log.debug("flow.created", "surface flow " + std::to_string(n) + "^2 over " + num(d.size_m) + " m, drift (" +
                                num(m.drift_x) + ", " + num(m.drift_z) + ") m/s, relaxation " + num(m.drift_tau_s) + " s");
  return SurfaceFlow(std::move(impl));
}

SurfaceFlow::SurfaceFlow(std::unique_ptr<detail::SurfaceFlowState> impl) : impl_(std::move(impl)) {}
SurfaceFlow::SurfaceFlow(SurfaceFlow&&) noexcept = default;
SurfaceFlow& SurfaceFlow::operator=(SurfaceFlow&&) noexcept = default;
SurfaceFlow::~SurfaceFlow() = default;

const SurfaceFlowDesc& SurfaceFlow::desc() const { return impl_->desc; }
FlowWindow SurfaceFlow::window() const { return impl_->window(); }
double SurfaceFlow::time_s() const { return static_cast<double>(impl_->steps) * impl_->desc.time_step_s; }
int64_t SurfaceFlow::steps() const { return impl_->steps; }
int SurfaceFlow::margin_texels() const { return impl_->desc.margin_texels; }
std::array<double, 2> SurfaceFlow::drift_velocity_mps() const { return {impl_->drift_x, impl_->drift_z}; }
std::array<double, 2> SurfaceFlow::background_velocity_mps() const { return {impl_->bg_x, impl_->bg_z}; }
double SurfaceFlow::drift_relaxation_s() const { return impl_->drift_tau_s; }
const FlowFields& SurfaceFlow::fields() const { return impl_->fields; }
std::span<const FlowParticle> SurfaceFlow::debris() const { return impl_->debris; }
void SurfaceFlow::clear_debris() { impl_->debris.clear(); }

FlowWindow detail::SurfaceFlowState::window() const {
  FlowWindow w;
  w.texel_m = texel;
  w.size_m = desc.size_m;
  w.resolution = n;
  w.origin_index_x = origin_ix;
  w.origin_index_z = origin_iz;
  w.origin_x_m = static_cast<double>(origin_ix) * texel;
  w.origin_z_m = static_cast<double>(origin_iz) * texel;
  return w;
}

double detail::SurfaceFlowState::wavenumber(int i) const {
  const int f = i < n / 2 ? i : i - n;
  return 2 * kFlowPi * f / desc.size_m;
}

Result<void> SurfaceFlow::set_wind(double speed_mps, double direction_deg) {
  if (!finite(speed_mps) || speed_mps < 0 || speed_mps > 75 || !finite(direction_deg))
    return logged_error(impl_->log, "flow.bad_wind",
                        "set_wind(" + num(speed_mps) + " m/s, " + num(direction_deg) +
                            " deg): speed must be in [0, 75] m/s and the azimuth finite");
  impl_->set_drift(speed_mps, direction_deg);
  return {};
}

// --- The spectral part (header step 3) ----------------------------------------

// Z = FFT(u + i w); with Zm = conj(Z(-k)) (u and w are real):
//   U = (Z + Zm) / 2,  W = (Z - Zm) / (2 i).
// Per mode: viscosity D = exp(-nu k^2 dt) (the exact solution of du/dt =
// nu lap u for one Fourier mode), the Leray projection
//   (U, W) <- (U, W) - k (k.(U, W)) / k^2
// (Stam 2001, sec. 3; the component along k is the gradient part, the rest
// divergence-free), and the mean (k = 0) relaxing exactly toward the drift
// over dt: mean <- drift + (mean - drift) exp(-dt / T). The Nyquist row and
// column are zeroed: their wavenumber has no sign, so the projection there
// has no Hermitian partner (a filter of the shortest resolved wave).
// project_only: the projection alone (set_state).
namespace {
// Header step 3 on row j of the spectrum Z = FFT(u + i w), every column
// (the caller clears the Nyquist column and restores the mean): with Zm =
// conj(Z(-k)), u^ = (Z + Zm) / 2, w^ = (Z - Zm) / (2 i); the divergence part
// k (k.u^) / k^2 is removed and the viscosity factor d applied (d null: 1),
// and U' + i W' written. The partner row is reversed into `rev` first so the
// loop reads forward, has no branch and vectorises (an AVX2 clone where the
// CPU has it, the same IEEE operations in the same order as the default:
// no FMA contraction in ISO C++ mode).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
__attribute__((target_clones("avx2", "default")))
#endif
void project_row(int n, const float* zrow_in, const float* mrow_in, const float* kx_in, float kz, const float* visc_in,
                 const float* inv_k2_in, float* orow_in, float* rev) {
  const float* __restrict z = zrow_in;
  const float* __restrict kx = kx_in;
  const float* __restrict ik2 = inv_k2_in;
  float* __restrict o = orow_in;
  float* __restrict m = rev;
  m[0] = mrow_in[0];
  m[1] = mrow_in[1];
  for (int i = 1; i < n; ++i) {
    m[2 * i] = mrow_in[2 * (n - i)];
    m[2 * i + 1] = mrow_in[2 * (n - i) + 1];
  }
  const auto body = [&](int i, float d) {
    const float zr = z[2 * i], zi = z[2 * i + 1];
    const float mr = m[2 * i], mi = -m[2 * i + 1];  // conj(Z(-k))
    const float ur = 0.5f * (zr + mr), ui = 0.5f * (zi + mi);
    const float wr = 0.5f * (zi - mi), wi = -0.5f * (zr - mr);
    const float kxi = kx[i];
    const float dr = (kxi * ur + kz * wr) * ik2[i], di = (kxi * ui + kz * wi) * ik2[i];
    const float pur = d * (ur - kxi * dr), pui = d * (ui - kxi * di);
    const float pwr = d * (wr - kz * dr), pwi = d * (wi - kz * di);
    o[2 * i] = pur - pwi;  // U' + i W'
    o[2 * i + 1] = pui + pwr;
  };
  if (visc_in) {
    const float* __restrict visc = visc_in;
    for (int i = 0; i < n; ++i) body(i, visc[i]);
  } else {
    for (int i = 0; i < n; ++i) body(i, 1.0f);
  }
}
}  // namespace

void detail::SurfaceFlowState::spectral_update(bool project_only) {
  const size_t nn = static_cast<size_t>(n) * n;
  float* uu = fields.velocity_x.data();
  float* ww = fields.velocity_z.data();
  for (size_t p = 0; p < nn; ++p) spec[p] = cf(uu[p], ww[p]);
  fft.forward(spec.data(), pool.get());
  const double dt = desc.time_step_s;
  parallel_for(pool.get(), static_cast<size_t>(n), [&](size_t jb, size_t je) {
    std::vector<float> rev(2 * static_cast<size_t>(n));
    for (size_t j = jb; j < je; ++j) {
      const size_t jm = (static_cast<size_t>(n) - j) % static_cast<size_t>(n);
      cf* orow = spec_out.data() + j * static_cast<size_t>(n);
      if (j == static_cast<size_t>(n / 2)) {
        std::fill(orow, orow + n, cf(0, 0));
        continue;
      }
      const size_t off = j * static_cast<size_t>(n);
      const float* d = project_only ? nullptr : visc.data() + off;
      project_row(n, reinterpret_cast<const float*>(spec.data() + off), reinterpret_cast<const float*>(spec.data() + jm * static_cast<size_t>(n)),
                  kx.data(), kx[j], d, inv_k2.data() + off, reinterpret_cast<float*>(orow), rev.data());
      orow[n / 2] = cf(0, 0);
      if (j == 0) orow[0] = spec[0];  // the mean: handled below in double
    }
  });
  // The mean: relax toward the drift (spec holds sum = n^2 mean).
  if (!project_only) {
    const double e = std::exp(-dt / drift_tau_s);
    const double mu = static_cast<double>(spec[0].real()) / static_cast<double>(nn);
    const double mw = static_cast<double>(spec[0].imag()) / static_cast<double>(nn);
    const double nu_ = drift_x + (mu - drift_x) * e, nw = drift_z + (mw - drift_z) * e;
    bg_x = drift_x + (bg_x - drift_x) * e;
    bg_z = drift_z + (bg_z - drift_z) * e;
    spec_out[0] = cf(static_cast<float>(nu_ * static_cast<double>(nn)), static_cast<float>(nw * static_cast<double>(nn)));
  }
  fft.inverse(spec_out.data(), pool.get());
  const float scale = 1.0f / static_cast<float>(nn);
  parallel_for(pool.get(), static_cast<size_t>(n), [&](size_t jb, size_t je) {
    for (size_t p = jb * static_cast<size_t>(n); p < je * static_cast<size_t>(n); ++p) {
      uu[p] = spec_out[p].real() * scale;
      ww[p] = spec_out[p].imag() * scale;
    }
  });
}

// --- The step ---------------------------------------------------------------

void detail::SurfaceFlowState::run_step() {
  const double dt = desc.time_step_s;
  const double t0 = static_cast<double>(steps) * dt;
  apply_foam_sources(t0);      // splashes due, queued foam
  apply_forces(t0 + 0.5 * dt);  // 1. forces, bodies, margin
  advect_velocity();           // 2. semi-Lagrangian
  spectral_update(false);      // 3. viscosity, projection, drift
  enforce_mask();              //    shores and posts
  advect_foam();               // 4. flux form, decay, margin
  move_debris();               // 5.
  ++steps;
}

void detail::SurfaceFlowState::rebuild_mask() {
  if (!desc.depth_at_m && obstacles.empty()) {
    open.clear();
    return;
  }
  const size_t sn = static_cast<size_t>(n);
  open.assign(sn * sn, 1.0f);
  for (size_t j = 0; j < sn; ++j)
    for (size_t i = 0; i < sn; ++i) {
      const double x = (static_cast<double>(origin_ix) + static_cast<double>(i)) * texel;
      const double z = (static_cast<double>(origin_iz) + static_cast<double>(j)) * texel;
      bool blocked = desc.depth_at_m && !(desc.depth_at_m(x, z) > 0.0);
      for (const WaveObstacle& o : obstacles)
        if (!blocked && (x - o.x_m) * (x - o.x_m) + (z - o.z_m) * (z - o.z_m) < o.radius_m * o.radius_m) blocked = true;
      if (blocked) open[j * sn + i] = 0.0f;
    }
}

void detail::SurfaceFlowState::enforce_mask() {
  if (open.empty()) return;
  auto zero_blocked = [&] {
    float* u = fields.velocity_x.data();
    float* w = fields.velocity_z.data();
    for (size_t p = 0; p < open.size(); ++p) {
      u[p] *= open[p];
      w[p] *= open[p];
    }
  };
  zero_blocked();
  spectral_update(true);  // project again: toward the flow that goes round
  zero_blocked();
}

void SurfaceFlow::step() {
  impl_->caller_time_s += impl_->desc.time_step_s;
  impl_->queue_rates(impl_->desc.time_step_s);
  impl_->run_step();
}

Result<void> SurfaceFlow::advance(double dt_s) {
  detail::SurfaceFlowState& m = *impl_;
  if (!finite(dt_s) || dt_s < 0)
    return logged_error(m.log, "flow.bad_time", "advance(dt_s = " + num(dt_s) + "): must be finite and >= 0 s");
  const double dt = m.desc.time_step_s;
  m.caller_time_s += dt_s;
  // As WaveField::advance: the 1e-6 step of slack keeps 144 Hz sums that
  // round just below a step boundary from losing the step.
  const int64_t target = static_cast<int64_t>(std::floor(m.caller_time_s / dt + 1e-6));
  int64_t todo = target - m.steps;
  if (todo > m.desc.max_steps_per_advance) {
    const int64_t dropped = todo - m.desc.max_steps_per_advance;
    m.log.warning("flow.behind", "advance(" + num(dt_s) + " s) would run " + std::to_string(todo) + " steps; dropped " +
                                     std::to_string(dropped) + " (" + num(static_cast<double>(dropped) * dt) +
                                     " s of caller time)");
    m.caller_time_s -= static_cast<double>(dropped) * dt;
    todo = m.desc.max_steps_per_advance;
  }
  m.queue_rates(dt_s);
  for (int64_t s = 0; s < todo; ++s) m.run_step();
  return {};
}

// --- Queries ----------------------------------------------------------------

std::array<double, 2> SurfaceFlow::mean_velocity_mps() const {
  const auto& f = impl_->fields;
  double su = 0, sw = 0;
  for (size_t p = 0; p < f.velocity_x.size(); ++p) {
    su += static_cast<double>(f.velocity_x[p]);
    sw += static_cast<double>(f.velocity_z[p]);
  }
  const double nn = static_cast<double>(f.velocity_x.size());
  return {su / nn, sw / nn};
}

double SurfaceFlow::foam_area_m2() const {
  double s = 0;
  for (float v : impl_->fields.foam) s += static_cast<double>(v);
  return s * impl_->texel * impl_->texel;
}

Result<void> SurfaceFlow::resample_foam(const WaveWindow& target, std::span<float> out) const {
  const int tn = target.resolution;
  if (tn <= 0 || out.size() != static_cast<size_t>(tn) * static_cast<size_t>(tn))
    return logged_error(impl_->log, "flow.bad_span",
                        "resample_foam: " + std::to_string(out.size()) + " values for a window of resolution " +
                            std::to_string(tn));
  // sample(x, z).foam at every target texel, with the same arithmetic, but
  // the bilinear weights are separable: the column's (i0, i1, fu) and the
  // row's (j0, j1, fv) are found once each instead of once per texel, and
  // the velocity sample() also interpolates is not computed (it was four
  // fifths of the cost: 18 % of a scenario tick at 256^2).
  const detail::SurfaceFlowState& m = *impl_;
  const FlowWindow w = m.window();
  struct Tap {
    int i0 = 0, i1 = 0;
    double f = 0;
    bool inside = false;
  };
  const auto tap = [&](double world_m, double origin_m) {
    const double u = (world_m - origin_m) / m.texel;
    Tap t;
    t.inside = u >= 0 && u < m.n;
    if (!t.inside) return t;
    t.i0 = static_cast<int>(u);
    t.i1 = (t.i0 + 1) & (m.n - 1);
    t.f = u - t.i0;
    return t;
  };
  std::vector<Tap> cols(static_cast<size_t>(tn));
  for (int i = 0; i < tn; ++i) cols[static_cast<size_t>(i)] = tap(target.origin_x_m + i * target.texel_m, w.origin_x_m);
  const float* foam = m.fields.foam.data();
  const size_t sn = static_cast<size_t>(m.n);
  for (int j = 0; j < tn; ++j) {
    float* orow = out.data() + static_cast<size_t>(j) * static_cast<size_t>(tn);
    const Tap r = tap(target.origin_z_m + j * target.texel_m, w.origin_z_m);
    if (!r.inside) {
      std::fill(orow, orow + tn, 0.0f);
      continue;
    }
    const float* f0 = foam + static_cast<size_t>(r.i0) * sn;
    const float* f1 = foam + static_cast<size_t>(r.i1) * sn;
    const double fv = r.f;
    for (int i = 0; i < tn; ++i) {
      const Tap& c = cols[static_cast<size_t>(i)];
      if (!c.inside) {
        orow[i] = 0.0f;
        continue;
      }
      const double fu = c.f;
      const auto a00 = static_cast<double>(f0[c.i0]), a10 = static_cast<double>(f0[c.i1]);
      const auto a01 = static_cast<double>(f1[c.i0]), a11 = static_cast<double>(f1[c.i1]);
      orow[i] = static_cast<float>((a00 * (1 - fu) + a10 * fu) * (1 - fv) + (a01 * (1 - fu) + a11 * fu) * fv);
    }
  }
  return {};
}

FlowSample SurfaceFlow::sample(double x_m, double z_m) const {
  const detail::SurfaceFlowState& m = *impl_;
  FlowSample s;
  const FlowWindow w = m.window();
  const double u = (x_m - w.origin_x_m) / m.texel, v = (z_m - w.origin_z_m) / m.texel;
  m.velocity_at(x_m, z_m, s.velocity_x_mps, s.velocity_z_mps);
  if (!(u >= 0 && v >= 0 && u < m.n && v < m.n)) return s;
  s.inside = true;
  const int i0 = static_cast<int>(u), j0 = static_cast<int>(v);
  const int i1 = (i0 + 1) & (m.n - 1), j1 = (j0 + 1) & (m.n - 1);
  const double fu = u - i0, fv = v - j0;
  const auto at = [&](int i, int j) { return static_cast<double>(m.fields.foam[static_cast<size_t>(j) * m.n + i]); };
  s.foam = (at(i0, j0) * (1 - fu) + at(i1, j0) * fu) * (1 - fv) + (at(i0, j1) * (1 - fu) + at(i1, j1) * fu) * fv;
  return s;
}

}  // namespace marea
