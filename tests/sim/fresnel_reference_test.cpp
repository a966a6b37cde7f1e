// Fresnel reflectance of water against references independent of
// src/sim/optics.cpp: the sine/tangent form of the Fresnel equations (Born &
// Wolf 1999, sec. 1.5.2, Eq. 21a-b), which shares no expression with the
// code's cosine form, and the known error of Schlick's approximation for
// air-to-water (n = 1.333) against it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "marea/optics.hpp"

namespace marea::optics {
namespace {

constexpr double kPi = std::numbers::pi;
double rad(double deg) { return deg * kPi / 180.0; }

// Unpolarised reflectance from the angles alone:
//   Rs = sin^2(ti - tt) / sin^2(ti + tt),  Rp = tan^2(ti - tt) / tan^2(ti + tt),
// with tt from Snell's law in its angle form.
double reflectance_sine_tangent(double ti, double n1, double n2) {
  const double tt = std::asin(n1 / n2 * std::sin(ti));
  const double rs = std::pow(std::sin(ti - tt) / std::sin(ti + tt), 2);
  const double rp = std::pow(std::tan(ti - tt) / std::tan(ti + tt), 2);
  return 0.5 * (rs + rp);
}

TEST(FresnelReference, ExactMatchesTheSineTangentFormBothWays) {
  for (double d = 0.5; d < 89.9; d += 0.5) {
    EXPECT_NEAR(fresnel_dielectric(std::cos(rad(d)), kAirIor, kWaterIor),
                reflectance_sine_tangent(rad(d), kAirIor, kWaterIor), 1e-12)
        << d;
    EXPECT_NEAR(fresnel_dielectric(std::cos(rad(d)), 1.0, 1.5), reflectance_sine_tangent(rad(d), 1.0, 1.5), 1e-12)
        << d;
    // From below, up to the critical angle asin(1/1.333) = 48.6 deg.
    if (d < 48.5) {
      EXPECT_NEAR(fresnel_dielectric(std::cos(rad(d)), kWaterIor, kAirIor),
                  reflectance_sine_tangent(rad(d), kWaterIor, kAirIor), 1e-12)
          << d;
    }
  }
  // A few values to read: water reflects 2.0 % at normal incidence, 6.0 %
  // at 60 deg, 13.3 % at 70, 34.8 % at 80, 58.4 % at 85 (n = 1.333).
  EXPECT_NEAR(fresnel_dielectric(std::cos(rad(60)), kAirIor, kWaterIor), 0.0597, 5e-4);
  EXPECT_NEAR(fresnel_dielectric(std::cos(rad(70)), kAirIor, kWaterIor), 0.1335, 5e-4);
  EXPECT_NEAR(fresnel_dielectric(std::cos(rad(80)), kAirIor, kWaterIor), 0.3479, 5e-4);
  EXPECT_NEAR(fresnel_dielectric(std::cos(rad(85)), kAirIor, kWaterIor), 0.5835, 5e-4);
}

TEST(FresnelReference, SchlickErrorForWaterHasItsKnownShape) {
  // Schlick (1994) matches the exact curve at 0 and 90 degrees; for water in
  // between it is low up to ~67 deg (by at most 0.0094, near 58 deg), high
  // beyond (by at most 0.059, near 84 deg). These bands come from the
  // sine/tangent reference, so a wrong exponent shows: with (1 - cos)^6 the
  // error at 60 deg is -0.024 and the curves cross only near 84 deg; with
  // (1 - cos)^4 it is +0.022 and they cross near 48 deg.
  const double f0 = fresnel_f0(kAirIor, kWaterIor);
  double crossing = -1, worst_low = 0, worst_high = 0;
  for (double d = 1.0; d < 89.95; d += 0.1) {
    const double err = fresnel_schlick(std::cos(rad(d)), f0) - reflectance_sine_tangent(rad(d), kAirIor, kWaterIor);
    if (d <= 60.0) {
      EXPECT_LT(std::abs(err), 0.010) << d;
    }
    if (err > 0 && crossing < 0) crossing = d;
    if (crossing < 0) worst_low = std::min(worst_low, err);
    if (crossing > 0) {
      EXPECT_GT(err, 0.0) << d;  // one crossing only
      worst_high = std::max(worst_high, err);
    }
  }
  EXPECT_GT(crossing, 66.0);
  EXPECT_LT(crossing, 68.0);
  EXPECT_NEAR(worst_low, -0.0094, 0.001);
  EXPECT_NEAR(worst_high, 0.0592, 0.002);
}

TEST(FresnelReference, SchlickFromBelowUsesTheTransmittedCosine) {
  // Lazanyi & Szirmay-Kalos (2005): from the denser side, Schlick in cos_t
  // follows the exact curve (reciprocity: R(ti, n1 -> n2) = R(tt, n2 -> n1)).
  // Checked against the sine/tangent reference of the reversed ray.
  for (double d = 1.0; d < 48.0; d += 1.0) {
    const double tt = std::asin(kWaterIor * std::sin(rad(d)));  // angle in the air
    const double exact = reflectance_sine_tangent(tt, kAirIor, kWaterIor);
    const double schlick = fresnel_schlick_tir(std::cos(rad(d)), kWaterIor, kAirIor);
    // The same error band as from above, at the air-side angle.
    EXPECT_LT(std::abs(schlick - exact), tt < rad(60) ? 0.010 : 0.06) << d;
  }
}

}  // namespace
}  // namespace marea::optics
