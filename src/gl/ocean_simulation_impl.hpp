// ocean_simulation_impl.hpp (internal) -- the state behind
// marea::gl::OceanSimulation, shared by ocean_simulation.cpp (creation, the
// ladder, the flat path), ocean_simulation_gpu.cpp (compute passes),
// ocean_simulation_cpu.cpp (CPU core + upload) and
// ocean_simulation_path.cpp (capabilities and the choice of path).
#pragma once

#include <epoxy/gl.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gpu_fft.hpp"
#include "marea/gl/gpu_timer.hpp"
#include "marea/gl/ocean_simulation.hpp"
#include "marea/gl/program.hpp"
#include "marea/ocean.hpp"
#include "uniform_blocks.hpp"
#include "uniform_buffer.hpp"

namespace marea::gl {

namespace detail {

// Timer stages (GpuStageTimers indices).
enum SimStage : int { stage_evolve = 0, stage_fft, stage_foam, stage_pack, stage_mipmaps, stage_upload, stage_count };

// What the current context can do, as far as the ladder cares.
struct SimCaps {
  bool compute = false;   // GL 4.3 or ARB_compute_shader
  bool software = false;  // GL_RENDERER names a software rasteriser
  std::string renderer;   // GL_RENDERER
  int gl_version = 0;     // epoxy_gl_version(): 45 for 4.5
};
SimCaps query_sim_caps();
// True for renderer strings of software rasterisers (llvmpipe, softpipe,
// swrast, SWR, Apple/Microsoft software renderers). Case-insensitive.
bool is_software_renderer(const std::string& renderer);

struct PathChoice {
  OceanSimPath path = OceanSimPath::flat;
  std::string reason;
  bool downgraded = false;  // the requested path could not be honoured
};
// The ladder as a pure function (tested without a GL context).
//   ocean_ok: the CPU Ocean was built; ocean_error: why not.
PathChoice choose_sim_path(OceanSimPath requested, const SimCaps& caps, bool ocean_ok, const std::string& ocean_error);

// GPU-path resources.
struct GpuSim {
  Program evolve, foam, pack;
  std::optional<GpuFft> fft;
  GlObject spectrum;                              // RGBA32F n x n x C: (a, b)
  GlObject waves;                                 // RG32F n x n x C: (f Hz, phi_ref cycles)
  GlObject fft_a;                                 // RGBA32F n x n x 2C
  GlObject fft_b;                                 // RGBA32F n x n x 2C (scratch)
  GlObject foam_state;                            // R32F n x n x 1: the one foam state
  std::vector<std::vector<double>> cycles_per_s;  // per cascade, n*n, Hz
  std::vector<float> dk;                          // per cascade, rad/m
  double t_ref_s = 0;
  bool have_ref = false;
  double window_s = 16;  // rebase when t leaves [t_ref, t_ref + window)
  UniformBuffer<OceanSimBlock> frame_block{kOceanSimBinding};  // the passes' per-frame constants
};

// CPU-path buffers.
struct CpuSim {
  std::vector<float> foam;          // n*n: the one foam state (cascade foam_cascade's texels)
  std::vector<float> displacement;  // RGBA n*n*C staging
  std::vector<float> slope_foam;    // RGBA n*n*C staging
  std::vector<float> jacobian_sum;  // n*n: J_sum at the foam state's texels
};

}  // namespace detail

struct detail::OceanSimulationState {
  Logger log;
  OceanSimDesc desc;
  OceanSimPath path = OceanSimPath::flat;
  std::string reason = "empty simulation";
  int n = 16;
  int cascades = 1;
  int levels = 1;
  std::vector<double> patch_m, slope_variance, height_variance;
  int foam_cascade = 0;  // marea::foam_state_cascade(patch_m, n): the layer whose alpha holds the foam
  FoamWindow foam_window;          // where the state's texels are (set_foam_center)
  FoamWindow foam_window_held;     // where they were at the last update (the foam there is for it)
  // Spectrum slope variance beyond the finest band and in all (the flat
  // path draws no cascade); has_unresolved when the spectrum has a short-wave end.
  bool has_unresolved = false;
  double unresolved_mss = 0, total_mss = 0;
  std::unique_ptr<Ocean> ocean;
  GlObject displacement, slope_foam;
  GLenum displacement_format = GL_RGBA32F, slope_format = GL_RGBA16F;
  double time_s = 0;
  bool has_time = false;
  mutable bool stale_logged = false;  // "ocean.query_stale" said once
  OceanSimTimings timings;
  GpuStageTimers timers;
  std::unique_ptr<detail::GpuSim> gpu;
  std::unique_ptr<detail::CpuSim> cpu;
};

namespace detail {
// ocean_simulation_gpu.cpp
Result<void> gpu_init(detail::OceanSimulationState& s, const ShaderLibrary& shaders);
void gpu_update(detail::OceanSimulationState& s, double time_s, double dt_foam_s);
void gpu_reset_foam(detail::OceanSimulationState& s);
// ocean_simulation_cpu.cpp
void cpu_init(detail::OceanSimulationState& s);
void cpu_update(detail::OceanSimulationState& s, double time_s, double dt_foam_s);
// The CPU core and the foam state only (no staging, no upload): spin-up steps.
void cpu_step_foam(detail::OceanSimulationState& s, double time_s, double dt_foam_s);
void cpu_reset_foam(detail::OceanSimulationState& s);
// ocean_simulation.cpp
void fill_flat(detail::OceanSimulationState& s);
// A 2D-array texture n x n x layers with `levels` levels; filtered and
// repeating when levels > 1, nearest otherwise.
GlObject make_texture_array(GLenum format, int n, int layers, int levels);
// True when glTextureStorage* succeeded for `tex`.
bool has_storage(const GlObject& tex);
}  // namespace detail

}  // namespace marea::gl
