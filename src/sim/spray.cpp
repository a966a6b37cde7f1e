// spray.cpp -- a splash's droplets: launched from the footprint's rim with
// speeds of the impact speed, flown ballistically (marea/spray.hpp).
#include "marea/spray.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "logged_error.hpp"
#include "random.hpp"

namespace marea {

namespace {

constexpr double kG = 9.81;
constexpr double kPi = 3.14159265358979323846;

using detail::num;

// Mean of u^2 for u uniform in [a, b] times V: V^2 (a^2 + ab + b^2) / 3.
double mean_speed2(const SprayDesc& d, double v) {
  return v * v * (d.speed_min * d.speed_min + d.speed_min * d.speed_max + d.speed_max * d.speed_max) / 3.0;
}

}  // namespace

Result<Spray> Spray::create(const SprayDesc& d, const Logger& log) {
  auto bad = [&](const std::string& what) { return detail::logged_error(log, "spray.bad_desc", what); };
  if (!(d.droplet_radius_m >= 1e-4 && d.droplet_radius_m <= 0.1))
    return bad("droplet_radius_m = " + num(d.droplet_radius_m) + ": must be in [1e-4, 0.1] m");
  if (!(d.energy_fraction >= 0 && d.energy_fraction <= 1))
    return bad("energy_fraction = " + num(d.energy_fraction) + ": must be in [0, 1]");
  if (!(d.speed_max >= 0 && d.speed_max <= 5)) return bad("speed_max = " + num(d.speed_max) + ": must be in [0, 5]");
  if (!(d.speed_min >= 0 && d.speed_min <= d.speed_max))
    return bad("speed_min = " + num(d.speed_min) + ": must be in [0, speed_max = " + num(d.speed_max) + "]");
  if (!(d.elevation_deg > 0 && d.elevation_deg <= 90))
    return bad("elevation_deg = " + num(d.elevation_deg) + ": must be in (0, 90]");
  if (!(d.elevation_spread_deg >= 0 && d.elevation_spread_deg <= 89))
    return bad("elevation_spread_deg = " + num(d.elevation_spread_deg) + ": must be in [0, 89]");
  if (d.max_per_splash < 0 || d.max_per_splash > 100000)
    return bad("max_per_splash = " + std::to_string(d.max_per_splash) + ": must be in [0, 1e5]");
  if (d.max_droplets < 0 || d.max_droplets > 1000000)
    return bad("max_droplets = " + std::to_string(d.max_droplets) + ": must be in [0, 1e6]");
  if (!(d.max_age_s > 0 && d.max_age_s <= 1e4))
    return bad("max_age_s = " + num(d.max_age_s) + ": must be in (0, 1e4] s");
  return Spray(d, log);
}

int Spray::droplet_count(const SprayDesc& d, const SpraySplash& s) {
  const double r = d.droplet_radius_m;
  const double droplet_kg = s.water_density_kgm3 * 4.0 / 3.0 * kPi * r * r * r;
  const double each_J = 0.5 * droplet_kg * mean_speed2(d, s.speed_mps);
  if (!(each_J > 0)) return 0;
  const double energy_J = 0.5 * s.mass_kg * s.speed_mps * s.speed_mps;
  const double n = std::round(d.energy_fraction * energy_J / each_J);
  return static_cast<int>(std::min(n, static_cast<double>(d.max_per_splash)));
}

Result<int> Spray::launch(const SpraySplash& s) {
  auto finite = [](double v, double limit) { return std::isfinite(v) && std::abs(v) <= limit; };
  if (!(finite(s.x_m, 1e7) && finite(s.y_m, 1e7) && finite(s.z_m, 1e7)))
    return detail::logged_error(log_, "spray.bad_splash", "launch: the impact point must be finite, |.| <= 1e7 m");
  if (!(s.radius_m > 0 && s.radius_m <= 1e3))
    return detail::logged_error(log_, "spray.bad_splash",
                                "launch: radius_m = " + num(s.radius_m) + ": must be in (0, 1e3] m");
  if (!(s.speed_mps >= 0 && s.speed_mps <= 1e3))
    return detail::logged_error(log_, "spray.bad_splash",
                                "launch: speed_mps = " + num(s.speed_mps) + ": must be in [0, 1e3] m/s");
  if (!(s.mass_kg >= 0 && s.mass_kg <= 1e9))
    return detail::logged_error(log_, "spray.bad_splash",
                                "launch: mass_kg = " + num(s.mass_kg) + ": must be in [0, 1e9] kg");
  if (!(s.water_density_kgm3 > 0 && s.water_density_kgm3 <= 1e5))
    return detail::logged_error(log_, "spray.bad_splash",
                                "launch: water_density_kgm3 = " + num(s.water_density_kgm3) + ": must be in (0, 1e5]");
  const int n = droplet_count(desc_, s);
  const uint32_t k = splashes_++;
  const uint64_t key = detail::stream_key(desc_.seed, k);
  const double deg = kPi / 180.0;
  for (int i = 0; i < n; ++i) {
    // Three uniform numbers per droplet, keyed by (seed, splash, droplet).
    const uint64_t base = key ^ (static_cast<uint64_t>(i) * 0x9e3779b97f4a7c15ull);
    const double u_az = detail::uniform_open0(detail::splitmix64(base));
    const double u_el = detail::uniform_open0(detail::splitmix64(base + 1));
    const double u_sp = detail::uniform_open0(detail::splitmix64(base + 2));
    const double az = 2.0 * kPi * u_az;
    const double el = (desc_.elevation_deg + desc_.elevation_spread_deg * (2.0 * u_el - 1.0)) * deg;
    const double speed = s.speed_mps * (desc_.speed_min + (desc_.speed_max - desc_.speed_min) * u_sp);
    const double cx = std::cos(az), cz = std::sin(az);
    SprayDroplet d;
    d.position_m = {s.x_m + s.radius_m * cx, s.y_m, s.z_m + s.radius_m * cz};
    d.velocity_mps = {speed * std::cos(el) * cx, speed * std::sin(el), speed * std::cos(el) * cz};
    d.splash = k;
    droplets_.push_back(d);
  }
  // At most max_droplets in flight: the oldest go first.
  if (droplets_.size() > static_cast<size_t>(desc_.max_droplets))
    droplets_.erase(
        droplets_.begin(),
        droplets_.begin() + static_cast<std::ptrdiff_t>(droplets_.size() - static_cast<size_t>(desc_.max_droplets)));
  return n;
}

Result<void> Spray::advance(double dt, const WaterSurface& water) {
  if (!(std::isfinite(dt) && dt >= 0))
    return detail::logged_error(log_, "spray.bad_time", "advance(dt_s = " + num(dt) + "): must be finite and >= 0 s");
  if (droplets_.empty() || dt == 0) return {};
  // Exact under constant gravity: x += v dt - 1/2 g dt^2 (y), v -= g dt.
  points_.resize(droplets_.size());
  for (size_t i = 0; i < droplets_.size(); ++i) {
    SprayDroplet& d = droplets_[i];
    for (size_t c = 0; c < 3; ++c) d.position_m[c] += d.velocity_mps[c] * dt;
    d.position_m[1] -= 0.5 * kG * dt * dt;
    d.velocity_mps[1] -= kG * dt;
    d.age_s += dt;
    points_[i] = {d.position_m[0], d.position_m[2]};
  }
  heights_.assign(droplets_.size(), 0.0);
  (void)water.query_heights(points_, heights_);  // same sizes by construction
  size_t keep = 0;
  for (size_t i = 0; i < droplets_.size(); ++i) {
    const SprayDroplet& d = droplets_[i];
    const bool fell_back = d.velocity_mps[1] < 0 && d.position_m[1] < heights_[i];
    if (fell_back || d.age_s > desc_.max_age_s) continue;
    droplets_[keep++] = d;
  }
  droplets_.resize(keep);
  return {};
}

}  // namespace marea
