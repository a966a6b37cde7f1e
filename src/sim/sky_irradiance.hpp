// src/sim/sky_irradiance.hpp -- the sky's irradiance on a horizontal
// surface, E = integral of L(d) cos(theta) d(omega) over the upper
// hemisphere, by the midpoint rule on 16 x 64 (theta, phi) cells: shared by
// PreethamSky and AtmosphereSky, whose sky_radiance() it integrates.
#pragma once

#include <cmath>
#include <numbers>

#include <glm/vec3.hpp>

namespace marea::detail {

template <class Radiance>  // glm::dvec3 radiance(const glm::dvec3& unit_dir)
glm::dvec3 horizontal_sky_irradiance(const Radiance& radiance) {
  constexpr double kPi = std::numbers::pi;
  constexpr int kTheta = 16, kPhi = 64;
  glm::dvec3 e(0);
  for (int i = 0; i < kTheta; ++i) {
    const double th = (i + 0.5) * (kPi / 2) / kTheta;
    for (int j = 0; j < kPhi; ++j) {
      const double ph = (j + 0.5) * 2 * kPi / kPhi;
      const glm::dvec3 d(std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph));
      e += radiance(d) * std::cos(th) * std::sin(th) * ((kPi / 2) / kTheta) * (2 * kPi / kPhi);
    }
  }
  return e;
}

}  // namespace marea::detail
