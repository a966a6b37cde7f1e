// ocean_simulation.cpp -- OceanSimulation's creation (the ladder, the
// textures, the flat sea), per-frame dispatch to the chosen path, and
// accessors. The passes themselves are in ocean_simulation_gpu.cpp and
// ocean_simulation_cpu.cpp.
#include <epoxy/gl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include "marea/gl/ocean_simulation.hpp"
#include "marea/ocean_export.hpp"
#include "marea/unresolved_slope.hpp"
#include "ocean_simulation_impl.hpp"

namespace marea::gl {

namespace detail {

GlObject make_texture_array(GLenum format, int n, int layers, int levels) {
  GLuint id = 0;
  glCreateTextures(GL_TEXTURE_2D_ARRAY, 1, &id);
  GlObject tex(id, GlObjectKind::texture);
  glTextureStorage3D(id, levels, format, n, n, layers);
  const bool filtered = levels > 1;
  glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, filtered ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST);
  glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, filtered ? GL_LINEAR : GL_NEAREST);
  glTextureParameteri(id, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTextureParameteri(id, GL_TEXTURE_WRAP_T, GL_REPEAT);
  return tex;
}

bool has_storage(const GlObject& tex) {
  if (!tex) return false;
  GLint immutable = GL_FALSE;
  glGetTextureParameteriv(tex.id(), GL_TEXTURE_IMMUTABLE_FORMAT, &immutable);
  return immutable == GL_TRUE;
}

void fill_flat(detail::OceanSimulationState& s) {
  // Still water: no displacement, no slope, J = 1 (no compression), no foam.
  const float zero[4] = {0, 0, 0, 0};
  const float flat_slope[4] = {0, 0, 1, 0};
  for (int level = 0; level < s.levels; ++level) {
    if (s.displacement) glClearTexImage(s.displacement.id(), level, GL_RGBA, GL_FLOAT, zero);
    if (s.slope_foam) glClearTexImage(s.slope_foam.id(), level, GL_RGBA, GL_FLOAT, flat_slope);
  }
}

}  // namespace detail

namespace {

bool is_pow2(int v) { return v > 0 && (v & (v - 1)) == 0; }

std::string gl_error_text(GLenum e) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%04X", e);
  return buf;
}

}  // namespace

OceanSimulation::OceanSimulation() : impl_(std::make_unique<detail::OceanSimulationState>()) {}
OceanSimulation::OceanSimulation(std::unique_ptr<detail::OceanSimulationState> impl) : impl_(std::move(impl)) {}
OceanSimulation::OceanSimulation(OceanSimulation&&) noexcept = default;
OceanSimulation& OceanSimulation::operator=(OceanSimulation&&) noexcept = default;
OceanSimulation::~OceanSimulation() = default;

OceanSimulation OceanSimulation::create(const OceanSimDesc& desc, const ShaderLibrary& shaders, const Logger& log) {
  auto s = std::make_unique<detail::OceanSimulationState>();
  s->log = log;
  s->desc = desc;
  s->desc.foam = validated_foam(desc.foam, log);

  // 1. The CPU core: the source of the spectrum, and the cpu_upload path.
  std::string ocean_error;
  if (auto ocean = Ocean::create(desc.ocean, log)) {
    s->ocean = std::make_unique<Ocean>(std::move(*ocean));
  } else {
    ocean_error = ocean.error().message;
  }

  // 2. The sizes: the Ocean's, or for an invalid desc the nearest sane ones.
  if (s->ocean) {
    s->n = s->ocean->resolution();
    s->cascades = s->ocean->cascade_count();
    for (int c = 0; c < s->cascades; ++c) s->patch_m.push_back(s->ocean->band(c).patch_size_m);
  } else {
    const int n = desc.ocean.resolution;
    s->n = is_pow2(n) && n >= 16 && n <= 2048 ? n : 16;
    s->cascades = std::clamp(desc.ocean.cascade_count, 1, kMaxCascades);
    const auto def = default_patch_sizes_m();
    s->patch_m.assign(def.begin(), def.begin() + s->cascades);
  }
  s->foam_cascade = foam_state_cascade(s->patch_m, s->n);
  s->slope_variance.assign(static_cast<size_t>(s->cascades), 0.0);
  s->height_variance.assign(static_cast<size_t>(s->cascades), 0.0);
  s->levels = 1;
  while ((1 << (s->levels - 1)) < s->n) ++s->levels;  // log2(n) + 1

  // 3. The ladder.
  const detail::SimCaps caps = detail::query_sim_caps();
  detail::PathChoice choice = detail::choose_sim_path(desc.path, caps, s->ocean != nullptr, ocean_error);
  if (choice.downgraded)
    log.warning("ocean.sim_fallback", std::string("ocean simulation: ") + to_string(desc.path) +
                                          " unavailable, using " + to_string(choice.path) + ": " + choice.reason);

  // 4. The textures the renderer samples.
  s->displacement_format = desc.displacement_float32 ? GL_RGBA32F : GL_RGBA16F;
  s->slope_format = desc.slope_foam_float32 ? GL_RGBA32F : GL_RGBA16F;
  s->displacement = detail::make_texture_array(s->displacement_format, s->n, s->cascades, s->levels);
  s->slope_foam = detail::make_texture_array(s->slope_format, s->n, s->cascades, s->levels);
  // Storage that failed (out of memory, absurd size) leaves the texture
  // without an immutable format; asking it rather than glGetError() does not
  // take the blame for the application's earlier errors.
  if (!detail::has_storage(s->displacement) || !detail::has_storage(s->slope_foam)) {
    const GLenum e = glGetError();
    log.error("ocean.sim_gl_error", "ocean simulation: could not allocate " + std::to_string(s->n) + "x" +
                                        std::to_string(s->n) + "x" + std::to_string(s->cascades) +
                                        " textures (GL error " + gl_error_text(e) + "); using a flat sea");
    choice = {OceanSimPath::flat, "could not allocate the textures (GL error " + gl_error_text(e) + ")", true};
    // No textures at all (id 0) rather than ones without storage.
    s->displacement.reset();
    s->slope_foam.reset();
  }
  detail::fill_flat(*s);
  if (desc.timers) s->timers = GpuStageTimers(detail::stage_count, 4, caps.software);
  s->timings.cpu_clock = caps.software;

  // 5. Path resources; a failure moves one rung down.
  if (choice.path == OceanSimPath::gpu_compute) {
    if (auto ok = detail::gpu_init(*s, shaders); !ok) {
      s->gpu.reset();
      choice = {OceanSimPath::cpu_upload, "compute path failed: " + ok.error().message, true};
      log.warning("ocean.sim_fallback", "ocean simulation: " + choice.reason + "; using cpu_upload");
    }
  }
  if (choice.path == OceanSimPath::cpu_upload) detail::cpu_init(*s);
  if (choice.path != OceanSimPath::flat && s->ocean) {
    for (int c = 0; c < s->cascades; ++c) {
      // Band statistics for the renderer (the GPU path computed them already).
      if (s->slope_variance[static_cast<size_t>(c)] == 0.0) {
        const CascadeSpectrumData data = cascade_spectrum(*s->ocean, c);
        s->slope_variance[static_cast<size_t>(c)] = data.slope_variance;
        s->height_variance[static_cast<size_t>(c)] = data.height_variance_m2;
      }
    }
  }
  // What the cascades cannot hold, from the spectrum (marea/unresolved_slope.hpp).
  if (s->ocean && has_short_wave_end(s->ocean->desc().spectrum.type)) {
    const SpectrumDesc& spectrum = s->ocean->desc().spectrum;
    s->has_unresolved = true;
    s->unresolved_mss =
        unresolved_mean_square_slope(spectrum, s->ocean->band(s->ocean->cascade_count() - 1).k_max_rad_per_m);
    s->total_mss = mean_square_slope_between(spectrum, 0.0, kSpectrumEndWavenumber);
  }
  s->path = choice.path;
  s->reason = choice.reason;
  log.info("ocean.sim_path", std::string("ocean simulation path: ") + to_string(s->path) + " (" + s->reason + "); " +
                                 std::to_string(s->cascades) + " cascades of " + std::to_string(s->n) + "^2 on '" +
                                 caps.renderer + "'");
  OceanSimulation sim(std::move(s));
  if (sim.impl_->path != OceanSimPath::flat) sim.update(0.0);
  return sim;
}

void OceanSimulation::update(double time_s) {
  detail::OceanSimulationState& s = *impl_;
  if (!std::isfinite(time_s)) {
    s.log.warning("ocean.bad_time", "OceanSimulation::update: time_s = " + std::to_string(time_s) +
                                        " is not finite; the frame is skipped");
    return;
  }
  const auto start = std::chrono::steady_clock::now();
  const double dt = s.has_time ? std::clamp(time_s - s.time_s, 0.0, s.desc.foam.max_step_s) : 0.0;
  switch (s.path) {
    case OceanSimPath::gpu_compute:
      detail::gpu_update(s, time_s, dt);
      if (s.desc.cpu_queries && s.ocean) {
        // Queries answer for the drawn sea: the CPU core follows (timed apart).
        const auto cpu_start = std::chrono::steady_clock::now();
        s.ocean->update(time_s);
        s.timings.cpu_update_ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - cpu_start).count();
      }
      break;
    case OceanSimPath::cpu_upload:
      detail::cpu_update(s, time_s, dt);
      break;
    case OceanSimPath::automatic:
    case OceanSimPath::flat:
      break;
  }
  s.timers.end_frame();
  auto gpu_ms = [&](int stage) { return s.timers.available() ? s.timers.ms(stage) : -1.0; };
  if (s.path == OceanSimPath::gpu_compute) {
    s.timings.evolve_ms = gpu_ms(detail::stage_evolve);
    s.timings.fft_ms = gpu_ms(detail::stage_fft);
    s.timings.foam_ms = gpu_ms(detail::stage_foam);
    s.timings.pack_ms = gpu_ms(detail::stage_pack);
    s.timings.mipmaps_ms = gpu_ms(detail::stage_mipmaps);
  } else if (s.path == OceanSimPath::cpu_upload) {
    s.timings.upload_ms = gpu_ms(detail::stage_upload);
    s.timings.mipmaps_ms = gpu_ms(detail::stage_mipmaps);
  }
  s.foam_window_held = s.foam_window;
  s.time_s = time_s;
  s.has_time = true;
  s.timings.update_call_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

void OceanSimulation::set_foam_center(double x_m, double z_m) {
  detail::OceanSimulationState& s = *impl_;
  if (!std::isfinite(x_m) || !std::isfinite(z_m)) return;
  const double texel = s.patch_m.at(static_cast<size_t>(s.foam_cascade)) / s.n;
  // Keep the indices well inside 32 bits for foam.comp (|x| < 1.5e9 texels).
  const double limit = 1.5e9 * texel;
  s.foam_window = foam_window_around(std::clamp(x_m, -limit, limit), std::clamp(z_m, -limit, limit), texel, s.n);
}
FoamWindow OceanSimulation::foam_window() const { return impl_->foam_window; }

double OceanSimulation::foam_memory_s() const { return 4.0 * impl_->desc.foam.decay_s; }

void OceanSimulation::spin_up(double time_s) {
  detail::OceanSimulationState& s = *impl_;
  if (!std::isfinite(time_s) || s.path == OceanSimPath::flat || time_s <= 0.0) {
    update(time_s);
    return;
  }
  reset_foam();
  const double step = s.desc.foam.max_step_s;
  const double t0 = std::max(0.0, time_s - foam_memory_s());
  // Whole steps from t0 (a fixed grid: the same foam for the same t on any machine), the last one ending at t.
  const int steps = static_cast<int>(std::ceil((time_s - t0) / step - 1e-9));
  s.has_time = false;  // the first step takes no foam step, as a fresh simulation's
  for (int k = steps; k >= 1; --k) {
    const double t = time_s - step * k;
    if (s.path == OceanSimPath::cpu_upload) {
      detail::cpu_step_foam(s, t, s.has_time ? std::clamp(t - s.time_s, 0.0, step) : 0.0);
      s.foam_window_held = s.foam_window;
      s.time_s = t;
      s.has_time = true;
    } else {
      update(t);
    }
  }
  update(time_s);
}

double OceanSimulation::time_s() const { return impl_->time_s; }
OceanSimPath OceanSimulation::path() const { return impl_->path; }
const std::string& OceanSimulation::path_reason() const { return impl_->reason; }
int OceanSimulation::resolution() const { return impl_->n; }
int OceanSimulation::cascade_count() const { return impl_->cascades; }
double OceanSimulation::patch_size_m(int cascade) const { return impl_->patch_m.at(static_cast<size_t>(cascade)); }
double OceanSimulation::slope_variance(int cascade) const {
  return impl_->path == OceanSimPath::flat ? 0.0 : impl_->slope_variance.at(static_cast<size_t>(cascade));
}
double OceanSimulation::height_variance_m2(int cascade) const {
  return impl_->path == OceanSimPath::flat ? 0.0 : impl_->height_variance.at(static_cast<size_t>(cascade));
}
const GlObject& OceanSimulation::displacement() const { return impl_->displacement; }
const GlObject& OceanSimulation::slope_foam() const { return impl_->slope_foam; }
const OceanSimTimings& OceanSimulation::timings() const { return impl_->timings; }
void OceanSimulation::set_foam(const FoamDesc& foam) { impl_->desc.foam = validated_foam(foam, impl_->log); }
const FoamDesc& OceanSimulation::foam() const { return impl_->desc.foam; }
void OceanSimulation::reset_foam() {
  if (impl_->path == OceanSimPath::gpu_compute) detail::gpu_reset_foam(*impl_);
  if (impl_->path == OceanSimPath::cpu_upload) detail::cpu_reset_foam(*impl_);
}
bool OceanSimulation::reload_shaders_if_changed() {
  if (impl_->path != OceanSimPath::gpu_compute || !impl_->gpu) return false;
  detail::GpuSim& g = *impl_->gpu;
  bool any = false;
  for (Program* p : {&g.evolve, &g.foam, &g.pack}) any = p->reload_if_changed() || any;
  any = g.fft->reload_if_changed() || any;
  return any;
}

SurfaceCascades OceanSimulation::cascades() const {
  const detail::OceanSimulationState& s = *impl_;
  SurfaceCascades c;
  if (!s.displacement || !s.slope_foam) return c;  // no textures: a flat sea
  c.displacement = {s.displacement.id(), GL_TEXTURE_2D_ARRAY};
  c.slope_foam = {s.slope_foam.id(), GL_TEXTURE_2D_ARRAY};
  c.resolution = std::max(s.n, 1);
  const bool flat = s.path == OceanSimPath::flat;
  for (int i = 0; i < s.cascades; ++i) {
    CascadeInfo info;
    info.patch_size_m = patch_size_m(i);
    // The CPU core's band (what the spectrum put in the cascade), not the
    // staleness-checked ocean(): drawing is not a query.
    if (s.ocean && i < s.ocean->cascade_count()) {
      info.k_min_rad_per_m = s.ocean->band(i).k_min_rad_per_m;
      info.k_max_rad_per_m = s.ocean->band(i).k_max_rad_per_m;
    }
    info.slope_variance = flat ? 0.0 : s.slope_variance.at(static_cast<size_t>(i));
    info.height_variance_m2 = flat ? 0.0 : s.height_variance.at(static_cast<size_t>(i));
    c.cascades.push_back(info);
  }
  c.wind_speed_mps = s.ocean ? s.ocean->desc().spectrum.wind_speed_mps : 0.0;
  c.wind_direction_deg = s.ocean ? s.ocean->desc().spectrum.wind_direction_deg : 90.0;
  c.foam_cascade = s.foam_cascade;
  // A flat sea draws no slope: all of the spectrum's is unresolved.
  c.has_unresolved_mss = s.has_unresolved;
  c.unresolved_mss = flat ? s.total_mss : s.unresolved_mss;
  return c;
}

const Ocean* OceanSimulation::ocean() const {
  const detail::OceanSimulationState& s = *impl_;
  if (s.ocean && s.has_time && s.path != OceanSimPath::flat && s.ocean->time_s() != s.time_s && !s.stale_logged) {
    s.stale_logged = true;
    s.log.warning("ocean.query_stale", "OceanSimulation::ocean(): the CPU Ocean is at t = " +
                                           std::to_string(s.ocean->time_s()) + " s but the drawn sea at t = " +
                                           std::to_string(s.time_s) +
                                           " s; queries answer for another time (set OceanSimDesc::cpu_queries, or "
                                           "update the Ocean yourself)");
  }
  return s.ocean.get();
}
Ocean* OceanSimulation::ocean() { return const_cast<Ocean*>(std::as_const(*this).ocean()); }

}  // namespace marea::gl
