// The Preetham sky looks like a daylight sky: measured properties.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>

#include "marea/sky_model.hpp"

namespace marea {
namespace {

double luminance(const glm::dvec3& c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

TEST(SkyModelTest, ZenithIsBlueAndDarkerThanTheHorizon) {
  PreethamSky sky({.sun_elevation_deg = 40, .sun_azimuth_deg = 180, .turbidity = 3});
  const glm::dvec3 zenith = sky.radiance({0, 1, 0});
  // Horizon away from the sun (north, sun is south).
  const glm::dvec3 horizon = sky.radiance(glm::normalize(glm::dvec3(0, 0.02, -1)));
  EXPECT_GT(zenith.b, zenith.r * 1.3) << zenith.r << " " << zenith.g << " " << zenith.b;
  EXPECT_GT(luminance(horizon), 1.1 * luminance(zenith));  // measured 7.8 vs 6.5 kcd/m^2
  // The horizon is hazier: less saturated (blue/red ratio nearer 1).
  EXPECT_LT(horizon.b / horizon.r, zenith.b / zenith.r);
}

TEST(SkyModelTest, ZenithLuminanceMatchesThePaperFormula) {
  // Appendix A.2 at T = 3, theta_s = 50 deg: chi = (4/9 - 1/40)(pi - 2*0.8727).
  PreethamSky sky({.sun_elevation_deg = 40, .sun_azimuth_deg = 0, .turbidity = 3});
  const double chi = (4.0 / 9.0 - 3.0 / 120.0) * (3.14159265358979 - 2.0 * 50.0 * 3.14159265358979 / 180.0);
  const double Yz = (4.0453 * 3 - 4.9710) * std::tan(chi) - 0.2155 * 3 + 2.4192;
  EXPECT_NEAR(sky.coefficients().zenith.x, Yz, 1e-9);
  EXPECT_GT(Yz, 2.0);  // a few kcd/m^2, the measured range of a clear zenith
  EXPECT_LT(Yz, 15.0);
}

TEST(SkyModelTest, BrightestNearTheSunAndWarmWhenTheSunIsLow) {
  PreethamSky low({.sun_elevation_deg = 4, .sun_azimuth_deg = 90, .turbidity = 3});
  const glm::dvec3 s = low.sun_direction();
  const glm::dvec3 near_sun = low.radiance(glm::normalize(s + glm::dvec3(0, 0.05, 0)));
  const glm::dvec3 opposite = low.radiance(glm::normalize(glm::dvec3(-s.x, 0.09, -s.z)));
  EXPECT_GT(luminance(near_sun), 2.0 * luminance(opposite));
  EXPECT_GT(near_sun.r, near_sun.b);  // warm glow around a low sun
  // The direct sun is reddened by the long air path.
  const glm::dvec3 e_low = low.sun_irradiance();
  const glm::dvec3 e_high = PreethamSky({.sun_elevation_deg = 70, .turbidity = 3}).sun_irradiance();
  EXPECT_GT(e_low.r / e_low.b, 1.5 * e_high.r / e_high.b);
  EXPECT_GT(e_high.g, 60.0);  // ~100 klux at midday, clear sky
  EXPECT_LT(e_high.g, 130.0);
}

TEST(SkyModelTest, HigherTurbidityMeansAWhiterSky) {
  const glm::dvec3 d = glm::normalize(glm::dvec3(0, 0.5, -1));
  const glm::dvec3 clear = PreethamSky({.sun_elevation_deg = 30, .turbidity = 2}).radiance(d);
  const glm::dvec3 hazy = PreethamSky({.sun_elevation_deg = 30, .turbidity = 8}).radiance(d);
  EXPECT_LT(hazy.b / hazy.r, clear.b / clear.r);
}

TEST(SkyModelTest, IrradianceAndGroundAreConsistent) {
  PreethamSky sky({.sun_elevation_deg = 30, .turbidity = 3, .ground_albedo = 0.2});
  const glm::dvec3 es = sky.sky_irradiance();
  EXPECT_GT(luminance(es), 5.0);   // diffuse sky illuminance, klux: ~10-20 for a clear sky
  EXPECT_LT(luminance(es), 40.0);
  const glm::dvec3 g = sky.radiance({0, -1, 0});
  const glm::dvec3 expect = 0.2 / 3.14159265358979 * (sky.sun_irradiance() * 0.5 + es);
  EXPECT_NEAR(g.g, expect.g, 1e-9);
}

TEST(SkyModelTest, BadInputIsClamped) {
  PreethamSky sky({.sun_elevation_deg = std::nan(""), .sun_azimuth_deg = 0, .turbidity = 100});
  EXPECT_EQ(sky.desc().turbidity, 10.0);
  EXPECT_EQ(sky.desc().sun_elevation_deg, 18.0);
  const glm::dvec3 z = sky.radiance({0, 1, 0});
  EXPECT_TRUE(std::isfinite(z.r) && std::isfinite(z.g) && std::isfinite(z.b));
  // Below the horizon it dims smoothly, never negative.
  PreethamSky dusk({.sun_elevation_deg = -6});
  EXPECT_LT(luminance(dusk.radiance({0, 1, 0})), 0.1 * luminance(PreethamSky({.sun_elevation_deg = 0}).radiance({0, 1, 0})));
  EXPECT_GE(dusk.radiance({0, 1, 0}).b, 0.0);
}

TEST(SkyModelTest, XyYToSrgbMapsTheD65WhiteToGreyAndKeepsLuminance) {
  // IEC 61966-2-1 (sRGB): the D65 white point, CIE x = 0.3127, y = 0.3290,
  // is R = G = B; and the Rec. 709 luminance weights give back Y for any
  // chromaticity (the matrix's middle row of its inverse).
  const glm::dvec3 w = xyY_to_linear_srgb(0.3127, 0.3290, 2.5);
  EXPECT_NEAR(w.r / 2.5, 1.0, 2e-3);
  EXPECT_NEAR(w.g / 2.5, 1.0, 2e-3);
  EXPECT_NEAR(w.b / 2.5, 1.0, 2e-3);
  // Primaries of sRGB (x, y): red (0.64, 0.33), green (0.30, 0.60), blue (0.15, 0.06).
  const glm::dvec3 r = xyY_to_linear_srgb(0.64, 0.33, 0.2126);
  const glm::dvec3 g = xyY_to_linear_srgb(0.30, 0.60, 0.7152);
  const glm::dvec3 b = xyY_to_linear_srgb(0.15, 0.06, 0.0722);
  EXPECT_NEAR(r.r, 1.0, 2e-3);
  EXPECT_NEAR(r.g, 0.0, 2e-3);
  EXPECT_NEAR(r.b, 0.0, 2e-3);
  EXPECT_NEAR(g.g, 1.0, 2e-3);
  EXPECT_NEAR(g.r, 0.0, 2e-3);
  EXPECT_NEAR(b.b, 1.0, 3e-3);
  EXPECT_NEAR(b.g, 0.0, 2e-3);
  for (double x : {0.25, 0.3, 0.35})
    for (double y : {0.28, 0.33, 0.38}) EXPECT_NEAR(luminance(xyY_to_linear_srgb(x, y, 4.0)), 4.0, 4e-3) << x << " " << y;
}

TEST(SkyModelTest, ZenithRadianceIsTheZenithLuminance) {
  // Preetham et al. 1999, Eq. 3: Y(theta, gamma) = Y_z F(theta, gamma) /
  // F(0, theta_s), so straight up (theta = 0, gamma = theta_s) the sky's
  // luminance is Y_z itself -- read back from the RGB through the Rec. 709
  // luminance weights, independent of the Perez coefficients.
  for (double elev : {10.0, 40.0, 75.0})
    for (double t : {2.0, 4.0, 8.0}) {
      PreethamSky sky({.sun_elevation_deg = elev, .sun_azimuth_deg = 120, .turbidity = t});
      EXPECT_NEAR(luminance(sky.radiance({0, 1, 0})) / sky.coefficients().zenith.x, 1.0, 3e-3)
          << "elevation " << elev << " turbidity " << t;
    }
}

}  // namespace
}  // namespace marea
