// A splash's spray (marea/spray.hpp): droplets fly ballistically under g,
// carry the fraction of the impact energy the model gives them, are as
// many as that energy pays for, fall back and are removed; the same seed
// gives the same droplets; bad input is named.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "marea/scenario.hpp"
#include "marea/spray.hpp"

namespace {

// The 0.1 m stone of 2600 kg/m^3 entering sea water at 6.1 m/s.
marea::SpraySplash stone_splash(double speed = 6.1) {
  const double m = 2600 * 4.0 / 3.0 * std::numbers::pi * 0.001;
  return {.x_m = 1, .y_m = 0, .z_m = -2, .radius_m = 0.1, .speed_mps = speed, .mass_kg = m, .water_density_kgm3 = 1025};
}

double kinetic_J(const marea::Spray& s, double droplet_kg) {
  double e = 0;
  for (const marea::SprayDroplet& d : s.droplets())
    e += 0.5 * droplet_kg *
         (d.velocity_mps[0] * d.velocity_mps[0] + d.velocity_mps[1] * d.velocity_mps[1] +
          d.velocity_mps[2] * d.velocity_mps[2]);
  return e;
}

TEST(Spray, DropletsCarryTheirShareOfTheImpactEnergy) {
  const marea::SprayDesc desc{.seed = 3, .max_per_splash = 100000};
  const double droplet_kg = 1025 * 4.0 / 3.0 * std::numbers::pi * std::pow(desc.droplet_radius_m, 3);
  for (double speed : {3.0, 6.1}) {
    for (double mass_scale : {1.0, 4.0}) {
      marea::SpraySplash sp = stone_splash(speed);
      sp.mass_kg *= mass_scale;
      auto spray = marea::Spray::create(desc);
      ASSERT_TRUE(spray.ok());
      const auto n = spray->launch(sp);
      ASSERT_TRUE(n.ok());
      const double impact_J = 0.5 * sp.mass_kg * speed * speed;
      const double e = kinetic_J(*spray, droplet_kg);
      std::printf("speed %.1f m/s, mass %.2f kg: %d droplets, their energy / impact energy %.5f (model %.3f)\n", speed,
                  sp.mass_kg, *n, e / impact_J, desc.energy_fraction);
      EXPECT_EQ(*n, marea::Spray::droplet_count(desc, sp));
      EXPECT_EQ(spray->droplets().size(), static_cast<size_t>(*n));
      EXPECT_GT(*n, 50) << "enough droplets for the statistics";
      // The spray's kinetic energy is eps E (within the sampling's spread).
      EXPECT_NEAR(e / impact_J, desc.energy_fraction, 0.15 * desc.energy_fraction);
    }
  }
  // Four times the mass: four times the energy, four times the droplets.
  marea::SpraySplash heavy = stone_splash();
  heavy.mass_kg *= 4;
  const int n1 = marea::Spray::droplet_count(desc, stone_splash()), n4 = marea::Spray::droplet_count(desc, heavy);
  EXPECT_NEAR(static_cast<double>(n4) / n1, 4.0, 0.05);
}

TEST(Spray, DropletsFallUnderGravityAndAreGoneWhenTheyLand) {
  auto spray = marea::Spray::create({.seed = 11});
  ASSERT_TRUE(spray.ok());
  const marea::WaterSurface still;
  EXPECT_TRUE(spray->droplets().empty()) << "nothing before the impact";
  ASSERT_TRUE(spray->launch(stone_splash()).ok());
  ASSERT_FALSE(spray->droplets().empty()) << "droplets right after it";
  // Track droplet 0: its height at three instants 0.05 s apart.
  const double dt = 1.0 / 60.0;
  std::vector<double> y;
  for (int i = 0; i < 7; ++i) {
    y.push_back(spray->droplets()[0].position_m[1]);
    ASSERT_TRUE(spray->advance(dt, still).ok());
  }
  const double g = -(y[6] - 2 * y[3] + y[0]) / (9 * dt * dt);
  std::printf("droplet 0: g measured %.5f m/s^2\n", g);
  EXPECT_NEAR(g, 9.81, 0.02 * 9.81);
  // Every droplet lands within 2 u_max sin(el_max) / g = 0.99 s + margin.
  for (int i = 0; i < 120 && !spray->droplets().empty(); ++i) ASSERT_TRUE(spray->advance(dt, still).ok());
  EXPECT_TRUE(spray->droplets().empty()) << "they fell back through the surface";
}

TEST(Spray, TheSameSeedGivesTheSameDroplets) {
  auto a = marea::Spray::create({.seed = 5}), b = marea::Spray::create({.seed = 5}),
       c = marea::Spray::create({.seed = 6});
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  ASSERT_TRUE(a->launch(stone_splash()).ok() && b->launch(stone_splash()).ok() && c->launch(stone_splash()).ok());
  ASSERT_EQ(a->droplets().size(), b->droplets().size());
  for (size_t i = 0; i < a->droplets().size(); ++i)
    EXPECT_EQ(a->droplets()[i].velocity_mps, b->droplets()[i].velocity_mps);
  EXPECT_NE(a->droplets()[0].velocity_mps, c->droplets()[0].velocity_mps);
}

TEST(Spray, BadInputIsNamed) {
  auto d = marea::Spray::create({.droplet_radius_m = 0});
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.error().id, "spray.bad_desc");
  EXPECT_NE(d.error().message.find("droplet_radius_m"), std::string::npos);
  auto e = marea::Spray::create({.speed_min = 0.9, .speed_max = 0.8});
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().message.find("speed_min"), std::string::npos);
  auto s = marea::Spray::create({});
  ASSERT_TRUE(s.ok());
  marea::SpraySplash bad = stone_splash();
  bad.radius_m = -1;
  auto r = s->launch(bad);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().id, "spray.bad_splash");
  EXPECT_NE(r.error().message.find("radius_m"), std::string::npos);
  auto t = s->advance(std::nan(""), marea::WaterSurface{});
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.error().id, "spray.bad_time");
}

TEST(Spray, AStoneInAScenarioThrowsSpray) {
  auto sc = marea::parse_scenario(
      R"({"water": {"scene": "ocean", "sea": "still"}, "waves": {"window_m": 32, "resolution": 128}, "bodies": [)"
      R"({"name": "stone", "shape": "sphere", "radius_m": 0.1, "density_kgm3": 2600, "position_m": [4, 2, 4]}]})",
      "spray.json");
  ASSERT_TRUE(sc.ok()) << sc.error().message;
  auto run = marea::ScenarioRunner::create(*sc);
  ASSERT_TRUE(run.ok());
  ASSERT_NE(run->spray(), nullptr);
  // The droplets in flight now (a copy: none when there is no spray).
  auto droplets = [&run] {
    const marea::Spray* sp = run->spray();
    return sp ? std::vector<marea::SprayDroplet>(sp->droplets().begin(), sp->droplets().end())
              : std::vector<marea::SprayDroplet>{};
  };
  ASSERT_TRUE(run->advance_to(0.6).ok());
  EXPECT_TRUE(droplets().empty()) << "still in the air";
  ASSERT_TRUE(run->advance_to(0.7).ok());
  ASSERT_EQ(run->splashes().size(), 1u);
  const std::vector<marea::SprayDroplet> flying = droplets();
  std::printf("scenario: %zu droplets 0.07 s after the splash\n", flying.size());
  EXPECT_GT(flying.size(), 20u);
  double highest = 0;
  for (const marea::SprayDroplet& d : flying) {
    highest = std::max(highest, d.position_m[1]);
    EXPECT_LT(std::hypot(d.position_m[0] - 4, d.position_m[2] - 4), 1.0) << "near the impact";
  }
  EXPECT_GT(highest, 0.05) << "thrown up";
  ASSERT_TRUE(run->advance_to(3.0).ok());
  EXPECT_TRUE(droplets().empty()) << "all fell back";
}

}  // namespace
