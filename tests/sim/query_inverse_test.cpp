// The query inverts x = x0 + D(x0) by Newton's method. Checked against
// brute-force measurements, not the code's formulas: the Jacobian it reports
// equals 1 / det(d x0 / d x) measured by central differences of the rest
// positions it finds, and Newton converges quadratically (a few iterations
// per query; a wrong 2x2 inverse or a step not divided by the determinant
// degrades it to linear convergence and many more iterations).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "marea/ocean.hpp"

namespace {

// A steep sea whose waves are all resolved by many texels (Phillips damped
// by exp(-k^2 l^2), l = 2.5 m: e^-4 at 7.9 m wavelength; texels of 1.6 m),
// so that the bicubic surface and its sampled gradients agree closely and
// finite differences can judge J.
marea::Ocean make_ocean(double choppiness) {
  const marea::OceanDesc d{.spectrum = {.type = marea::SpectrumType::phillips,
                                        .wind_speed_mps = 15,
                                        .phillips_amplitude = 5e-2,
                                        .small_wave_cutoff_m = 2.5},
                           .resolution = 64,
                           .cascade_count = 1,
                           .patch_sizes_m = {100.0},
                           .choppiness = choppiness,
                           .seed = 5};
  auto o = marea::Ocean::create(d, {});
  EXPECT_TRUE(o.ok());
  o->update(3.0);
  return std::move(*o);
}

TEST(OceanQueryInverse, JacobianIsTheAreaRatioOfTheInverseMap) {
  const marea::Ocean o = make_ocean(1.0);
  constexpr double h = 0.02;  // m; the surface's shortest waves here are ~1 m
  double sum_sq = 0, sum_sq_shear = 0;
  int n = 0;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) {
      const double x = 7.3 * i + 0.37, z = 6.1 * j - 3.1;
      const marea::SurfaceSample s = o.query(x, z);
      if (s.jacobian < 0.3) continue;  // near folds the inverse map is ill-conditioned
      const marea::SurfaceSample px = o.query(x + h, z), mx = o.query(x - h, z);
      const marea::SurfaceSample pz = o.query(x, z + h), mz = o.query(x, z - h);
      // d x0 / d x by central differences of the rest positions.
      const double a = (px.rest_x_m - mx.rest_x_m) / (2 * h), b = (pz.rest_x_m - mz.rest_x_m) / (2 * h);
      const double c = (px.rest_z_m - mx.rest_z_m) / (2 * h), d = (pz.rest_z_m - mz.rest_z_m) / (2 * h);
      const double j_measured = 1.0 / (a * d - b * c);
      sum_sq += (s.jacobian - j_measured) * (s.jacobian - j_measured);
      // The shear part of J, b c, sets the scale a sign error in it would have.
      sum_sq_shear += 4 * (b * c) * (b * c) * j_measured * j_measured * j_measured * j_measured;
      ++n;
    }
  ASSERT_GT(n, 300);
  const double rms = std::sqrt(sum_sq / n), rms_shear = std::sqrt(sum_sq_shear / n);
  std::printf("  J: RMS(query - finite differences) = %.2e over %d points; shear term RMS %.2e\n", rms, n, rms_shear);
  EXPECT_LT(rms, 0.01);
  EXPECT_LT(rms, 0.3 * rms_shear) << "the check must be finer than the shear term it guards";
}

TEST(OceanQueryInverse, NewtonConvergesQuadratically) {
  const marea::Ocean o = make_ocean(1.0);
  int total = 0, worst = 0, n = 0;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 30; ++j) {
      const marea::SurfaceSample s = o.query(4.9 * i + 0.11, 5.3 * j - 0.7);
      EXPECT_LT(s.residual_m, 1e-6);
      total += s.iterations;
      worst = std::max(worst, s.iterations);
      ++n;
    }
  const double mean = static_cast<double>(total) / n;
  std::printf("  Newton: %.2f iterations per query on average, %d at most (%d queries)\n", mean, worst, n);
  // Quadratic convergence from x0 = x (an initial error of |D| ~ 1 m to
  // 1e-6 m): 1 m -> ~1e-1 -> 1e-2 -> 1e-4 -> 1e-8 takes ~3-4 steps.
  EXPECT_LT(mean, 5.0);  // measured 3.7; a wrong 2x2 inverse: 11.5
  EXPECT_LE(worst, 10);  // measured 6; the budget is 32
}

}  // namespace
