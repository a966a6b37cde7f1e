// Wind gusts (marea/gusts.hpp), measured: determinism for a seed, other
// seeds differ, the patches drift at drift_ratio U along the wind (found by
// cross-correlating two snapshots), the mean and variance of the patch
// field against Campbell's theorem, its spatial autocorrelation against
// the blobs' own, the texture against point samples and Cox & Munk, the
// errors for bad input, and the scenario's "wind.gusts".
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "marea/azimuth.hpp"
#include "marea/gusts.hpp"
#include "marea/scenario.hpp"
#include "marea/spectrum.hpp"

namespace {

using marea::GustDesc;
using marea::GustField;
using marea::GustGrid;

GustField make(const GustDesc& d) {
  auto r = GustField::create(d);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
  return std::move(r).value();
}

// The patch channel (A) of a texture.
std::vector<double> patch_of(const GustField& g, const GustGrid& grid, double t) {
  std::vector<float> rgba;
  EXPECT_TRUE(g.fill_texture(grid, t, rgba).ok());
  std::vector<double> p(rgba.size() / 4);
  for (size_t k = 0; k < p.size(); ++k) p[k] = rgba[4 * k + 3];
  return p;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

TEST(Gusts, SameSeedSameGustsBitForBit) {
  const GustDesc d{.wind_speed_mps = 7, .wind_direction_deg = 30, .seed = 11};
  const GustField a = make(d), b = make(d);
  const GustGrid grid{.origin_m = {-100, 50}, .size_m = {300, 200}, .resolution = 64};
  std::vector<float> ta, tb;
  ASSERT_TRUE(a.fill_texture(grid, 12.5, ta).ok());
  ASSERT_TRUE(b.fill_texture(grid, 12.5, tb).ok());
  ASSERT_EQ(ta.size(), tb.size());
  EXPECT_EQ(ta, tb);
  for (double x : {-40.0, 3.0, 77.0}) EXPECT_EQ(a.factor(x, 9.0, 3.0), b.factor(x, 9.0, 3.0));
  // Something is there at all (not a trivially equal flat field).
  double peak = 0;
  for (size_t k = 0; k < ta.size(); k += 4) peak = std::max(peak, static_cast<double>(ta[k]));
  EXPECT_GT(peak, 1.1);
}

TEST(Gusts, OtherSeedsGiveOtherGusts) {
  const GustGrid grid{.origin_m = {0, 0}, .size_m = {800, 800}, .resolution = 128};
  const std::vector<double> p1 = patch_of(make({.seed = 1}), grid, 5.0);
  const std::vector<double> p2 = patch_of(make({.seed = 2}), grid, 5.0);
  // Independent fields: the mean square difference is about twice the variance.
  const double m1 = mean(p1), m2 = mean(p2);
  double diff2 = 0, var1 = 0;
  for (size_t k = 0; k < p1.size(); ++k) {
    diff2 += (p1[k] - p2[k]) * (p1[k] - p2[k]);
    var1 += (p1[k] - m1) * (p1[k] - m1);
  }
  EXPECT_GT(diff2 / var1, 1.0) << "seeds 1 and 2 look alike";
  EXPECT_GT(m2, 0.0);
}

// Displacement (metres along x, z) that best maps the snapshots a onto b:
// the peak of their cross-correlation (summed over the pairs) over integer
// texel shifts, refined on each axis through the peak and its neighbours.
using Snapshots = std::vector<std::pair<std::vector<double>, std::vector<double>>>;
std::array<double, 2> measured_shift(const Snapshots& pairs, int n, double texel, int search) {
  auto corr = [&](int sx, int sz) {
    double s = 0;
    for (const auto& [a, b] : pairs) {
      const double ma = mean(a), mb = mean(b);
      for (int j = search; j < n - search; ++j)
        for (int i = search; i < n - search; ++i)
          s += (a[static_cast<size_t>(j * n + i)] - ma) * (b[static_cast<size_t>((j + sz) * n + i + sx)] - mb);
    }
    return s;
  };
  int bx = 0, bz = 0;
  double best = -1e300;
  for (int sz = -search + 1; sz < search; ++sz)
    for (int sx = -search + 1; sx < search; ++sx) {
      const double c = corr(sx, sz);
      if (c > best) best = c, bx = sx, bz = sz;
    }
  // A parabola through the logarithms (the correlation of Gaussian blobs is
  // Gaussian near its peak, so this is exact for it).
  auto vertex = [](double cm, double c0, double cp) {
    const double lm = std::log(cm), l0 = std::log(c0), lp = std::log(cp);
    return 0.5 * (lm - lp) / (lm - 2 * l0 + lp);
  };
  const double fx = vertex(corr(bx - 1, bz), best, corr(bx + 1, bz));
  const double fz = vertex(corr(bx, bz - 1), best, corr(bx, bz + 1));
  return {(bx + fx) * texel, (bz + fz) * texel};
}

TEST(Gusts, PatchesDriftWithTheWindAtTheDocumentedSpeed) {
  struct Case {
    double u, dir, ratio, life;
    int pairs;
    double tolerance;  // of the expected distance
  };
  // Frozen patches (a lifetime far longer than the run): the pattern only
  // moves, and its shift is found within 1.5 % (0.15 texel; what is left
  // is the edges of the finite window). Living ones
  // (the default lifetime, 16.7 s and 22.2 s here) also grow and fade
  // between the snapshots, which blurs the correlation's peak: several
  // pairs are summed and the tolerance is wider.
  for (const Case c : {Case{8, 60, 1.0, 1e6, 1, 0.015}, Case{8, 60, 1.0, 0, 6, 0.04}, Case{6, 200, 0.7, 0, 6, 0.04}}) {
    const GustField g = make(
        {.wind_speed_mps = c.u, .wind_direction_deg = c.dir, .drift_ratio = c.ratio, .lifetime_s = c.life, .seed = 5});
    const int n = 256;
    const double texel = 4.0, dt = 5.0;
    const GustGrid grid{.origin_m = {-512, -512}, .size_m = {n * texel, n * texel}, .resolution = n};
    Snapshots pairs;
    for (int k = 0; k < c.pairs; ++k) pairs.emplace_back(patch_of(g, grid, 30.0 * k), patch_of(g, grid, 30.0 * k + dt));
    const std::array<double, 2> s = measured_shift(pairs, n, texel, 16);
    const glm::dvec2 d = marea::azimuth_direction(c.dir);
    const double expect = c.ratio * c.u * dt;
    std::printf("azimuth %.0f, life %.1f s: shift (%.2f, %.2f) m, expected (%.2f, %.2f) m\n", c.dir, g.lifetime_s(),
                s[0], s[1], expect * d.x, expect * d.y);
    EXPECT_NEAR(s[0], expect * d.x, c.tolerance * expect) << "azimuth " << c.dir;
    EXPECT_NEAR(s[1], expect * d.y, c.tolerance * expect) << "azimuth " << c.dir;
    const std::array<double, 2> v = g.drift_velocity_mps();
    EXPECT_NEAR(std::hypot(v[0], v[1]), c.ratio * c.u, 1e-12);
  }
}

TEST(Gusts, MeanAndVarianceFollowCampbellsTheorem) {
  const GustField g = make({.wind_speed_mps = 6, .strength = 0.4, .size_m = 30, .coverage = 0.5, .seed = 9});
  // Several snapshots of a wide area, each a few lifetimes apart.
  const GustGrid grid{.origin_m = {-1500, -1500}, .size_m = {3000, 3000}, .resolution = 600};
  double s1 = 0, s2 = 0, sf = 0;
  size_t count = 0;
  for (int k = 0; k < 4; ++k) {
    std::vector<float> rgba;
    ASSERT_TRUE(g.fill_texture(grid, 100.0 * k, rgba).ok());
    for (size_t i = 0; i < rgba.size(); i += 4) {
      const double p = rgba[i + 3];
      s1 += p;
      s2 += p * p;
      sf += static_cast<double>(rgba[i]);
      ++count;
    }
  }
  const double m = s1 / count, var = s2 / count - m * m;
  std::printf("P: mean %.4f (Campbell %.4f), variance %.4f (Campbell %.4f), mean factor %.4f (%.4f)\n", m,
              g.mean_patch(), var, g.patch_variance(), sf / count, g.mean_factor());
  EXPECT_NEAR(m, g.mean_patch(), 0.04 * g.mean_patch());
  EXPECT_NEAR(var, g.patch_variance(), 0.08 * g.patch_variance());
  EXPECT_NEAR(sf / count, g.mean_factor(), 0.005);
  // The documented closed forms: <P> ~ coverage / 2, Var ~ coverage 3/16.
  EXPECT_NEAR(g.mean_patch(), 0.25, 1e-3);
  EXPECT_NEAR(g.patch_variance(), 0.5 * 3.0 / 16.0, 1e-3);
}

TEST(Gusts, SpatialAutocorrelationIsTheBlobsOwn) {
  // Shot noise of Gaussian blobs of radius R: rho(r) = exp(-r^2 / (2 R^2)).
  const double size = 40, r_blob = size / 2;
  const GustField g = make({.size_m = size, .coverage = 0.6, .seed = 4});
  const int n = 500;
  const double texel = 4.0;
  const GustGrid grid{.origin_m = {0, 0}, .size_m = {n * texel, n * texel}, .resolution = n};
  for (int lag : {3, 5, 8}) {  // 12, 20, 32 m
    double num = 0, den = 0;
    size_t count = 0;
    for (int k = 0; k < 3; ++k) {
      const std::vector<double> p = patch_of(g, grid, 200.0 * k);
      const double m = mean(p);
      for (int j = 0; j < n; ++j)
        for (int i = 0; i + lag < n; ++i) {
          const double a = p[static_cast<size_t>(j * n + i)] - m, b = p[static_cast<size_t>(j * n + i + lag)] - m;
          num += a * b;
          den += a * a;
          ++count;
        }
    }
    const double r = lag * texel;
    std::printf("autocorrelation at %.0f m: %.3f (blobs: %.3f)\n", r, num / den,
                std::exp(-r * r / (2 * r_blob * r_blob)));
    EXPECT_NEAR(num / den, std::exp(-r * r / (2 * r_blob * r_blob)), 0.05) << "lag " << r << " m";
  }
}

TEST(Gusts, TextureMatchesPointSamplesAndCoxMunk) {
  const GustField g = make({.wind_speed_mps = 4, .wind_direction_deg = 135, .strength = 0.5, .size_m = 25, .seed = 3});
  const GustGrid grid{.origin_m = {-60, 20}, .size_m = {120, 80}, .resolution = 32};
  const double t = 17.0;
  std::vector<float> rgba;
  ASSERT_TRUE(g.fill_texture(grid, t, rgba).ok());
  ASSERT_EQ(rgba.size(), 4u * 32u * 32u);
  const double mss0 = marea::cox_munk_mean_square_slope(4.0);
  int gusty = 0;
  for (int j = 0; j < 32; ++j)
    for (int i = 0; i < 32; ++i) {
      const double x = -60 + (i + 0.5) * 120.0 / 32, z = 20 + (j + 0.5) * 80.0 / 32;
      const marea::GustSample s = g.sample(x, z, t);
      const float* px = &rgba[4 * static_cast<size_t>(j * 32 + i)];
      EXPECT_NEAR(px[0], s.factor, 1e-5);
      EXPECT_NEAR(px[3], s.patch, 1e-5);
      EXPECT_GE(s.factor, 1.0);
      // Cox & Munk at the local wind.
      const double mss1 = marea::cox_munk_mean_square_slope(4.0 * s.factor);
      EXPECT_NEAR(px[1], mss1 / mss0, 1e-5);
      EXPECT_NEAR(px[2], mss1 - mss0, 1e-7);
      EXPECT_NEAR(s.mss_ratio, mss1 / mss0, 1e-12);
      if (s.factor > 1.2) {
        ++gusty;
        EXPECT_GT(s.mss_ratio, 1.1);
      }
    }
  EXPECT_GT(gusty, 0) << "no gust patch in the sampled rectangle";
}

TEST(Gusts, NoWindOrNoStrengthIsNoGust) {
  for (const GustDesc& d : {GustDesc{.wind_speed_mps = 0}, GustDesc{.strength = 0}, GustDesc{.coverage = 0}}) {
    const GustField g = make(d);
    EXPECT_EQ(g.mean_factor(), 1.0);
    std::vector<float> rgba;
    ASSERT_TRUE(g.fill_texture({.resolution = 16}, 3.0, rgba).ok());
    for (size_t k = 0; k < rgba.size(); k += 4) {
      EXPECT_EQ(rgba[k], 1.0f);
      EXPECT_EQ(rgba[k + 2], 0.0f);
    }
  }
}

TEST(Gusts, BadInputIsAClearError) {
  struct Bad {
    GustDesc d;
    const char* field;
  };
  const double nan = std::nan("");
  for (const Bad& b : {Bad{{.wind_speed_mps = -1}, "wind_speed_mps"}, Bad{{.wind_speed_mps = nan}, "wind_speed_mps"},
                       Bad{{.wind_direction_deg = INFINITY}, "wind_direction_deg"}, Bad{{.strength = 4}, "strength"},
                       Bad{{.size_m = 0}, "size_m"}, Bad{{.coverage = -0.1}, "coverage"},
                       Bad{{.drift_ratio = 5}, "drift_ratio"}, Bad{{.lifetime_s = 0.01}, "lifetime_s"}}) {
    std::vector<std::string> logged;
    const marea::Logger log([&](const marea::LogMessage& m) { logged.emplace_back(m.id); });
    auto r = GustField::create(b.d, log);
    ASSERT_FALSE(r.ok()) << b.field;
    EXPECT_EQ(r.error().id, "gusts.bad_desc");
    EXPECT_NE(r.error().message.find(b.field), std::string::npos) << r.error().message;
    ASSERT_EQ(logged.size(), 1u);
    EXPECT_EQ(logged[0], "gusts.bad_desc");
  }
  const GustField g = make({});
  std::vector<float> rgba;
  for (const GustGrid& grid : {GustGrid{.size_m = {0, 10}}, GustGrid{.origin_m = {nan, 0}}, GustGrid{.resolution = 0},
                               GustGrid{.resolution = 5000}}) {
    auto r = g.fill_texture(grid, 0.0, rgba);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().id, "gusts.bad_grid");
  }
  // Huge patches over a millimetre: one texel, the blobs' bounds far outside it.
  const GustField big = make({.size_m = 1e5, .coverage = 10, .seed = 8});
  ASSERT_TRUE(big.fill_texture({.origin_m = {3, 4}, .size_m = {1e-3, 1e-3}, .resolution = 2}, 1.0, rgba).ok());
  EXPECT_NEAR(rgba[0], big.factor(3.00025, 4.00025, 1.0), 1e-5);
  // Tiny patches over a continent: refused, not minutes of hashing.
  const GustField tiny = make({.size_m = 0.1});
  auto huge = tiny.fill_texture({.size_m = {1e5, 1e5}, .resolution = 16}, 0.0, rgba);
  ASSERT_FALSE(huge.ok());
  EXPECT_NE(huge.error().message.find("cells"), std::string::npos) << huge.error().message;
  auto r = g.fill_texture({}, nan, rgba);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("t_s"), std::string::npos);
}

}  // namespace

// The scenario's "wind": {"gusts": true} (marea/scenario.hpp): the runner
// exposes the gust field at the scenario's wind and keys; false: none.

namespace {

const char* kGustyScenario = R"({
  "waves": {"window_m": 16, "resolution": 16},
  "wind": {"speed_mps": 6, "direction_deg": 90, "gusts": true,
           "gust_strength": 0.4, "gust_size_m": 30, "gust_seed": 3}
})";

TEST(GustsScenario, TheRunnerExposesTheScenariosGustField) {
  auto sc = marea::parse_scenario(kGustyScenario, "gusty.json");
  ASSERT_TRUE(sc.ok()) << sc.error().message;
  auto run = marea::ScenarioRunner::create(*sc);
  ASSERT_TRUE(run.ok()) << run.error().message;
  const GustField* g = run->gusts();
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->desc().wind_speed_mps, 6.0);
  EXPECT_EQ(g->desc().strength, 0.4);
  EXPECT_EQ(g->desc().size_m, 30.0);
  EXPECT_EQ(g->desc().seed, 3u);
  // Toward +x (azimuth 90).
  EXPECT_NEAR(g->drift_velocity_mps()[0], 6.0, 1e-12);
  EXPECT_NEAR(g->drift_velocity_mps()[1], 0.0, 1e-12);
  const GustField same =
      make({.wind_speed_mps = 6, .wind_direction_deg = 90, .strength = 0.4, .size_m = 30, .seed = 3});
  for (double x : {-50.0, 0.0, 35.0}) EXPECT_EQ(g->factor(x, 10.0, 4.0), same.factor(x, 10.0, 4.0));
  // The echo keeps the keys: parsing it again gives the same gusts.
  auto again = marea::parse_scenario(marea::scenario_json(*sc), "echo");
  ASSERT_TRUE(again.ok()) << again.error().message;
  EXPECT_EQ(again->wind.gust_strength, 0.4);
  EXPECT_EQ(again->wind.gust_size_m, 30.0);
  EXPECT_EQ(again->wind.gust_seed, 3u);

  auto calm = marea::parse_scenario(R"({"waves": {"window_m": 16, "resolution": 16}})", "calm.json");
  ASSERT_TRUE(calm.ok());
  auto run2 = marea::ScenarioRunner::create(*calm);
  ASSERT_TRUE(run2.ok());
  EXPECT_EQ(run2->gusts(), nullptr);
}

TEST(GustsScenario, BadGustKeysNameThePathAndTheReason) {
  struct Bad {
    const char* wind;
    const char* says;
  };
  for (const Bad& b :
       {Bad{R"({"gust_strength": 5})", "wind.gust_strength"}, Bad{R"({"gust_size_m": 0})", "wind.gust_size_m"},
        Bad{R"({"gust_seed": 1.5})", "wind.gust_seed: must be a whole number"},
        Bad{R"({"gust_seed": -1})", "wind.gust_seed"}}) {
    const std::string text = std::string(R"({"wind": )") + b.wind + "}";
    auto sc = marea::parse_scenario(text, "bad.json");
    ASSERT_FALSE(sc.ok()) << text;
    EXPECT_EQ(sc.error().id, "scenario.invalid");
    EXPECT_NE(sc.error().message.find(b.says), std::string::npos) << sc.error().message;
  }
}

}  // namespace
