// scenario_bodies.hpp (internal) -- a scenario's "bodies" as a BodyWorld,
// and the rows of bodies.csv (docs/bodies.md).
#pragma once

#include <optional>
#include <string>

#include "marea/bodies.hpp"
#include "marea/log.hpp"
#include "marea/result.hpp"
#include "marea/scenario.hpp"

namespace marea::detail {

// The world of the scenario's bodies (none: nullopt), at internal steps of
// half the waves' step, in the scenario's water density. OBJ meshes are
// read relative to the scenario file's directory. Its steps split the
// bodies over `threads` (BodyWorldDesc::threads; results do not depend on it).
// @errors "scenario.invalid" naming bodies[i] and the reason.
Result<std::optional<BodyWorld>> scenario_body_world(const Scenario& s, const Logger& log, unsigned threads = 1);

// bodies.csv: the header, then one row per body at time t_s.
inline constexpr const char* kBodiesCsvHeader =
    "t_s,body,x_m,y_m,z_m,qw,qx,qy,qz,vx_mps,vy_mps,vz_mps,wx_radps,wy_radps,wz_radps,"
    "draft_m,submerged_volume_m3,fx_N,fy_N,fz_N\n";
void append_bodies_csv(const BodyWorld& world, double t_s, std::string& csv);

}  // namespace marea::detail
