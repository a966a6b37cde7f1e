// Whitecap coverage of the one foam state (marea/foam.hpp) against Monahan &
// O'Muircheartaigh (1980), W = 3.84e-6 U^3.41, at winds that were never
// used to calibrate: the rule's one threshold (kWhitecapJacobianThreshold)
// was set once at U10 = 10 m/s. The sea at each wind is
// sea_preset_for_wind(U) at the rendering default (256^2 x 4 cascades,
// seed 7), integrated from rest in 0.25 s steps (a headless render's);
// coverage is the mean of the state over its tile (189 m square) and over
// 35 s after a 15 s spin-up (4 tau of foam memory). Also: the mean does not
// depend on the step (a 0.25 s render vs a 20 Hz viewer), and the sea
// presets set no foam parameters of their own.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <span>
#include <vector>

#include "marea/foam.hpp"
#include "marea/ocean_presets.hpp"

namespace {

struct Measured {
  double coverage = 0;  // mean over time of whitecap_coverage
  double tile_m = 0;    // side of the foam state's tile
};

// The foam state of sea_preset_for_wind(u) stepped by dt from t = 0 to
// t_end; coverage averaged over the steps from t_from.
Measured measure(double u10, double dt, double t_from, double t_end) {
  const marea::SeaPreset sea = marea::sea_preset_for_wind(u10);
  marea::OceanDesc d = sea.ocean_desc(256, 4, 7);
  d.threads = 2;
  auto ocean = marea::Ocean::create(d);
  EXPECT_TRUE(ocean.ok());
  if (!ocean.ok()) return {};
  std::vector<double> patch;
  for (int c = 0; c < ocean->cascade_count(); ++c) patch.push_back(ocean->band(c).patch_size_m);
  const int fc = marea::foam_state_cascade(patch, d.resolution);
  const marea::FoamDesc fd = sea.foam_desc();
  std::vector<float> foam(static_cast<size_t>(d.resolution) * static_cast<size_t>(d.resolution), 0.0f), j;
  double sum = 0;
  int samples = 0;
  const int steps = static_cast<int>(t_end / dt + 0.5);
  for (int k = 0; k <= steps; ++k) {
    const double t = k * dt;
    ocean->update(t);
    marea::summed_jacobian(*ocean, fc, j);
    marea::integrate_foam(foam, j, fd, marea::foam_step(fd, k == 0 ? 0.0 : dt));
    if (t >= t_from - 1e-9) {
      sum += marea::whitecap_coverage(foam);
      ++samples;
    }
  }
  return {sum / samples, patch[static_cast<size_t>(fc)]};
}

class WhitecapCoverage : public ::testing::TestWithParam<double> {};

// Within a factor of 1.5 of Monahan at each wind (calibrated at 10 m/s only).
TEST_P(WhitecapCoverage, FollowsMonahanWithinAFactorOfOnePointFive) {
  const double u = GetParam();
  const Measured m = measure(u, 0.25, 15.0, 50.0);
  const double w = marea::whitecap_fraction_monahan(u);
  std::printf("U10 %4.1f m/s: whitecap coverage %.5f over a %.0f m tile, Monahan %.5f, ratio %.2f\n", u, m.coverage,
              m.tile_m, w, m.coverage / w);
  EXPECT_GT(m.coverage, w / 1.5) << "U10 = " << u;
  EXPECT_LT(m.coverage, w * 1.5) << "U10 = " << u;
}

INSTANTIATE_TEST_SUITE_P(NotTheCalibrationWind, WhitecapCoverage, ::testing::Values(6.0, 7.5, 9.0, 14.0, 18.0, 20.0),
                         [](const ::testing::TestParamInfo<double>& i) {
                           return "U" + std::to_string(static_cast<int>(i.param * 10));
                         });

// The calibration itself, so a change to the sea or the rule that moves it shows here first.
TEST(WhitecapCoverageCalibration, TenMetresPerSecondIsMonahansWithinTenPercent) {
  const Measured m = measure(10.0, 0.25, 15.0, 50.0);
  const double w = marea::whitecap_fraction_monahan(10.0);
  std::printf("calibration U10 10 m/s: %.5f vs Monahan %.5f (ratio %.2f)\n", m.coverage, w, m.coverage / w);
  EXPECT_NEAR(m.coverage / w, 1.0, 0.1);
}

// The mean coverage is the same for a headless render's 0.25 s steps and a
// viewer's 20 Hz frames (a thresholded share of texels would differ ~3x).
TEST(WhitecapCoverageCalibration, MeanCoverageDoesNotDependOnTheStep) {
  const Measured coarse = measure(14.0, 0.25, 10.0, 25.0);
  const Measured fine = measure(14.0, 0.05, 10.0, 25.0);
  std::printf("U10 14 m/s, 10-25 s: coverage %.5f with 0.25 s steps, %.5f with 0.05 s\n", coarse.coverage,
              fine.coverage);
  ASSERT_GT(fine.coverage, 0.0);
  EXPECT_NEAR(coarse.coverage / fine.coverage, 1.0, 0.1);
}

TEST(WhitecapCoverageCalibration, PresetsSetNoFoamParametersOfTheirOwn) {
  const marea::FoamDesc rule;
  EXPECT_EQ(rule.jacobian_threshold, marea::kWhitecapJacobianThreshold);
  EXPECT_EQ(rule.decay_s, marea::kWhitecapDecaySaltS);
  for (const marea::SeaPreset& p : marea::sea_presets()) {
    SCOPED_TRACE(p.name);
    EXPECT_FALSE(p.foam_jacobian_threshold.has_value());
    EXPECT_FALSE(p.foam_decay_s.has_value());
    EXPECT_EQ(p.foam_desc().jacobian_threshold, rule.jacobian_threshold);
    EXPECT_EQ(p.foam_desc().decay_s, rule.decay_s);
  }
  // A user override on a copy is honoured.
  marea::SeaPreset custom = marea::sea_preset(marea::SeaPresetId::beaufort6);
  custom.foam_jacobian_threshold = 0.3;
  EXPECT_EQ(custom.foam_desc().jacobian_threshold, 0.3);
  EXPECT_EQ(custom.foam_desc().decay_s, rule.decay_s);
}

TEST(WhitecapCoverageCalibration, SeaForWindInterpolatesThePresets) {
  const marea::SeaPreset& b4 = marea::sea_preset(marea::SeaPresetId::beaufort4);
  const marea::SeaPreset& b6 = marea::sea_preset(marea::SeaPresetId::beaufort6);
  const marea::SeaPreset& b8 = marea::sea_preset(marea::SeaPresetId::beaufort8);
  for (const marea::SeaPreset* p : {&b4, &b6, &b8}) {
    const marea::SeaPreset s = marea::sea_preset_for_wind(p->wind_speed_mps);
    EXPECT_DOUBLE_EQ(s.fetch_km, p->fetch_km);
    EXPECT_DOUBLE_EQ(s.choppiness, p->choppiness);
  }
  const marea::SeaPreset mid = marea::sea_preset_for_wind(0.5 * (b6.wind_speed_mps + b8.wind_speed_mps));
  EXPECT_DOUBLE_EQ(mid.fetch_km, 0.5 * (b6.fetch_km + b8.fetch_km));
  EXPECT_DOUBLE_EQ(marea::sea_preset_for_wind(3.0).fetch_km, b4.fetch_km);  // held below beaufort4
  EXPECT_DOUBLE_EQ(marea::sea_preset_for_wind(30.0).choppiness, b8.choppiness);
  EXPECT_DOUBLE_EQ(marea::sea_preset_for_wind(std::nan("")).wind_speed_mps, 0.1);
}

TEST(WhitecapCoverageCalibration, FoamStateCascadeIsTheCoarsestFineEnough) {
  const std::vector<double> patch = {1000.0, 188.9, 35.7, 6.74};
  EXPECT_EQ(marea::foam_state_cascade(patch, 256), 1);  // 0.74 m texels
  EXPECT_EQ(marea::foam_state_cascade(patch, 1024), 0);  // 0.98 m texels: the 1000 m tile
  EXPECT_EQ(marea::foam_state_cascade(patch, 64), 2);    // 189 / 64 = 2.95 m > 1.5 m
  EXPECT_EQ(marea::foam_state_cascade(std::span(patch).first(1), 64), 0);  // none fine enough: the finest
  EXPECT_EQ(marea::foam_state_cascade({}, 256), 0);
  const std::vector<float> half = {0.0f, 1.0f, 0.5f, 0.5f};
  EXPECT_DOUBLE_EQ(marea::whitecap_coverage(half), 0.5);
  EXPECT_EQ(marea::whitecap_coverage({}), 0.0);
}

}  // namespace
