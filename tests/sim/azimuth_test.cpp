// The one azimuth convention (marea/azimuth.hpp): compass bearings, north
// = -Z, east = +X, for wind, swell, sun and camera alike.
#include "marea/azimuth.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "marea/camera.hpp"
#include "marea/sky_model.hpp"
#include "marea/spectrum.hpp"

namespace marea {
namespace {

TEST(Azimuth, CompassPointsAreTheAxes) {
  const struct {
    double deg, x, z;
  } points[] = {{0, 0, -1}, {90, 1, 0}, {180, 0, 1}, {270, -1, 0}, {-90, -1, 0}, {450, 1, 0}};
  for (const auto& p : points) {
    const glm::dvec2 d = azimuth_direction(p.deg);
    EXPECT_NEAR(d.x, p.x, 1e-12) << p.deg;
    EXPECT_NEAR(d.y, p.z, 1e-12) << p.deg;
  }
}

TEST(Azimuth, BearingOfADirectionInvertsIt) {
  for (double a = 0; a < 360; a += 7.5) {
    const glm::dvec2 d = azimuth_direction(a);
    EXPECT_NEAR(azimuth_deg(d.x, d.y), a, 1e-9) << a;
  }
  EXPECT_EQ(azimuth_deg(0, 0), 0.0);
}

TEST(Azimuth, TheSpectrumPeaksWhereTheWindBlowsToward) {
  // At every bearing, the wave vector of most energy points along
  // azimuth_direction(wind_direction_deg).
  for (double a : {0.0, 37.0, 90.0, 200.0, 315.0}) {
    SpectrumDesc d{.type = SpectrumType::jonswap, .wind_speed_mps = 10, .wind_direction_deg = a};
    const SpectrumEvaluator ev(d);
    const double k = 0.2;
    double best = -1, best_deg = 0;
    for (double b = 0; b < 360; b += 1) {
      const glm::dvec2 dir = azimuth_direction(b);
      const double f = ev.directional_spectrum_k(k * dir.x, k * dir.y);
      if (f > best) best = f, best_deg = b;
    }
    EXPECT_NEAR(best_deg, a, 0.5) << a;
  }
}

TEST(Azimuth, TheSunUsesTheSameBearings) {
  for (double a : {0.0, 90.0, 200.0}) {
    const glm::dvec3 s = sun_direction(0.0, a);
    const glm::dvec2 d = azimuth_direction(a);
    EXPECT_NEAR(s.x, d.x, 1e-12);
    EXPECT_NEAR(s.z, d.y, 1e-12);
  }
}

TEST(Azimuth, TheCameraLooksAlongItsYawBearing) {
  for (double a : {0.0, 45.0, 90.0, 200.0, 300.0}) {
    Camera c;
    c.yaw_deg = static_cast<float>(a);
    c.pitch_deg = 0.0f;
    const glm::vec3 f = c.forward();
    const glm::dvec2 d = azimuth_direction(a);
    EXPECT_NEAR(f.x, d.x, 1e-6) << a;
    EXPECT_NEAR(f.z, d.y, 1e-6) << a;
    // look_at() gives the bearing back.
    const Camera back = Camera::look_at(glm::vec3(0.0f), glm::vec3(f.x, 0.0f, f.z));
    EXPECT_NEAR(std::remainder(static_cast<double>(back.yaw_deg) - a, 360.0), 0.0, 1e-3) << a;
  }
}

}  // namespace
}  // namespace marea
