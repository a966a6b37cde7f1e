// Fresnel, Snell and total internal reflection against closed forms.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <numbers>

#include "marea/optics.hpp"

namespace marea::optics {
namespace {

constexpr double kPi = std::numbers::pi;
double deg(double d) { return d * kPi / 180.0; }

TEST(OpticsTest, F0AirToWaterIsAbout0Point0204) {
  // ((1 - 1/1.333) / (1 + 1/1.333))^2 = (0.333/2.333)^2 = 0.020373...
  EXPECT_NEAR(fresnel_f0(kAirIor, kWaterIor), 0.02037, 1e-4);
  EXPECT_DOUBLE_EQ(fresnel_f0(kAirIor, kWaterIor), fresnel_f0(kWaterIor, kAirIor));
  EXPECT_DOUBLE_EQ(fresnel_f0(1.5, 1.5), 0.0);
}

TEST(OpticsTest, SchlickAndExactAgreeAtNormalIncidence) {
  const double f0 = fresnel_f0(kAirIor, kWaterIor);
  EXPECT_NEAR(fresnel_schlick(1.0, f0), f0, 1e-12);
  EXPECT_NEAR(fresnel_dielectric(1.0, kAirIor, kWaterIor), f0, 1e-12);
}

TEST(OpticsTest, BothGoToOneAtGrazingIncidence) {
  const double f0 = fresnel_f0(kAirIor, kWaterIor);
  EXPECT_NEAR(fresnel_schlick(0.0, f0), 1.0, 1e-12);
  EXPECT_NEAR(fresnel_dielectric(0.0, kAirIor, kWaterIor), 1.0, 1e-12);
  EXPECT_GT(fresnel_dielectric(std::cos(deg(89.9)), kAirIor, kWaterIor), 0.98);
}

TEST(OpticsTest, SchlickStaysCloseToExactForAirToWater) {
  // Over the whole range the two differ by 0.059 at most (measured: at 83.8
  // degrees, Schlick 0.574 vs exact 0.514), and both rise monotonically.
  const double f0 = fresnel_f0(kAirIor, kWaterIor);
  double max_diff = 0, prev_s = 0, prev_e = 0;
  for (int i = 0; i <= 900; ++i) {
    const double c = std::cos(deg(i * 0.1));
    const double s = fresnel_schlick(c, f0), e = fresnel_dielectric(c, kAirIor, kWaterIor);
    max_diff = std::max(max_diff, std::abs(s - e));
    EXPECT_GE(s, prev_s - 1e-12);
    EXPECT_GE(e, prev_e - 1e-12);
    prev_s = s;
    prev_e = e;
  }
  EXPECT_LT(max_diff, 0.065);
  EXPECT_GT(max_diff, 1e-3);  // they are different formulas
}

TEST(OpticsTest, ExactFresnelAtBrewsterAngleHasNoPPolarisedPart) {
  // At Brewster's angle atan(n2/n1) Rp = 0, so F = Rs/2, with Rs from the
  // sine form of the Fresnel equations, sin^2(ti - tt) / sin^2(ti + tt).
  const double tb = std::atan(kWaterIor / kAirIor);
  const double tt = *snell_angle(tb, kAirIor, kWaterIor);
  const double rs = std::pow(std::sin(tb - tt) / std::sin(tb + tt), 2.0);
  EXPECT_NEAR(fresnel_dielectric(std::cos(tb), kAirIor, kWaterIor), 0.5 * rs, 1e-12);
  EXPECT_NEAR(tb + tt, kPi / 2, 1e-12);  // reflected and refracted rays are perpendicular
}

TEST(OpticsTest, SnellAnglesMatchClosedForm) {
  for (double d : {0.0, 10.0, 30.0, 45.0, 60.0, 89.0}) {
    const auto t = snell_angle(deg(d), kAirIor, kWaterIor);
    ASSERT_TRUE(t.has_value()) << d;
    EXPECT_NEAR(std::sin(*t) * kWaterIor, std::sin(deg(d)) * kAirIor, 1e-12) << d;
  }
  EXPECT_NEAR(*snell_angle(deg(45.0), kAirIor, kWaterIor), std::asin(std::sin(deg(45.0)) / 1.333), 1e-12);
}

TEST(OpticsTest, RefractVectorObeysSnell) {
  const glm::dvec3 n(0, 1, 0);
  for (double d : {0.0, 20.0, 50.0, 80.0}) {
    const glm::dvec3 i(std::sin(deg(d)), -std::cos(deg(d)), 0);
    const auto t = refract(i, n, kAirIor / kWaterIor);
    ASSERT_TRUE(t.has_value());
    EXPECT_NEAR(glm::length(*t), 1.0, 1e-12);
    const double theta_t = std::atan2(t->x, -t->y);
    EXPECT_NEAR(theta_t, *snell_angle(deg(d), kAirIor, kWaterIor), 1e-12) << d;
  }
}

TEST(OpticsTest, TotalInternalReflectionBeyondTheCriticalAngleFromBelow) {
  const auto crit = critical_angle(kWaterIor, kAirIor);
  ASSERT_TRUE(crit.has_value());
  EXPECT_NEAR(*crit * 180.0 / kPi, 48.6, 0.05);  // asin(1/1.333) = 48.61 deg
  EXPECT_FALSE(critical_angle(kAirIor, kWaterIor).has_value());
  // Looking up from under the water (normal points down, toward the eye).
  const glm::dvec3 n(0, -1, 0);
  const double eta = kWaterIor / kAirIor;
  for (double d : {10.0, 30.0, 48.0}) {
    const glm::dvec3 i(std::sin(deg(d)), std::cos(deg(d)), 0);
    EXPECT_TRUE(refract(i, n, eta).has_value()) << d;
    EXPECT_LT(fresnel_dielectric(std::cos(deg(d)), kWaterIor, kAirIor), 1.0) << d;
    EXPECT_TRUE(snell_angle(deg(d), kWaterIor, kAirIor).has_value()) << d;
  }
  for (double d : {49.0, 60.0, 85.0}) {
    const glm::dvec3 i(std::sin(deg(d)), std::cos(deg(d)), 0);
    EXPECT_FALSE(refract(i, n, eta).has_value()) << d;
    EXPECT_EQ(fresnel_dielectric(std::cos(deg(d)), kWaterIor, kAirIor), 1.0) << d;
    EXPECT_EQ(fresnel_schlick_tir(std::cos(deg(d)), kWaterIor, kAirIor), 1.0) << d;
    EXPECT_FALSE(snell_angle(deg(d), kWaterIor, kAirIor).has_value()) << d;
  }
  // Just below the critical angle the exact reflectance climbs steeply to 1.
  EXPECT_GT(fresnel_dielectric(std::cos(*crit - 1e-4), kWaterIor, kAirIor), 0.9);
}

TEST(OpticsTest, ReflectMirrorsAboutTheNormal) {
  const glm::dvec3 n(0, 1, 0);
  const glm::dvec3 i = glm::normalize(glm::dvec3(1, -2, 0.5));
  const glm::dvec3 r = reflect(i, n);
  EXPECT_NEAR(r.x, i.x, 1e-15);
  EXPECT_NEAR(r.y, -i.y, 1e-15);
  EXPECT_NEAR(r.z, i.z, 1e-15);
  EXPECT_NEAR(glm::length(r), 1.0, 1e-12);
}

}  // namespace
}  // namespace marea::optics
