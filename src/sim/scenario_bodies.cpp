// scenario_bodies.cpp -- the scenario's bodies (marea/scenario.hpp,
// ScenarioBody) built into a BodyWorld, and their bodies.csv rows.
#include "scenario_bodies.hpp"

#include <cstdio>
#include <filesystem>

#include "logged_error.hpp"

namespace marea::detail {

Result<std::optional<BodyWorld>> scenario_body_world(const Scenario& s, const Logger& log, unsigned threads) {
  if (s.bodies.empty()) return std::optional<BodyWorld>{};
  auto world = BodyWorld::create(
      {.water_density_kgm3 = s.water.density_kgm3, .time_step_s = s.waves.time_step_s / 2, .threads = threads}, log);
  if (!world) return logged_error(log, "scenario.invalid", s.source + ": bodies: " + world.error().message);
  for (size_t i = 0; i < s.bodies.size(); ++i) {
    const ScenarioBody& b = s.bodies[i];
    const std::string path = s.source + ": bodies[" + std::to_string(i) + "]";
    BodyDesc d{.name = b.name,
               .shape = {.shape = b.shape,
                         .size_m = b.size_m,
                         .radius_m = b.radius_m,
                         .height_m = b.height_m,
                         .length_m = b.length_m},
               .density_kgm3 = b.density_kgm3,
               .mass_kg = b.mass_kg,
               .position_m = b.position_m,
               .rotation_deg = b.rotation_deg,
               .velocity_mps = b.velocity_mps,
               .motion = b.motion,
               .controls = {.thrust_N = b.thrust_N, .rudder_deg = b.rudder_deg}};
    if (b.shape == BodyShape::mesh) {
      std::filesystem::path file(b.mesh);
      if (file.is_relative()) file = std::filesystem::path(s.source).parent_path() / file;
      // generic_string: '/' on every system (Windows opens it too), so the
      // error names the mesh the way the scenario and its source are named.
      auto mesh = load_obj_mesh(file.generic_string(), log);
      if (!mesh) return logged_error(log, "scenario.invalid", path + ".mesh: " + mesh.error().message);
      d.mesh = std::move(*mesh);
    }
    if (auto id = world->add_body(d); !id)
      return logged_error(log, "scenario.invalid", path + ": " + id.error().message);
  }
  return std::optional<BodyWorld>(std::move(*world));
}

void append_bodies_csv(const BodyWorld& world, double t_s, std::string& csv) {
  char row[640];
  for (BodyId id : world.bodies()) {
    const BodyState s = *world.state(id);
    const WaterForces f = *world.forces(id);
    const std::string name = *world.name(id);
    std::snprintf(row, sizeof row,
                  "%.6f,%s,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n",
                  t_s, name.c_str(), s.position_m[0], s.position_m[1], s.position_m[2], s.orientation[0],
                  s.orientation[1], s.orientation[2], s.orientation[3], s.velocity_mps[0], s.velocity_mps[1],
                  s.velocity_mps[2], s.angular_velocity_radps[0], s.angular_velocity_radps[1],
                  s.angular_velocity_radps[2], f.draft_m, f.submerged_volume_m3, f.force_N[0], f.force_N[1],
                  f.force_N[2]);
    csv += row;
  }
}

}  // namespace marea::detail
