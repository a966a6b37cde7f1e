// wave_field_current.cpp -- a uniform current carrying the dynamic waves
// (WaveField::set_current), and the disturbances a surface flow follows
// (WaveField::disturbances).
//
// Linear waves on a uniform current U are the still-water waves seen from a
// frame moving with the water: eta(x, t) = eta_w(x - U t, t), so each mode
// gains the phase exp(-i k.U t) and its frequency in the fixed frame is
// omega + k.U (Phillips 1977, "The Dynamics of the Upper Ocean", sec. 3.6).
// Both the rotation of a step and this shift are diagonal in k, so they
// commute; only the pressure forcing needs care: within a step the water
// frame moves by U dt, and the pressure head of mid-step is taken where the
// water is at mid-step, i.e. shifted back by U dt / 2 before the rotation
// and carried the whole U dt with the rest after it (a Strang splitting of
// the rotation and the shift, exact for a uniform current).
#include <cmath>
#include <cstdio>
#include <string>

#include "logged_error.hpp"
#include "wave_field_impl.hpp"

namespace marea {

void detail::WaveFieldState::build_current_tables() {
  const size_t sn = static_cast<size_t>(n);
  current_ax.assign(sn, cf(1, 0));
  current_az.assign(sn, cf(1, 0));
  current_half_ax.assign(sn, cf(1, 0));
  current_half_az.assign(sn, cf(1, 0));
  const double dt = desc.time_step_s;
  for (int i = 0; i < n; ++i) {
    const double k = wavenumber(i);
    const auto put = [&](std::vector<cf>& full, std::vector<cf>& half, double u) {
      const double ph = k * u * dt;
      if (i == n / 2) {
        // The Nyquist mode is its own partner: a real field keeps only the
        // cosine of a sub-texel shift (cos(pi (x - s)) sampled at whole x).
        full[static_cast<size_t>(i)] = cf(static_cast<float>(std::cos(ph)), 0.0f);
        half[static_cast<size_t>(i)] = cf(static_cast<float>(std::cos(0.5 * ph)), 0.0f);
      } else {
        full[static_cast<size_t>(i)] = cf(static_cast<float>(std::cos(ph)), static_cast<float>(-std::sin(ph)));
        half[static_cast<size_t>(i)] = cf(static_cast<float>(std::cos(0.5 * ph)), static_cast<float>(std::sin(0.5 * ph)));
      }
    };
    put(current_ax, current_half_ax, current_x);
    put(current_az, current_half_az, current_z);
  }
}

// spectrum(k) *= ax(kx) az(kz): the whole step's shift, or (half_back) the
// half step back of the mid-step pressure head.
void detail::WaveFieldState::shift_by_current(cf* spectrum, bool half_back) const {
  const std::vector<cf>& ax = half_back ? current_half_ax : current_ax;
  const std::vector<cf>& az = half_back ? current_half_az : current_az;
  parallel_for(pool.get(), static_cast<size_t>(n), [&](size_t jb, size_t je) {
    for (size_t j = jb; j < je; ++j) {
      const float zr = az[j].real(), zi = az[j].imag();
      float* row = reinterpret_cast<float*>(spectrum + j * static_cast<size_t>(n));
      const float* xs = reinterpret_cast<const float*>(ax.data());
      for (int i = 0; i < n; ++i) {
        const float fr = zr * xs[2 * i] - zi * xs[2 * i + 1], fi = zr * xs[2 * i + 1] + zi * xs[2 * i];
        const float ar = row[2 * i], ai = row[2 * i + 1];
        row[2 * i] = ar * fr - ai * fi;
        row[2 * i + 1] = ar * fi + ai * fr;
      }
    }
  });
}

Result<void> WaveField::set_current(double ux, double uz) {
  detail::WaveFieldState& m = *impl_;
  if (!std::isfinite(ux) || !std::isfinite(uz) || std::hypot(ux, uz) > 100) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "set_current(%g, %g): must be finite, |U| <= 100 m/s", ux, uz);
    return detail::logged_error(m.log, "waves.bad_current", buf);
  }
  if (ux == m.current_x && uz == m.current_z && (m.current_on || (ux == 0 && uz == 0))) return {};
  m.current_x = ux;
  m.current_z = uz;
  m.current_on = ux != 0 || uz != 0;
  if (m.current_on) m.build_current_tables();
  return {};
}

std::array<double, 2> WaveField::current_mps() const { return {impl_->current_x, impl_->current_z}; }

std::vector<WaveDisturbance> WaveField::disturbances() const {
  std::vector<WaveDisturbance> out;
  out.reserve(impl_->disturbances.size());
  for (const auto& e : impl_->disturbances) out.push_back(e.d);
  return out;
}

}  // namespace marea
