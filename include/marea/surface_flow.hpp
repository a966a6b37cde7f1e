// marea/surface_flow.hpp -- the surface flow: a 2D incompressible velocity
// field in a square window of world space (Stam's "stable fluids"), driven
// by the wind's drift current and by what moves through the water (moving
// disturbances, bodies), and what it carries: foam (wake and splash foam, or
// any foam the caller feeds in) and floating debris points.
//
// What it does NOT do: no waves (marea::WaveField; the flow's mean velocity
// carries them, WaveField::set_current), no rendering (the renderer uploads
// fields()), no vertical structure (one depth-averaged surface layer), no
// coupling of the flow back into the wind, no exact walls (shores and posts,
// SurfaceFlowDesc::depth_at_m and set_obstacles, are a mask applied by
// alternating projections: see "Shores and posts" below). What leaves the window
// is gone: the relaxing margin turns the flow into the background current
// and eats the foam; nothing outside the window is simulated.
//
// Method (docs/interaction.md, "Surface flow", has the equations and the
// measured figures). State: velocity (u, w) along (x, z), m/s, and the foam
// coverage f (dimensionless, 0..1) at each texel. Each internal step of
// fixed length dt (Stam 1999, "Stable Fluids", SIGGRAPH; the periodic
// Fourier variant of Stam 2001, "A Simple Fluid Solver based on the FFT",
// J. Graphics Tools 6(2)):
//   1. forces in space: queued forces (add_force), the bodies and the moving
//      disturbances dragging the water toward their velocity (Brinkman
//      penalization, Angot, Bruneau & Fabrie 1999), the margin relaxing
//      toward the background current;
//   2. self-advection, semi-Lagrangian: u(x) <- u(x - dt u), the departure
//      point traced back with a midpoint (RK2) step, the velocity there
//      interpolated by Catmull-Rom cubics (unconditionally stable; the
//      cubic keeps the numerical diffusion of bilinear interpolation out of
//      the viscous decay, tests/sim/surface_flow_test.cpp);
//   3. one forward FFT of u + i w; in Fourier space, exactly, per mode k:
//      viscosity u^ *= exp(-nu k^2 dt), the projection onto divergence-free
//      fields u^ -= k (k.u^) / k^2, and the mean (k = 0) relaxing toward the
//      wind's drift current; one inverse FFT;
//   4. foam: advected by the new velocity with a conservative flux-form
//      finite-volume scheme (LeVeque 2002, Finite Volume Methods for
//      Hyperbolic Problems, sec. 6.12: limited Lax-Wendroff fluxes, van
//      Leer limiter, dimension split, sub-stepped to Courant <= 0.8), so
//      the window's foam mass changes only by sources, decay and the
//      margin; then sources and decay exp(-dt / foam_decay_s);
//   5. debris points move with the new velocity (midpoint RK2, bilinear).
// advance(dt) of any caller step accumulates time and runs whole internal
// steps, so 30, 60 and 144 Hz callers run the same steps.
//
// Shores and posts: texels where depth_at_m(x, z) <= 0 or whose centre is
// inside an obstacle (a vertical cylinder, WaveObstacle) are blocked. After
// the projection the velocity is zeroed there, projected again and zeroed
// again (two rounds of alternating projections onto the divergence-free
// fields and the fields that vanish in the blocked texels, whose
// intersection is the flow that goes around them; von Neumann 1950): each
// step brings the flow closer to it, so a current meeting a wall stops
// against it over a few seconds rather than at once (measured in
// tests/sim/surface_flow_test.cpp). Foam crosses no face of a blocked texel
// (its mass is kept), sources on dry land make none, and debris stops at a
// shore.
//
// Wind drift: the surface drift current is drift_fraction (default 0.03) of
// U10 toward the wind's azimuth (the "3% rule": AMS Glossary of Meteorology,
// "wind drift", "surface current": 2.5-3.0 % at the surface; Wu 1975,
// "Wind-induced drift currents", J. Fluid Mech. 68, measured the total
// surface drift approaching 3.5 % of the wind at long fetch). The Ekman
// deflection (about 10 degrees) is not modelled. The window's mean velocity
// relaxes toward it with the time scale drift_relaxation_s (default: the
// spin-up of a surface layer of 5 cm by the wind stress, below), and so does
// the background current around the window; the flow starts at the drift
// current (the wind has blown for long).
//
// Frame: as WaveField's (marea/waves.hpp): world (x, z) metres, texel (i, j)
// at origin + (i, j) * texel, row-major [j * n + i], row j along +z; the
// origin is whole texels and follow() moves by whole texels. Directions are
// compass azimuths (marea/azimuth.hpp: 0 = -z north, 90 = +x east, toward).
//
// Usage:
//   auto flow = marea::SurfaceFlow::create({.size_m = 64, .resolution = 128,
//                                           .wind_speed_mps = 8, .wind_direction_deg = 90}, log);
//   if (!flow) return;
//   flow->set_disturbances(field.disturbances());   // boats of a WaveField drag the water
//   flow->add_foam({.x_m = 3, .z_m = -2, .radius_m = 0.5, .amount = 1});  // a splash
//   flow->advance(frame_dt_s);
//   auto [ux, uz] = flow->mean_velocity_mps();
//   field.set_current(ux, uz);                        // the waves drift with it
//   const marea::FlowFields& f = flow->fields();      // velocity and foam, n*n
//   std::vector<float> foam(field.window().resolution * field.window().resolution);
//   flow->resample_foam(field.window(), foam);        // on the waves' texels
//
// Errors: every fallible call returns Result<> with a stable id
// ("flow.bad_desc", "flow.bad_time", "flow.bad_source", "flow.bad_span",
// "flow.bad_wind", "fft.bad_size") and logs it; nothing throws or prints.
// Warnings go to the Logger ("flow.behind" when advance() drops time).
//
// Thread safety: a SurfaceFlow is not safe to modify from two threads; its
// const member functions may be called from several threads at once.
// Results are bit-identical for any thread count.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "marea/log.hpp"
#include "marea/result.hpp"
#include "marea/waves.hpp"

namespace marea {

struct SurfaceFlowDesc {
  double size_m = 64.0;      // S, side of the window, [1e-3, 1e5] m
  int resolution = 128;      // n, texels per side: power of two, 16..2048 (may be coarser than the waves')
  double center_x_m = 0.0;   // initial centre (snapped to whole texels)
  double center_z_m = 0.0;
  double time_step_s = 1.0 / 60.0;  // fixed internal step, (0, 1] s (the advection is stable for any)
  // nu: an eddy viscosity, [0, 100] m^2/s. Water's molecular 1e-6 would keep
  // a wake for hours at these scales; 0.01 is the order of a small boat's
  // turbulent wake (nu_T ~ u' l with u' ~ 0.1 U, l ~ 0.1 hull width).
  double viscosity_m2ps = 0.01;
  double wind_speed_mps = 0.0;      // U10, [0, 75] m/s
  double wind_direction_deg = 0.0;  // compass azimuth the wind blows toward, finite
  double drift_fraction = 0.03;     // surface drift / U10, [0, 0.2] (about 3 %, see above)
  // Time scale of the mean flow's relaxation toward the drift current, s.
  // 0 = default: the spin-up of a surface layer of h = 0.05 m by the wind
  // stress, T = drift_fraction U10 rho_w h / (rho_a C_D U10^2) (about 105 s
  // at U10 = 10 m/s), C_D of Large & Pond 1981, clamped to [1, 3600] s (3600
  // without wind). Otherwise (0, 1e6].
  double drift_relaxation_s = 0.0;
  // Relaxing margin: a band of this many texels along each edge where the
  // velocity relaxes toward the background current and foam decays, at a rate
  // ramping smoothly (squared sine) from 0 to margin_rate_per_s at the edge.
  // 0 = none (the flow is periodic). [0, n/4].
  int margin_texels = -1;            // -1 = default: max(2, n/16)
  double margin_rate_per_s = 4.0;    // (0, 1e4] 1/s
  // Foam: e-folding time of foam left alone, s; 0 = no decay. Default: the
  // whitecap decay constant in salt water, 3.85 s (Monahan 1971, J. Phys.
  // Oceanogr. 1; 2.54 s in fresh water; single whitecaps range 0.5-8 s,
  // Callaghan et al. 2012).
  double foam_decay_s = 3.85;
  // Moving disturbances and bodies: how fast they drag the water under them
  // toward their velocity, 1/s, [0, 1e4], and the wake foam they make at
  // their centre, coverage per second, [0, 1e3], scaled by their speed
  // through the water up to 1 m/s. Large coupling is a no-slip hull; the
  // default is of the order of V / (2 R), the time a hull takes to pass over
  // the water under it, which entrains that water partly (a wake). Much
  // stronger coupling of a soft (Gaussian) footprint drives a jet behind it
  // faster than the body (docs/interaction.md measures both).
  double body_coupling_per_s = 2.0;
  double wake_foam_per_s = 4.0;
  // Optional world depth (e.g. -terrain height): texels where it is <= 0
  // are dry land, blocked (see "Shores and posts").
  WaterDepthFunction depth_at_m = {};
  unsigned threads = 1;              // worker threads counting the caller; 0 = all cores
  int max_steps_per_advance = 240;   // advance() drops older time beyond this ("flow.behind"), >= 1
};

// Ok, or Error{"flow.bad_desc", "<field> = <value>: <why>"} for the first
// bad field. @thread_safety any thread.
Result<void> validate(const SurfaceFlowDesc& desc);

// The window in world space (the same struct as the wave field's).
using FlowWindow = WaveWindow;

// The fields after the last step, n*n floats each, row-major [j * n + i].
struct FlowFields {
  std::vector<float> velocity_x;  // u, m/s
  std::vector<float> velocity_z;  // w, m/s
  std::vector<float> foam;        // coverage, 0..1 (the scheme may overshoot by rounding)
};

struct FlowSample {
  double velocity_x_mps = 0, velocity_z_mps = 0;  // the background current outside the window
  double foam = 0;
  bool inside = false;
};

// A Gaussian push: acceleration (ax, az) * exp(-r^2 / radius^2), m/s^2,
// counted for the caller time of the next advance() (a frame's force).
struct FlowForce {
  double x_m = 0, z_m = 0;
  double radius_m = 0.5;  // (0, S/4]; narrower than a texel is widened to one
  double accel_x_mps2 = 0, accel_z_mps2 = 0;  // finite, |.| <= 1e4
};

// A body in the water (held until replaced): drags the water under it
// toward its velocity (step 1) and makes wake foam if it moves.
struct FlowBody {
  double x_m = 0, z_m = 0;
  double radius_m = 0.5;  // (0, S/4]; narrower than a texel is widened to one
  double velocity_x_mps = 0, velocity_z_mps = 0;  // finite, |.| <= 1000
};

// Foam put down at once: f <- 1 - (1 - f)(1 - amount exp(-r^2 / radius^2))
// (saturating: coverage never passes 1), at the first internal step that
// starts at or after time_s (flow time; default: the next step).
struct FlowFoamSource {
  double x_m = 0, z_m = 0;
  double radius_m = 0.5;  // (0, S/4]
  double amount = 1.0;    // [0, 1]
  double time_s = -std::numeric_limits<double>::infinity();
};

// A floating point carried by the flow.
struct FlowParticle {
  double x_m = 0, z_m = 0;
};

namespace detail {
struct SurfaceFlowState;  // src/sim/surface_flow_impl.hpp
}  // namespace detail

class SurfaceFlow {
 public:
  // @errors "flow.bad_desc", "fft.bad_size". @thread_safety any thread.
  static Result<SurfaceFlow> create(const SurfaceFlowDesc& desc, const Logger& log = {});
  SurfaceFlow(SurfaceFlow&&) noexcept;
  SurfaceFlow& operator=(SurfaceFlow&&) noexcept;
  ~SurfaceFlow();

  const SurfaceFlowDesc& desc() const;  // with the defaults filled in
  FlowWindow window() const;
  double time_s() const;  // steps() * time_step_s
  int64_t steps() const;
  int margin_texels() const;
  // The drift current the wind drives (m/s, x and z), and the time scale
  // the mean flow relaxes toward it with (s).
  std::array<double, 2> drift_velocity_mps() const;
  double drift_relaxation_s() const;
  // The background current around the window: it relaxes toward the drift
  // with the same time scale (the wind spins the whole surface up); the
  // margin relaxes the flow toward it, and it is the flow outside.
  std::array<double, 2> background_velocity_mps() const;
  // The window's mean velocity (its k = 0 mode), m/s: what carries the waves.
  std::array<double, 2> mean_velocity_mps() const;

  // As WaveField::advance: whole internal steps; at most
  // max_steps_per_advance ("flow.behind"). @errors "flow.bad_time".
  Result<void> advance(double dt_s);
  void step();  // exactly one internal step

  // Moves the window by whole texels so (x, z) is near its centre; the flow
  // and the foam keep their world positions; texels entering start at the
  // background current without foam. @errors "flow.bad_source".
  Result<bool> follow(double x_m, double z_m);

  // Changes the wind (speed >= 0 m/s, <= 75; azimuth finite): the drift
  // target and its time scale. @errors "flow.bad_wind".
  Result<void> set_wind(double speed_mps, double direction_deg);

  // Sources. @errors "flow.bad_source" naming the field (nothing added).
  Result<void> add_force(std::span<const FlowForce> forces);
  Result<void> set_bodies(std::span<const FlowBody> bodies);
  // The moving disturbances of a WaveField (WaveField::disturbances()),
  // paths in the same clock (both fields start at 0 s); held until
  // replaced. Each drags the water like a body and makes wake foam.
  Result<void> set_disturbances(std::span<const WaveDisturbance> disturbances);
  Result<void> add_foam(const FlowFoamSource& source);
  // Foam made per texel (n*n, coverage per second, >= 0), counted for the
  // caller time of the next advance(): the ocean's own foam, a body's
  // spray. @errors "flow.bad_span", "flow.bad_source".
  Result<void> add_foam_rate(std::span<const float> rate_per_s);
  // Floating debris. @errors "flow.bad_source" (non-finite point).
  Result<void> add_debris(std::span<const FlowParticle> points);
  // Posts and rocks standing in the water (replaces the previous list):
  // texels whose centre is inside a cylinder are blocked, as dry land is.
  // @errors "flow.bad_source" (a non-finite position or a radius <= 0).
  Result<void> set_obstacles(std::span<const WaveObstacle> obstacles);
  void clear_debris();
  std::span<const FlowParticle> debris() const;

  // Replaces the velocity (n*n each) and optionally the foam (empty: kept);
  // the velocity is projected onto divergence-free fields. Tests, snapshots.
  // @errors "flow.bad_span", "flow.bad_source" (non-finite).
  Result<void> set_state(std::span<const float> velocity_x_mps, std::span<const float> velocity_z_mps,
                         std::span<const float> foam = {});

  const FlowFields& fields() const;
  // Bilinear at world (x, z), periodic inside the window [origin, origin +
  // S); outside, the background current, no foam and inside = false.
  FlowSample sample(double x_m, double z_m) const;
  // Total foam in the window: sum of coverage times texel area, m^2.
  double foam_area_m2() const;
  // The foam resampled onto another window's texels (a WaveField's, for
  // gl::WaveLayer::upload(field, foam)): bilinear, periodic inside this
  // window, 0 outside it; `out` holds target.resolution^2 floats, layout of
  // WaveFields. @errors "flow.bad_span" (wrong size or resolution <= 0).
  // @thread_safety const.
  Result<void> resample_foam(const WaveWindow& target, std::span<float> out) const;

 private:
  explicit SurfaceFlow(std::unique_ptr<detail::SurfaceFlowState> impl);
  std::unique_ptr<detail::SurfaceFlowState> impl_;
};

}  // namespace marea
