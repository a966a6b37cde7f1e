// wave_field_sources.cpp -- what puts waves into a WaveField and what
// blocks them: impulses, moving pressure disturbances, the bodies' volume
// and pressure sources, obstacles, a replaced state, and the window that
// follows a point in whole texels (marea/waves.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>

#include "gaussian_rows.hpp"
#include "logged_error.hpp"
#include "wave_field_impl.hpp"

namespace marea {

using detail::logged_error;

namespace {

using detail::num;

// The first bad field of a source, or an empty string.
std::string check_point(const char* what, double x, double z, double radius, double size_m) {
  if (!std::isfinite(x) || std::abs(x) > 1e9) return std::string(what) + ".x_m = " + num(x) + ": must be finite, |.| <= 1e9 m";
  if (!std::isfinite(z) || std::abs(z) > 1e9) return std::string(what) + ".z_m = " + num(z) + ": must be finite, |.| <= 1e9 m";
  if (!std::isfinite(radius) || !(radius > 0) || radius > size_m / 4)
    return std::string(what) + ".radius_m = " + num(radius) + ": must be in (0, window/4 = " + num(size_m / 4) + "] m";
  return {};
}

std::string check_value(const char* what, const char* field, double v, double limit) {
  if (!std::isfinite(v) || std::abs(v) > limit)
    return std::string(what) + "." + field + " = " + num(v) + ": must be finite, |.| <= " + num(limit);
  return {};
}

// Moves `a` (n x n) by whole texels: new[j][i] = old[j + sz][i + sx],
// `fill` where that falls outside.
template <class T>
void shift(std::vector<T>& a, int n, int64_t sx, int64_t sz, T fill) {
  std::vector<T> out(a.size(), fill);
  for (int j = 0; j < n; ++j) {
    const int64_t js = j + sz;
    if (js < 0 || js >= n) continue;
    for (int i = 0; i < n; ++i) {
      const int64_t is = i + sx;
      if (is < 0 || is >= n) continue;
      out[static_cast<size_t>(j) * n + i] = a[static_cast<size_t>(js) * n + static_cast<size_t>(is)];
    }
  }
  a.swap(out);
}

}  // namespace

double detail::WaveFieldState::splat_gaussian(std::vector<float>& field, double x_m, double z_m, double radius_m, double amp,
                                       bool normalise_volume) {
  const WaveWindow w = window();
  const double reach = 4 * radius_m;
  const int i0 = std::max(0, static_cast<int>(std::ceil((x_m - reach - w.origin_x_m) / texel)));
  const int i1 = std::min(n - 1, static_cast<int>(std::floor((x_m + reach - w.origin_x_m) / texel)));
  const int j0 = std::max(0, static_cast<int>(std::ceil((z_m - reach - w.origin_z_m) / texel)));
  const int j1 = std::min(n - 1, static_cast<int>(std::floor((z_m + reach - w.origin_z_m) / texel)));
  if (i0 > i1 || j0 > j1) return 0;
  const double inv_r2 = 1.0 / (radius_m * radius_m);
  // Separable (gaussian_rows.hpp); truncated at 4 R, where the weight is
  // exp(-16) = 1.1e-7 of the peak. Scratch per thread: the splats run on
  // the caller's thread, the factors are rebuilt for every source.
  thread_local std::vector<double> fx, fz;
  const double* gx = detail::gaussian_factors(fx, w.origin_x_m, texel, x_m, inv_r2, i0, i1);
  const double* gz = detail::gaussian_factors(fz, w.origin_z_m, texel, z_m, inv_r2, j0, j1);
  double sum = 0;
  for (int j = j0; j <= j1; ++j) {
    const double g = gz[j - j0];
    for (int i = i0; i <= i1; ++i) sum += g * gx[i - i0];
  }
  double scale = amp;
  if (normalise_volume) {
    // amp is a volume (or volume rate): the weights are normalised so the
    // texels receive exactly amp (m^3) whatever the sampling.
    if (sum < 1e-6) {
      const int i = static_cast<int>(std::lround((x_m - w.origin_x_m) / texel));
      const int j = static_cast<int>(std::lround((z_m - w.origin_z_m) / texel));
      if (i < 0 || j < 0 || i >= n || j >= n) return 0;
      field[static_cast<size_t>(j) * n + i] += static_cast<float>(amp / (texel * texel));
      return 1;
    }
    scale = amp / (sum * texel * texel);
  }
  for (int j = j0; j <= j1; ++j) {
    const double g = scale * gz[j - j0];
    float* row = field.data() + static_cast<size_t>(j) * n;
    for (int i = i0; i <= i1; ++i) row[i] += static_cast<float>(g * gx[i - i0]);
  }
  return sum;
}

// Header step 1: impulses whose time has come and the queued volume enter
// the height (blocked texels receive nothing). Returns whether the state
// changed.
bool detail::WaveFieldState::apply_due_sources(double t0) {
  const double slack = 1e-9 * desc.time_step_s;
  for (size_t k = 0; k < impulses.size();) {
    const WaveImpulse& im = impulses[k];
    if (im.time_s <= t0 + slack) {
      splat_gaussian(pending_height, im.x_m, im.z_m, im.radius_m, -im.strength_m, false);
      pending_nonzero = true;
      impulses.erase(impulses.begin() + static_cast<std::ptrdiff_t>(k));
    } else {
      ++k;
    }
  }
  if (!pending_nonzero) return false;
  const size_t nn = static_cast<size_t>(n) * n;
  for (size_t p = 0; p < nn; ++p) {
    state[p] += cf(pending_height[p] * world_mask[p], 0.0f);
    pending_height[p] = 0;
  }
  pending_nonzero = false;
  return true;
}

// Header step 2: the spectrum of the pressure head of the moving
// disturbances at time t and of the bodies' pressure sources, written
// directly in Fourier space (no FFT): each is a Gaussian A exp(-r^2/R^2)
// centred at c (relative to the window's origin), whose DFT on the
// periodic grid is, up to aliasing (negligible for R >= a texel),
//   S(k) = A pi R^2 / texel^2 exp(-k^2 R^2 / 4) e^{-i k.c},
// separable in kx and kz. A source forces the waves while its centre is
// inside the window (its tail across an edge wraps into the opposite
// margin). The Nyquist row and column are left out (their modes have no
// Hermitian partner). Returns whether there is any pressure.
bool detail::WaveFieldState::fill_pressure(double t) {
  const WaveWindow win = window();
  const size_t sn = static_cast<size_t>(n);
  pressure_count = 0;
  // With a current the head of mid-step is taken where the water is then:
  // shifted back by U dt / 2 (the Strang splitting of
  // wave_field_current.cpp); a Gaussian's spectrum is separable, so the
  // shift is only a change of the phase ramps below.
  const double back_x = current_on ? 0.5 * desc.time_step_s * current_x : 0.0;
  const double back_z = current_on ? 0.5 * desc.time_step_s * current_z : 0.0;
  // The spectrum of amp exp(-r^2 / R^2) at (cx, cz): a (gx e^{-i kx cx})
  // (gz e^{-i kz cz}), g = exp(-k^2 R^2 / 4), a = amp pi R^2 / h^2; the
  // rotation sums the sources' products row by row.
  const auto add = [&](double x, double z, double radius, double amp) {
    const double cx = x - win.origin_x_m, cz = z - win.origin_z_m;
    if (!(cx >= 0 && cx < desc.size_m && cz >= 0 && cz < desc.size_m) || amp == 0) return;
    const double px = cx - back_x, pz = cz - back_z;
    const size_t base = pressure_count * sn;
    if (pressure_x.size() < base + sn) {
      pressure_x.resize(base + sn);
      pressure_z.resize(base + sn);
    }
    const float a = static_cast<float>(amp * kWavePi * radius * radius / (texel * texel));
    for (int i = 0; i < n; ++i) {
      const double k = wavenumber(i);
      const double g = i == n / 2 ? 0.0 : std::exp(-0.25 * k * k * radius * radius);
      pressure_x[base + static_cast<size_t>(i)] =
          cf(static_cast<float>(g * std::cos(k * px)), static_cast<float>(-g * std::sin(k * px)));
      const cf zc(static_cast<float>(g * std::cos(k * pz)), static_cast<float>(-g * std::sin(k * pz)));
      pressure_z[base + static_cast<size_t>(i)] = cf(a * zc.real(), a * zc.imag());
    }
    ++pressure_count;
  };
  for (const Disturbance& e : disturbances) {
    const WaveDisturbance& d = e.d;
    if (!(t >= d.start_s && t - d.start_s < d.duration_s)) continue;
    add(d.x_m + d.velocity_x_mps * (t - d.start_s), d.z_m + d.velocity_z_mps * (t - d.start_s), d.radius_m,
        d.strength_m);
  }
  for (const WavePointSource& s : pressure_sources) add(s.x_m, s.z_m, s.radius_m, s.value);
  return pressure_count > 0;
}

// The frame's height rates count for dt_s of caller time.
void detail::WaveFieldState::queue_rates(double dt_s) {
  if (!rate_nonzero) return;
  const size_t nn = static_cast<size_t>(n) * n;
  for (size_t p = 0; p < nn; ++p) {
    pending_height[p] += static_cast<float>(static_cast<double>(rate[p]) * dt_s);
    rate[p] = 0;
  }
  rate_nonzero = false;
  pending_nonzero = true;
}

Result<void> WaveField::add_impulse(const WaveImpulse& im) {
  detail::WaveFieldState& m = *impl_;
  std::string why = check_point("impulse", im.x_m, im.z_m, im.radius_m, m.desc.size_m);
  if (why.empty()) why = check_value("impulse", "strength_m", im.strength_m, 100);
  if (why.empty() && (std::isnan(im.time_s) || im.time_s == std::numeric_limits<double>::infinity()))
    why = "impulse.time_s = " + num(im.time_s) + ": must be finite or -inf (the next step)";
  if (!why.empty()) return logged_error(m.log, "waves.bad_source", why);
  if (im.radius_m < m.texel)
    m.log.warning("waves.under_resolved", "impulse radius " + num(im.radius_m) + " m is below the texel (" +
                                              num(m.texel) + " m): its shape is aliased");
  m.impulses.push_back(im);
  return {};
}

namespace {
std::string check_disturbance(const WaveDisturbance& d, double size_m) {
  std::string why = check_point("disturbance", d.x_m, d.z_m, d.radius_m, size_m);
  if (why.empty()) why = check_value("disturbance", "velocity_x_mps", d.velocity_x_mps, 1000);
  if (why.empty()) why = check_value("disturbance", "velocity_z_mps", d.velocity_z_mps, 1000);
  if (why.empty()) why = check_value("disturbance", "strength_m", d.strength_m, 100);
  if (why.empty() && (std::isnan(d.start_s) || d.start_s == std::numeric_limits<double>::infinity()))
    why = "disturbance.start_s = " + num(d.start_s) + ": must be finite or -inf (now)";
  if (why.empty() && (std::isnan(d.duration_s) || !(d.duration_s > 0)))
    why = "disturbance.duration_s = " + num(d.duration_s) + ": must be > 0 (inf = for ever)";
  return why;
}
}  // namespace

Result<WaveDisturbanceId> WaveField::add_disturbance(const WaveDisturbance& d_in) {
  detail::WaveFieldState& m = *impl_;
  if (std::string why = check_disturbance(d_in, m.desc.size_m); !why.empty())
    return logged_error(m.log, "waves.bad_source", why);
  WaveDisturbance d = d_in;
  if (d.start_s == -std::numeric_limits<double>::infinity()) d.start_s = time_s();
  if (d.radius_m < m.texel)
    m.log.warning("waves.under_resolved", "disturbance radius " + num(d.radius_m) + " m is below the texel (" +
                                              num(m.texel) + " m): its shape is aliased");
  const WaveDisturbanceId id = m.next_id++;
  m.disturbances.push_back({id, d});
  return id;
}

Result<void> WaveField::update_disturbance(WaveDisturbanceId id, const WaveDisturbance& d_in) {
  detail::WaveFieldState& m = *impl_;
  auto it = std::find_if(m.disturbances.begin(), m.disturbances.end(), [&](const auto& e) { return e.id == id; });
  if (it == m.disturbances.end())
    return logged_error(m.log, "waves.bad_id", "update_disturbance: no disturbance " + std::to_string(id));
  if (std::string why = check_disturbance(d_in, m.desc.size_m); !why.empty())
    return logged_error(m.log, "waves.bad_source", why);
  it->d = d_in;
  if (it->d.start_s == -std::numeric_limits<double>::infinity()) it->d.start_s = time_s();
  return {};
}

Result<void> WaveField::remove_disturbance(WaveDisturbanceId id) {
  detail::WaveFieldState& m = *impl_;
  auto it = std::find_if(m.disturbances.begin(), m.disturbances.end(), [&](const auto& e) { return e.id == id; });
  if (it == m.disturbances.end())
    return logged_error(m.log, "waves.bad_id", "remove_disturbance: no disturbance " + std::to_string(id));
  m.disturbances.erase(it);
  return {};
}

Result<void> WaveField::add_volume_rate(std::span<const WavePointSource> sources) {
  detail::WaveFieldState& m = *impl_;
  for (size_t k = 0; k < sources.size(); ++k) {
    const std::string what = "sources[" + std::to_string(k) + "]";
    std::string why = check_point(what.c_str(), sources[k].x_m, sources[k].z_m, sources[k].radius_m, m.desc.size_m);
    if (why.empty()) why = check_value(what.c_str(), "value", sources[k].value, 1e6);
    if (!why.empty()) return logged_error(m.log, "waves.bad_source", "add_volume_rate: " + why);
  }
  for (const WavePointSource& s : sources) {
    if (m.splat_gaussian(m.rate, s.x_m, s.z_m, s.radius_m, s.value, true) > 0) m.rate_nonzero = true;
  }
  return {};
}

Result<void> WaveField::add_height_rate(std::span<const float> rate_mps) {
  detail::WaveFieldState& m = *impl_;
  const size_t nn = static_cast<size_t>(m.n) * m.n;
  if (rate_mps.size() != nn)
    return logged_error(m.log, "waves.bad_span", "add_height_rate: " + std::to_string(rate_mps.size()) +
                                                     " values, the window has " + std::to_string(nn));
  for (size_t p = 0; p < nn; ++p)
    if (!std::isfinite(rate_mps[p]))
      return logged_error(m.log, "waves.bad_source", "add_height_rate: rate[" + std::to_string(p) + "] is not finite");
  for (size_t p = 0; p < nn; ++p) m.rate[p] += rate_mps[p];
  m.rate_nonzero = true;
  return {};
}

Result<void> WaveField::set_pressure_sources(std::span<const WavePointSource> sources) {
  detail::WaveFieldState& m = *impl_;
  for (size_t k = 0; k < sources.size(); ++k) {
    const std::string what = "sources[" + std::to_string(k) + "]";
    std::string why = check_point(what.c_str(), sources[k].x_m, sources[k].z_m, sources[k].radius_m, m.desc.size_m);
    if (why.empty()) why = check_value(what.c_str(), "value", sources[k].value, 100);
    if (!why.empty()) return logged_error(m.log, "waves.bad_source", "set_pressure_sources: " + why);
  }
  m.pressure_sources.assign(sources.begin(), sources.end());
  return {};
}

Result<void> WaveField::set_obstacles(std::span<const WaveObstacle> obstacles) {
  detail::WaveFieldState& m = *impl_;
  for (size_t k = 0; k < obstacles.size(); ++k) {
    const WaveObstacle& o = obstacles[k];
    const std::string what = "obstacles[" + std::to_string(k) + "]";
    if (!std::isfinite(o.x_m) || !std::isfinite(o.z_m) || !std::isfinite(o.radius_m) || !(o.radius_m > 0))
      return logged_error(m.log, "waves.bad_source",
                          what + " = (" + num(o.x_m) + ", " + num(o.z_m) + ", r " + num(o.radius_m) +
                              "): position must be finite and radius > 0");
  }
  m.obstacles.assign(obstacles.begin(), obstacles.end());
  m.update_world_texels(0, 0, m.n, m.n);
  m.update_attenuation();
  return {};
}

Result<void> WaveField::set_state(std::span<const float> height_m, std::span<const float> vertical_velocity_mps) {
  detail::WaveFieldState& m = *impl_;
  const size_t nn = static_cast<size_t>(m.n) * m.n;
  if (height_m.size() != nn || vertical_velocity_mps.size() != nn)
    return logged_error(m.log, "waves.bad_span", "set_state: " + std::to_string(height_m.size()) + " heights and " +
                                                     std::to_string(vertical_velocity_mps.size()) +
                                                     " velocities, the window has " + std::to_string(nn));
  for (size_t p = 0; p < nn; ++p)
    if (!std::isfinite(height_m[p]) || !std::isfinite(vertical_velocity_mps[p]))
      return logged_error(m.log, "waves.bad_source", "set_state: texel " + std::to_string(p) + " is not finite");
  for (size_t p = 0; p < nn; ++p)
    m.state[p] = detail::WaveFieldState::cf(height_m[p] * m.world_mask[p], vertical_velocity_mps[p] * m.world_mask[p]);
  m.spec_valid = false;
  m.heights_current = false;
  m.refresh();
  return {};
}

Result<bool> WaveField::follow(double x_m, double z_m) {
  detail::WaveFieldState& m = *impl_;
  if (!std::isfinite(x_m) || !std::isfinite(z_m) || std::abs(x_m) > 1e9 || std::abs(z_m) > 1e9)
    return logged_error(m.log, "waves.bad_source", "follow(" + num(x_m) + ", " + num(z_m) + "): must be finite, |.| <= 1e9 m");
  const int n = m.n;
  const int64_t ix = static_cast<int64_t>(std::llround(x_m / m.texel)) - n / 2;
  const int64_t iz = static_cast<int64_t>(std::llround(z_m / m.texel)) - n / 2;
  const int64_t sx = ix - m.origin_ix, sz = iz - m.origin_iz;
  if (sx == 0 && sz == 0) return false;
  // The waves and the queued sources keep their world positions.
  shift(m.state, n, sx, sz, detail::WaveFieldState::cf(0, 0));
  shift(m.pending_height, n, sx, sz, 0.0f);
  shift(m.rate, n, sx, sz, 0.0f);
  shift(m.world_mask, n, sx, sz, 1.0f);
  shift(m.band_lo, n, sx, sz, uint8_t{0});
  shift(m.band_t, n, sx, sz, 0.0f);
  m.origin_ix = ix;
  m.origin_iz = iz;
  // Only the texels that entered the window ask the world for depth.
  if (std::abs(sx) >= n || std::abs(sz) >= n) {
    m.update_world_texels(0, 0, n, n);
  } else {
    if (sx > 0) m.update_world_texels(n - static_cast<int>(sx), 0, n, n);
    if (sx < 0) m.update_world_texels(0, 0, static_cast<int>(-sx), n);
    if (sz > 0) m.update_world_texels(0, n - static_cast<int>(sz), n, n);
    if (sz < 0) m.update_world_texels(0, 0, n, static_cast<int>(-sz));
  }
  m.update_attenuation();
  m.spec_valid = false;
  m.heights_current = false;
  m.refresh();
  return true;
}

}  // namespace marea
