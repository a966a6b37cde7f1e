// surface_flow_impl.hpp (internal) -- the state of a SurfaceFlow, shared by
// surface_flow.cpp (creation, the step, the spectral part, queries),
// surface_flow_advect.cpp (semi-Lagrangian velocity, flux-form foam,
// debris) and surface_flow_sources.cpp (forces, bodies, foam sources, the
// moving window).
//
// Buffers (n*n elements each, row-major [j * n + i]):
//   u, w            velocity along x and z, m/s (also fields().velocity_*)
//   uw0             the velocity before advection, u and w interleaved, with
//                   periodic ghosts (surface_flow_advect.cpp), 2 (n + 2G)^2 + 8
//   foam            coverage (fields().foam); foam_tmp the sweep's scratch
//   spec, spec_out  FFT(u + i w) before and after the spectral update
//   force_u/w       accelerations of this frame's add_force, m/s^2
//   inc_u/w         velocity increments queued for the next step, m/s
//   foam_rate       this frame's add_foam_rate, 1/s
//   foam_queue      foam queued for the next step, as -log(1 - coverage)
//   sponge          margin factor per step by texel index (n)
#pragma once

#include <complex>
#include <cstdint>
#include <memory>
#include <vector>

#include "marea/fft.hpp"
#include "marea/surface_flow.hpp"
#include "marea/worker_pool.hpp"

namespace marea {

inline constexpr double kFlowPi = 3.14159265358979323846;

namespace detail {
// Whether the semi-Lagrangian kernel takes its AVX2 path (the CPU has it);
// tests turn it off to check that both paths give the same bits.
extern bool flow_use_avx2;
}  // namespace detail

struct detail::SurfaceFlowState {
  using cf = std::complex<float>;

  explicit SurfaceFlowState(Fft2d f) : fft(std::move(f)) {}

  Fft2d fft;
  std::unique_ptr<WorkerPool> pool;
  Logger log;
  SurfaceFlowDesc desc;
  int n = 0;
  double texel = 0;                      // m
  int64_t origin_ix = 0, origin_iz = 0;  // window origin in whole texels
  int64_t steps = 0;
  double caller_time_s = 0;

  double drift_x = 0, drift_z = 0;  // drift target, m/s
  double drift_tau_s = 3600;        // relaxation time of the mean toward it
  // The background current: the large-scale surface current around the
  // window, which the wind spins up uniformly (it relaxes toward the drift
  // with drift_tau_s each step). The margin, entering texels and samples
  // outside the window take it.
  double bg_x = 0, bg_z = 0;

  FlowFields fields;  // u = fields.velocity_x, w = fields.velocity_z, foam
  std::vector<float> uw0, foam_tmp;
  std::vector<cf> spec, spec_out;
  std::vector<float> force_u, force_w, inc_u, inc_w, foam_queue, foam_rate;
  bool force_nonzero = false, inc_nonzero = false, foam_queue_nonzero = false, foam_rate_nonzero = false;
  std::vector<float> sponge;  // margin factor exp(-sigma dt) per step, by texel index (n)
  std::vector<float> open;    // 1 water, 0 blocked (dry land, obstacles); empty: nothing blocked
  std::vector<WaveObstacle> obstacles;
  std::vector<float> kx;      // wavenumber of FFT index i, rad/m (n)
  std::vector<float> visc;    // exp(-nu k^2 dt) per mode (n*n)
  std::vector<float> inv_k2;  // 1 / k^2 per mode, m^2 (n*n; 0 at k = 0)

  std::vector<FlowBody> bodies;
  std::vector<WaveDisturbance> disturbances;
  std::vector<FlowFoamSource> foam_sources;  // queued, in the order added
  std::vector<FlowParticle> debris;

  FlowWindow window() const;
  double wavenumber(int i) const;
  void set_drift(double speed_mps, double direction_deg);
  void run_step();
  void rebuild_mask();      // `open` from depth_at_m and the obstacles
  void enforce_mask();      // velocity zero in blocked texels, by alternating projections

  // surface_flow.cpp: step 3 (spectral), on fields.velocity_*.
  void spectral_update(bool project_only);
  // surface_flow_advect.cpp
  void advect_velocity();  // step 2: uw0 <- u/w, then u/w <- advected
  void advect_foam();      // step 4, flux form
  void move_debris();      // step 5
  void velocity_at(double x_m, double z_m, double& ux, double& uz) const;  // bilinear, periodic
  // surface_flow_sources.cpp
  void queue_rates(double dt_s);      // this frame's rates count for dt_s
  void apply_forces(double t_mid_s);  // step 1
  void apply_foam_sources(double t0_s);             // then none on blocked texels
  void apply_foam_sources_everywhere(double t0_s);
  // Adds amp * exp(-r^2 / radius^2) around world (x, z) to `field` (radius
  // at least one texel; texels within 4 radii, periodic in the window).
  void splat(std::vector<float>& field, double x_m, double z_m, double radius_m, double amp) const;
};

}  // namespace marea
