// bodies.cpp -- the body world: descriptions checked, mass properties, and
// the fixed-step integration against the water (marea/bodies.hpp).
#include "marea/bodies.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "body_controls.hpp"
#include "body_math.hpp"
#include "logged_error.hpp"
#include "marea/ocean.hpp"
#include "marea/worker_pool.hpp"

namespace marea {

using detail::add;
using detail::cross;
using detail::mul;
using detail::scale;
using detail::sub;

namespace {

constexpr double kG = 9.81;

using detail::num;

struct Body {
  BodyId id = 0;
  std::string name;
  TriangleMesh mesh;  // about the centre of mass
  MassProperties mass;
  Mat3d inertia_inv_body{};
  double length_m = 1;  // longest extent, for the skin friction's Reynolds number
  BodyMotion motion = BodyMotion::free;
  HydroCoefficients hydro;
  BodyControls controls;
  RudderDesc rudder;      // area resolved (0: none)
  Vec3d stern_m{};        // body frame: (0, lowest y, largest z)
  BodyState state;
  WaterForces forces;
  double radiation_damping_kgps = 0;  // BodyWorld::set_radiation_damping
  // Water entry (entry_impulse): dry at the last step; entering the water
  // (from the first wet step after a dry one while the footprint grows);
  // the entry added mass the momentum is shared with so far, kg.
  bool dry = false;
  bool entering = false;
  double entry_mass_kg = 0;
};

constexpr double kPi = 3.14159265358979323846;

// The water-entry impulse (von Karman 1929, "The impact on seaplane floats
// during landing", NACA TN 321; for a body of revolution Shiffman & Spencer
// 1945): the water a body entering from the air sets moving is the added
// mass of the disk of its wetted footprint, m_e = (4/3) rho c^3 (half the
// 8/3 rho c^3 of a disk broadside in unbounded fluid, Lamb 1932 sec. 108),
// c = sqrt(footprint / pi) -- c^2 = 2 R h for a sphere (von Karman's
// geometric wetting; Wagner's 1932 pile-up, c^2 = 3 R h, would give 1.84x
// the added mass). The slamming force is d(m_e V)/dt: over a step the
// vertical momentum (m + m_e)(v_y - w) is kept while m_e grows, so the
// body loses the speed the water gains. Applied at the centre of mass
// (no torque), only while entering: from the first wet step after a dry
// one while the footprint grows and the body moves down into the water.
// A sphere ends its entry with m_e = (4/3) rho R^3 and its speed reduced
// by m / (m + m_e). Bodies placed in the water never enter.
void water_entry(Body& b, double rho, double dt) {
  BodyState& s = b.state;
  WaterForces& f = b.forces;
  if (!(f.submerged_volume_m3 > 0)) {
    b.dry = true;
    b.entering = false;
    b.entry_mass_kg = 0;
    return;
  }
  if (b.dry) b.entering = true;
  b.dry = false;
  f.entry_added_mass_kg = b.entry_mass_kg;
  if (!b.entering) return;
  const double c = std::sqrt(std::max(f.footprint_m2, 0.0) / kPi);
  const double me = 4.0 / 3.0 * rho * c * c * c;
  const double vrel = s.velocity_mps[1] - f.water_velocity_mps[1];
  if (!(me > b.entry_mass_kg && vrel < 0)) {
    b.entering = false;
    return;
  }
  const double m = b.mass.mass_kg;
  const double dv = vrel * (b.entry_mass_kg - me) / (m + me);  // > 0: slows the descent
  s.velocity_mps[1] += dv;
  f.entry_N = m * dv / dt;
  b.entry_mass_kg = me;
  f.entry_added_mass_kg = me;
}

}  // namespace

namespace detail {
struct BodyWorldState {
  BodyWorldDesc desc;
  Logger log;
  std::vector<Body> bodies;
  BodyId next_id = 1;
  int64_t steps = 0;
  double caller_time_s = 0;
  Vec3d wind_mps{0, 0, 0};
  std::unique_ptr<WorkerPool> pool;  // desc.threads != 1

  Body* find(BodyId id) {
    for (Body& b : bodies)
      if (b.id == id) return &b;
    return nullptr;
  }
  const Body* find(BodyId id) const { return const_cast<BodyWorldState*>(this)->find(id); }
  Error bad_id(BodyId id) const {
    return logged_error(log, "body.bad_id", "no body with id " + std::to_string(id));
  }
  void step(const WaterSurface& water);
  void step_body(Body& b, const WaterSurface& water) const;
};

// One internal step: forces at the start, then semi-implicit Euler. The
// bodies do not see each other within a step, so they are split over the
// pool in contiguous chunks (the same result for any thread count); an
// Ocean with a pool of its own splits each hull's queries instead.
void BodyWorldState::step(const WaterSurface& water) {
  const Ocean* ocean = water.desc().ocean;
  WorkerPool* p = ocean != nullptr && ocean->desc().threads != 1 ? nullptr : pool.get();
  parallel_for(p, bodies.size(), [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) step_body(bodies[i], water);
  });
  ++steps;
}

void BodyWorldState::step_body(Body& b, const WaterSurface& water) const {
  const double dt = desc.time_step_s, rho = desc.water_density_kgm3;
  {
    BodyState& s = b.state;
    b.forces = water_forces(b.mesh, s, water, rho, b.length_m, b.hydro, wind_mps);
    if (b.motion == BodyMotion::prescribed) {
      s.position_m = add(s.position_m, scale(s.velocity_mps, dt));
      return;
    }
    if (b.controls.thrust_N != 0 || b.rudder.area_m2 > 0) {
      const Vec3d& u = b.forces.water_velocity_mps;  // the query water_forces made
      const detail::ControlForces c = detail::control_forces(s, b.stern_m, b.controls, b.rudder, rho, u);
      b.forces.thrust_N = c.thrust_N;
      b.forces.rudder_N = c.rudder_N;
      b.forces.force_N = add(b.forces.force_N, add(c.thrust_N, c.rudder_N));
      b.forces.torque_Nm = add(b.forces.torque_Nm, c.torque_Nm);
    }
    if (b.hydro.entry_impulse) water_entry(b, rho, dt);
    if (b.radiation_damping_kgps > 0) {
      b.forces.radiation_N = -b.radiation_damping_kgps * (s.velocity_mps[1] - b.forces.water_velocity_mps[1]);
      b.forces.force_N[1] += b.forces.radiation_N;
    }
    const double m = b.mass.mass_kg;
    // Linear: gravity and the water; the heave added mass C_a rho V_sub.
    Vec3d f = b.forces.force_N;
    f[1] -= m * kG;
    const double added = b.hydro.added_mass * rho * std::max(b.forces.submerged_volume_m3, 0.0);
    const Vec3d a{f[0] / m, f[1] / (m + added), f[2] / m};
    s.velocity_mps = add(s.velocity_mps, scale(a, dt));
    s.position_m = add(s.position_m, scale(s.velocity_mps, dt));
    // Rotation: Euler's equations in the body frame, I w' = tau - w x I w.
    const Quatd q = s.orientation, qc = conj(q);
    const Vec3d w_body = rotate(qc, s.angular_velocity_radps);
    const Vec3d tau_body = rotate(qc, b.forces.torque_Nm);
    const Vec3d iw = mul(b.mass.inertia_kgm2, w_body);
    const Vec3d dw = mul(b.inertia_inv_body, sub(tau_body, cross(w_body, iw)));
    const Vec3d w_new = add(w_body, scale(dw, dt));
    s.angular_velocity_radps = rotate(q, w_new);
    // q' = q + dt/2 (0, w_world) q
    const Vec3d& w = s.angular_velocity_radps;
    const Quatd dq = qmul(Quatd{0, w[0], w[1], w[2]}, q);
    s.orientation = normalized({q[0] + 0.5 * dt * dq[0], q[1] + 0.5 * dt * dq[1], q[2] + 0.5 * dt * dq[2],
                                q[3] + 0.5 * dt * dq[3]});
    if (s.position_m[1] < desc.floor_y_m) {  // resting on the floor: no further sinking
      s.position_m[1] = desc.floor_y_m;
      s.velocity_mps = {0, 0, 0};
      s.angular_velocity_radps = {0, 0, 0};
    }
  }
}

std::optional<std::string> bad_controls(const BodyControls& c) {
  if (!(std::isfinite(c.thrust_N) && std::abs(c.thrust_N) <= 1e7))
    return "controls.thrust_N = " + num(c.thrust_N) + ": must be finite, |.| <= 1e7 N";
  if (!(std::isfinite(c.rudder_deg) && std::abs(c.rudder_deg) <= 90))
    return "controls.rudder_deg = " + num(c.rudder_deg) + ": must be in [-90, 90]";
  return std::nullopt;
}
}  // namespace detail

Result<BodyWorld> BodyWorld::create(const BodyWorldDesc& d, const Logger& log) {
  auto bad = [&](const std::string& what) { return detail::logged_error(log, "body.bad_desc", what); };
  if (!(d.water_density_kgm3 > 0 && d.water_density_kgm3 <= 1e5))
    return bad("water_density_kgm3 = " + num(d.water_density_kgm3) + ": must be in (0, 1e5]");
  if (!(d.time_step_s > 0 && d.time_step_s <= 0.1))
    return bad("time_step_s = " + num(d.time_step_s) + ": must be in (0, 0.1] s");
  if (d.max_steps_per_advance < 1)
    return bad("max_steps_per_advance = " + std::to_string(d.max_steps_per_advance) + ": must be >= 1");
  if (std::isnan(d.floor_y_m)) return bad("floor_y_m is NaN");
  auto s = std::make_unique<detail::BodyWorldState>();
  s->desc = d;
  s->log = log;
  if (d.threads != 1) s->pool = std::make_unique<WorkerPool>(d.threads);
  return BodyWorld(std::move(s));
}

BodyWorld::BodyWorld(std::unique_ptr<detail::BodyWorldState> impl) : impl_(std::move(impl)) {}
BodyWorld::BodyWorld(BodyWorld&&) noexcept = default;
BodyWorld& BodyWorld::operator=(BodyWorld&&) noexcept = default;
BodyWorld::~BodyWorld() = default;

const BodyWorldDesc& BodyWorld::desc() const { return impl_->desc; }
double BodyWorld::time_s() const { return static_cast<double>(impl_->steps) * impl_->desc.time_step_s; }
int64_t BodyWorld::steps() const { return impl_->steps; }

Result<BodyId> BodyWorld::add_body(const BodyDesc& d) {
  const Logger& log = impl_->log;
  const std::string who = d.name.empty() ? std::string("body") : "body '" + d.name + "'";
  auto bad = [&](const std::string& what) { return detail::logged_error(log, "body.bad_desc", who + ": " + what); };
  auto finite3 = [](const Vec3d& v, double limit) {
    return std::all_of(v.begin(), v.end(), [limit](double c) { return std::isfinite(c) && std::abs(c) <= limit; });
  };
  if (!finite3(d.position_m, 1e7)) return bad("position_m must be finite, |.| <= 1e7 m");
  if (!finite3(d.rotation_deg, 1e4)) return bad("rotation_deg must be finite, |.| <= 1e4");
  if (!finite3(d.velocity_mps, 1e3)) return bad("velocity_mps must be finite, |.| <= 1000 m/s");
  if (!finite3(d.angular_velocity_radps, 1e3)) return bad("angular_velocity_radps must be finite, |.| <= 1000 rad/s");
  const bool by_mass = d.mass_kg > 0;
  if (!by_mass && !(d.density_kgm3 > 0 && d.density_kgm3 <= 1e5))
    return bad("give density_kgm3 in (0, 1e5] or mass_kg > 0 (density " + num(d.density_kgm3) + ", mass " +
               num(d.mass_kg) + ")");
  if (by_mass && !(std::isfinite(d.mass_kg) && d.mass_kg <= 1e9)) return bad("mass_kg = " + num(d.mass_kg) + ": must be <= 1e9");
  const HydroCoefficients& k = d.hydro;
  if (!(k.pressure_drag >= 0 && k.pressure_drag <= 10)) return bad("hydro.pressure_drag must be in [0, 10]");
  if (!(k.linear_drag_kgm2s >= 0 && k.linear_drag_kgm2s <= 1e5)) return bad("hydro.linear_drag_kgm2s must be in [0, 1e5]");
  if (!(k.added_mass >= 0 && k.added_mass <= 5)) return bad("hydro.added_mass must be in [0, 5]");
  if (!(k.water_viscosity_m2ps > 0 && k.water_viscosity_m2ps <= 1)) return bad("hydro.water_viscosity_m2ps must be in (0, 1]");
  if (std::optional<std::string> why = detail::bad_controls(d.controls)) return bad(*why);
  const RudderDesc& r = d.rudder;
  if (!(r.area_m2 >= 0 && r.area_m2 <= 1e4)) return bad("rudder.area_m2 = " + num(r.area_m2) + ": must be in [0, 1e4]");
  if (!(r.aspect_ratio > 0 && r.aspect_ratio <= 20))
    return bad("rudder.aspect_ratio = " + num(r.aspect_ratio) + ": must be in (0, 20]");
  if (!(r.stall_deg > 0 && r.stall_deg <= 60)) return bad("rudder.stall_deg = " + num(r.stall_deg) + ": must be in (0, 60]");

  Body b;
  if (d.shape.shape == BodyShape::mesh) {
    if (Result<void> ok = validate_mesh(d.mesh, who, log); !ok) return ok.error();
    b.mesh = d.mesh;
  } else {
    Result<TriangleMesh> m = make_body_mesh(d.shape, log);
    if (!m) return m.error();
    b.mesh = std::move(*m);
  }
  b.mass = mass_properties(b.mesh, by_mass ? 1.0 : d.density_kgm3);
  if (by_mass) {  // the inertia of uniform density, scaled to the given mass
    const double f = d.mass_kg / b.mass.mass_kg;
    b.mass.mass_kg = d.mass_kg;
    for (auto& row : b.mass.inertia_kgm2)
      for (double& c : row) c *= f;
  }
  // Re-centre the mesh on its centre of mass.
  Vec3d lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (Vec3d& v : b.mesh.vertices) {
    v = sub(v, b.mass.centroid_m);
    for (size_t i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], v[i]);
      hi[i] = std::max(hi[i], v[i]);
    }
  }
  b.mass.centroid_m = {0, 0, 0};
  b.length_m = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  b.inertia_inv_body = detail::inverse(b.mass.inertia_kgm2);
  b.id = impl_->next_id++;
  b.name = d.name;
  b.motion = d.motion;
  b.hydro = d.hydro;
  b.controls = d.controls;
  b.rudder = d.rudder;
  if (b.rudder.area_m2 == 0 && d.shape.shape == BodyShape::boat)
    b.rudder.area_m2 = 0.1 * (d.shape.length_m / 6.0) * (d.shape.length_m / 6.0);
  b.stern_m = {0.0, lo[1], hi[2]};
  b.state = {.position_m = d.position_m,
             .orientation = quaternion_from_euler_deg(d.rotation_deg),
             .velocity_mps = d.velocity_mps,
             .angular_velocity_radps = d.angular_velocity_radps};
  impl_->bodies.push_back(std::move(b));
  return impl_->bodies.back().id;
}

Result<void> BodyWorld::remove_body(BodyId id) {
  auto& v = impl_->bodies;
  const auto it = std::find_if(v.begin(), v.end(), [id](const Body& b) { return b.id == id; });
  if (it == v.end()) return impl_->bad_id(id);
  v.erase(it);
  return {};
}

std::vector<BodyId> BodyWorld::bodies() const {
  std::vector<BodyId> ids;
  for (const Body& b : impl_->bodies) ids.push_back(b.id);
  return ids;
}

Result<void> BodyWorld::advance(double dt_s, const WaterSurface& water) {
  detail::BodyWorldState& m = *impl_;
  if (!std::isfinite(dt_s) || dt_s < 0)
    return detail::logged_error(m.log, "body.bad_time", "advance(dt_s = " + num(dt_s) + "): must be finite and >= 0 s");
  const double dt = m.desc.time_step_s;
  m.caller_time_s += dt_s;
  // As WaveField::advance: whole steps by the caller's clock, with a 1e-6
  // step of slack so sums of 1/144 s do not lose a step to rounding.
  int64_t todo = static_cast<int64_t>(std::floor(m.caller_time_s / dt + 1e-6)) - m.steps;
  if (todo > m.desc.max_steps_per_advance) {
    const int64_t dropped = todo - m.desc.max_steps_per_advance;
    m.log.warning("body.behind", "advance(" + num(dt_s) + " s) would run " + std::to_string(todo) + " steps; dropped " +
                                     std::to_string(dropped));
    m.caller_time_s -= static_cast<double>(dropped) * dt;
    todo = m.desc.max_steps_per_advance;
  }
  for (int64_t s = 0; s < todo; ++s) m.step(water);
  return {};
}

Result<BodyState> BodyWorld::state(BodyId id) const {
  if (const Body* b = impl_->find(id)) return b->state;
  return impl_->bad_id(id);
}
Result<WaterForces> BodyWorld::forces(BodyId id) const {
  if (const Body* b = impl_->find(id)) return b->forces;
  return impl_->bad_id(id);
}
Result<MassProperties> BodyWorld::mass(BodyId id) const {
  if (const Body* b = impl_->find(id)) return b->mass;
  return impl_->bad_id(id);
}
Result<std::string> BodyWorld::name(BodyId id) const {
  if (const Body* b = impl_->find(id)) return b->name;
  return impl_->bad_id(id);
}
Result<const TriangleMesh*> BodyWorld::mesh(BodyId id) const {
  if (const Body* b = impl_->find(id)) return &b->mesh;
  return impl_->bad_id(id);
}
Result<void> BodyWorld::set_state(BodyId id, const BodyState& st) {
  Body* b = impl_->find(id);
  if (!b) return impl_->bad_id(id);
  b->state = st;
  b->state.orientation = detail::normalized(st.orientation);
  return {};
}

Result<void> BodyWorld::set_controls(BodyId id, const BodyControls& c) {
  Body* b = impl_->find(id);
  if (!b) return impl_->bad_id(id);
  if (std::optional<std::string> why = detail::bad_controls(c)) {
    const std::string who = b->name.empty() ? std::string("body") : "body '" + b->name + "'";
    return detail::logged_error(impl_->log, "body.bad_desc", who + ": " + *why);
  }
  b->controls = c;
  return {};
}
Result<void> BodyWorld::set_radiation_damping(BodyId id, double kg_per_s) {
  Body* b = impl_->find(id);
  if (!b) return impl_->bad_id(id);
  if (!(std::isfinite(kg_per_s) && kg_per_s >= 0 && kg_per_s <= 1e9))
    return detail::logged_error(impl_->log, "body.bad_desc",
                                "set_radiation_damping(" + num(kg_per_s) + " kg/s): must be in [0, 1e9]");
  b->radiation_damping_kgps = kg_per_s;
  return {};
}
Result<double> BodyWorld::radiation_damping(BodyId id) const {
  const Body* b = impl_->find(id);
  if (!b) return impl_->bad_id(id);
  return b->radiation_damping_kgps;
}
Result<void> BodyWorld::set_wind(const Vec3d& v) {
  if (!(std::isfinite(v[0]) && std::isfinite(v[2]) && std::hypot(v[0], v[2]) <= 100))
    return detail::logged_error(impl_->log, "body.bad_desc",
                                "set_wind(" + num(v[0]) + ", " + num(v[2]) + "): must be finite, at most 100 m/s");
  impl_->wind_mps = {v[0], 0.0, v[2]};
  return {};
}
Vec3d BodyWorld::wind() const { return impl_->wind_mps; }
WorkerPool* BodyWorld::pool() const { return impl_->pool.get(); }

Result<BodyControls> BodyWorld::controls(BodyId id) const {
  if (const Body* b = impl_->find(id)) return b->controls;
  return impl_->bad_id(id);
}

}  // namespace marea
