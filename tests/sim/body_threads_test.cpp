// body_threads_test.cpp -- a BodyWorld's step split over its bodies
// (BodyWorldDesc::threads) gives the same bits on any number of threads,
// and so does a scenario's runner with its bodies and the waves they make
// (BodyWaveCoupling::update also splits the bodies over the world's pool).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "marea/bodies.hpp"
#include "marea/scenario.hpp"
#include "marea/waves.hpp"

namespace {

// Five bodies of different shapes and motions on a wave field that an
// impulse set moving: 1 s (240 steps); every state's bits.
std::vector<marea::BodyState> run(unsigned threads) {
  auto field = marea::WaveField::create({.size_m = 32, .resolution = 128});
  EXPECT_TRUE(bool(field));
  (void)field->add_impulse({.x_m = 1, .z_m = -2, .radius_m = 1.0, .strength_m = 0.2});
  auto world = marea::BodyWorld::create({.water_density_kgm3 = 1025, .threads = threads});
  EXPECT_TRUE(bool(world));
  const marea::BodyShape shapes[] = {marea::BodyShape::boat, marea::BodyShape::box, marea::BodyShape::sphere,
                                     marea::BodyShape::boat, marea::BodyShape::cylinder};
  std::vector<marea::BodyId> ids;
  for (int i = 0; i < 5; ++i) {
    auto id = world->add_body({.shape = {.shape = shapes[i], .length_m = 4},
                               .density_kgm3 = 500,
                               .position_m = {-8.0 + 4.0 * i, 0.2 * (i % 3), 1.0 * (i % 2)},
                               .rotation_deg = {3.0 * i, 10.0 * i, 0},
                               .velocity_mps = {0.5 * (i - 2), -0.3, 0}});
    EXPECT_TRUE(bool(id));
    ids.push_back(*id);
  }
  const marea::WaterSurface water({.waves = &*field});
  for (int f = 0; f < 60; ++f) {
    (void)field->advance(1.0 / 60.0);
    EXPECT_TRUE(bool(world->advance(1.0 / 60.0, water)));
  }
  std::vector<marea::BodyState> out;
  for (marea::BodyId id : ids) out.push_back(*world->state(id));
  return out;
}

void expect_same(const std::vector<marea::BodyState>& a, const std::vector<marea::BodyState>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    for (size_t k = 0; k < 3; ++k) {
      EXPECT_EQ(a[i].position_m[k], b[i].position_m[k]) << "body " << i;
      EXPECT_EQ(a[i].velocity_mps[k], b[i].velocity_mps[k]) << "body " << i;
      EXPECT_EQ(a[i].angular_velocity_radps[k], b[i].angular_velocity_radps[k]) << "body " << i;
    }
    for (size_t k = 0; k < 4; ++k) EXPECT_EQ(a[i].orientation[k], b[i].orientation[k]) << "body " << i;
  }
}

TEST(BodyThreads, SameBitsOnOneTwoThreeThreads) {
  const std::vector<marea::BodyState> one = run(1);
  // The bodies moved (a run that did nothing would agree trivially).
  double moved = 0;
  for (const marea::BodyState& s : one) moved += std::abs(s.velocity_mps[1]) + std::abs(s.angular_velocity_radps[0]);
  EXPECT_GT(moved, 1e-3);
  expect_same(one, run(2));
  expect_same(one, run(3));
}

TEST(BodyThreads, ScenarioRunnerSameBitsOnTwoThreads) {
  std::string bodies;
  for (int i = 0; i < 6; ++i)
    bodies += std::string(i ? "," : "") + R"({"name": "b)" + std::to_string(i) +
              R"(", "shape": "boat", "length_m": 4, "mass_kg": 400, "position_m": [)" +
              std::to_string(-12.0 + 5.0 * i) + ", 0.3, " + std::to_string(2.0 * (i % 2)) + "]}";
  const std::string json = R"({"water": {"scene": "ocean", "sea": "still", "density_kgm3": 1025},
    "waves": {"window_m": 48, "resolution": 128}, "bodies": [)" + bodies + "]}";
  auto sc = marea::parse_scenario(json, "threads.json");
  ASSERT_TRUE(bool(sc)) << sc.error().message;
  std::vector<std::vector<marea::BodyState>> states;
  std::vector<std::vector<float>> heights;  // the waves the bodies made (the coupling runs across the pool too)
  for (unsigned threads : {1u, 2u}) {
    auto run = marea::ScenarioRunner::create(*sc, {}, threads);
    ASSERT_TRUE(bool(run)) << run.error().message;
    ASSERT_TRUE(bool(run->advance_to(1.0)));
    const marea::BodyWorld* world = run->bodies();
    ASSERT_NE(world, nullptr);
    std::vector<marea::BodyState> s;
    for (marea::BodyId id : world->bodies()) s.push_back(*world->state(id));
    states.push_back(s);
    heights.push_back(run->field().fields().height);
  }
  expect_same(states[0], states[1]);
  double peak = 0;
  for (float h : heights[0]) peak = std::max(peak, static_cast<double>(std::abs(h)));
  EXPECT_GT(peak, 1e-5) << "the bodies made no waves";
  EXPECT_TRUE(heights[0] == heights[1]) << "the waves differ on 2 threads";
}

}  // namespace
