// The surface that is drawn, as queries (marea/water_surface.hpp): the FFT
// ocean plus the dynamic waves summed at one rest position, as the
// renderers compose them; still water at the level without either.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "marea/ocean.hpp"
#include "marea/water_surface.hpp"
#include "marea/waves.hpp"

namespace {

struct Recorder {
  std::vector<std::string> ids;
  marea::Logger logger() {
    return marea::Logger([this](const marea::LogMessage& m) { ids.emplace_back(m.id); });
  }
  int count(const std::string& id) const { return static_cast<int>(std::count(ids.begin(), ids.end(), id)); }
};

marea::Ocean make_ocean(bool velocity, double time_s, const marea::Logger& log = {}) {
  marea::OceanDesc d;
  d.spectrum = {.type = marea::SpectrumType::jonswap, .wind_speed_mps = 10, .fetch_km = 100};
  d.resolution = 64;
  d.cascade_count = 2;
  d.choppiness = 1.0;
  d.velocity = velocity;
  d.threads = 1;
  auto o = marea::Ocean::create(d, log);
  EXPECT_TRUE(o.ok());
  o->update(time_s);
  return std::move(*o);
}

// A 32 m window with rings 1.5 s after a stone at (2, -1); steps of 1/120 s.
marea::WaveField make_waves(double choppiness) {
  auto f = marea::WaveField::create({.size_m = 32, .resolution = 128, .choppiness = choppiness});
  EXPECT_TRUE(f.ok());
  EXPECT_TRUE(f->add_impulse({.x_m = 2, .z_m = -1, .radius_m = 0.6, .strength_m = 0.3}).ok());
  for (int i = 0; i < 180; ++i) f->step();
  return std::move(*f);
}

std::vector<marea::QueryPoint> points_in(double half_m, size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-half_m, half_m);
  std::vector<marea::QueryPoint> p(n);
  for (auto& q : p) q = {u(rng), u(rng)};
  return p;
}

TEST(WaterSurface, StillWaterIsFlatAtTheLevel) {
  const marea::WaterSurface still({.level_m = 0.7});
  const marea::SurfaceSample s = still.query(12.0, -40.0);
  EXPECT_DOUBLE_EQ(s.height_m, 0.7);
  EXPECT_DOUBLE_EQ(s.normal[1], 1.0);
  EXPECT_DOUBLE_EQ(s.velocity_mps[1], 0.0);
  EXPECT_DOUBLE_EQ(s.height_rate_mps, 0.0);
  EXPECT_DOUBLE_EQ(still.query_height(3, 4), 0.7);
}

TEST(WaterSurface, WavesAloneAreTheFieldInsideAndNothingOutside) {
  const marea::WaveField waves = make_waves(0.0);
  const marea::WaterSurface water({.waves = &waves, .level_m = -0.25});
  double max_h = 0;
  // Inside the fade: exactly the field's sample (no choppiness: x0 = x).
  for (const auto& p : points_in(8.0, 400, 3)) {
    const marea::WaveSample w = waves.sample(p.x_m, p.z_m);
    const marea::SurfaceSample s = water.query(p.x_m, p.z_m);
    ASSERT_TRUE(w.inside);
    EXPECT_NEAR(s.height_m, -0.25 + w.height_m, 1e-12);
    EXPECT_NEAR(s.velocity_mps[1], w.vertical_velocity_mps, 1e-12);
    EXPECT_NEAR(s.height_rate_mps, w.vertical_velocity_mps, 1e-12);
    // The normal of the height field: (-sx, 1, -sz) / |.|.
    const double len = std::sqrt(1 + w.slope_x * w.slope_x + w.slope_z * w.slope_z);
    EXPECT_NEAR(s.normal[0], -w.slope_x / len, 1e-12);
    EXPECT_NEAR(s.normal[2], -w.slope_z / len, 1e-12);
    EXPECT_NEAR(water.query_height(p.x_m, p.z_m), s.height_m, 1e-12);
    max_h = std::max(max_h, std::abs(w.height_m));
  }
  EXPECT_GT(max_h, 1e-3) << "the rings must be there for this test to mean anything";
  // Outside the window: still water.
  EXPECT_DOUBLE_EQ(water.query(40.0, 0.0).height_m, -0.25);
  EXPECT_DOUBLE_EQ(water.query_height(0.0, -17.0), -0.25);
}

TEST(WaterSurface, TheEdgeFadeIsTheRenderersSmoothstep) {
  // Rectangle [0, 10)^2 faded over 2 m: 1 inside, 0.5 halfway into the
  // fade (smoothstep(0.5) = 0.5), 0 at and beyond the edge, products at corners.
  EXPECT_DOUBLE_EQ(marea::surface_layer_fade(0, 0, 10, 2, 5, 5), 1.0);
  EXPECT_NEAR(marea::surface_layer_fade(0, 0, 10, 2, 1, 5), 0.5, 1e-12);
  EXPECT_NEAR(marea::surface_layer_fade(0, 0, 10, 2, 9, 9), 0.25, 1e-12);
  EXPECT_DOUBLE_EQ(marea::surface_layer_fade(0, 0, 10, 2, 0, 5), 0.0);
  EXPECT_DOUBLE_EQ(marea::surface_layer_fade(0, 0, 10, 2, -1, 5), 0.0);
  EXPECT_DOUBLE_EQ(marea::surface_layer_fade(0, 0, 10, 0, 0.01, 5), 1.0);
  // In the field's margin the query is the sample times that fade.
  marea::WaveField waves = make_waves(0.0);
  std::vector<float> h(128 * 128, 0.01f), w(128 * 128, 0.0f);
  ASSERT_TRUE(waves.set_state(h, w).ok());
  const marea::WaterSurface water({.waves = &waves});
  const marea::WaveWindow win = waves.window();
  const double fade_m = waves.margin_texels() * win.texel_m;
  const double z = win.origin_z_m + win.size_m / 2;
  for (double x = win.origin_x_m; x < win.origin_x_m + fade_m; x += 0.05) {
    const double f = marea::surface_layer_fade(win.origin_x_m - win.texel_m / 2, win.origin_z_m - win.texel_m / 2,
                                               win.size_m, fade_m, x, z);
    EXPECT_NEAR(water.query_height(x, z), f * waves.sample(x, z).height_m, 1e-9) << "x = " << x;
  }
}

TEST(WaterSurface, OceanAndWavesAddAtTheOceansRestPosition) {
  const marea::WaveField waves = make_waves(0.0);
  const marea::Ocean ocean = make_ocean(true, waves.time_s());
  const marea::WaterSurface water({.ocean = &ocean, .waves = &waves});
  for (const auto& p : points_in(8.0, 300, 5)) {
    const marea::SurfaceSample o = ocean.query(p.x_m, p.z_m);
    const marea::SurfaceSample s = water.query(p.x_m, p.z_m);
    const marea::WaveSample w = waves.sample(o.rest_x_m, o.rest_z_m);
    EXPECT_NEAR(s.rest_x_m, o.rest_x_m, 1e-6);
    EXPECT_NEAR(s.height_m, o.height_m + w.height_m, 1e-6);
    EXPECT_NEAR(s.velocity_mps[1], o.velocity_mps[1] + w.vertical_velocity_mps, 1e-5);
    EXPECT_NEAR(s.velocity_mps[0], o.velocity_mps[0], 1e-5);
  }
}

TEST(WaterSurface, ChoppyLayersInvertTogether) {
  const marea::WaveField waves = make_waves(1.0);
  ASSERT_FALSE(waves.fields().displacement_x.empty());
  const marea::Ocean ocean = make_ocean(true, waves.time_s());
  const marea::WaterSurface alone({.waves = &waves});
  const marea::WaterSurface both({.ocean = &ocean, .waves = &waves});
  double max_disp = 0;
  for (const auto& p : points_in(8.0, 300, 7)) {
    // Waves alone: the rest point displaced by the field lands on (x, z).
    const marea::SurfaceSample s = alone.query(p.x_m, p.z_m);
    const marea::WaveSample w = waves.sample(s.rest_x_m, s.rest_z_m);
    EXPECT_NEAR(s.rest_x_m + w.displacement_x_m, p.x_m, 1e-6);
    EXPECT_NEAR(s.rest_z_m + w.displacement_z_m, p.z_m, 1e-6);
    EXPECT_NEAR(s.height_m, w.height_m, 1e-9);
    max_disp = std::max(max_disp, std::hypot(w.displacement_x_m, w.displacement_z_m));
    // Both: converged, and the height-only answer agrees.
    const marea::SurfaceSample b = both.query(p.x_m, p.z_m);
    EXPECT_LE(b.residual_m, 1e-6);
    EXPECT_NEAR(both.query_height(p.x_m, p.z_m), b.height_m, 2e-4);
  }
  EXPECT_GT(max_disp, 1e-3) << "the waves must displace for this test to mean anything";
}

TEST(WaterSurface, BatchesMatchSingleQueriesAndRejectShortSpans) {
  const marea::WaveField waves = make_waves(0.0);
  const marea::Ocean ocean = make_ocean(true, waves.time_s());
  Recorder rec;
  const marea::WaterSurface water({.ocean = &ocean, .waves = &waves, .log = rec.logger()});
  const auto pts = points_in(10.0, 64, 9);
  std::vector<marea::SurfaceSample> out(pts.size());
  std::vector<double> heights(pts.size());
  ASSERT_TRUE(water.query(pts, out).ok());
  ASSERT_TRUE(water.query_heights(pts, heights).ok());
  for (size_t i = 0; i < pts.size(); ++i) {
    EXPECT_EQ(out[i].height_m, water.query(pts[i].x_m, pts[i].z_m).height_m);
    EXPECT_EQ(heights[i], water.query_height(pts[i].x_m, pts[i].z_m));
  }
  std::vector<double> short_out(pts.size() - 1, -99.0);
  const auto r = water.query_heights(pts, short_out);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().id, "surface.bad_span");
  for (double h : short_out) EXPECT_EQ(h, -99.0);
  std::vector<marea::SurfaceSample> short_samples(3);
  EXPECT_FALSE(water.query(pts, short_samples).ok());
  EXPECT_EQ(rec.count("surface.bad_span"), 2);
}

TEST(WaterSurface, TwoInstantsAreReportedOnce) {
  const marea::WaveField waves = make_waves(0.0);  // t = 1.5 s
  const marea::Ocean ocean = make_ocean(true, 4.0);
  Recorder rec;
  const marea::WaterSurface water({.ocean = &ocean, .waves = &waves, .log = rec.logger()});
  for (int i = 0; i < 5; ++i) water.query_height(i, 0);
  EXPECT_EQ(rec.count("surface.time_mismatch"), 1);
  Recorder same;
  const marea::Ocean in_step = make_ocean(true, waves.time_s());
  const marea::WaterSurface ok({.ocean = &in_step, .waves = &waves, .log = same.logger()});
  ok.query(1, 1);
  EXPECT_EQ(same.count("surface.time_mismatch"), 0);
}

TEST(WaterSurface, AnOceanWithoutVelocityAnswersNaNNotZero) {
  Recorder rec;
  const marea::Ocean ocean = make_ocean(false, 0.0, rec.logger());
  const marea::WaterSurface water({.ocean = &ocean});
  const marea::SurfaceSample s = water.query(1, 2);
  EXPECT_TRUE(std::isnan(s.velocity_mps[1]));
  EXPECT_TRUE(std::isnan(s.height_rate_mps));
  water.query(3, 4);
  EXPECT_EQ(rec.count("ocean.no_velocity"), 1);
  EXPECT_TRUE(std::isfinite(water.query_height(1, 2)));
}

}  // namespace
