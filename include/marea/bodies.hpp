// marea/bodies.hpp -- rigid bodies floating on the water that is drawn:
// hydrostatic pressure integrated over each hull triangle's submerged part,
// cut at the surface that marea::WaterSurface answers for (the FFT ocean
// plus the dynamic waves, as the renderer composes them), hydrodynamic
// drag, gravity, a heave added mass, and a fixed-step integrator.
//
// Bodies make waves through BodyWaveCoupling (below): each hull presses
// its pressure patch on a WaveField, whose waves it then feels.
//
// Boats carry a thrust and a rudder at the stern (BodyControls).
//
// The wind (BodyWorld::set_wind) drags on their emerged part.
//
// A body that enters the water from the air is slowed by the entry impulse
// (von Karman's added mass of its growing footprint, HydroCoefficients).
//
// What it does NOT do (yet): no slamming on hull panels, no collisions between bodies or with the terrain
// (bodies interact only through the water; no collision engine is invented
// here), no fluid flow around the hull beyond the drag terms below.
//
// The model (docs/bodies.md has the equations, sources and measured figures):
//   * Hydrostatics (Kerner 2015, "Water interaction model for boats in
//     video games", Game Developer / Gamasutra, part 1; the method of
//     asv_wave_sim): for each triangle, the depth below the surface
//     d = eta(x, z) - y at its vertices; the submerged part (the triangle
//     cut where d = 0, linearly along its edges) carries the pressure
//     p = rho g d, linear over it, so its force is exactly
//     -A n (p1 + p2 + p3) / 3 and it acts at the centre of pressure
//     ((sum p)(sum x) + sum p_i x_i) / (4 sum p).
//   * Drag on every submerged part, at its centroid, against the water's
//     velocity at the body (WaterSurface::query: orbital velocity of the
//     FFT waves plus the dynamic waves' vertical velocity): pressure drag
//     -1/2 rho C_p A |v_n| v_n n on the normal component (C_p = 0.5 per
//     face: front and back faces together give a cube's C_D ~ 1.0, Hoerner
//     1965 "Fluid-Dynamic Drag", ch. 3) plus a linear term -c_lin A v_n n
//     (Kerner 2015, part 2: C_PD1 = 10 kg m^-2 s^-1 as there), and skin
//     friction -1/2 rho C_f A |v_t| v_t with the ITTC 1957 line
//     C_f = 0.075 / (log10 Re - 2)^2, Re = |v| L / nu (L: the body's
//     length).
//   * Added mass in heave: the vertical acceleration is F_y / (m + m_a),
//     m_a = C_a rho V_submerged, C_a = 0.5 (a sphere's added mass in
//     unbounded fluid, DNV-RP-C205 (2010) Table A-2; documented, a
//     parameter).
//   * Integration: semi-implicit (symplectic) Euler at a fixed internal
//     step (default 1/240 s) with the forces of the start of the step,
//     quaternion orientation renormalised each step, Euler's equations for
//     the rotation in the body frame. advance(dt) of any caller step runs
//     whole internal steps (as WaveField::advance): 30, 60 and 144 Hz
//     callers run the same steps. The water is what the caller passes for
//     the whole advance (advance it first, to the same time).
//
// Frame: world (x, y, z) metres, y up, still water at y = 0. A body's mesh
// is in its own frame about its centre of mass; its pose is the position
// of the centre of mass and the rotation body -> world.
//
// Usage:
//   auto world = marea::BodyWorld::create({.water_density_kgm3 = 1000}, log);
//   auto box = world->add_body({.name = "box", .shape = {.shape = marea::BodyShape::box, .size_m = {2, 1, 2}},
//                               .density_kgm3 = 500, .position_m = {0, 0.3, 0}});
//   marea::WaterSurface water({.waves = &field});    // what is drawn
//   world->advance(frame_dt, water);
//   marea::BodyState s = world->state(*box);         // pose and velocities
//
// Engines with their own rigid-body solver use water_forces() alone.
//
// Errors: Result<> with "body.bad_desc" (a parameter out of range, named),
// "body.bad_shape", "body.bad_id", "body.bad_time". Warnings: "body.behind"
// (advance dropped time). Nothing throws or prints.
// Thread safety: a BodyWorld is not safe to modify from two threads; const
// calls may run concurrently after a modifying call returns. Results do
// not depend on the number of threads (BodyWorldDesc::threads: each body's
// step reads only the water and writes only that body).
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "marea/body_shapes.hpp"
#include "marea/log.hpp"
#include "marea/result.hpp"
#include "marea/water_surface.hpp"
#include "marea/waves.hpp"

namespace marea {

using Quatd = std::array<double, 4>;  // (w, x, y, z), unit

// Pose and motion of a body's centre of mass.
struct BodyState {
  Vec3d position_m = {0, 0, 0};
  Quatd orientation = {1, 0, 0, 0};           // body -> world
  Vec3d velocity_mps = {0, 0, 0};
  Vec3d angular_velocity_radps = {0, 0, 0};   // world frame
};

// The drag and added-mass coefficients (see the header comment).
struct HydroCoefficients {
  double pressure_drag = 0.5;        // C_p per face, [0, 10]
  double linear_drag_kgm2s = 10.0;   // c_lin, [0, 1e5] kg m^-2 s^-1
  bool skin_friction = true;         // ITTC 1957 C_f
  double added_mass = 0.5;           // C_a in heave, [0, 5]
  double water_viscosity_m2ps = 1.0e-6;
  // The water-entry impulse (BodyWorld only; docs/bodies.md, "Stones: the
  // entry impulse"): while a body that was dry enters the water, the
  // added mass of the water its growing footprint sets moving,
  // m_e = (4/3) rho c^3 (von Karman 1929; c = sqrt(footprint / pi)),
  // shares the body's vertical momentum: (m + m_e) (v_y - w) is kept.
  bool entry_impulse = true;
};

// What the water does to a body now.
struct WaterForces {
  Vec3d force_N = {0, 0, 0};          // hydrostatic + drag + wind (no gravity)
  Vec3d torque_Nm = {0, 0, 0};        // about the centre of mass, world frame
  Vec3d buoyancy_N = {0, 0, 0};       // the hydrostatic part alone
  Vec3d drag_N = {0, 0, 0};           // the drag part alone
  Vec3d wind_N = {0, 0, 0};           // the wind's drag on the emerged part alone
  double radiation_N = 0;             // heave radiation damping, -B (v_y - w) (BodyWorld::set_radiation_damping)
  Vec3d water_velocity_mps = {0, 0, 0};  // the water's velocity at the centre (0 where unknown), what the drag used
  double emerged_area_m2 = 0;         // area of the emerged triangle parts (counted with a wind only)
  double submerged_volume_m3 = 0;     // buoyancy_N.y / (rho g): the displaced volume
  double wetted_area_m2 = 0;          // area of the submerged triangle parts
  // Horizontal projection of the submerged parts that face down, sum of
  // max(0, -A n_y): the wetted footprint (pi c^2 for a sphere's cap).
  double footprint_m2 = 0;
  // BodyWorld only: the water-entry impulse of the last step as a mean
  // force over it, N (vertical; HydroCoefficients::entry_impulse), and
  // the entry added mass (4/3) rho c^3 it shared the momentum with, kg.
  double entry_N = 0;
  double entry_added_mass_kg = 0;
  double waterline_height_m = 0;      // mean surface height under the body's vertices
  double draft_m = 0;                 // surface height at the centre minus the body's lowest point
  // BodyWorld only (water_forces leaves them zero): a boat's thrust and its
  // rudder's lift and drag (BodyControls), included in force_N / torque_Nm.
  Vec3d thrust_N = {0, 0, 0};
  Vec3d rudder_N = {0, 0, 0};
};

// Wind drag on the emerged part (docs/bodies.md, "Wind"): on each
// triangle's part above the surface, -1/2 rho_air C_p A |v_n| v_n n with v
// the part's velocity less the wind's and C_p the water's pressure_drag per
// face (front and back faces of a box together: C_D = 2 C_p = 1.0, Hoerner
// 1965 ch. 3), rho_air of the ISA at sea level. The wind is the 10 m wind at
// every height (no boundary-layer profile: an overestimate near the water).
inline constexpr double kAirDensity_kgm3 = 1.225;

// The forces on `mesh` (body frame, about its centre of mass) in `state`
// from `water` and the wind `wind_mps` (world, m/s); `length_m` is the
// Reynolds length of the skin friction. Pure: for engines that integrate
// bodies themselves.
WaterForces water_forces(const TriangleMesh& mesh, const BodyState& state, const WaterSurface& water,
                         double water_density_kgm3, double length_m, const HydroCoefficients& coefficients = {},
                         const Vec3d& wind_mps = {0, 0, 0});

enum class BodyMotion { free, prescribed };

// A boat's controls (docs/bodies.md, "Boats: thrust and rudder"), applied
// at its stern: the point of the body frame at the largest z (the boat's
// transom; bow toward -z) and the lowest y (the propeller and rudder sit
// under the hull), on the centre line x = 0.
//   * Thrust: thrust_N along the hull's forward axis (-z of its frame).
//   * Rudder: a low-aspect-ratio foil in the water's flow at the stern
//     (the body's velocity there less the water's): lift
//     L = 1/2 rho C_L(alpha) A U^2 across the flow, drag
//     D = 1/2 rho C_D(alpha) A U^2 along it (rudder_coefficients).
//     A rudder out of the water still acts (no emergence test).
struct BodyControls {
  double thrust_N = 0;    // |.| <= 1e7 N; negative: astern
  double rudder_deg = 0;  // |.| <= 90; positive: trailing edge to starboard (+x), the bow turns to starboard
};
struct RudderDesc {
  // [0, 1e4]; 0: a boat shape gets 0.1 (L / 6 m)^2 (a 6 m runabout's
  // 0.25 m x 0.4 m blade), any other shape no rudder.
  double area_m2 = 0;
  double aspect_ratio = 1.5;  // span^2 / area, (0, 20]
  double stall_deg = 25;      // (0, 60]: the lift falls to the flat plate's past it
};
// C_L, C_D of the rudder at angle of attack alpha (radians, any value):
// below stall the lift slope of a finite wing by Prandtl's lifting line,
// a = a0 / (1 + a0 / (pi AR)) with a0 = 2 pi: dC_L/dalpha = 2 pi AR / (AR + 2)
// (Anderson, "Fundamentals of Aerodynamics", ch. 5; Molland & Turnock 2007,
// "Marine Rudders and Control Surfaces", ch. 3, for rudders; Helmbold's 1942
// low-AR form would give 2.09 instead of 2.69 /rad at AR = 1.5),
// with induced drag C_D = C_D0 + C_L^2 / (pi AR) (C_D0 = 0.013, ibid.);
// past stall a flat plate in separated flow: normal force C_N = 1.2 sin alpha
// (Hoerner 1965, "Fluid-Dynamic Drag", 3-16), C_L = C_N cos alpha,
// C_D = C_N sin alpha. Returns {C_L, C_D}; C_L is odd in alpha.
std::array<double, 2> rudder_coefficients(double alpha_rad, const RudderDesc& rudder);

struct BodyDesc {
  std::string name = {};
  BodyShapeDesc shape = {};      // the shape, or BodyShape::mesh with `mesh`
  TriangleMesh mesh = {};        // used when shape.shape == mesh (body frame; re-centred on its centroid)
  double density_kgm3 = 0;       // > 0: mass = density x volume; or give mass_kg
  double mass_kg = 0;            // > 0: overrides density (inertia scaled to it)
  Vec3d position_m = {0, 0, 0};  // centre of mass, world
  // Rotation, degrees, about the world x, then y, then z axes (R = Rz Ry Rx).
  Vec3d rotation_deg = {0, 0, 0};
  Vec3d velocity_mps = {0, 0, 0};
  Vec3d angular_velocity_radps = {0, 0, 0};
  BodyMotion motion = BodyMotion::free;  // prescribed: moves at velocity_mps, forces only measured
  HydroCoefficients hydro = {};
  BodyControls controls = {};  // thrust and rudder at the start (free bodies only)
  RudderDesc rudder = {};
};
using BodyId = uint32_t;

// g = 9.81 m/s^2 everywhere, as in the wave field and the ocean core.
struct BodyWorldDesc {
  double water_density_kgm3 = 1000.0;       // (0, 1e5]; 1025 for sea water
  double time_step_s = 1.0 / 240.0;         // fixed internal step, (0, 0.1]
  int max_steps_per_advance = 960;          // >= 1; older time is dropped ("body.behind")
  double floor_y_m = -std::numeric_limits<double>::infinity();  // a body whose centre sinks below rests there (stones)
  // Threads a step splits the bodies over (the caller's counted; 0 = all
  // cores). On one thread when the water has an Ocean with its own pool
  // (its queries run on that pool, which one thread at a time may use).
  unsigned threads = 1;
};

class WorkerPool;  // marea/worker_pool.hpp

namespace detail {
struct BodyWorldState;  // src/sim/bodies.cpp
}  // namespace detail

class BodyWorld {
 public:
  // @errors "body.bad_desc". @thread_safety any thread.
  static Result<BodyWorld> create(const BodyWorldDesc& desc = {}, const Logger& log = {});
  BodyWorld(BodyWorld&&) noexcept;
  BodyWorld& operator=(BodyWorld&&) noexcept;
  ~BodyWorld();

  const BodyWorldDesc& desc() const;
  // @errors "body.bad_desc", "body.bad_shape".
  Result<BodyId> add_body(const BodyDesc& desc);
  Result<void> remove_body(BodyId id);  // @errors "body.bad_id"
  std::vector<BodyId> bodies() const;   // in the order they were added

  // Runs every whole internal step that fits in the accumulated caller
  // time against `water`. @errors "body.bad_time" (nothing changes).
  Result<void> advance(double dt_s, const WaterSurface& water);
  double time_s() const;
  int64_t steps() const;

  // @errors "body.bad_id".
  Result<BodyState> state(BodyId id) const;
  Result<WaterForces> forces(BodyId id) const;  // of the last step
  Result<MassProperties> mass(BodyId id) const; // mass, volume, inertia about the centre of mass
  Result<std::string> name(BodyId id) const;
  // The body's mesh in its own frame about its centre of mass (for drawing).
  Result<const TriangleMesh*> mesh(BodyId id) const;
  // Sets a body's state (tests, a caller steering a prescribed body).
  Result<void> set_state(BodyId id, const BodyState& state);
  // A boat's thrust and rudder from now on (BodyControls).
  // @errors "body.bad_id", "body.bad_desc" (a control out of range, named).
  Result<void> set_controls(BodyId id, const BodyControls& controls);
  // A heave radiation damping B, kg/s: the force -B (v_y - w) (w the
  // water's vertical velocity at the body) at the centre of mass, for the
  // energy a body's radiated waves carry away when it does not feel them
  // (BodyWaveCoupling estimates B from that energy). 0 by default.
  // @errors "body.bad_id", "body.bad_desc" (negative or not finite).
  Result<void> set_radiation_damping(BodyId id, double kg_per_s);
  Result<double> radiation_damping(BodyId id) const;  // @errors "body.bad_id"
  Result<BodyControls> controls(BodyId id) const;  // @errors "body.bad_id"
  // The wind at 10 m (world, m/s; y ignored: set to 0) that blows on every
  // body's emerged part from now on. @errors "body.bad_desc" (not finite, or
  // faster than 100 m/s).
  Result<void> set_wind(const Vec3d& velocity_mps);
  Vec3d wind() const;
  // The pool of BodyWorldDesc::threads (nullptr on one thread), for work
  // across the bodies outside a step (BodyWaveCoupling::update); one
  // thread at a time may use it, never during advance.
  WorkerPool* pool() const;

 private:
  explicit BodyWorld(std::unique_ptr<detail::BodyWorldState> impl);
  std::unique_ptr<detail::BodyWorldState> impl_;
};

// Two-way coupling of bodies and the dynamic waves: bodies make the waves
// they should, and feel the waves of the world. Each frame, after
// BodyWorld::advance and before advancing the fields with the same dt:
//   coupling.update(world, field, felt, dt, &radiated);
// measures each body's submerged volume by world cell against `felt` (the
// triangles' submerged parts projected on the horizontal, -A n_y times
// their mean depth: the integral of the buoyancy, over cells of about a
// quarter of the body's size and at least three texels) and hands `field`
// -- and `radiated`, a second field of the same desc that holds only the
// bodies' waves -- as volume rates over dt (WaveField::add_volume_rate):
// (1) the change of the whole displaced volume as a ring around the hull
// (a bobbing box radiates rings) and (2) the volume that moved between
// cells (water pushed up ahead of a moving hull and drawn down behind it:
// its Kelvin wake). A body's first update only records its volume (a body
// placed afloat makes no rings).
// The bodies float on `felt` = the surface with `radiated` taken away
// (WaterSurfaceDesc::waves_excluded): they feel the ocean, the stones and
// the disturbances, never the waves bodies made -- a radiated wave that
// comes back to its body in a closed window, or focuses under it from its
// own ring, fed the heave (measured: 3.25x its first heave in 60 s in a 32 m
// window) -- so no self-excitation, by construction; bodies do not rock on
// each other's wakes either (documented in docs/bodies.md). What the
// radiated waves take from a body is given back to it as a heave damping
// measured from energy (BodyWorld::set_radiation_damping): the power its
// sources put into the radiated field, P = rho g sum_s q_s <eta_R>_s (q_s
// a source's volume rate, <eta_R>_s the radiated height averaged over its
// Gaussian: the work of raising water there), and the body's heave speed
// relative to the water, both averaged over 2 s: B = <P> / <v^2> (0 while
// <P> <= 0) -- the linear damping that removes from the body what its
// waves carry away. Without `radiated` they feel everything in `field`,
// their own waves included, and get no such damping.
// @errors "body.bad_time", the fields' "waves.bad_source"; a body whose
// cells lie outside the field's window adds nothing there (not an error).
class BodyWaveCoupling {
 public:
  Result<void> update(BodyWorld& world, WaveField& field, const WaterSurface& felt, double dt_s,
                      WaveField* radiated = nullptr);
  // The volume rates handed to the field by the last update, m^3/s.
  const std::vector<WavePointSource>& sources() const { return sources_; }

 private:
  struct Record {
    BodyId id = 0;
    double cell_m = 0;
    std::map<std::pair<int64_t, int64_t>, double> cells = {};  // world cell -> submerged m^3
    double volume_m3 = 0;
    double waterplane_m2 = 0;
    std::array<double, 2> centre_m = {0, 0};  // volume-weighted (x, z)
    double power_W = 0;                       // <P> into the radiated field, 2 s average
    double heave2 = 0;                        // <(v_y - w)^2>, 2 s average
  };
  std::vector<Record> last_;
  std::vector<WavePointSource> sources_;
};

// Rotation body -> world of R = Rz Ry Rx (degrees) as a unit quaternion.
Quatd quaternion_from_euler_deg(const Vec3d& rotation_deg);
// v rotated by the unit quaternion q.
Vec3d rotate(const Quatd& q, const Vec3d& v);

}  // namespace marea
