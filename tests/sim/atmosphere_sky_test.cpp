// The physical sky (marea/atmosphere_sky.hpp) against published values:
// Bucholtz 1995's Rayleigh optical depth, the IES clear-sky daylight
// formulas, and the sky's own invariants (LUT vs direct integration,
// aerial perspective vs the atmosphere, blue zenith, limb darkening law).
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "marea/atmosphere_sky.hpp"
#include "marea/sky_model.hpp"

namespace marea {
namespace {

constexpr double kPi = 3.14159265358979323846;

double luminance(const glm::dvec3& c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

// HSV hue (deg) and saturation of a linear RGB triple.
double saturation(const glm::dvec3& c) {
  const double mx = std::max({c.r, c.g, c.b}), mn = std::min({c.r, c.g, c.b});
  return mx > 0 ? (mx - mn) / mx : 0.0;
}
double hue_deg(const glm::dvec3& c) {
  const double mx = std::max({c.r, c.g, c.b}), mn = std::min({c.r, c.g, c.b}), d = mx - mn;
  if (d <= 0) return 0;
  double h = 0;
  if (mx == c.r) h = std::fmod((c.g - c.b) / d, 6.0);
  else if (mx == c.g) h = (c.b - c.r) / d + 2.0;
  else h = (c.r - c.g) / d + 4.0;
  return std::fmod(60.0 * h + 360.0, 360.0);
}

// Bucholtz 1995, Appl. Opt. 34(15), Eq. 9 with Table 3 (U.S. Standard
// Atmosphere 1962, depolarisation included): the Rayleigh optical depth of
// the whole atmosphere from sea level, lambda in um (0.0973 at 0.55 um).
double bucholtz_optical_depth(double l) {
  const bool shortwave = l < 0.5;
  const double A = shortwave ? 6.50362e-3 : 8.64627e-3;
  const double B = shortwave ? 3.55212 : 3.99668;
  const double C = shortwave ? 1.35579 : 1.10298e-3;
  const double D = shortwave ? 0.11563 : 2.71393e-2;
  return A * std::pow(l, -(B + C * l + D / l));
}

// Relative optical air mass, Kasten & Young 1989, z the zenith angle in degrees.
double air_mass(double z_deg) {
  return 1.0 / (std::cos(z_deg * kPi / 180.0) + 0.50572 * std::pow(96.07995 - z_deg, -1.6364));
}

TEST(AtmosphereSkyTest, RayleighOpticalDepthMatchesBucholtz) {
  AtmosphereConstants k = atmosphere_constants(2.5, 0.2);
  k.mie_extinction_per_m = k.mie_scattering_per_m = k.ozone_absorption_per_m = glm::dvec3(0.0);
  const glm::dvec3 tau = optical_depth_to_space(k, 0.0, 1.0);
  const double lambda[3] = {0.680, 0.550, 0.440};
  EXPECT_NEAR(bucholtz_optical_depth(0.55), 0.0973, 0.0005);  // the fit against his table
  for (int c = 0; c < 3; ++c) {
    const double want = bucholtz_optical_depth(lambda[c]);
    std::printf("[ measure  ] Rayleigh tau(%.0f nm) = %.5f, Bucholtz %.5f (%+.2f %%)\n", lambda[c] * 1e3, tau[c], want,
                100.0 * (tau[c] / want - 1.0));
    EXPECT_NEAR(tau[c], want, 0.02 * want);  // measured -0.4 % (isothermal 8.43 km column vs the standard atmosphere)
  }
}

TEST(AtmosphereSkyTest, TransmittanceLutMatchesTheIntegralAndIsExpOfTheOpticalDepth) {
  const AtmosphereSky sky({.sun_elevation_deg = 30, .turbidity = 2.5});
  // At the zenith: exp(-tau) with tau the Rayleigh + aerosol + ozone column.
  const glm::dvec3 tau = optical_depth_to_space(sky.constants(), 0.0, 1.0);
  const glm::dvec3 t = sky.transmittance(0.0, 1.0);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(t[c], std::exp(-tau[c]), 0.005 * t[c]);
  // Everywhere above the horizon, from sea level and from 5 km: the LUT
  // (256 x 64, 40 samples a texel) against 4096 samples.
  double worst = 0;
  for (double alt : {0.0, 5000.0})
    for (double mu = 0.02; mu <= 1.0; mu += 0.07) {
      const glm::dvec3 a = sky.transmittance(alt, mu), b = sky.transmittance_integrated(alt, mu);
      for (int c = 0; c < 3; ++c)
        if (b[c] > 1e-3) worst = std::max(worst, std::abs(a[c] - b[c]) / b[c]);
    }
  std::printf("[ measure  ] transmittance LUT vs integral: max relative difference %.4f\n", worst);
  EXPECT_LT(worst, 0.01);
  EXPECT_EQ(sky.transmittance(0.0, -0.1), glm::dvec3(0.0)) << "below the horizon the ground blocks the ray";
}

TEST(AtmosphereSkyTest, NoonZenithIsSaturatedBlueAndTheHorizonBrighterAndPaler) {
  // Sun 60 degrees high, a clear day (T = 2: aerosol optical depth 0.097 at 550 nm).
  const AtmosphereSky sky({.sun_elevation_deg = 60, .sun_azimuth_deg = 180, .turbidity = 2});
  const glm::dvec3 zenith = sky.radiance({0, 1, 0});
  const glm::dvec3 horizon = sky.radiance(glm::normalize(glm::dvec3(0, 0.02, -1)));  // north, away from the sun
  std::printf("[ measure  ] zenith %.3f %.3f %.3f (hue %.0f, saturation %.2f), horizon %.3f %.3f %.3f (saturation %.2f)\n",
              zenith.r, zenith.g, zenith.b, hue_deg(zenith), saturation(zenith), horizon.r, horizon.g, horizon.b,
              saturation(horizon));
  // Blue: hue between cyan-blue (200) and pure blue (240). Saturated: more
  // than half of the blue channel is not grey (HSV saturation of the linear
  // radiance > 0.5); the horizon's haze is ~0.25, an overcast sky ~0.05.
  EXPECT_GT(hue_deg(zenith), 200.0);
  EXPECT_LT(hue_deg(zenith), 240.0);
  EXPECT_GT(saturation(zenith), 0.5);  // measured 0.58
  EXPECT_GT(luminance(horizon), 1.2 * luminance(zenith));  // measured 6.3 vs 3.9 kcd/m^2
  EXPECT_LT(saturation(horizon), 0.7 * saturation(zenith));
  // Toward the horizon at the zenith's azimuth from the sun (30 degrees
  // off the zenith's way, 38 deg from the sun) the sky first darkens out of
  // the aureole, then brightens into the horizon's haze.
  const glm::dvec3 mid = sky.radiance(glm::normalize(glm::dvec3(0, 1, -1)));
  EXPECT_GT(luminance(horizon), 1.5 * luminance(mid));
}

// IES RP-21 (1984), "Recommended practice for the calculation of daylight
// availability", J. IES 13(4): clear-sky direct normal illuminance
// E_dn = 128 exp(-0.21 m) klux, and horizontal sky illuminance
// E_kh = 0.8 + 15.5 sqrt(sin h) klux (h the solar altitude).
TEST(AtmosphereSkyTest, DaylightMatchesTheIesClearSky) {
  for (double el : {10.0, 20.0, 30.0, 45.0, 60.0, 75.0}) {
    const AtmosphereSky sky({.sun_elevation_deg = el, .turbidity = 2});
    const double e_dn = luminance(sky.sun_irradiance()), e_kh = luminance(sky.sky_irradiance());
    const double ies_dn = 128.0 * std::exp(-0.21 * air_mass(90.0 - el));
    const double ies_kh = 0.8 + 15.5 * std::sqrt(std::sin(el * kPi / 180.0));
    std::printf("[ measure  ] sun %2.0f deg: direct normal %.1f klux (IES %.1f, %+.1f %%), sky %.2f klux (IES %.2f, %+.1f %%)\n",
                el, e_dn, ies_dn, 100 * (e_dn / ies_dn - 1), e_kh, ies_kh, 100 * (e_kh / ies_kh - 1));
    EXPECT_NEAR(e_dn, ies_dn, 0.08 * ies_dn);  // measured within +5 %
    EXPECT_NEAR(e_kh, ies_kh, 0.15 * ies_kh);  // measured -12 .. +7 %
  }
}

TEST(AtmosphereSkyTest, SkyViewLutMatchesTheRayMarch) {
  for (double el : {-4.0, 3.0, 30.0, 80.0}) {
    const AtmosphereSky sky({.sun_elevation_deg = el, .sun_azimuth_deg = 100, .turbidity = 3});
    double worst = 0;
    for (double e = 0.5; e < 90; e += 7.3)
      for (double az = 0; az < 360; az += 13.7) {
        const double er = e * kPi / 180, ar = az * kPi / 180;
        const glm::dvec3 d(std::cos(er) * std::sin(ar), std::sin(er), -std::cos(er) * std::cos(ar));
        const glm::dvec3 a = sky.sky_radiance(d), b = sky.sky_radiance_marched(d);
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(a[c] - b[c]) / std::max(b[c], 1e-3 * luminance(sky.radiance({0, 1, 0}))));
      }
    std::printf("[ measure  ] sun %.0f deg: sky-view LUT vs ray march, max relative difference %.4f\n", el, worst);
    EXPECT_LT(worst, 0.05);
  }
}

TEST(AtmosphereSkyTest, ReusingTheAirGivesTheSameSky) {
  const AtmosphereSky a({.sun_elevation_deg = 20, .turbidity = 3});
  const AtmosphereSky fresh({.sun_elevation_deg = 35, .sun_azimuth_deg = 40, .turbidity = 3});
  const AtmosphereSky reused({.sun_elevation_deg = 35, .sun_azimuth_deg = 40, .turbidity = 3}, &a);
  const glm::dvec3 d = glm::normalize(glm::dvec3(0.3, 0.4, -1));
  EXPECT_EQ(fresh.radiance(d), reused.radiance(d));
  EXPECT_EQ(fresh.sun_irradiance(), reused.sun_irradiance());
  // Another turbidity is other air: not reused.
  const AtmosphereSky hazy({.sun_elevation_deg = 35, .sun_azimuth_deg = 40, .turbidity = 6}, &a);
  EXPECT_NE(hazy.radiance(d), fresh.radiance(d));
}

TEST(AtmosphereSkyTest, LowSunReddensTheLightAndTwilightKeepsABlueZenith) {
  const AtmosphereSky low({.sun_elevation_deg = 3, .sun_azimuth_deg = 90, .turbidity = 2.5});
  const AtmosphereSky high({.sun_elevation_deg = 60, .sun_azimuth_deg = 90, .turbidity = 2.5});
  const glm::dvec3 el = low.sun_irradiance(), eh = high.sun_irradiance();
  EXPECT_GT(el.r / el.b, 5.0 * eh.r / eh.b);
  const glm::dvec3 s = low.sun_direction();
  const glm::dvec3 near_sun = low.radiance(glm::normalize(s + glm::dvec3(0, 0.05, 0)));
  const glm::dvec3 opposite = low.radiance(glm::normalize(glm::dvec3(-s.x, 0.09, -s.z)));
  EXPECT_GT(luminance(near_sun), 2.0 * luminance(opposite));
  EXPECT_GT(near_sun.r, near_sun.b);
  // The sun 4 degrees below the horizon: no direct light, the sky lit by
  // scattering alone, its zenith blue (ozone's Chappuis band takes the red
  // and green of the long grazing path: Hulburt 1953).
  const AtmosphereSky dusk({.sun_elevation_deg = -4, .sun_azimuth_deg = 90, .turbidity = 2.5});
  EXPECT_EQ(dusk.sun_irradiance(), glm::dvec3(0.0));
  const glm::dvec3 z = dusk.radiance({0, 1, 0});
  EXPECT_GT(z.b, 1.5 * z.r);
  EXPECT_GT(luminance(z), 0.0);
  EXPECT_LT(luminance(z), 0.05 * luminance(high.radiance({0, 1, 0})));
}

TEST(AtmosphereSkyTest, HigherTurbidityMeansHazierAirAndAShorterVisibility) {
  const glm::dvec3 d = glm::normalize(glm::dvec3(0, 0.3, -1));
  const AtmosphereSky clear({.sun_elevation_deg = 40, .turbidity = 2});
  const AtmosphereSky hazy({.sun_elevation_deg = 40, .turbidity = 6});
  EXPECT_LT(saturation(hazy.radiance(d)), saturation(clear.radiance(d)));
  EXPECT_LT(hazy.visibility_m(), 0.5 * clear.visibility_m());
  // Koschmieder's meteorological range of the clear sea-level air: tens of km.
  EXPECT_GT(clear.visibility_m(), 20e3);
  EXPECT_LT(clear.visibility_m(), 80e3);
}

// Aerial perspective (common/lighting.glsl) dims a point at distance d by
// exp(-3.912 d / V) with V = visibility_m(): the atmosphere's own
// transmittance along a sea-level path, at 550 nm.
TEST(AtmosphereSkyTest, AerialPerspectiveTransmittanceIsTheAtmospheres) {
  const AtmosphereSky sky({.sun_elevation_deg = 30, .turbidity = 2.5});
  for (double d : {500.0, 2000.0, 8000.0, 20000.0}) {
    const double haze = std::exp(-3.912 * d / sky.visibility_m());
    const glm::dvec3 t = sky.transmittance_along(glm::dvec3(1, 0, 0), d);
    std::printf("[ measure  ] %5.0f m: shader haze %.4f, atmosphere %.4f %.4f %.4f\n", d, haze, t.r, t.g, t.b);
    // In optical depth within 2 %: the path rises over the Earth's curve
    // (31 m at 20 km), into thinner aerosols (scale height 1.2 km).
    const double tau_haze = 3.912 * d / sky.visibility_m();
    EXPECT_NEAR(-std::log(t.g), tau_haze, 0.02 * tau_haze);
    EXPECT_GT(t.r, t.b) << "red crosses the air better than blue (Rayleigh's lambda^-4)";
  }
}

TEST(AtmosphereSkyTest, SunDiscFollowsTheLimbDarkeningLaw) {
  const SunDisc disc = AtmosphereSky({.sun_elevation_deg = 30}).sun_disc();
  EXPECT_NEAR(disc.radius_deg, 0.2666, 1e-4);
  EXPECT_EQ(limb_darkening(disc, 1.0), glm::dvec3(1.0));
  // mu^alpha: at r = 0.9 of the radius (mu = 0.436) the blue limb is darkest.
  const double mu = std::sqrt(1.0 - 0.81);
  const glm::dvec3 l = limb_darkening(disc, mu);
  EXPECT_NEAR(l.r, std::pow(mu, 0.397), 1e-12);
  EXPECT_NEAR(l.g, std::pow(mu, 0.503), 1e-12);
  EXPECT_NEAR(l.b, std::pow(mu, 0.652), 1e-12);
  EXPECT_LT(l.b, l.g);
  EXPECT_LT(l.g, l.r);
  // Preetham's disc keeps the linear law u = 0.6.
  const SunDisc p = PreethamSky(SkyModelDesc{}).sun_disc();
  EXPECT_NEAR(limb_darkening(p, mu).g, 1.0 - 0.6 * (1.0 - mu), 1e-12);
}

TEST(AtmosphereSkyTest, FactoryBuildsTheNamedModelAndThePhysicalIsTheDefault) {
  EXPECT_EQ(SkyModelDesc{}.kind, SkyKind::physical);
  EXPECT_EQ(make_sky_model({})->kind(), SkyKind::physical);
  EXPECT_EQ(make_sky_model({.kind = SkyKind::preetham})->kind(), SkyKind::preetham);
  EXPECT_EQ(sky_kind_from_string("preetham"), SkyKind::preetham);
  EXPECT_EQ(sky_kind_from_string("physical"), SkyKind::physical);
  EXPECT_FALSE(sky_kind_from_string("hosek").has_value());
  EXPECT_STREQ(to_string(SkyKind::preetham), "preetham");
}

}  // namespace
}  // namespace marea
