// Dispersion relation: limits, the analytic group velocity against a
// numerical derivative, the inverse, and the gravity-capillary minimum.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "marea/spectrum.hpp"

namespace {

using marea::dispersion_group_velocity;
using marea::dispersion_k;
using marea::dispersion_omega;
using marea::dispersion_phase_speed;
using marea::kGravity;
constexpr double kPi = std::numbers::pi;

TEST(Dispersion, DeepWaterLimitIsOmegaSquaredEqualsGk) {
  // k d >= 20: tanh(k d) = 1 to 1e-17, so omega^2 = g k.
  for (double k : {0.02, 0.1, 1.0, 10.0}) {
    const double w = dispersion_omega(k, 1000.0);
    EXPECT_NEAR(w * w / (kGravity * k), 1.0, 1e-12) << "k = " << k;
    // Deep water: c_g = c / 2.
    EXPECT_NEAR(dispersion_group_velocity(k, 1000.0) / (0.5 * w / k), 1.0, 1e-12) << "k = " << k;
  }
}

TEST(Dispersion, ShallowWaterLimitIsNonDispersive) {
  // k d = 1e-3: omega = k sqrt(g d) (1 - (kd)^2/6 + ...), relative error 1.7e-7.
  for (double d : {0.5, 5.0, 50.0}) {
    const double k = 1e-3 / d;
    const double c0 = std::sqrt(kGravity * d);
    EXPECT_NEAR(dispersion_omega(k, d) / (k * c0), 1.0, 1e-6) << "d = " << d;
    EXPECT_NEAR(dispersion_group_velocity(k, d) / c0, 1.0, 1e-6) << "d = " << d;
  }
}

TEST(Dispersion, SafeForHugeKdAndTinyK) {
  // tanh saturates: k d = 1.1e7 must give the deep-water value, not NaN.
  const double w = dispersion_omega(1000.0, 11000.0, true);
  EXPECT_TRUE(std::isfinite(w));
  EXPECT_TRUE(std::isfinite(dispersion_group_velocity(1000.0, 11000.0, true)));
  EXPECT_NEAR(dispersion_group_velocity(1e4, 11000.0), 0.5 * std::sqrt(kGravity / 1e4), 1e-12);
  // Tiny and zero k: the shallow-water limit sqrt(g d), finite.
  EXPECT_EQ(dispersion_omega(0.0, 10.0), 0.0);
  EXPECT_NEAR(dispersion_group_velocity(0.0, 10.0), std::sqrt(kGravity * 10.0), 1e-12);
  EXPECT_NEAR(dispersion_group_velocity(1e-15, 10.0), std::sqrt(kGravity * 10.0), 1e-9);
  EXPECT_NEAR(dispersion_phase_speed(1e-15, 10.0, true), std::sqrt(kGravity * 10.0), 1e-9);
  EXPECT_EQ(dispersion_k(0.0, 10.0), 0.0);
}

TEST(Dispersion, GroupVelocityEqualsNumericalDerivative) {
  // Central difference, step 1e-5 k: truncation ~1e-10, round-off ~1e-11.
  for (bool cap : {false, true})
    for (double d : {0.3, 3.0, 30.0, 3000.0})
      for (double k : {1e-3, 0.05, 0.7, 5.0, 60.0, 400.0, 3000.0}) {
        const double h = 1e-5 * k;
        const double numeric = (dispersion_omega(k + h, d, cap) - dispersion_omega(k - h, d, cap)) / (2 * h);
        EXPECT_NEAR(dispersion_group_velocity(k, d, cap) / numeric, 1.0, 1e-7)
            << "k = " << k << " d = " << d << " capillary = " << cap;
      }
}

TEST(Dispersion, InverseRoundTrips) {
  for (bool cap : {false, true})
    for (double d : {0.3, 3.0, 30.0, 3000.0})
      for (double w : {1e-3, 0.05, 0.5, 2.0, 10.0, 100.0, 3000.0}) {
        const double k = dispersion_k(w, d, cap);
        EXPECT_NEAR(dispersion_omega(k, d, cap) / w, 1.0, 1e-12) << "omega = " << w << " d = " << d << " cap " << cap;
      }
}

TEST(Dispersion, CapillaryMinimumPhaseSpeed) {
  // Gravity-capillary waves have a minimum phase speed
  // c_min = (4 g sigma / rho)^(1/4) ~ 0.23 m/s at lambda = 2 pi sqrt(sigma / (rho g)) ~ 1.7 cm
  // (Lamb 1932, sec. 267). Measure it by scanning k in deep water.
  double best_c = 1e9, best_k = 0;
  for (double k = 50.0; k < 1000.0; k *= 1.0001) {
    const double c = dispersion_phase_speed(k, 100.0, true);
    if (c < best_c) best_c = c, best_k = k;
  }
  const double lambda = 2 * kPi / best_k;
  EXPECT_NEAR(best_c, 0.23, 0.005);
  EXPECT_NEAR(lambda, 0.017, 0.0005);
  // At the minimum, group and phase speeds coincide.
  EXPECT_NEAR(dispersion_group_velocity(best_k, 100.0, true) / best_c, 1.0, 1e-3);
  // Without the capillary term, c = sqrt(g / k) keeps falling.
  EXPECT_LT(dispersion_phase_speed(1000.0, 100.0, false), 0.1);
}

TEST(Dispersion, IsTanhNotArctan) {
  // The thesis prints tan^-1(k d); at k d = 1 tanh gives 0.7616 g k, atan 0.7854 g k.
  const double w = dispersion_omega(1.0, 1.0);
  EXPECT_NEAR(w * w / kGravity, std::tanh(1.0), 1e-14);
}

}  // namespace
