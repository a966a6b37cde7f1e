// surface_flow_sources.cpp -- what drives and feeds the surface flow: the
// frame's forces, bodies and moving disturbances dragging the water, foam
// sources, debris, a replaced state, and the window that follows a point in
// whole texels (marea/surface_flow.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "gaussian_rows.hpp"
#include "logged_error.hpp"
#include "surface_flow_impl.hpp"

namespace marea {

using detail::logged_error;

namespace {

using detail::num;

std::string check_point(const std::string& what, double x, double z, double radius, double size_m) {
  if (!std::isfinite(x) || std::abs(x) > 1e9) return what + ".x_m = " + num(x) + ": must be finite, |.| <= 1e9 m";
  if (!std::isfinite(z) || std::abs(z) > 1e9) return what + ".z_m = " + num(z) + ": must be finite, |.| <= 1e9 m";
  if (!std::isfinite(radius) || !(radius > 0) || radius > size_m / 4)
    return what + ".radius_m = " + num(radius) + ": must be in (0, window/4 = " + num(size_m / 4) + "] m";
  return {};
}

std::string check_value(const std::string& what, const char* field, double v, double limit) {
  if (!std::isfinite(v) || std::abs(v) > limit) return what + "." + field + " = " + num(v) + ": must be finite, |.| <= " + num(limit);
  return {};
}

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

namespace {

// Calls fn(p, g) for the texels within 4 radii of world (x, z), clipped to
// the window, g = exp(-r^2 / R^2) with R = max(radius, texel) (a source
// narrower than a texel is widened so it stays resolved).
template <class Fn>
void for_gaussian(const detail::SurfaceFlowState& m, double x_m, double z_m, double radius_m, Fn&& fn) {
  const FlowWindow w = m.window();
  const double r = std::max(radius_m, m.texel);
  const double reach = 4 * r;
  const int i0 = std::max(0, static_cast<int>(std::ceil((x_m - reach - w.origin_x_m) / m.texel)));
  const int i1 = std::min(m.n - 1, static_cast<int>(std::floor((x_m + reach - w.origin_x_m) / m.texel)));
  const int j0 = std::max(0, static_cast<int>(std::ceil((z_m - reach - w.origin_z_m) / m.texel)));
  const int j1 = std::min(m.n - 1, static_cast<int>(std::floor((z_m + reach - w.origin_z_m) / m.texel)));
  const double inv_r2 = 1.0 / (r * r);
  // Separable (gaussian_rows.hpp): exp(-16) = 1.1e-7 of the peak at the
  // 4 R cut. Scratch per thread, rebuilt for every source.
  thread_local std::vector<double> fx, fz;
  const double* gx = detail::gaussian_factors(fx, w.origin_x_m, m.texel, x_m, inv_r2, i0, i1);
  const double* gz = detail::gaussian_factors(fz, w.origin_z_m, m.texel, z_m, inv_r2, j0, j1);
  for (int j = j0; j <= j1; ++j) {
    const double g = gz[j - j0];
    for (int i = i0; i <= i1; ++i)
      fn(static_cast<size_t>(j) * static_cast<size_t>(m.n) + static_cast<size_t>(i), g * gx[i - i0]);
  }
}

}  // namespace

void detail::SurfaceFlowState::splat(std::vector<float>& field, double x_m, double z_m, double radius_m, double amp) const {
  for_gaussian(*this, x_m, z_m, radius_m, [&](size_t p, double g) { field[p] += static_cast<float>(amp * g); });
}

void detail::SurfaceFlowState::queue_rates(double dt_s) {
  const size_t nn = force_u.size();
  if (force_nonzero) {
    for (size_t p = 0; p < nn; ++p) {
      inc_u[p] += force_u[p] * static_cast<float>(dt_s);
      inc_w[p] += force_w[p] * static_cast<float>(dt_s);
      force_u[p] = force_w[p] = 0;
    }
    force_nonzero = false;
    inc_nonzero = true;
  }
  if (foam_rate_nonzero) {
    for (size_t p = 0; p < nn; ++p) {
      foam_queue[p] += foam_rate[p] * static_cast<float>(dt_s);
      foam_rate[p] = 0;
    }
    foam_rate_nonzero = false;
    foam_queue_nonzero = true;
  }
}

// Splashes whose time has come and queued foam: saturating, so coverage
// never passes 1 (f <- 1 - (1 - f)(1 - a g), f <- 1 - (1 - f) exp(-q)).
void detail::SurfaceFlowState::apply_foam_sources(double t0) {
  apply_foam_sources_everywhere(t0);
  if (open.empty()) return;
  for (size_t p = 0; p < open.size(); ++p)  // dry land and posts hold no foam
    if (open[p] == 0.0f) fields.foam[p] = 0.0f;
}

void detail::SurfaceFlowState::apply_foam_sources_everywhere(double t0) {
  const double slack = 1e-9 * desc.time_step_s;
  std::vector<float>& f = fields.foam;
  for (size_t k = 0; k < foam_sources.size();) {
    const FlowFoamSource& s = foam_sources[k];
    if (s.time_s <= t0 + slack) {
      for_gaussian(*this, s.x_m, s.z_m, s.radius_m,
                   [&](size_t p, double g) { f[p] = 1.0f - (1.0f - f[p]) * static_cast<float>(1.0 - s.amount * g); });
      foam_sources.erase(foam_sources.begin() + static_cast<std::ptrdiff_t>(k));
    } else {
      ++k;
    }
  }
  if (!foam_queue_nonzero) return;
  for (size_t p = 0; p < f.size(); ++p) {
    if (foam_queue[p] != 0) f[p] = 1.0f - (1.0f - f[p]) * std::exp(-foam_queue[p]);
    foam_queue[p] = 0;
  }
  foam_queue_nonzero = false;
}

// Header step 1. Bodies and disturbances (at mid-step) drag the water under
// them toward their velocity V, exactly over dt for a fixed V:
//   u <- u + (V - u)(1 - exp(-beta g dt)),  g = exp(-r^2 / R^2)
// (Brinkman penalization, Angot, Bruneau & Fabrie 1999, Numer. Math. 81:
// beta -> infinity is a no-slip body), and make wake foam at the rate
// wake_foam_per_s g min(1, |V - bg| / 1 m/s) (foam from the hull's speed
// through the water around it, bg the background current). Then the margin relaxes the flow toward the
// background current: u <- bg + (u - bg) exp(-sigma dt).
void detail::SurfaceFlowState::apply_forces(double t_mid) {
  float* uu = fields.velocity_x.data();
  float* ww = fields.velocity_z.data();
  const size_t nn = fields.velocity_x.size();
  if (inc_nonzero) {
    for (size_t p = 0; p < nn; ++p) {
      uu[p] += inc_u[p];
      ww[p] += inc_w[p];
      inc_u[p] = inc_w[p] = 0;
    }
    inc_nonzero = false;
  }
  const double dt = desc.time_step_s;
  const double beta_dt = desc.body_coupling_per_s * dt;
  const double foam_dt = desc.wake_foam_per_s * dt;
  std::vector<float>& foam = fields.foam;
  const auto drag = [&](double x, double z, double radius, double vx, double vz) {
    const double rel = std::min(1.0, std::hypot(vx - bg_x, vz - bg_z));
    for_gaussian(*this, x, z, radius, [&](size_t p, double g) {
      const double du = vx - static_cast<double>(uu[p]), dw = vz - static_cast<double>(ww[p]);
      if (foam_dt > 0) foam[p] = 1.0f - (1.0f - foam[p]) * static_cast<float>(std::exp(-foam_dt * g * rel));
      const double a = 1.0 - std::exp(-beta_dt * g);
      uu[p] += static_cast<float>(a * du);
      ww[p] += static_cast<float>(a * dw);
    });
  };
  for (const FlowBody& b : bodies) drag(b.x_m, b.z_m, b.radius_m, b.velocity_x_mps, b.velocity_z_mps);
  for (const WaveDisturbance& d : disturbances) {
    if (!(t_mid >= d.start_s && t_mid - d.start_s < d.duration_s)) continue;
    const double s = t_mid - d.start_s;
    drag(d.x_m + d.velocity_x_mps * s, d.z_m + d.velocity_z_mps * s, d.radius_m, d.velocity_x_mps, d.velocity_z_mps);
  }
  if (desc.margin_texels <= 0) return;
  const float dx = static_cast<float>(bg_x), dz = static_cast<float>(bg_z);
  parallel_for(pool.get(), static_cast<size_t>(n), [&](size_t jb, size_t je) {
    for (size_t j = jb; j < je; ++j) {
      for (int i = 0; i < n; ++i) {
        const float f = sponge[j] * sponge[static_cast<size_t>(i)];
        if (f == 1.0f) continue;
        const size_t p = j * static_cast<size_t>(n) + static_cast<size_t>(i);
        uu[p] = dx + (uu[p] - dx) * f;
        ww[p] = dz + (ww[p] - dz) * f;
      }
    }
  });
}

Result<void> SurfaceFlow::add_force(std::span<const FlowForce> forces) {
  detail::SurfaceFlowState& m = *impl_;
  for (size_t k = 0; k < forces.size(); ++k) {
    const std::string what = "forces[" + std::to_string(k) + "]";
    std::string why = check_point(what, forces[k].x_m, forces[k].z_m, forces[k].radius_m, m.desc.size_m);
    if (why.empty()) why = check_value(what, "accel_x_mps2", forces[k].accel_x_mps2, 1e4);
    if (why.empty()) why = check_value(what, "accel_z_mps2", forces[k].accel_z_mps2, 1e4);
    if (!why.empty()) return logged_error(m.log, "flow.bad_source", "add_force: " + why);
  }
  for (const FlowForce& f : forces) {
    m.splat(m.force_u, f.x_m, f.z_m, f.radius_m, f.accel_x_mps2);
    m.splat(m.force_w, f.x_m, f.z_m, f.radius_m, f.accel_z_mps2);
    m.force_nonzero = true;
  }
  return {};
}

Result<void> SurfaceFlow::set_bodies(std::span<const FlowBody> bodies) {
  detail::SurfaceFlowState& m = *impl_;
  for (size_t k = 0; k < bodies.size(); ++k) {
    const std::string what = "bodies[" + std::to_string(k) + "]";
    std::string why = check_point(what, bodies[k].x_m, bodies[k].z_m, bodies[k].radius_m, m.desc.size_m);
    if (why.empty()) why = check_value(what, "velocity_x_mps", bodies[k].velocity_x_mps, 1000);
    if (why.empty()) why = check_value(what, "velocity_z_mps", bodies[k].velocity_z_mps, 1000);
    if (!why.empty()) return logged_error(m.log, "flow.bad_source", "set_bodies: " + why);
  }
  m.bodies.assign(bodies.begin(), bodies.end());
  return {};
}

Result<void> SurfaceFlow::set_disturbances(std::span<const WaveDisturbance> ds) {
  detail::SurfaceFlowState& m = *impl_;
  for (size_t k = 0; k < ds.size(); ++k) {
    const WaveDisturbance& d = ds[k];
    const std::string what = "disturbances[" + std::to_string(k) + "]";
    // The path may start anywhere (a boat heading for the window), so its
    // radius is checked against the flow's window only.
    std::string why = check_point(what, d.x_m, d.z_m, d.radius_m, m.desc.size_m);
    if (why.empty()) why = check_value(what, "velocity_x_mps", d.velocity_x_mps, 1000);
    if (why.empty()) why = check_value(what, "velocity_z_mps", d.velocity_z_mps, 1000);
    if (why.empty() && !std::isfinite(d.start_s)) why = what + ".start_s = " + num(d.start_s) + ": must be finite (WaveField::disturbances() resolves it)";
    if (why.empty() && (std::isnan(d.duration_s) || !(d.duration_s > 0))) why = what + ".duration_s = " + num(d.duration_s) + ": must be > 0";
    if (!why.empty()) return logged_error(m.log, "flow.bad_source", "set_disturbances: " + why);
  }
  m.disturbances.assign(ds.begin(), ds.end());
  return {};
}

Result<void> SurfaceFlow::add_foam(const FlowFoamSource& s) {
  detail::SurfaceFlowState& m = *impl_;
  std::string why = check_point("foam", s.x_m, s.z_m, s.radius_m, m.desc.size_m);
  if (why.empty() && (!std::isfinite(s.amount) || s.amount < 0 || s.amount > 1))
    why = "foam.amount = " + num(s.amount) + ": must be in [0, 1]";
  if (why.empty() && (std::isnan(s.time_s) || s.time_s == std::numeric_limits<double>::infinity()))
    why = "foam.time_s = " + num(s.time_s) + ": must be finite or -inf (the next step)";
  if (!why.empty()) return logged_error(m.log, "flow.bad_source", why);
  m.foam_sources.push_back(s);
  return {};
}

Result<void> SurfaceFlow::add_foam_rate(std::span<const float> rate) {
  detail::SurfaceFlowState& m = *impl_;
  const size_t nn = m.fields.foam.size();
  if (rate.size() != nn)
    return logged_error(m.log, "flow.bad_span",
                        "add_foam_rate: " + std::to_string(rate.size()) + " values, the window has " + std::to_string(nn));
  for (size_t p = 0; p < nn; ++p)
    if (!std::isfinite(rate[p]) || rate[p] < 0)
      return logged_error(m.log, "flow.bad_source",
                          "add_foam_rate: rate[" + std::to_string(p) + "] = " + num(rate[p]) + ": must be finite and >= 0");
  for (size_t p = 0; p < nn; ++p) m.foam_rate[p] += rate[p];
  m.foam_rate_nonzero = true;
  return {};
}

Result<void> SurfaceFlow::add_debris(std::span<const FlowParticle> points) {
  detail::SurfaceFlowState& m = *impl_;
  for (size_t k = 0; k < points.size(); ++k)
    if (!std::isfinite(points[k].x_m) || !std::isfinite(points[k].z_m) || std::abs(points[k].x_m) > 1e9 ||
        std::abs(points[k].z_m) > 1e9)
      return logged_error(m.log, "flow.bad_source",
                          "add_debris: points[" + std::to_string(k) + "] = (" + num(points[k].x_m) + ", " +
                              num(points[k].z_m) + "): must be finite, |.| <= 1e9 m");
  m.debris.insert(m.debris.end(), points.begin(), points.end());
  return {};
}

Result<void> SurfaceFlow::set_state(std::span<const float> u, std::span<const float> w, std::span<const float> foam) {
  detail::SurfaceFlowState& m = *impl_;
  const size_t nn = m.fields.foam.size();
  if (u.size() != nn || w.size() != nn || (!foam.empty() && foam.size() != nn))
    return logged_error(m.log, "flow.bad_span",
                        "set_state: " + std::to_string(u.size()) + ", " + std::to_string(w.size()) + " and " +
                            std::to_string(foam.size()) + " values, the window has " + std::to_string(nn) +
                            " (foam may be empty)");
  for (size_t p = 0; p < nn; ++p)
    if (!std::isfinite(u[p]) || !std::isfinite(w[p]) || (!foam.empty() && !std::isfinite(foam[p])))
      return logged_error(m.log, "flow.bad_source", "set_state: texel " + std::to_string(p) + " is not finite");
  std::copy(u.begin(), u.end(), m.fields.velocity_x.begin());
  std::copy(w.begin(), w.end(), m.fields.velocity_z.begin());
  if (!foam.empty()) std::copy(foam.begin(), foam.end(), m.fields.foam.begin());
  m.spectral_update(true);
  return {};
}

Result<void> SurfaceFlow::set_obstacles(std::span<const WaveObstacle> obstacles) {
  detail::SurfaceFlowState& m = *impl_;
  for (size_t i = 0; i < obstacles.size(); ++i) {
    const WaveObstacle& o = obstacles[i];
    if (!std::isfinite(o.x_m) || !std::isfinite(o.z_m) || !(o.radius_m > 0) || !std::isfinite(o.radius_m))
      return logged_error(m.log, "flow.bad_source",
                          "set_obstacles: obstacle " + std::to_string(i) + " must have a finite position and a radius > 0");
  }
  m.obstacles.assign(obstacles.begin(), obstacles.end());
  m.rebuild_mask();
  m.enforce_mask();
  return {};
}

Result<bool> SurfaceFlow::follow(double x_m, double z_m) {
  detail::SurfaceFlowState& m = *impl_;
  if (!std::isfinite(x_m) || !std::isfinite(z_m) || std::abs(x_m) > 1e9 || std::abs(z_m) > 1e9)
    return logged_error(m.log, "flow.bad_source", "follow(" + num(x_m) + ", " + num(z_m) + "): must be finite, |.| <= 1e9 m");
  const int n = m.n;
  const int64_t ix = static_cast<int64_t>(std::llround(x_m / m.texel)) - n / 2;
  const int64_t iz = static_cast<int64_t>(std::llround(z_m / m.texel)) - n / 2;
  const int64_t sx = ix - m.origin_ix, sz = iz - m.origin_iz;
  if (sx == 0 && sz == 0) return false;
  shift(m.fields.velocity_x, n, sx, sz, static_cast<float>(m.bg_x));
  shift(m.fields.velocity_z, n, sx, sz, static_cast<float>(m.bg_z));
  shift(m.fields.foam, n, sx, sz, 0.0f);
  shift(m.inc_u, n, sx, sz, 0.0f);
  shift(m.inc_w, n, sx, sz, 0.0f);
  shift(m.force_u, n, sx, sz, 0.0f);
  shift(m.force_w, n, sx, sz, 0.0f);
  shift(m.foam_queue, n, sx, sz, 0.0f);
  shift(m.foam_rate, n, sx, sz, 0.0f);
  m.origin_ix = ix;
  m.origin_iz = iz;
  m.rebuild_mask();
  // The strip that entered is not divergence-free against the rest: project.
  m.spectral_update(true);
  return true;
}

}  // namespace marea
