// Cheaper and honest queries: the height-only query agrees with the full
// one; max_cascades sums only the longest bands (measured by the height
// variance against the cascades' own fields); span mismatches are errors
// that write nothing; without velocity fields velocities are NaN, said once.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "marea/ocean.hpp"

namespace {

marea::Ocean make_ocean(bool velocity, const marea::Logger& log = {}) {
  marea::OceanDesc d;
  d.spectrum = {.type = marea::SpectrumType::jonswap, .wind_speed_mps = 14, .fetch_km = 200};
  d.resolution = 64;
  d.cascade_count = 3;
  d.choppiness = 1.0;
  d.velocity = velocity;
  d.threads = 1;
  auto o = marea::Ocean::create(d, log);
  EXPECT_TRUE(o.ok());
  o->update(12.5);
  return std::move(*o);
}

std::vector<marea::QueryPoint> random_points(size_t n, double side_m, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-side_m / 2, side_m / 2);
  std::vector<marea::QueryPoint> p(n);
  for (auto& q : p) q = {u(rng), u(rng)};
  return p;
}

double variance(const std::vector<double>& v) {
  double s = 0, s2 = 0;
  for (double x : v) {
    s += x;
    s2 += x * x;
  }
  const double n = static_cast<double>(v.size());
  return s2 / n - (s / n) * (s / n);
}

TEST(QueryOptions, HeightOnlyAgreesWithTheFullQuery) {
  const marea::Ocean o = make_ocean(true);
  const auto pts = random_points(3000, 400.0, 1);
  double worst = 0;
  for (const auto& p : pts) {
    const double full = o.query(p.x_m, p.z_m).height_m;
    worst = std::max(worst, std::abs(o.query_height(p.x_m, p.z_m) - full));
  }
  std::printf("[ measure  ] height-only vs full query: max |dh| %.3g m over %zu points\n", worst, pts.size());
  // The looser tolerance (1e-4 m of horizontal error) moves the height by at
  // most that times the slope.
  EXPECT_LT(worst, 2e-4);
  // With one tight tolerance for both it is the same surface.
  marea::QueryOptions tight = marea::kHeightQueryDefaults;
  tight.tolerance_m = 1e-9;
  for (size_t i = 0; i < 200; ++i)
    EXPECT_NEAR(o.query_height(pts[i].x_m, pts[i].z_m, tight), o.query(pts[i].x_m, pts[i].z_m, tight).height_m,
                1e-8);
}

TEST(QueryOptions, MaxCascadesSumsOnlyTheLongestBands) {
  const marea::Ocean o = make_ocean(false);
  // Var of the height over many points, against the cascades' own fields:
  // summing the first k cascades gives the sum of their variances.
  auto field_variance = [&](int c) {
    const auto& h = o.fields(c).height;
    return variance(std::vector<double>(h.begin(), h.end()));
  };
  // Points spread over the largest patch, so every cascade is sampled evenly.
  const auto pts = random_points(6000, o.band(0).patch_size_m, 2);
  double expected = 0;
  for (int k = 1; k <= o.cascade_count(); ++k) {
    expected += field_variance(k - 1);
    marea::QueryOptions q = marea::kHeightQueryDefaults;
    q.max_cascades = k;
    std::vector<double> h(pts.size());
    ASSERT_TRUE(o.query_heights(pts, h, q).ok());
    const double measured = variance(h);
    std::printf("[ measure  ] max_cascades %d: Var(h) %.4g m^2, sum of the cascades' field variances %.4g\n", k,
                measured, expected);
    EXPECT_NEAR(measured / expected, 1.0, 0.05) << k;  // all cascades at k = 1 would be 1.13
  }
  // Out-of-range options are clamped, not undefined: 0 cascades means 1.
  marea::QueryOptions zero = marea::kHeightQueryDefaults;
  zero.max_cascades = 0;
  marea::QueryOptions one = marea::kHeightQueryDefaults;
  one.max_cascades = 1;
  EXPECT_EQ(o.query_height(3.0, 4.0, zero), o.query_height(3.0, 4.0, one));
  marea::QueryOptions bad_tol;
  bad_tol.tolerance_m = std::nan("");
  EXPECT_TRUE(std::isfinite(o.query(3.0, 4.0, bad_tol).height_m));
}

TEST(QueryOptions, SpanMismatchIsAnErrorAndWritesNothing) {
  std::vector<std::string> ids;
  const marea::Ocean o = make_ocean(true, marea::Logger([&](const marea::LogMessage& m) {
    if (m.level >= marea::LogLevel::warning) ids.emplace_back(m.id);
  }));
  const auto pts = random_points(3, 50.0, 3);
  std::vector<marea::SurfaceSample> out(2);
  out[0].height_m = 123.0;
  auto r = o.query(pts, out);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().id, "ocean.bad_span");
  EXPECT_NE(r.error().message.find("2 outputs for 3 points"), std::string::npos) << r.error().message;
  EXPECT_EQ(out[0].height_m, 123.0) << "nothing may be written on a mismatch";
  std::vector<double> heights(4, -7.0);
  r = o.query_heights(pts, heights);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().id, "ocean.bad_span");
  EXPECT_EQ(heights[0], -7.0);
  EXPECT_EQ(ids, (std::vector<std::string>{"ocean.bad_span", "ocean.bad_span"}));
  // Matching spans work and agree with the single queries.
  heights.resize(3);
  ASSERT_TRUE(o.query_heights(pts, heights).ok());
  for (size_t i = 0; i < 3; ++i) EXPECT_EQ(heights[i], o.query_height(pts[i].x_m, pts[i].z_m));
}

TEST(QueryOptions, WithoutVelocityFieldsVelocitiesAreNaNAndSaidOnce) {
  std::vector<std::string> ids;
  const marea::Ocean o = make_ocean(false, marea::Logger([&](const marea::LogMessage& m) {
    if (m.level >= marea::LogLevel::warning) ids.emplace_back(m.id);
  }));
  const marea::SurfaceSample a = o.query(1.0, 2.0), b = o.query(5.0, -3.0);
  for (const auto& s : {a, b}) {
    EXPECT_TRUE(std::isnan(s.velocity_mps[0]) && std::isnan(s.velocity_mps[1]) && std::isnan(s.velocity_mps[2]));
    EXPECT_TRUE(std::isnan(s.height_rate_mps));
    EXPECT_TRUE(std::isfinite(s.height_m));
  }
  EXPECT_EQ(ids, std::vector<std::string>{"ocean.no_velocity"});
  // With velocity fields they are finite and not all zero.
  const marea::Ocean v = make_ocean(true);
  const marea::SurfaceSample s = v.query(1.0, 2.0);
  EXPECT_TRUE(std::isfinite(s.velocity_mps[1]) && std::isfinite(s.height_rate_mps));
  EXPECT_GT(std::abs(s.velocity_mps[0]) + std::abs(s.velocity_mps[1]) + std::abs(s.velocity_mps[2]), 1e-4);
}

}  // namespace
