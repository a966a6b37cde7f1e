// The sky passes' constants without a GL context: the skybox's sun disc
// carries the sky model's direct irradiance (the physical sky) or keeps
// Preetham's old radiance; aerial perspective takes the model's visibility.
#include <gtest/gtest.h>

#include <cmath>

#include "gl/frame_constants.hpp"
#include "gl/sky_blocks.hpp"
#include "marea/atmosphere_sky.hpp"
#include "marea/sky_model.hpp"

namespace marea::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The disc of `block` integrated over its solid angle as skybox.frag draws
// it (without the antialiased rim): L_centre (1 - u (1 - mu^alpha)) over
// rings of the angle theta from the centre, r = theta / R, mu = sqrt(1 - r^2).
glm::dvec3 disc_irradiance(const gl::detail::SkyboxBlock& b, double radius_rad) {
  constexpr int kRings = 4000;
  glm::dvec3 e(0.0);
  for (int i = 0; i < kRings; ++i) {
    const double r = (i + 0.5) / kRings, theta = r * radius_rad;
    const double mu = std::sqrt(1.0 - r * r);
    const double d_omega = 2.0 * kPi * std::sin(theta) * (radius_rad / kRings);
    for (int c = 0; c < 3; ++c) {
      const double law = 1.0 - static_cast<double>(b.u_limb_u) * (1.0 - std::pow(mu, static_cast<double>(b.u_limb_alpha[c])));
      e[c] += static_cast<double>(b.u_sun_radiance[c]) * law * d_omega;
    }
  }
  return e;
}

TEST(SkyBlocks, PhysicalSunDiscCarriesTheDirectIrradiance) {
  // A low sun, so the centre radiance stays under the half-float cap.
  const AtmosphereSky sky({.sun_elevation_deg = 2, .sun_azimuth_deg = 90, .turbidity = 3});
  const gl::detail::SkyboxBlock b = gl::detail::skybox_block(sky, {});
  const double radius = 0.2666 * kPi / 180.0;
  EXPECT_NEAR(static_cast<double>(b.u_sun_cos_radius), std::cos(radius), 1e-7);
  ASSERT_LT(b.u_sun_radiance.r, 6.0e4f) << "test needs an uncapped disc";
  const glm::dvec3 e = disc_irradiance(b, radius), want = sky.sun_irradiance();
  std::printf("[ measure  ] disc integral %.4f %.4f %.5f klux, sun irradiance %.4f %.4f %.5f\n", e.r, e.g, e.b, want.r,
              want.g, want.b);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(e[c], want[c], 0.005 * want[c]) << "channel " << c;
}

TEST(SkyBlocks, PreethamSunDiscKeepsItsDrawnRadiusAndLinearLaw) {
  const PreethamSky sky({.sun_elevation_deg = 30, .turbidity = 3});
  const gl::detail::SkyboxBlock b = gl::detail::skybox_block(sky, {.sun_disc_radius_deg = 0.6f});
  const double r = 0.6 * kPi / 180.0, omega = 2.0 * kPi * (1.0 - std::cos(r));
  EXPECT_NEAR(static_cast<double>(b.u_sun_cos_radius), std::cos(r), 1e-7);
  EXPECT_NEAR(static_cast<double>(b.u_sun_radiance.g), std::min(sky.sun_irradiance().g / omega, 6.0e4), 1e-3 * static_cast<double>(b.u_sun_radiance.g));
  EXPECT_FLOAT_EQ(b.u_limb_u, 0.6f);
  EXPECT_EQ(b.u_limb_alpha, glm::vec3(1.0f));
}

TEST(SkyBlocks, AerialPerspectiveTakesTheSkysVisibility) {
  const AtmosphereSky physical({.sun_elevation_deg = 30, .turbidity = 2.5});
  const PreethamSky preetham({.sun_elevation_deg = 30, .turbidity = 2.5});
  gl::LakeSettings lake;
  EXPECT_FLOAT_EQ(gl::detail::lake_radiometry(lake, physical, 8).visibility_m,
                  static_cast<float>(physical.visibility_m()));
  EXPECT_FLOAT_EQ(gl::detail::lake_radiometry(lake, preetham, 8).visibility_m, 75000.0f / 2.5f);
  gl::OceanRenderSettings ocean;
  EXPECT_DOUBLE_EQ(gl::detail::ocean_radiometry(ocean, physical, glm::dvec3(0.0)).visibility_m,
                   physical.visibility_m());
}

}  // namespace
}  // namespace marea::test
