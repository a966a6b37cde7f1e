// Floating bodies (marea/bodies.hpp, marea/body_shapes.hpp): mass
// properties against closed forms, the hydrostatic force and centre of
// pressure against closed forms, Archimedes' drafts, heave free decay, rest
// without jitter at every internal step, frame-rate independence, and bad
// input named.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "marea/bodies.hpp"
#include "marea/body_shapes.hpp"
#include "marea/ocean.hpp"
#include "marea/water_surface.hpp"

namespace {

using marea::BodyShape;
using marea::Vec3d;
constexpr double kPi = std::numbers::pi;
constexpr double g = 9.81;

struct Recorder {
  std::vector<std::string> ids, texts;
  marea::Logger logger() {
    return marea::Logger([this](const marea::LogMessage& m) {
      ids.emplace_back(m.id);
      texts.emplace_back(m.text);
    });
  }
  bool has(const std::string& id, const std::string& needle = "") const {
    for (size_t i = 0; i < ids.size(); ++i)
      if (ids[i] == id && texts[i].find(needle) != std::string::npos) return true;
    return false;
  }
};

marea::TriangleMesh mesh_of(const marea::BodyShapeDesc& d) {
  auto m = marea::make_body_mesh(d);
  EXPECT_TRUE(m.ok()) << (m.ok() ? "" : m.error().message);
  EXPECT_TRUE(marea::validate_mesh(*m, marea::to_string(d.shape)).ok());
  return *m;
}

// --- Shapes and mass ----------------------------------------------------------

TEST(BodyShapes, MassPropertiesMatchTheClosedForms) {
  {  // Box: exact.
    const auto mp = marea::mass_properties(mesh_of({.shape = BodyShape::box, .size_m = {2, 1, 3}}), 500);
    EXPECT_NEAR(mp.volume_m3, 6.0, 1e-12);
    EXPECT_NEAR(mp.mass_kg, 3000.0, 1e-9);
    EXPECT_NEAR(mp.inertia_kgm2[0][0], 3000.0 * (1 + 9) / 12, 1e-9);
    EXPECT_NEAR(mp.inertia_kgm2[1][1], 3000.0 * (4 + 9) / 12, 1e-9);
    EXPECT_NEAR(mp.inertia_kgm2[2][2], 3000.0 * (4 + 1) / 12, 1e-9);
    EXPECT_NEAR(mp.inertia_kgm2[0][1], 0.0, 1e-9);
    for (double c : mp.centroid_m) EXPECT_NEAR(c, 0.0, 1e-12);
  }
  {  // Sphere (icosphere): within 1 % in volume, 2 % in inertia 2/5 m r^2.
    const double r = 0.5;
    const auto mp = marea::mass_properties(mesh_of({.shape = BodyShape::sphere, .radius_m = r}), 1.0);
    EXPECT_NEAR(mp.volume_m3 / (4.0 / 3.0 * kPi * r * r * r), 1.0, 0.01);
    EXPECT_NEAR(mp.inertia_kgm2[1][1] / (0.4 * mp.mass_kg * r * r), 1.0, 0.02);
  }
  {  // Cylinder: pi r^2 h within 1 %, I_yy = m r^2 / 2 within 2 %.
    const auto mp = marea::mass_properties(mesh_of({.shape = BodyShape::cylinder, .radius_m = 0.3, .height_m = 2}), 1.0);
    EXPECT_NEAR(mp.volume_m3 / (kPi * 0.09 * 2), 1.0, 0.01);
    EXPECT_NEAR(mp.inertia_kgm2[1][1] / (0.5 * mp.mass_kg * 0.09), 1.0, 0.02);
  }
  {  // Capsule: a cylinder and a sphere.
    const auto mp = marea::mass_properties(mesh_of({.shape = BodyShape::capsule, .radius_m = 0.3, .height_m = 1}), 1.0);
    EXPECT_NEAR(mp.volume_m3 / (kPi * 0.09 * 1 + 4.0 / 3.0 * kPi * 0.027), 1.0, 0.015);
  }
  {  // The boat hull: closed, a few hundred triangles, a hull's volume.
    const marea::TriangleMesh hull = mesh_of({.shape = BodyShape::boat, .length_m = 6});
    EXPECT_GE(hull.triangles.size(), 200u);
    EXPECT_LE(hull.triangles.size(), 2000u);
    const auto mp = marea::mass_properties(hull, 1.0);
    const double box = 6 * (0.38 * 6) * (0.15 * 6);
    EXPECT_GT(mp.volume_m3, 0.3 * box);  // block coefficient of a small hull: 0.3-0.7
    EXPECT_LT(mp.volume_m3, 0.8 * box);
    EXPECT_GT(mp.centroid_m[2], 0.0) << "fuller aft than at the pointed bow (-z)";
  }
}

TEST(BodyShapes, BadMeshesAndFilesAreNamed) {
  Recorder rec;
  marea::TriangleMesh open = mesh_of({.shape = BodyShape::box});
  open.triangles.pop_back();
  EXPECT_FALSE(marea::validate_mesh(open, "lid", rec.logger()).ok());
  EXPECT_TRUE(rec.has("body.bad_shape", "not closed"));
  marea::TriangleMesh flipped = mesh_of({.shape = BodyShape::box});
  for (auto& t : flipped.triangles) std::swap(t[1], t[2]);
  EXPECT_FALSE(marea::validate_mesh(flipped, "inside-out", rec.logger()).ok());
  EXPECT_TRUE(rec.has("body.bad_shape", "not positive"));
  EXPECT_FALSE(marea::make_body_mesh({.shape = BodyShape::sphere, .radius_m = -1}, rec.logger()).ok());
  EXPECT_TRUE(rec.has("body.bad_shape", "radius_m"));

  const std::string dir = MAREA_TEST_OUTPUT_DIR;
  {  // A unit cube of quads, 1-based and negative indices, "v/vt/vn" forms.
    std::ofstream f(dir + "/cube.obj");
    f << "# cube\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
         "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 4 8 7 3\nf 1/1 5/2 8/3 4/4\nf -7 -6 -2 -3\n";
  }
  auto cube = marea::load_obj_mesh(dir + "/cube.obj");
  ASSERT_TRUE(cube.ok()) << cube.error().message;
  EXPECT_EQ(cube->triangles.size(), 12u);
  EXPECT_NEAR(marea::mass_properties(*cube, 1.0).volume_m3, 1.0, 1e-12);
  EXPECT_FALSE(marea::load_obj_mesh(dir + "/no_such.obj", rec.logger()).ok());
  EXPECT_TRUE(rec.has("body.bad_file", "no_such.obj"));
  {
    std::ofstream f(dir + "/bad.obj");
    f << "v 0 0 0\nv 1 0 0\nv 0 1\nf 1 2 3\n";
  }
  EXPECT_FALSE(marea::load_obj_mesh(dir + "/bad.obj", rec.logger()).ok());
  EXPECT_TRUE(rec.has("body.bad_file", "bad.obj:3"));
  {
    std::ofstream f(dir + "/index.obj");
    f << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n";
  }
  EXPECT_FALSE(marea::load_obj_mesh(dir + "/index.obj", rec.logger()).ok());
  EXPECT_TRUE(rec.has("body.bad_file", "index.obj:4"));
}

// --- Hydrostatics ---------------------------------------------------------------

marea::BodyState at(const Vec3d& p) { return {.position_m = p}; }

TEST(Hydrostatics, AFullySubmergedBoxFeelsRhoGVUpAndNoTorque) {
  const marea::WaterSurface deep({.level_m = 10.0});
  const marea::TriangleMesh box = mesh_of({.shape = BodyShape::box, .size_m = {2, 1, 3}});
  const marea::WaterForces f = marea::water_forces(box, at({0.3, 2.0, -1.0}), deep, 1000.0, 3.0);
  EXPECT_NEAR(f.buoyancy_N[1] / (1000.0 * g * 6.0), 1.0, 1e-6);
  EXPECT_NEAR(f.buoyancy_N[0], 0.0, 1e-6 * f.buoyancy_N[1]);
  EXPECT_NEAR(f.buoyancy_N[2], 0.0, 1e-6 * f.buoyancy_N[1]);
  for (double t : f.torque_Nm) EXPECT_NEAR(t, 0.0, 1e-6 * f.buoyancy_N[1]);
  EXPECT_NEAR(f.submerged_volume_m3, 6.0, 1e-6 * 6.0);
  EXPECT_NEAR(f.wetted_area_m2, 2 * (2 + 6 + 3), 1e-9);
  // Tilted, the same.
  marea::BodyState s = at({0, 3, 0});
  s.orientation = marea::quaternion_from_euler_deg({20, 35, -10});
  EXPECT_NEAR(marea::water_forces(box, s, deep, 1000.0, 3.0).buoyancy_N[1] / (1000.0 * g * 6.0), 1.0, 1e-6);
}

TEST(Hydrostatics, ATrianglesCentreOfPressureIsTheClosedForm) {
  // A vertical triangle facing +z: apex at the surface, base 2 m wide at
  // depth H: the centre of pressure lies 3H/4 down; base at the surface and
  // apex at H: H/2 down (I / (y_c A) about the surface line).
  const double H = 1.6;
  const marea::WaterSurface still;
  for (const bool apex_up : {true, false}) {
    marea::TriangleMesh t;
    if (apex_up)
      t.vertices = {{0, 0, 0}, {-1, -H, 0}, {1, -H, 0}};
    else
      t.vertices = {{-1, 0, 0}, {0, -H, 0}, {1, 0, 0}};
    t.triangles = {{0, 1, 2}};
    const marea::WaterForces f = marea::water_forces(t, at({0, 0, 0}), still, 1000.0, 1.0,
                                                     {.pressure_drag = 0, .linear_drag_kgm2s = 0});
    // Force along -n (n = +z here), |F| = rho g y_c A; torque about the
    // origin = r_cp x F: tau_x = -y_cp F_z... so y_cp = tau_x / F_z.
    const double area = H;  // base 2, height H
    const double yc = apex_up ? 2 * H / 3 : H / 3;
    EXPECT_NEAR(-f.buoyancy_N[2], 1000.0 * g * yc * area, 1e-9 * 1000.0 * g * area);
    const double y_cp = f.torque_Nm[0] / f.buoyancy_N[2];
    EXPECT_NEAR(-y_cp, apex_up ? 0.75 * H : 0.5 * H, 1e-9) << (apex_up ? "apex up" : "apex down");
  }
}

// --- Floating -------------------------------------------------------------------

marea::BodyWorld make_world(double rho, double dt = 1.0 / 240.0) {
  auto w = marea::BodyWorld::create({.water_density_kgm3 = rho, .time_step_s = dt});
  EXPECT_TRUE(w.ok());
  return std::move(*w);
}

// The mean of `f(world)` over [t0, t1] of a run, sampled every internal step.
template <class F>
double mean_over(marea::BodyWorld& world, const marea::WaterSurface& water, double t0, double t1, F f) {
  double sum = 0;
  int n = 0;
  const double dt = world.desc().time_step_s;
  if (!world.advance(t0, water).ok()) return 0;
  for (double t = t0; t < t1; t += dt) {
    if (!world.advance(dt, water).ok()) return 0;
    sum += f(world);
    ++n;
  }
  return n ? sum / n : 0.0;
}

// Started 5 cm above the expected rest and left to oscillate: its mean
// draft over 40 s (about 20 heave periods; the small-amplitude motion of a
// wall-sided box is linear, so its mean is its rest).
TEST(Floating, ABoxFloatsAtArchimedesDraftInFreshAndSeaWater) {
  const marea::WaterSurface still;
  for (const double rho_w : {1000.0, 1025.0}) {
    for (const double rho_b : {300.0, 500.0, 800.0}) {
      marea::BodyWorld world = make_world(rho_w);
      const double H = 1.0, expected = H * rho_b / rho_w;
      auto id = world.add_body({.shape = {.shape = BodyShape::box, .size_m = {2, H, 2}},
                                .density_kgm3 = rho_b,
                                .position_m = {0, H / 2 - expected + 0.05, 0}});
      ASSERT_TRUE(id.ok());
      const double draft = mean_over(world, still, 20.0, 60.0, [&](marea::BodyWorld& w) { return w.forces(*id)->draft_m; });
      EXPECT_NEAR(draft / expected, 1.0, 0.01) << "rho_b " << rho_b << ", rho_w " << rho_w;
    }
  }
}

TEST(Floating, ASphereFloatsAtTheCapHoldingItsMass) {
  const marea::WaterSurface still;
  marea::BodyWorld world = make_world(1000.0);
  const double r = 0.5;
  auto id = world.add_body({.shape = {.shape = BodyShape::sphere, .radius_m = r}, .density_kgm3 = 250,
                            .position_m = {8, 0.2, 0}});
  ASSERT_TRUE(id.ok());
  const double v = world.mass(*id)->mass_kg / 1000.0;
  // Cap volume pi h^2 (3 r - h) / 3 = v: bisection for h.
  double lo = 0, hi = 2 * r;
  for (int i = 0; i < 60; ++i) {
    const double h = 0.5 * (lo + hi);
    (kPi * h * h * (3 * r - h) / 3 < v ? lo : hi) = h;
  }
  const double draft = mean_over(world, still, 20.0, 60.0, [&](marea::BodyWorld& w) { return r - w.state(*id)->position_m[1]; });
  EXPECT_NEAR(draft / lo, 1.0, 0.01) << "draft " << draft << " m, cap " << lo << " m";
}

TEST(Floating, HeaveFreeDecayHasThePeriodOfItsStiffnessAndMassAndDecays) {
  const marea::WaterSurface still;
  marea::BodyWorld world = make_world(1000.0);
  const double d = 0.5;  // draft of a 500 kg/m^3, 1 m box
  auto id = world.add_body({.shape = {.shape = BodyShape::box, .size_m = {2, 1, 2}},
                            .density_kgm3 = 500,
                            .position_m = {0, 0.5 - d + 0.3, 0}});  // 0.3 m above its rest
  ASSERT_TRUE(id.ok());
  std::vector<double> t_up;  // upward zero crossings of y - y_rest
  std::vector<double> peaks;
  double prev = 0.3, y_rest = 0.5 - d, best = 0;
  for (int k = 0; k < 240 * 20; ++k) {
    ASSERT_TRUE(world.advance(1.0 / 240.0, still).ok());
    const double y = world.state(*id)->position_m[1] - y_rest;
    if (prev < 0 && y >= 0) t_up.push_back(world.time_s() - (1.0 / 240.0) * y / (y - prev));
    if (y > 0) best = std::max(best, y);
    if (prev > 0 && y <= 0 && best > 0) {
      peaks.push_back(best);
      best = 0;
    }
    prev = y;
  }
  ASSERT_GE(t_up.size(), 3u);
  const double period = (t_up.back() - t_up.front()) / static_cast<double>(t_up.size() - 1);
  const double t_min = 2 * kPi * std::sqrt(d / g), t_max = 2 * kPi * std::sqrt(d * 1.5 / g);
  RecordProperty("heave_period_s", std::to_string(period));
  EXPECT_GT(period, t_min);
  EXPECT_LT(period, t_max);
  ASSERT_GE(peaks.size(), 3u);
  EXPECT_LT(peaks.back(), 0.8 * peaks.front()) << "the drag takes energy out";
}

TEST(Floating, AtRestNothingJittersAtAnyInternalStep) {
  const marea::WaterSurface still;
  for (const double dt : {1.0 / 30, 1.0 / 60, 1.0 / 120, 1.0 / 240}) {
    marea::BodyWorld world = make_world(1000.0, dt);
    // At its Archimedes rest: a light box, and a ball.
    auto box = world.add_body({.shape = {.shape = BodyShape::box, .size_m = {2, 1, 2}}, .density_kgm3 = 300,
                               .position_m = {0, 0.5 - 0.3, 0}});
    ASSERT_TRUE(box.ok());
    ASSERT_TRUE(world.advance(30.0, still).ok());
    const marea::BodyState s = *world.state(*box);
    double speed = std::hypot(s.velocity_mps[0], s.velocity_mps[1], s.velocity_mps[2]);
    EXPECT_LT(speed, 1e-3) << "dt = " << dt;
    EXPECT_LT(std::hypot(s.angular_velocity_radps[0], s.angular_velocity_radps[2]), 1e-3) << "dt = " << dt;
  }
}

TEST(Floating, AStoneSinksToTheFloorAndAFastPrescribedBoatKeepsItsCourse) {
  const marea::WaterSurface still;
  auto w = marea::BodyWorld::create({.water_density_kgm3 = 1000, .time_step_s = 1.0 / 60, .floor_y_m = -6.0});
  ASSERT_TRUE(w.ok());
  auto stone = w->add_body({.shape = {.shape = BodyShape::sphere, .radius_m = 0.1}, .density_kgm3 = 2600,
                            .position_m = {4, 2, 4}});
  auto boat = w->add_body({.shape = {.shape = BodyShape::boat, .length_m = 6}, .mass_kg = 900,
                           .position_m = {-60, 0, 0}, .velocity_mps = {12, 0, 0}, .motion = marea::BodyMotion::prescribed});
  ASSERT_TRUE(stone.ok() && boat.ok());
  double max_speed = 0;
  for (int k = 0; k < 600; ++k) {
    ASSERT_TRUE(w->advance(1.0 / 60, still).ok());
    const marea::BodyState s = *w->state(*stone);
    max_speed = std::max(max_speed, std::abs(s.velocity_mps[1]));
  }
  EXPECT_DOUBLE_EQ(w->state(*stone)->position_m[1], -6.0) << "it rests on the floor";
  // Terminal speed in water: sqrt(2 (m - rho V) g / (rho C_D A)), C_D ~ 2 x 0.5 per face pair.
  EXPECT_LT(max_speed, 7.0) << "the water's drag limits the fall";
  EXPECT_NEAR(w->state(*boat)->position_m[0], -60 + 12 * 10.0, 1e-6);
  EXPECT_GT(w->forces(*boat)->drag_N[0], -1e7);
  EXPECT_LT(w->forces(*boat)->drag_N[0], 0.0) << "the water resists the boat";
}

TEST(Floating, CallersAt30_60And144HzRunTheSameSteps) {
  marea::OceanDesc od;
  od.spectrum = {.type = marea::SpectrumType::jonswap, .wind_speed_mps = 8, .fetch_km = 50};
  od.resolution = 32;
  od.cascade_count = 2;
  od.threads = 1;
  auto ocean = marea::Ocean::create(od);
  ASSERT_TRUE(ocean.ok());
  ocean->update(5.0);
  const marea::WaterSurface sea({.ocean = &*ocean});
  std::vector<marea::BodyState> end;
  for (const int hz : {30, 60, 144}) {
    marea::BodyWorld world = make_world(1025.0);
    auto id = world.add_body({.shape = {.shape = BodyShape::box, .size_m = {2, 1, 2}}, .density_kgm3 = 500,
                              .position_m = {0, 0.2, 0}, .rotation_deg = {5, 0, 3}});
    ASSERT_TRUE(id.ok());
    for (int k = 0; k < 20 * hz; ++k) ASSERT_TRUE(world.advance(1.0 / hz, sea).ok());
    EXPECT_EQ(world.steps(), 20 * 240);
    end.push_back(*world.state(*id));
  }
  for (size_t i = 1; i < end.size(); ++i)
    for (size_t c = 0; c < 3; ++c) EXPECT_EQ(end[i].position_m[c], end[0].position_m[c]);
}

TEST(Floating, BadInputIsNamed) {
  Recorder rec;
  EXPECT_FALSE(marea::BodyWorld::create({.water_density_kgm3 = -1}, rec.logger()).ok());
  EXPECT_TRUE(rec.has("body.bad_desc", "water_density_kgm3"));
  auto w = marea::BodyWorld::create({}, rec.logger());
  ASSERT_TRUE(w.ok());
  EXPECT_FALSE(w->add_body({.name = "ghost", .shape = {.shape = BodyShape::box}}).ok());
  EXPECT_TRUE(rec.has("body.bad_desc", "body 'ghost': give density_kgm3"));
  EXPECT_FALSE(w->add_body({.name = "far", .density_kgm3 = 500, .position_m = {NAN, 0, 0}}).ok());
  EXPECT_TRUE(rec.has("body.bad_desc", "position_m"));
  EXPECT_FALSE(w->add_body({.name = "m", .shape = {.shape = BodyShape::mesh}, .density_kgm3 = 500}).ok());
  EXPECT_TRUE(rec.has("body.bad_shape"));
  EXPECT_FALSE(w->state(42).ok());
  EXPECT_TRUE(rec.has("body.bad_id", "42"));
  const marea::WaterSurface still;
  EXPECT_FALSE(w->advance(-1.0, still).ok());
  EXPECT_TRUE(rec.has("body.bad_time"));
}

}  // namespace
