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
// the rotation and the shift, exact for a uniform current). The rotation
// kernel (wave_field.cpp, rotate_row) multiplies each mode by the step's
// shift as it writes it; fill_pressure (wave_field_sources.cpp) builds the
// head's spectrum at the shifted positions.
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
  const double dt = desc.time_step_s;
  for (int i = 0; i < n; ++i) {
    const double k = wavenumber(i);
    const auto put = [&](std::vector<cf>& full, double u) {
      const double ph = k * u * dt;
      // The Nyquist mode is its own partner: a real field keeps only the
      // cosine of a sub-texel shift (cos(pi (x - s)) sampled at whole x).
      full[static_cast<size_t>(i)] = i == n / 2 ? cf(static_cast<float>(std::cos(ph)), 0.0f)
                                                : cf(static_cast<float>(std::cos(ph)), static_cast<float>(-std::sin(ph)));
    };
    put(current_ax, current_x);
    put(current_az, current_z);
  }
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
