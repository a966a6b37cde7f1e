// ocean_simulation_gpu.cpp -- the gpu_compute path of OceanSimulation:
// upload of the CPU core's spectrum, then per frame
//   evolve (h~ and derivative spectra, packed)  shaders/ocean_sim/evolve.comp
//   inverse FFTs, 2 log2(n) Stockham stages     shaders/ocean_sim/fft_*.comp
//   foam accumulation from the summed Jacobian  shaders/ocean_sim/foam.comp
//   packing into displacement / slope_foam      shaders/ocean_sim/pack.comp
//   glGenerateTextureMipmap
//
// GPU memory per cascade, n = 256: spectrum 1 MiB, waves 0.5 MiB, FFT
// ping-pong 2 x 2 MiB, foam 0.25 MiB (once, not per cascade); the sampled textures 1.33 MiB
// (RGBA32F + mips) and 0.67 MiB (RGBA16F + mips).
#include <algorithm>
#include <cmath>
#include <string>

#include "marea/ocean_export.hpp"
#include "ocean_simulation_impl.hpp"

namespace marea::gl::detail {

namespace {

const char* image_format_name(GLenum format) { return format == GL_RGBA32F ? "rgba32f" : "rgba16f"; }

Program build_pass(const char* name, const char* file, const detail::OceanSimulationState& s, const ShaderLibrary& shaders) {
  return Program::build({.name = std::string("ocean_sim.") + name,
                         .stages = {file},
                         .defines = {"MAX_CASCADES " + std::to_string(kMaxCascades),
                                     std::string("DISPLACEMENT_FORMAT ") + image_format_name(s.displacement_format),
                                     std::string("SLOPE_FORMAT ") + image_format_name(s.slope_format)}},
                        shaders, s.log);
}

// phi_ref = fract(f t_ref) in double for every bin, uploaded with f.
void rebase_phases(detail::OceanSimulationState& s, double t_ref_s) {
  GpuSim& g = *s.gpu;
  const size_t nn = static_cast<size_t>(s.n) * static_cast<size_t>(s.n);
  std::vector<float> waves(nn * 2 * static_cast<size_t>(s.cascades));
  for (int c = 0; c < s.cascades; ++c) {
    const std::vector<double>& f = g.cycles_per_s[static_cast<size_t>(c)];
    float* out = waves.data() + nn * 2 * static_cast<size_t>(c);
    for (size_t i = 0; i < nn; ++i) {
      const double cycles = f[i] * t_ref_s;
      out[2 * i] = static_cast<float>(f[i]);
      out[2 * i + 1] = static_cast<float>(cycles - std::floor(cycles));
    }
  }
  glTextureSubImage3D(g.waves.id(), 0, 0, 0, 0, s.n, s.n, s.cascades, GL_RG, GL_FLOAT, waves.data());
  g.t_ref_s = t_ref_s;
  g.have_ref = true;
}

// Unpack state that would corrupt our uploads, saved and reset around them.
class UnpackScope {
 public:
  UnpackScope() {
    glGetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &buffer_);
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &alignment_);
    glGetIntegerv(GL_UNPACK_ROW_LENGTH, &row_length_);
    glGetIntegerv(GL_UNPACK_IMAGE_HEIGHT, &image_height_);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 0);
  }
  ~UnpackScope() {
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, static_cast<GLuint>(buffer_));
    glPixelStorei(GL_UNPACK_ALIGNMENT, alignment_);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, row_length_);
    glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, image_height_);
  }
  UnpackScope(const UnpackScope&) = delete;
  UnpackScope& operator=(const UnpackScope&) = delete;

 private:
  GLint buffer_ = 0, alignment_ = 4, row_length_ = 0, image_height_ = 0;
};

}  // namespace

Result<void> gpu_init(detail::OceanSimulationState& s, const ShaderLibrary& shaders) {
  s.gpu = std::make_unique<GpuSim>();
  GpuSim& g = *s.gpu;
  g.evolve = build_pass("evolve", "ocean_sim/evolve.comp", s, shaders);
  if (!g.evolve.ok()) return *g.evolve.last_error();
  g.foam = build_pass("foam", "ocean_sim/foam.comp", s, shaders);
  if (!g.foam.ok()) return *g.foam.last_error();
  g.pack = build_pass("pack", "ocean_sim/pack.comp", s, shaders);
  if (!g.pack.ok()) return *g.pack.last_error();
  auto fft = GpuFft::create(s.n, shaders, s.log);
  if (!fft) return fft.error();
  g.fft.emplace(std::move(*fft));

  // The initial spectrum, exactly the CPU core's (marea/ocean_export.hpp).
  const int n = s.n, C = s.cascades;
  const size_t nn = static_cast<size_t>(n) * static_cast<size_t>(n);
  std::vector<float> spectrum(nn * 4 * static_cast<size_t>(C));
  double f_max = 0;
  for (int c = 0; c < C; ++c) {
    CascadeSpectrumData data = cascade_spectrum(*s.ocean, c);
    float* out = spectrum.data() + nn * 4 * static_cast<size_t>(c);
    for (size_t i = 0; i < nn; ++i) {
      out[4 * i + 0] = data.a[i].real();
      out[4 * i + 1] = data.a[i].imag();
      out[4 * i + 2] = data.b[i].real();
      out[4 * i + 3] = data.b[i].imag();
      f_max = std::max(f_max, data.cycles_per_s[i]);
    }
    g.dk.push_back(static_cast<float>(data.dk_rad_per_m));
    s.slope_variance[static_cast<size_t>(c)] = data.slope_variance;
    s.height_variance[static_cast<size_t>(c)] = data.height_variance_m2;
    g.cycles_per_s.push_back(std::move(data.cycles_per_s));
  }
  // Rebase window: keep f (t - t_ref) under 256 cycles, where a float
  // product is good to ~2e-5 cycles (1e-4 rad); 16 s for ordinary seas.
  g.window_s = f_max > 0 ? std::min(16.0, 256.0 / f_max) : 16.0;

  g.spectrum = make_texture_array(GL_RGBA32F, n, C, 1);
  g.waves = make_texture_array(GL_RG32F, n, C, 1);
  g.fft_a = make_texture_array(GL_RGBA32F, n, 2 * C, 1);
  g.fft_b = make_texture_array(GL_RGBA32F, n, 2 * C, 1);
  g.foam_state = make_texture_array(GL_R32F, n, 1, 1);  // the one foam state
  {
    UnpackScope unpack;
    glTextureSubImage3D(g.spectrum.id(), 0, 0, 0, 0, n, n, C, GL_RGBA, GL_FLOAT, spectrum.data());
    rebase_phases(s, 0.0);
  }
  gpu_reset_foam(s);
  for (const GlObject* t : {&g.spectrum, &g.waves, &g.fft_a, &g.fft_b, &g.foam_state})
    if (!has_storage(*t))
      return Error{"ocean.sim_gl_error",
                   "could not allocate the compute path's " + std::to_string(n) + "x" + std::to_string(n) + " images"};
  return {};
}

void gpu_reset_foam(detail::OceanSimulationState& s) {
  const float zero[4] = {0, 0, 0, 0};
  glClearTexImage(s.gpu->foam_state.id(), 0, GL_RED, GL_FLOAT, zero);
}

void gpu_update(detail::OceanSimulationState& s, double time_s, double dt_foam_s) {
  GpuSim& g = *s.gpu;
  GLint previous_program = 0;
  glGetIntegerv(GL_CURRENT_PROGRAM, &previous_program);
  // Phases: rebase when t leaves [t_ref, t_ref + window) (also backwards).
  if (!g.have_ref || time_s < g.t_ref_s || time_s - g.t_ref_s >= g.window_s) {
    UnpackScope unpack;
    rebase_phases(s, time_s);
  }
  const GLuint groups = static_cast<GLuint>((s.n + 7) / 8);
  const GLuint layers = static_cast<GLuint>(s.cascades);

  // 1. Evolve: h~(k, t) and the derivative spectra, packed in pairs.
  s.timers.begin(stage_evolve);
  // The frame's constants of every pass, one OceanSim block (sim_frame.glsl).
  const FoamStep step = foam_step(s.desc.foam, dt_foam_s);
  detail::OceanSimBlock k;
  k.u_n = s.n;
  k.u_cascades = s.cascades;
  k.u_dt_ref_s = static_cast<float>(time_s - g.t_ref_s);
  // Negated as on the CPU (src/sim/cascade.cpp): crests sharpen.
  k.u_lambda = static_cast<float>(-s.ocean->desc().choppiness);
  k.u_decay = step.decay;
  k.u_gain = step.gain;
  k.u_threshold = static_cast<float>(s.desc.foam.jacobian_threshold);
  k.u_softness = static_cast<float>(s.desc.foam.softness);
  k.u_foam_cascade = s.foam_cascade;
  {
    // The window (marea::FoamWindow): corners modulo n, the move, and the
    // corner in each cascade's texel coordinates (double, then float).
    const long long n = s.n;
    auto mod_n = [n](long long v) { return static_cast<int>((v % n + n) % n); };
    const FoamWindow& w = s.foam_window;
    const FoamWindow& held = s.foam_window_held;
    k.u_foam_r0x = mod_n(w.i0);
    k.u_foam_r0z = mod_n(w.j0);
    k.u_foam_p0x = mod_n(held.i0);
    k.u_foam_p0z = mod_n(held.j0);
    k.u_foam_shift_x = static_cast<int>(std::clamp(w.i0 - held.i0, -(n + 1), n + 1));
    k.u_foam_shift_z = static_cast<int>(std::clamp(w.j0 - held.j0, -(n + 1), n + 1));
    const double texel = s.patch_m[static_cast<size_t>(s.foam_cascade)] / s.n;
    for (int c = 0; c < s.cascades && c < detail::kMaxCascades; ++c) {
      auto base = [&](long long i0) {
        const double cycles = static_cast<double>(i0) * texel / s.patch_m[static_cast<size_t>(c)];
        return static_cast<float>((cycles - std::floor(cycles)) * s.n);
      };
      k.u_foam_base[c].value = glm::vec2(base(w.i0), base(w.j0));
    }
  }
  for (int c = 0; c < s.cascades && c < detail::kMaxCascades; ++c) {
    k.u_dk[c].value = g.dk[static_cast<size_t>(c)];
    k.u_patch_m[c].value = static_cast<float>(s.patch_m[static_cast<size_t>(c)]);
  }
  const detail::BlockBindingScope keep_binding(detail::kOceanSimBinding);
  g.frame_block.upload(k);
  g.evolve.use();
  glBindImageTexture(0, g.spectrum.id(), 0, GL_TRUE, 0, GL_READ_ONLY, GL_RGBA32F);
  glBindImageTexture(1, g.waves.id(), 0, GL_TRUE, 0, GL_READ_ONLY, GL_RG32F);
  glBindImageTexture(2, g.fft_a.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA32F);
  glDispatchCompute(groups, groups, layers);
  glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);

  // 2. Inverse FFTs of all 4 packed spectra of every cascade (2 per layer).
  s.timers.begin(stage_fft);
  g.fft->inverse_2d(g.fft_a.id(), g.fft_b.id(), 2 * s.cascades);

  // 3. The one foam state, from the summed Jacobian of all cascades at each
  //    of its texels' world positions (every layer of fft_a is written
  //    before this dispatch).
  s.timers.begin(stage_foam);
  g.foam.use();
  glBindImageTexture(0, g.fft_a.id(), 0, GL_TRUE, 0, GL_READ_ONLY, GL_RGBA32F);
  glBindImageTexture(1, g.foam_state.id(), 0, GL_TRUE, 0, GL_READ_WRITE, GL_R32F);
  glDispatchCompute(groups, groups, 1);
  glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);

  // 4. Pack into the sampled textures (level 0).
  s.timers.begin(stage_pack);
  g.pack.use();
  glBindImageTexture(0, g.fft_a.id(), 0, GL_TRUE, 0, GL_READ_ONLY, GL_RGBA32F);
  glBindImageTexture(1, g.foam_state.id(), 0, GL_TRUE, 0, GL_READ_ONLY, GL_R32F);
  glBindImageTexture(2, s.displacement.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, s.displacement_format);
  glBindImageTexture(3, s.slope_foam.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, s.slope_format);
  glDispatchCompute(groups, groups, layers);
  // Later sampling, mipmap generation and read-back see the stores.
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT |
                  GL_FRAMEBUFFER_BARRIER_BIT);

  // 5. Mipmaps of both arrays.
  s.timers.begin(stage_mipmaps);
  glGenerateTextureMipmap(s.displacement.id());
  glGenerateTextureMipmap(s.slope_foam.id());
  s.timers.end();

  for (GLuint unit = 0; unit < 4; ++unit) glBindImageTexture(unit, 0, 0, GL_FALSE, 0, GL_READ_ONLY, GL_RGBA32F);
  glUseProgram(static_cast<GLuint>(previous_program));
}

}  // namespace marea::gl::detail
