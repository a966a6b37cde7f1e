// The compass azimuth convention (marea/azimuth.hpp).
#include "marea/azimuth.hpp"

#include <cmath>
#include <numbers>

namespace marea {
namespace {
constexpr double kDegToRad = std::numbers::pi / 180.0;
}  // namespace

glm::dvec2 azimuth_direction(double azimuth_deg) {
  const double a = azimuth_deg * kDegToRad;
  return {std::sin(a), -std::cos(a)};
}

double azimuth_deg(double x, double z) {
  if (x == 0.0 && z == 0.0) return 0.0;
  const double a = std::atan2(x, -z) / kDegToRad;
  return a < 0.0 ? a + 360.0 : a;
}

// Bearing A and the (x, z)-plane angle phi name the same direction when
// (sin A, -cos A) = (cos phi, sin phi): phi = A - 90 deg. Subtracting in
// degrees first keeps whole-degree inputs exact (110 -> 20 deg).
double azimuth_to_xz_angle_rad(double azimuth_deg) { return (azimuth_deg - 90.0) * kDegToRad; }

}  // namespace marea
