// marea/waves.hpp -- dynamic waves: a local, dispersive wave field in a
// square window of world space, for what objects do to the water (a stone's
// rings, a boat's Kelvin wake, a floating body's displaced volume).
//
// What it does NOT do: no rendering (the renderer uploads fields() over
// window()), no FFT ocean (the caller adds this field to Ocean queries and
// fields), no surface flow or foam (marea/surface_flow.hpp; its mean
// velocity carries the waves through set_current), no scenario
// files, no nonlinearity (linear waves: amplitudes small against the
// wavelength). Whatever leaves the window is gone: the absorbing margin eats
// it and nothing outside the window is ever simulated.
//
// Method (docs/interaction.md has the equations, citations and measured
// figures). The state is the height eta and the vertical velocity
// w = d eta / dt at each texel. Each internal step of fixed length dt:
//   1. sources in space: impulses that are due, queued volume (m^3) from
//      add_volume_rate()/add_height_rate();
//   2. one forward FFT of eta + i w (skipped when its spectrum is already
//      known); the pressure head's spectrum s^ is written analytically
//      (every pressure source is a Gaussian: no FFT);
//   3. every Fourier mode k is rotated exactly through omega dt about its
//      equilibrium -s^(k) (linear pressure forcing, Lamb 1932 sec. 242):
//        eta' = -s + (eta + s) cos(w dt) + (w / omega) sin(w dt)
//        w'   = -omega (eta + s) sin(w dt) + w cos(w dt)
//      with omega = sqrt((g k + sigma/rho k^3) tanh(k d)) (Tessendorf 2001,
//      Eq. 14; Lamb 1932 sec. 228, 267), then damped by
//      exp(-(2 nu k^2 + extra) dt) (Lamb 1932 sec. 348) -- so the update has
//      no CFL limit and no numerical dispersion at any resolved wavelength;
//   4. one inverse FFT per depth band; the bands are blended by the local
//      depth of each texel;
//   5. in space: eta and w are multiplied by the obstruction mask (0 on dry
//      land (depth <= 0) and inside obstacles: waves are blocked and reflect)
//      and by the absorbing margin's factor exp(-sigma(x) dt).
// advance(dt) of any caller step accumulates time and runs whole internal
// steps, so 30, 60 and 144 Hz callers run the same steps.
//
// Frame: world (x, z) in metres, y up, still water at y = 0. The window
// spans [origin, origin + size) in x and z; texel (i, j) samples world
// (origin_x + i * texel, origin_z + j * texel); arrays are row-major, row j
// along +z, column i along +x: element [j * n + i]. The origin is always a
// whole number of texels (origin = index * texel), so following a point
// shifts the arrays by whole texels and never resamples the waves.
//
// Usage:
//   auto field = marea::WaveField::create({.size_m = 64, .resolution = 256}, log);
//   if (!field) return;
//   field->add_impulse({.x_m = 3, .z_m = -2, .radius_m = 0.3, .strength_m = 0.05});
//   auto boat = field->add_disturbance({.x_m = -20, .velocity_x_mps = 3,
//                                       .radius_m = 0.4, .strength_m = 0.05});
//   field->advance(frame_dt_s);                    // whole internal steps
//   marea::WaveSample s = field->sample(x, z);     // height, slopes, w
//   const marea::WaveFields& f = field->fields();  // n*n arrays for upload
//
// Errors: every fallible call returns Result<> with a stable id
// ("waves.bad_desc", "waves.bad_source", "waves.bad_time", "waves.bad_span",
// "waves.bad_id", "waves.bad_current", "fft.bad_size") and logs it; nothing throws or prints.
// Warnings go to the Logger ("waves.behind" when advance() drops time).
//
// Thread safety: a WaveField is not safe to modify from two threads. After
// a modifying call returns, const member functions (fields, sample, window,
// energy_J) may be called from several threads at once. Results are
// bit-identical for any thread count.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "marea/log.hpp"
#include "marea/result.hpp"

namespace marea {

// Depth of the water at world (x, z), m; <= 0 is dry land (blocks waves).
using WaterDepthFunction = std::function<double(double x_m, double z_m)>;

// How the slope fields are made from the height (WaveFieldDesc::slope_method).
//   finite_difference  fourth-order central differences on the grid, no FFT
//                      (the default: a step then costs the evolution only).
//                      A mode of wavelength L texels has its slope scaled by
//                      (8 sin(kh) - sin(2kh)) / (6 kh), kh = 2 pi / L: -1.2 %
//                      at 8 texels, -15 % at 4 (the shortest resolved ripples
//                      look slightly smoother); local, so a blocked texel
//                      disturbs only its neighbours' slopes.
//   spectral           exact derivative of the Fourier series, i k eta^: one
//                      forward and one packed inverse FFT more per refresh.
enum class WaveSlopeMethod { finite_difference, spectral };

// Every field has a default; zero-initialised fields mean the default only
// where the comment says so.
struct WaveFieldDesc {
  double size_m = 64.0;       // S, side of the square window, [1e-3, 1e5] m
  int resolution = 256;       // n, texels per side: power of two, 16..2048
  double center_x_m = 0.0;    // initial centre (snapped to whole texels)
  double center_z_m = 0.0;
  double depth_m = 1000.0;    // water depth where depth_at_m is not given, (0, 11000] m
  // Optional world depth (e.g. -terrain height). When set, texels where it
  // is <= 0 are dry (masked), and waves evolve with the depth bands below.
  WaterDepthFunction depth_at_m = {};
  // Depths at which the modes are evolved, m, strictly increasing, each in
  // (0, 11000], at most 8. A texel's waves are blended linearly in depth
  // between the two bands around its local depth (clamped at the ends).
  // Empty: one band at depth_m (every texel evolves at depth_m; depth_at_m
  // then only masks dry land). Each band costs one inverse FFT per step.
  std::vector<double> depth_bands_m = {};
  bool capillary = false;            // add the surface-tension term sigma/rho k^3
  double time_step_s = 1.0 / 120.0;  // fixed internal step, (0, 1] s
  double viscosity_m2ps = 1.0e-6;    // nu of the viscous decay 2 nu k^2 (water: 1.0e-6), [0, 1] m^2/s
  double extra_damping_per_s = 0.0;  // user term, amplitude decays as exp(-extra t), [0, 100] 1/s
  // Absorbing margin: a band of this many texels along each edge where
  // eta and w decay at a rate ramping smoothly (squared sine) from 0 to
  // margin_absorption_per_s at the edge. 0 = no margin (the field is then
  // periodic: what leaves one side enters the other). [0, n/4].
  int margin_texels = -1;                // -1 = default: max(4, n/16)
  double margin_absorption_per_s = 0.0;  // [0, 1e4]; 0 = default: omega of a wave as long as the margin is wide
  double choppiness = 0.0;               // lambda of the horizontal displacement, as in the ocean core; 0 = none, [0, 10]
  bool slopes = true;                    // keep slope fields (cost: slope_method)
  WaveSlopeMethod slope_method = WaveSlopeMethod::finite_difference;
  double density_kgm3 = 1000.0;          // rho, for energy_J only, (0, 1e5]
  unsigned threads = 1;                  // worker threads counting the caller; 0 = all cores
  int max_steps_per_advance = 240;       // advance() drops older time beyond this ("waves.behind"), >= 1
};

// Ok, or Error{"waves.bad_desc", "<field> = <value>: <why>"} for the first
// bad field. @thread_safety any thread.
Result<void> validate(const WaveFieldDesc& desc);

// The window in world space.
struct WaveWindow {
  double origin_x_m = 0, origin_z_m = 0;  // world (x, z) of texel (0, 0)
  double texel_m = 0;                     // S / n
  double size_m = 0;                      // S
  int resolution = 0;                     // n
  int64_t origin_index_x = 0, origin_index_z = 0;  // origin / texel, exact
};

// The fields after the last step, n*n floats each, layout as above.
struct WaveFields {
  std::vector<float> height;             // eta, m
  std::vector<float> vertical_velocity;  // d eta / dt at fixed (x, z), m/s
  std::vector<float> slope_x;            // d eta / dx (empty unless desc.slopes)
  std::vector<float> slope_z;            // d eta / dz
  std::vector<float> displacement_x;     // lambda Dx, m (empty when choppiness = 0)
  std::vector<float> displacement_z;     // lambda Dz, m
  std::vector<float> mask;               // 1 water, 0 blocked (dry land, obstacle)
};

// One answer of sample(): bilinear in the fields, 0 outside the window.
struct WaveSample {
  double height_m = 0;
  double slope_x = 0, slope_z = 0;  // 0 when desc.slopes is false
  double vertical_velocity_mps = 0;
  double displacement_x_m = 0, displacement_z_m = 0;
  bool inside = false;  // (x, z) is inside the window
};

// A stone's impact: eta -= strength * exp(-r^2 / radius^2) (a smooth
// depression of depth strength_m; negative strength raises a bump), added
// at the first internal step that starts at or after time_s (field time;
// the default: the next step).
struct WaveImpulse {
  double x_m = 0, z_m = 0;
  double radius_m = 0.5;    // (0, S/4]
  double strength_m = 0.1;  // finite, |.| <= 100
  double time_s = -std::numeric_limits<double>::infinity();
};

// The simplest boat: a surface pressure p = rho g strength exp(-r^2/radius^2)
// (a static depression of strength_m, Lamb 1932 sec. 242) whose centre
// moves as (x, z) + velocity (t - start_s) for start_s <= t < start_s +
// duration_s (field time; start_s = -inf: from now). Evaluated at the
// middle of each internal step; it forces the waves while its centre is
// inside the window.
struct WaveDisturbance {
  double x_m = 0, z_m = 0;  // position at start_s (at the current time when start_s = -inf)
  double velocity_x_mps = 0, velocity_z_mps = 0;  // finite, |.| <= 1000
  double radius_m = 0.5;    // (0, S/4]
  double strength_m = 0.05; // pressure head p/(rho g), finite, |.| <= 100
  double start_s = -std::numeric_limits<double>::infinity();
  double duration_s = std::numeric_limits<double>::infinity();  // > 0
};
using WaveDisturbanceId = uint32_t;

// A Gaussian source of a body: exp(-r^2/radius^2) around (x, z). `value` is
// a volume rate in m^3/s (add_volume_rate) or a pressure head in m
// (set_pressure_sources).
struct WavePointSource {
  double x_m = 0, z_m = 0;
  double radius_m = 0.5;  // (0, S/4]
  double value = 0;       // finite
};

// Obstacles standing in the water (posts, rocks): vertical cylinders.
struct WaveObstacle {
  double x_m = 0, z_m = 0;
  double radius_m = 0.5;  // > 0
};

namespace detail {
struct WaveFieldState;  // src/sim/wave_field_impl.hpp
}  // namespace detail

class WaveField {
 public:
  // @errors "waves.bad_desc", "fft.bad_size". @thread_safety any thread.
  static Result<WaveField> create(const WaveFieldDesc& desc, const Logger& log = {});
  WaveField(WaveField&&) noexcept;
  WaveField& operator=(WaveField&&) noexcept;
  ~WaveField();

  const WaveFieldDesc& desc() const;  // with the defaults filled in
  WaveWindow window() const;
  double time_s() const;     // steps() * time_step_s
  int64_t steps() const;     // internal steps run so far
  int margin_texels() const;          // the margin actually used
  double margin_absorption_per_s() const;

  // Advances by dt_s (>= 0, finite) of caller time: runs every whole
  // internal step that fits in the accumulated time (the remainder waits
  // for the next call), then refreshes fields(). At most
  // max_steps_per_advance steps run; older time is dropped with the
  // warning "waves.behind". @errors "waves.bad_time" (nothing changes).
  Result<void> advance(double dt_s);
  // Exactly one internal step (as advance(time_step_s)), then fields() are
  // refreshed.
  void step();

  // Moves the window so that (x, z) is as near its centre as whole texels
  // allow. The waves keep their world positions; texels entering the
  // window start still. Returns whether the window moved.
  // @errors "waves.bad_source" for a non-finite point.
  Result<bool> follow(double x_m, double z_m);

  // Sources. @errors "waves.bad_source" naming the field (nothing added).
  Result<void> add_impulse(const WaveImpulse& impulse);
  Result<WaveDisturbanceId> add_disturbance(const WaveDisturbance& d);
  // Replaces a disturbance's path from now on (steering): position now,
  // velocity, radius, strength; start_s/duration_s as for add_disturbance.
  // @errors "waves.bad_id", "waves.bad_source".
  Result<void> update_disturbance(WaveDisturbanceId id, const WaveDisturbance& d);
  Result<void> remove_disturbance(WaveDisturbanceId id);  // @errors "waves.bad_id"
  // Volume sources of bodies: each rate (m^3/s) counts for the caller time
  // of the next advance(dt) (volume = rate * dt), and that volume enters at
  // the next internal step that runs, spread as a Gaussian; then the list
  // is empty again. Call it every frame a body moves water.
  Result<void> add_volume_rate(std::span<const WavePointSource> sources);
  // The same with one height rate (m/s) per texel of the window, n*n.
  // @errors "waves.bad_span", "waves.bad_source" (non-finite value).
  Result<void> add_height_rate(std::span<const float> rate_mps);
  // Pressure heads (m) of bodies, held until replaced (an empty span
  // removes them); they force the waves like a disturbance does.
  Result<void> set_pressure_sources(std::span<const WavePointSource> sources);

  // The moving disturbances now (their paths, start_s resolved to field
  // time), in the order added: what a SurfaceFlow follows
  // (SurfaceFlow::set_disturbances). @thread_safety const.
  std::vector<WaveDisturbance> disturbances() const;

  // A uniform current (u_x, u_z), m/s, that carries the waves from the next
  // step on: every mode is shifted exactly in Fourier space by
  // exp(-i k.U dt) per step (omega -> omega + k.U, the Doppler shift of
  // linear waves on a uniform current; Phillips 1977, "The Dynamics of the
  // Upper Ocean", sec. 3.6), and the pressure sources act in the water's
  // frame at mid-step. The state's vertical velocity is then the rate
  // following the current, D eta / Dt. Only the uniform part of a flow is
  // taken (a SurfaceFlow's mean_velocity_mps()): refraction by a
  // non-uniform current is not modelled (docs/interaction.md, "Surface
  // flow"). @errors "waves.bad_current" (not finite or |U| > 100 m/s;
  // nothing changes).
  Result<void> set_current(double velocity_x_mps, double velocity_z_mps);
  std::array<double, 2> current_mps() const;

  // Posts and rocks (replaces the previous list); blocked texels are those
  // whose centre is inside a cylinder or where depth_at_m <= 0.
  Result<void> set_obstacles(std::span<const WaveObstacle> obstacles);

  // Replaces the state (n*n each; tests, snapshots); blocked texels are
  // zeroed. @errors "waves.bad_span", "waves.bad_source" (non-finite).
  Result<void> set_state(std::span<const float> height_m, std::span<const float> vertical_velocity_mps);

  const WaveFields& fields() const;
  // Bilinear in the fields at world (x, z); zero and inside = false outside
  // [origin, origin + (n - 1) texel]. @thread_safety const, concurrent calls fine.
  WaveSample sample(double x_m, double z_m) const;

  // Wave energy in the window, J: (rho/2) sum_k (g + sigma/rho k^2)
  // (|eta^(k)|^2 + |w^(k)|^2 / omega^2) over the modes of the first depth
  // band (potential + kinetic of linear waves); one forward FFT a call, on
  // the calling thread only.
  double energy_J() const;


 private:
  explicit WaveField(std::unique_ptr<detail::WaveFieldState> impl);
  std::unique_ptr<detail::WaveFieldState> impl_;
};

}  // namespace marea
