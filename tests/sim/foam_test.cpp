// Foam on the CPU (marea/foam.hpp), without a GL context: the step factors
// against the closed form of dfoam/dt = -foam / tau + rate c, frame-rate
// independence of the decay, the coverage ramp, saturation at 1, the summed
// Jacobian of several cascades, and the validation of FoamDesc. The GPU twin
// and the cpu_upload path are held to an independent reference in
// tests/gl/ocean_simulation_gl_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "marea/foam.hpp"

namespace {

using marea::FoamDesc;

TEST(Foam, StepIsTheExactDecayAndTheRateTimesDt) {
  const FoamDesc fd{.decay_s = 2.0, .rate_per_s = 3.0};
  const marea::FoamStep s = marea::foam_step(fd, 0.5);
  EXPECT_FLOAT_EQ(s.decay, static_cast<float>(std::exp(-0.25)));
  EXPECT_FLOAT_EQ(s.gain, 1.5f);
  const marea::FoamStep none = marea::foam_step(fd, 0.0);
  EXPECT_EQ(none.decay, 1.0f);
  EXPECT_EQ(none.gain, 0.0f);
}

TEST(Foam, DecayDoesNotDependOnTheFrameRate) {
  // Foam left alone (coverage 0) decays as exp(-t / tau) whatever the steps.
  const FoamDesc fd{.decay_s = 1.5};
  const std::vector<float> calm(1, 10.0f);  // J_sum far above the threshold
  for (int steps : {1, 4, 60}) {
    std::vector<float> foam(1, 0.8f);
    for (int k = 0; k < steps; ++k) marea::integrate_foam(foam, calm, fd, marea::foam_step(fd, 1.2 / steps));
    EXPECT_NEAR(foam[0], 0.8 * std::exp(-1.2 / 1.5), 1e-5) << steps << " steps";
  }
}

TEST(Foam, CoverageRampsOverTheSoftnessBelowTheThreshold) {
  const FoamDesc fd{.jacobian_threshold = 0.5, .softness = 0.25, .rate_per_s = 1.0};
  const marea::FoamStep step = marea::foam_step(fd, 0.1);  // gain 0.1, from no foam
  const std::vector<float> j = {0.9f, 0.5f, 0.375f, 0.25f, -2.0f};
  std::vector<float> foam(j.size(), 0.0f);
  marea::integrate_foam(foam, j, fd, step);
  EXPECT_EQ(foam[0], 0.0f);           // above the threshold
  EXPECT_EQ(foam[1], 0.0f);           // at it
  EXPECT_NEAR(foam[2], 0.05f, 1e-6);  // half way down the ramp
  EXPECT_NEAR(foam[3], 0.1f, 1e-6);   // full coverage
  EXPECT_NEAR(foam[4], 0.1f, 1e-6);   // folded: still full coverage, no more
}

TEST(Foam, BuildsTowardRateTimesTauAndNeverPassesOne) {
  // Full coverage: foam -> rate tau (1 - e^(-t/tau)) for small steps; capped at 1.
  const FoamDesc fd{.decay_s = 2.0, .rate_per_s = 0.2};
  const std::vector<float> breaking(1, -1.0f);
  std::vector<float> foam(1, 0.0f);
  const double dt = 1.0 / 240;
  for (int k = 0; k < 240 * 3; ++k) marea::integrate_foam(foam, breaking, fd, marea::foam_step(fd, dt));
  EXPECT_NEAR(foam[0], 0.2 * 2.0 * (1 - std::exp(-3.0 / 2.0)), 2e-3);
  const FoamDesc strong{.rate_per_s = 50.0};
  for (int k = 0; k < 20; ++k) marea::integrate_foam(foam, breaking, strong, marea::foam_step(strong, 0.25));
  EXPECT_EQ(foam[0], 1.0f);
}

// The window (marea::FoamWindow): state texel i holds world texel
// i0 + ((i - i0) mod n); J_sum there samples every other cascade at that
// world point (recomputed here in double), its own cascade at the texel.
TEST(Foam, WindowSamplesTheTrueWorldPointsAroundTheEye) {
  EXPECT_EQ(marea::foam_window_index(0, 5, 32), 5);
  EXPECT_EQ(marea::foam_window_index(-16, 5, 32), 5);
  EXPECT_EQ(marea::foam_window_index(-16, 20, 32), -12);
  EXPECT_EQ(marea::foam_window_index(100, 3, 32), 131);   // 100 + (3 - 100) mod 32 = 100 + 31
  const marea::FoamWindow w = marea::foam_window_around(1000.2, -50.0, 2.0, 32);
  EXPECT_EQ(w.i0, 500 - 16);
  EXPECT_EQ(w.j0, -25 - 16);
  marea::Logger quiet;
  auto ocean = marea::Ocean::create({.spectrum = {.wind_speed_mps = 14},
                                     .resolution = 32,
                                     .cascade_count = 3,
                                     .patch_sizes_m = {250.0, 61.0, 17.0},
                                     .seed = 5},
                                    quiet);
  ASSERT_TRUE(ocean.ok()) << ocean.error().message;
  ocean->update(3.0);
  const int c = 1;
  const double L = ocean->band(c).patch_size_m, h = L / 32;
  const marea::FoamWindow far = marea::foam_window_around(123456.7, -98765.4, h, 32);
  std::vector<float> sum;
  marea::summed_jacobian(*ocean, c, sum, far);
  for (auto [i, j] : {std::pair{7, 19}, std::pair{0, 0}, std::pair{31, 2}}) {
    const long long I = marea::foam_window_index(far.i0, i, 32), J = marea::foam_window_index(far.j0, j, 32);
    double ref = 1;
    for (int c2 = 0; c2 < 3; ++c2) {
      const auto& Jc = ocean->fields(c2).jacobian;
      auto at = [&](long long px, long long py) {
        return double(Jc[size_t(((py % 32) + 32) % 32) * 32 + size_t(((px % 32) + 32) % 32)]);
      };
      if (c2 == c) {
        ref += at(i, j) - 1;
        continue;
      }
      const double L2 = ocean->band(c2).patch_size_m;
      const double x = double(I) * h / L2 * 32, y = double(J) * h / L2 * 32;
      const double fx = x - std::floor(x), fy = y - std::floor(y);
      const auto x0 = static_cast<long long>(std::floor(x)), y0 = static_cast<long long>(std::floor(y));
      ref += (at(x0, y0) * (1 - fx) + at(x0 + 1, y0) * fx) * (1 - fy) +
             (at(x0, y0 + 1) * (1 - fx) + at(x0 + 1, y0 + 1) * fx) * fy - 1;
    }
    EXPECT_NEAR(sum[size_t(j) * 32 + size_t(i)], ref, 2e-4) << "texel " << i << ", " << j;
  }
  // Far away the window sees another part of the longer cascade than the tile at the origin.
  std::vector<float> origin;
  marea::summed_jacobian(*ocean, c, origin);
  double diff = 0;
  for (size_t k = 0; k < sum.size(); ++k) diff = std::max(diff, double(std::abs(sum[k] - origin[k])));
  EXPECT_GT(diff, 1e-3);
}

TEST(Foam, ScrollClearsOnlyTheTexelsThatNowHoldAnotherPlace) {
  const int n = 8;
  std::vector<float> foam(n * n, 1.0f);
  marea::scroll_foam(foam, n, {0, 0}, {0, 0});
  for (float f : foam) EXPECT_EQ(f, 1.0f);
  // Two texels east: state columns 0 and 1 now hold world columns 8 and 9.
  marea::scroll_foam(foam, n, {0, 0}, {2, 0});
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) EXPECT_EQ(foam[size_t(y * n + x)], x < 2 ? 0.0f : 1.0f) << x << ", " << y;
  // A jump past the window: everything restarts.
  marea::scroll_foam(foam, n, {2, 0}, {2, 100});
  for (float f : foam) EXPECT_EQ(f, 0.0f);
}

TEST(Foam, SummedJacobianAddsEveryCascadesDeviationFromOne) {
  marea::Logger quiet;
  auto ocean = marea::Ocean::create({.spectrum = {.wind_speed_mps = 14},
                                     .resolution = 32,
                                     .cascade_count = 3,
                                     .patch_sizes_m = {250.0, 61.0, 17.0},
                                     .seed = 5},
                                    quiet);
  ASSERT_TRUE(ocean.ok()) << ocean.error().message;
  ocean->update(3.0);
  const size_t nn = 32 * 32;
  std::vector<float> sum;
  // One cascade alone: J_sum is its own J.
  auto single = marea::Ocean::create({.resolution = 32, .cascade_count = 1, .seed = 5}, quiet);
  ASSERT_TRUE(single.ok());
  single->update(3.0);
  marea::summed_jacobian(*single, 0, sum);
  ASSERT_EQ(sum.size(), nn);
  for (size_t i = 0; i < nn; ++i) ASSERT_NEAR(sum[i], single->fields(0).jacobian[i], 1e-6f) << i;
  for (int c = 0; c < 3; ++c) {
    marea::summed_jacobian(*ocean, c, sum);
    ASSERT_EQ(sum.size(), nn);
    // Rest position 0 is texel (0, 0) of every cascade: no resampling there.
    double expected = 1;
    for (int c2 = 0; c2 < 3; ++c2) expected += double(ocean->fields(c2).jacobian[0]) - 1.0;
    EXPECT_NEAR(sum[0], expected, 1e-5) << "cascade " << c;
    // Elsewhere: every other cascade's J, bilinear at this texel's world
    // position, recomputed here in double.
    const int i = 7, j = 19;
    const double L = ocean->band(c).patch_size_m;
    double ref = 1;
    for (int c2 = 0; c2 < 3; ++c2) {
      const double L2 = ocean->band(c2).patch_size_m;
      const double x = i * L / L2, y = j * L / L2;
      const double fx = x - std::floor(x), fy = y - std::floor(y);
      const int x0 = static_cast<int>(std::floor(x)) % 32, y0 = static_cast<int>(std::floor(y)) % 32;
      const int x1 = (x0 + 1) % 32, y1 = (y0 + 1) % 32;
      const auto& J = ocean->fields(c2).jacobian;
      auto at = [&](int px, int py) { return double(J[size_t(py) * 32 + size_t(px)]); };
      ref += (at(x0, y0) * (1 - fx) + at(x1, y0) * fx) * (1 - fy) + (at(x0, y1) * (1 - fx) + at(x1, y1) * fx) * fy - 1;
    }
    EXPECT_NEAR(sum[size_t(j) * 32 + size_t(i)], ref, 1e-4) << "cascade " << c;
  }
}

TEST(Foam, ValidationReplacesEachBadFieldByItsDefaultAndSaysSo) {
  std::vector<std::string> ids, messages;
  marea::Logger log{[&](const marea::LogMessage& m) {
    ids.emplace_back(m.id);
    messages.emplace_back(m.text);
  }};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const FoamDesc good{.decay_s = 1.0, .jacobian_threshold = -0.2, .softness = 0.1, .rate_per_s = 0.0, .max_step_s = 1};
  const FoamDesc kept = marea::validated_foam(good, log);
  EXPECT_TRUE(ids.empty());
  EXPECT_EQ(kept.decay_s, 1.0);
  EXPECT_EQ(kept.jacobian_threshold, -0.2);
  EXPECT_EQ(kept.rate_per_s, 0.0);
  const FoamDesc bad{.decay_s = 0, .jacobian_threshold = 11, .softness = nan, .rate_per_s = -1, .max_step_s = -0.5};
  const FoamDesc fixed = marea::validated_foam(bad, log);
  const FoamDesc def;
  EXPECT_EQ(fixed.decay_s, def.decay_s);
  EXPECT_EQ(fixed.jacobian_threshold, def.jacobian_threshold);
  EXPECT_EQ(fixed.softness, def.softness);
  EXPECT_EQ(fixed.rate_per_s, def.rate_per_s);
  EXPECT_EQ(fixed.max_step_s, def.max_step_s);
  ASSERT_EQ(ids.size(), 5u);
  for (const std::string& id : ids) EXPECT_EQ(id, "ocean.bad_foam");
  EXPECT_NE(messages[0].find("decay_s"), std::string::npos) << messages[0];
  EXPECT_NE(messages[4].find("max_step_s"), std::string::npos) << messages[4];
}

}  // namespace
