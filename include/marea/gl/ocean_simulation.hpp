// marea/gl/ocean_simulation.hpp -- the FFT ocean (marea/ocean.hpp) brought
// to the GPU: per frame, the textures an ocean renderer samples, made by
// compute shaders, or by the CPU core with an upload, or flat.
//
// What it does NOT do: no drawing, no mesh, no shading, no queries (use
// ocean() for buoyancy: the CPU core holds the same sea). It never owns the
// context; every call needs the context it was created in to be current.
//
// Capability ladder (chosen by create(), overridable with OceanSimDesc::path;
// the choice and the reason are logged as "ocean.sim_path" and kept in
// path() / path_reason()):
//   1. gpu_compute  GL 4.3+ compute shaders: spectrum evolution, inverse
//                   FFTs (Stockham radix-2, one dispatch per stage,
//                   horizontal then vertical), packing, foam, mipmaps.
//   2. cpu_upload   the CPU marea::Ocean updates the fields and they are
//                   uploaded (glTextureSubImage3D); foam is integrated on the
//                   CPU. Used without compute shaders (macOS's GL 4.1), when
//                   a compute program fails to build, and by default on
//                   software renderers (GL_RENDERER naming llvmpipe,
//                   softpipe or SWR), where it is the faster of the two
//                   (measured figures: docs/ocean_gpu.md).
//   3. flat         a still, flat sea: displacement 0, slopes 0, Jacobian 1,
//                   foam 0. Used when the OceanDesc is invalid (logged as the
//                   Ocean's "ocean.bad_parameter") or the CPU core cannot be
//                   built. Requesting a path the GL cannot run falls down the
//                   ladder with a warning.
//
// Textures (all GL_TEXTURE_2D_ARRAY, layer c = cascade c, n x n texels, full
// mip chain, GL_LINEAR_MIPMAP_LINEAR, GL_REPEAT in s and t):
//   displacement()  RGBA32F (RGBA16F with displacement_float32 = false):
//                   r = lambda Dx, g = h, b = lambda Dz (metres), a = 0.
//                   The surface point over rest position x0 = (x, z) is
//                   (x + r, g, z + b).
//   slope_foam()    RGBA16F (RGBA32F with slope_foam_float32 = true):
//                   r = dh/dx0, g = dh/dz0 (slopes in rest coordinates),
//                   b = Jacobian J of x0 -> x0 + lambda D (< 1 where crests
//                   crowd, < 0 where they fold), a = the foam state [0, 1]
//                   (the covered share of the texel) in the foam cascade's
//                   layer, 0 in the others.
//   Texel (i, j) holds the field at rest position (i, j) * L_c / n, so a
//   world rest position (x, z) samples at uv = (x, z) / L_c + 0.5 / n.
//   Layers beyond what a renderer uses may simply be ignored.
//
// Foam (per texel, in rest coordinates): marea/foam.hpp has the model, its
// parameters (marea::FoamDesc) and the CPU integration the cpu_upload path
// runs; shaders/ocean_sim/foam.comp is its GPU twin. ONE foam state per sea,
// in the alpha of layer cascades().foam_cascade (marea::foam_state_cascade;
// the other layers' alpha is 0), its texels a toroidal window around the
// point set_foam_center() was given (marea::FoamWindow). Driven by the
// Jacobian of the SUMMED displacement of all cascades,
// J_sum = 1 + sum_c (J_c - 1) (b keeps the cascade's own J_c); it persists
// on breaking crests, decays where they stop, and its mean does not depend
// on the frame rate.
//
// Time: update() takes seconds in double. On the GPU path each bin's phase
// is 2 pi fract(phi_ref + f (t - t_ref)), with phi_ref = fract(f t_ref)
// computed in double on the CPU and re-uploaded whenever t leaves
// [t_ref, t_ref + 16 s); the float product f (t - t_ref) stays small, so
// t = 1e6 s is as exact as t = 1 s (the GL test checks both against the CPU).
//
// Usage:
//   marea::gl::OceanSimulation sim = marea::gl::OceanSimulation::create(
//       {.ocean = {.spectrum = {.wind_speed_mps = 12}, .resolution = 256}},
//       shaders, log);
//   log("path: %s (%s)", to_string(sim.path()), sim.path_reason().c_str());
//   each frame:
//     sim.update(t_s);
//     glBindTextureUnit(0, sim.displacement().id());
//     glBindTextureUnit(1, sim.slope_foam().id());
//     ocean_program.set("u_patch_m[0]", float(sim.patch_size_m(0)));
//   viewer: sim.timings().fft_ms, ...
//
// Thread safety: GL thread only (the thread whose context is current).
#pragma once

#include <memory>
#include <string>

#include "marea/foam.hpp"
#include "marea/gl/gl_object.hpp"
#include "marea/gl/program.hpp"
#include "marea/gl/surface_inputs.hpp"
#include "marea/log.hpp"
#include "marea/ocean.hpp"

namespace marea::gl {

enum class OceanSimPath { automatic, gpu_compute, cpu_upload, flat };
// "automatic", "gpu_compute", "cpu_upload", "flat".
const char* to_string(OceanSimPath path);

struct OceanSimDesc {
  OceanDesc ocean = {};                         // the sea; velocity is not needed here
  OceanSimPath path = OceanSimPath::automatic;  // force a rung of the ladder
  FoamDesc foam = {};
  bool displacement_float32 = true;  // RGBA32F displacement; false: RGBA16F (half the bandwidth)
  bool slope_foam_float32 = false;   // RGBA32F slope_foam; false: RGBA16F
  bool timers = true;                // GL_TIME_ELAPSED queries per stage
  // Keep the CPU core (ocean()) at the simulation's time on every path, so
  // height/normal/velocity queries answer for the sea that is drawn. Costs
  // one CPU Ocean::update per update() on the gpu_compute path (the
  // cpu_upload path makes it anyway). Off: ocean() stays where the caller
  // left it, and reading it while its time differs from time_s() logs
  // "ocean.query_stale" once.
  bool cpu_queries = true;
};

// Cost of the most recent update()s, milliseconds; -1 = not measured (yet,
// or not on this path). GPU times come from timer queries read a few frames
// late (never waiting), so they describe a frame shortly before the last.
struct OceanSimTimings {
  // gpu_compute path (GPU time):
  double evolve_ms = -1;   // spectrum evolution and packing of the 4 complex spectra
  double fft_ms = -1;      // all 2 log2(n) inverse FFT stages, all cascades
  double pack_ms = -1;     // FFT results -> displacement / slope_foam level 0
  double foam_ms = -1;     // foam accumulation
  double mipmaps_ms = -1;  // glGenerateTextureMipmap of both arrays
  // cpu_upload path, and gpu_compute with cpu_queries:
  double cpu_update_ms = -1;  // CPU wall time: Ocean::update (+ foam + interleaving on cpu_upload)
  double upload_ms = -1;      // GPU time of the glTextureSubImage3D uploads (mipmaps in mipmaps_ms)
  // any path: CPU wall time spent inside update() (submission on the GPU path).
  double update_call_ms = -1;
  // How the GPU times were taken: timer queries (false), or -- on software
  // renderers, whose timer queries do not see compute work -- glFinish()
  // around each stage and the CPU clock (true; blocking, but there the GPU
  // is the CPU anyway).
  bool cpu_clock = false;
};

namespace detail {
struct OceanSimulationState;  // src/gl/ocean_simulation_impl.hpp
}  // namespace detail

class OceanSimulation final : public SurfaceInputs {
 public:
  // Never fails: always returns a simulation whose textures can be bound
  // (at worst the flat path). Errors are logged:
  //   "ocean.bad_parameter" / "spectrum.bad_parameter"  invalid OceanDesc (-> flat)
  //   "ocean.bad_foam"        a FoamDesc field out of range (-> defaults for it)
  //   "ocean.sim_fallback"    the requested path is unavailable (warning) or a
  //                           compute program failed to build (-> cpu_upload)
  //   "ocean.sim_path"        info: the path chosen and why
  //   "ocean.sim_gl_error"    the textures could not be allocated (-> flat,
  //                           and displacement()/slope_foam() are empty, id 0)
  // An invalid OceanDesc gives a flat sea of cascade_count clamped to
  // [1, kMaxCascades] and, if resolution is not a valid size, 16 texels.
  // @thread_safety GL thread only.
  static OceanSimulation create(const OceanSimDesc& desc, const ShaderLibrary& shaders, const Logger& log);
  OceanSimulation();  // empty: flat, no textures
  OceanSimulation(OceanSimulation&&) noexcept;
  OceanSimulation& operator=(OceanSimulation&&) noexcept;
  ~OceanSimulation() override;

  // Synthesises every cascade at time t (s) into the textures, mipmaps
  // included, and advances the foam by t - t_prev (first call: no foam
  // step). Non-finite t is ignored with a "ocean.bad_time" warning.
  // GL state: restores the current program, the pixel-unpack state
  // (buffer binding, alignment, row length, image height) and the uniform
  // buffer bindings (generic and point 16) it changes; leaves image units
  // 0-3 unbound.
  // @thread_safety GL thread only.
  void update(double time_s);
  double time_s() const;

  // For a first frame at t (a headless render, a viewer that jumps): the
  // foam a viewer would see after t seconds of sea, i.e. the foam state
  // integrated from 0 to t, not started at t. Restarts the foam and steps
  // it from t0 = max(0, t - foam_memory_s()) to t in steps of max_step_s
  // (the mean coverage does not depend on the step, marea/foam.hpp), then
  // makes the same update(t) a frame would: foam older than t0 has decayed
  // below exp(-foam_memory_s / tau) = e^-4 (foam <= 1), so this is the
  // integration from 0 within 0.018 per texel. On cpu_upload only the last
  // step uploads. t <= 0: update(t) with no history. Non-finite t: as update().
  // @thread_safety GL thread only.
  void spin_up(double time_s);
  double foam_memory_s() const;  // 4 tau

  // The foam state is a toroidal window of n x n texels of the foam
  // cascade (marea::FoamWindow) centred on the rest point (x, z): give it
  // the camera's position each frame. Texels the window leaves behind and
  // takes on at its far side start without foam at the next update(). The
  // textures' layout is unchanged (uv = x / L_c still finds each point).
  // Default: the tile at the origin (window {0, 0}). Non-finite: ignored.
  // @thread_safety GL thread only.
  void set_foam_center(double x_m, double z_m);
  FoamWindow foam_window() const;

  OceanSimPath path() const;
  const std::string& path_reason() const;  // why this path, for the viewer

  int resolution() const;     // n
  int cascade_count() const;  // layers of both textures
  double patch_size_m(int cascade) const;
  // Mean-square slope of the cascade's band, sum over its bins of
  // k^2 F(k) dk^2 (0 on the flat path): what a renderer adds to the
  // specular lobe's roughness for detail finer than it resolves.
  double slope_variance(int cascade) const;
  // Height variance m0 of the cascade's band (m^2).
  double height_variance_m2(int cascade) const;

  // The cascades as a renderer reads them (marea/gl/surface_inputs.hpp):
  // both textures, n, and each cascade's patch, band and variances.
  SurfaceCascades cascades() const override;

  const GlObject& displacement() const;  // GL_TEXTURE_2D_ARRAY, layout above
  const GlObject& slope_foam() const;    // GL_TEXTURE_2D_ARRAY, layout above

  const OceanSimTimings& timings() const;

  // Foam parameters may change at any time (validated as in create()).
  void set_foam(const FoamDesc& foam);
  const FoamDesc& foam() const;
  // Clears the accumulated foam (seen from the next update()).
  void reset_foam();

  // Development: rebuilds the compute programs whose files changed in the
  // ShaderLibrary's override directory (Program::reload_if_changed); a
  // failed rebuild keeps the last good program and is logged. True when a
  // program was rebuilt. No-op (false) off the gpu_compute path.
  // @thread_safety GL thread only.
  bool reload_shaders_if_changed();

  // The CPU core with the same sea (null when the OceanDesc was invalid),
  // for queries. With OceanSimDesc::cpu_queries (default) update() keeps it
  // at time_s() on every path; without, it stays at the time the caller
  // last updated it, and the first ocean() call that finds it at another
  // time than the textures logs "ocean.query_stale" (once).
  const Ocean* ocean() const;
  Ocean* ocean();


 private:
  explicit OceanSimulation(std::unique_ptr<detail::OceanSimulationState> impl);
  std::unique_ptr<detail::OceanSimulationState> impl_;
};

}  // namespace marea::gl
