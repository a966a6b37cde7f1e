// marea/spray.hpp -- the spray of a splash: droplets thrown up where a body
// enters the water fast (a stone), flying ballistically under gravity and
// gone when they fall back through the surface.
//
// The model (docs/bodies.md, "Stones: spray"): a splash of a body of mass
// m entering at speed V puts a fraction eps (SprayDesc::energy_fraction,
// an assumption of this model, not a measured constant) of its kinetic
// energy E = 1/2 m V^2 into droplets of radius r (mass m_d = rho_w 4/3 pi r^3)
// launched from the rim of its footprint, outward and up at an elevation
// of elevation_deg +- elevation_spread_deg with speeds u uniform in
// [speed_min, speed_max] x V (the splash crown's sheet leaves at speeds of
// the order of the impact speed: Truscott, Epps & Belden 2014, "Water entry
// of projectiles", Annu. Rev. Fluid Mech. 46). Their number is
// N = eps E / (1/2 m_d <u^2>), so it grows with the impact energy, at most
// max_per_splash. In flight: x(t) = x0 + u t + 1/2 g t^2 exactly (no air
// drag: a 1 cm droplet at 5 m/s is slowed by under 10 % over its flight),
// g = 9.81 m/s^2.
//
// What it does NOT do: no air drag, no break-up or merging, no droplets
// feeding back into the waves (their volume is negligible); the GL side
// draws them (marea::gl::BodyMeshes::update).
//
// Usage:
//   auto spray = marea::Spray::create({.seed = 7}, log);
//   spray->launch({.x_m = x, .y_m = 0, .z_m = z, .radius_m = 0.1, .speed_mps = 6, .mass_kg = 11, .water_density_kgm3 =
//   1025}); each step: spray->advance(dt, water);   // water: marea::WaterSurface for (const marea::SprayDroplet& d :
//   spray->droplets()) ...
//
// Errors: Result<> with "spray.bad_desc" (a parameter out of range, named),
// "spray.bad_splash", "spray.bad_time". Deterministic: the droplets of
// splash k draw their numbers from (seed, k, droplet index).
// Thread safety: not safe to modify from two threads.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "marea/body_shapes.hpp"
#include "marea/log.hpp"
#include "marea/result.hpp"
#include "marea/water_surface.hpp"

namespace marea {

struct SprayDesc {
  uint64_t seed = 1;
  double droplet_radius_m = 0.01;    // [1e-4, 0.1] m
  double energy_fraction = 0.02;     // eps, [0, 1]
  double speed_min = 0.3;            // of the impact speed, [0, speed_max]
  double speed_max = 0.8;            // [speed_min, 5]
  double elevation_deg = 60;         // launch elevation above the horizontal, (0, 90]
  double elevation_spread_deg = 20;  // +- uniform, [0, 89]
  int max_per_splash = 256;          // [0, 1e5]
  int max_droplets = 4096;           // in flight at once, [0, 1e6]; older ones go first
  double max_age_s = 20;             // a droplet older than this is removed, (0, 1e4]
};

struct SprayDroplet {
  Vec3d position_m = {0, 0, 0};
  Vec3d velocity_mps = {0, 0, 0};
  double age_s = 0;
  uint32_t splash = 0;  // index of the splash that launched it
};

// A splash: where and how fast a body entered the water.
struct SpraySplash {
  double x_m = 0, y_m = 0, z_m = 0;  // the impact point (centre of the footprint, on the surface)
  double radius_m = 0;               // the footprint's radius, (0, 1e3] m: droplets leave from its rim
  double speed_mps = 0;              // the body's downward speed, [0, 1e3]
  double mass_kg = 0;                // the body's mass, [0, 1e9]
  double water_density_kgm3 = 1000;  // (0, 1e5]
};

class Spray {
 public:
  // @errors "spray.bad_desc".
  static Result<Spray> create(const SprayDesc& desc = {}, const Logger& log = {});
  const SprayDesc& desc() const { return desc_; }

  // The number of droplets a splash launches: eps E / (1/2 m_d <u^2>),
  // rounded, at most max_per_splash.
  static int droplet_count(const SprayDesc& desc, const SpraySplash& splash);
  // Launches a splash's droplets. Returns how many. @errors "spray.bad_splash".
  Result<int> launch(const SpraySplash& splash);
  // Flies every droplet dt_s (exact ballistics) and removes those that
  // fell back through `water` (below its height there while descending)
  // or grew older than max_age_s. @errors "spray.bad_time".
  Result<void> advance(double dt_s, const WaterSurface& water);
  std::span<const SprayDroplet> droplets() const { return droplets_; }
  uint32_t splashes() const { return splashes_; }

 private:
  Spray(const SprayDesc& desc, const Logger& log) : desc_(desc), log_(log) {}
  SprayDesc desc_;
  Logger log_;
  std::vector<SprayDroplet> droplets_ = {};
  std::vector<QueryPoint> points_ = {};  // scratch of advance()
  std::vector<double> heights_ = {};
  uint32_t splashes_ = 0;
};

}  // namespace marea
