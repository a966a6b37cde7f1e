// The water-entry impulse (marea/bodies.hpp, HydroCoefficients::entry_impulse):
// a body entering from the air shares its vertical momentum with von
// Karman's added mass of its footprint, m_e = (4/3) rho c^3. Measured
// against closed forms: a sphere ends its entry with m_e = (4/3) rho R^3 and
// its speed reduced by m / (m + m_e) against the same fall without the
// impulse; a flat-bottomed box hitting level takes the whole impulse at
// once; a body placed afloat never enters.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "marea/bodies.hpp"

namespace {

constexpr double kRho = 1025.0, kDt = 1.0 / 240.0;

marea::BodyWorld world_with(const marea::BodyDesc& body) {
  auto w = marea::BodyWorld::create({.water_density_kgm3 = kRho});
  EXPECT_TRUE(w.ok());
  EXPECT_TRUE(w->add_body(body).ok());
  return std::move(*w);
}

// No drag: what changes the speed at entry is then gravity, buoyancy and
// the impulse; the same fall without the impulse isolates it.
marea::HydroCoefficients no_drag(bool entry) {
  return {.pressure_drag = 0, .linear_drag_kgm2s = 0, .skin_friction = false, .entry_impulse = entry};
}

TEST(StoneEntry, ASphereLosesTheSpeedItsEntryAddedMassTakes) {
  const double r = 0.1, density = 2600;
  const marea::BodyDesc stone{.name = "stone",
                              .shape = {.shape = marea::BodyShape::sphere, .radius_m = r},
                              .density_kgm3 = density,
                              .position_m = {0, 1.0, 0},
                              .hydro = no_drag(true)};
  marea::BodyDesc plain = stone;
  plain.hydro = no_drag(false);
  marea::BodyWorld a = world_with(stone), b = world_with(plain);
  const marea::WaterSurface still;
  const marea::BodyId ia = a.bodies()[0], ib = b.bodies()[0];
  const double m = a.mass(ia)->mass_kg;
  bool entered = false;
  int entry_steps = 0;
  double v_contact = 0;
  for (int step = 0; step < 240; ++step) {
    const double v_before = a.state(ia)->velocity_mps[1];
    ASSERT_TRUE(a.advance(kDt, still).ok());
    ASSERT_TRUE(b.advance(kDt, still).ok());
    const marea::WaterForces f = *a.forces(ia);
    if (f.entry_N != 0) {
      if (!entered) v_contact = v_before;
      entered = true;
      ++entry_steps;
      EXPECT_GT(f.entry_N, 0) << "the impulse only slows a body going down";
      continue;
    }
    if (!entered) continue;
    // The entry has just ended (the footprint stopped growing).
    const double me = f.entry_added_mass_kg, me_closed = 4.0 / 3.0 * kRho * r * r * r;
    const double va = a.state(ia)->velocity_mps[1], vb = b.state(ib)->velocity_mps[1];
    const double expected = m / (m + me_closed);
    std::printf(
        "entry in %d steps from %.3f m/s: m_e %.4f kg (closed %.4f), speed ratio %.5f (model %.5f), "
        "%.3f vs %.3f m/s\n",
        entry_steps, v_contact, me, me_closed, va / vb, expected, va, vb);
    EXPECT_NEAR(me / me_closed, 1.0, 0.02) << "the icosphere's footprint at the end is pi R^2";
    EXPECT_NEAR(va / vb, expected, 0.1 * (1 - expected)) << "the speed loss within 10 % of m_e / (m + m_e)";
    EXPECT_GE(entry_steps, 3) << "a sphere's footprint grows over several steps";
    break;
  }
  EXPECT_TRUE(entered);
  EXPECT_LT(v_contact, -4.0) << "it fell about 0.9 m first";
}

TEST(StoneEntry, AFlatBottomHittingLevelTakesItsImpulseAtOnce) {
  // 2 x 1 x 2 m box, 500 kg/m^3 (2000 kg), its bottom 5 cm above the water,
  // thrown down at 3 m/s: the whole 4 m^2 footprint wets in one step.
  const marea::BodyDesc box{.name = "box",
                            .shape = {.shape = marea::BodyShape::box, .size_m = {2, 1, 2}},
                            .density_kgm3 = 500,
                            .position_m = {0, 0.55, 0},
                            .velocity_mps = {0, -3, 0},
                            .hydro = no_drag(true)};
  marea::BodyWorld w = world_with(box);
  const marea::WaterSurface still;
  const marea::BodyId id = w.bodies()[0];
  int hits = 0;
  double v_before = 0, v_after = 0, me = 0;
  for (int step = 0; step < 60; ++step) {
    const double v = w.state(id)->velocity_mps[1];
    ASSERT_TRUE(w.advance(kDt, still).ok());
    if (w.forces(id)->entry_N > 0) {
      if (hits++ == 0) {
        v_before = v;
        v_after = w.state(id)->velocity_mps[1];
        me = w.forces(id)->entry_added_mass_kg;
      }
    }
  }
  const double c = std::sqrt(4.0 / std::numbers::pi), me_closed = 4.0 / 3.0 * kRho * c * c * c;
  std::printf("box: %d entry steps, m_e %.1f kg (closed %.1f), %.3f -> %.3f m/s\n", hits, me, me_closed, v_before,
              v_after);
  EXPECT_EQ(hits, 1) << "a level flat bottom wets at once";
  EXPECT_NEAR(me, me_closed, 1e-6 * me_closed);
  // One step of gravity and a sliver of buoyancy besides the impulse.
  EXPECT_NEAR(v_after / v_before, 2000.0 / (2000.0 + me_closed), 0.02);
}

// The impulse keeps a momentum, so it is stable at any step: the same
// stone at internal steps of 1/30 ... 1/240 s loses the same share of its
// speed (the entry takes 1 to 7 steps).
TEST(StoneEntry, TheSpeedLossDoesNotDependOnTheTimeStep) {
  const double r = 0.1;
  for (const double dt : {1.0 / 30, 1.0 / 60, 1.0 / 120, 1.0 / 240}) {
    double ratio[2] = {0, 0};
    for (int with = 0; with < 2; ++with) {
      auto w = marea::BodyWorld::create({.water_density_kgm3 = kRho, .time_step_s = dt});
      ASSERT_TRUE(w.ok());
      ASSERT_TRUE(w->add_body({.name = "stone",
                               .shape = {.shape = marea::BodyShape::sphere, .radius_m = r},
                               .density_kgm3 = 2600,
                               .position_m = {0, 1.0, 0},
                               .hydro = no_drag(with == 1)})
                      .ok());
      const marea::WaterSurface still;
      // Until the stone's centre is 2 R under the surface: its entry is over.
      const marea::BodyId id = w->bodies()[0];
      double v = 0;
      for (int k = 0; k < 10000 && w->state(id)->position_m[1] > -2 * r; ++k) {
        ASSERT_TRUE(w->advance(dt, still).ok());
        v = w->state(id)->velocity_mps[1];
        ASSERT_TRUE(std::isfinite(v));
      }
      ratio[with] = v;
    }
    const double m = 2600 * 4.0 / 3.0 * std::numbers::pi * r * r * r, me = 4.0 / 3.0 * kRho * r * r * r;
    std::printf("dt 1/%.0f s: speed 2 R down with / without the impulse %.4f (model %.4f)\n", 1 / dt,
                ratio[1] / ratio[0], m / (m + me));
    EXPECT_NEAR(ratio[1] / ratio[0], m / (m + me), 0.25 * me / (m + me)) << "dt " << dt;
  }
}

TEST(StoneEntry, ABodyPlacedAfloatNeverEnters) {
  const marea::BodyDesc box{.name = "box",
                            .shape = {.shape = marea::BodyShape::box, .size_m = {2, 1, 2}},
                            .density_kgm3 = 500,
                            .position_m = {0, 0.1, 0}};
  marea::BodyWorld w = world_with(box);
  const marea::WaterSurface still;
  for (int step = 0; step < 480; ++step) {
    ASSERT_TRUE(w.advance(kDt, still).ok());
    ASSERT_EQ(w.forces(w.bodies()[0])->entry_N, 0.0) << "step " << step;
  }
}

}  // namespace
