// ocean_simulation_cpu.cpp -- the cpu_upload path of OceanSimulation: the
// CPU core (marea::Ocean, the project's own FFT on its worker threads)
// synthesises the fields, the one foam state (at the texels of cascade
// foam_cascade) is integrated by marea/foam.hpp with the same rule and step
// as shaders/ocean_sim/foam.comp (coverage from the summed Jacobian
// J_sum = 1 + sum_c (J_c - 1) at the texel's world position), and both
// textures are uploaded with one glTextureSubImage3D each (all layers), then
// mipmapped.
//
// Staging: 2 x n*n*C RGBA floats (2 MiB per cascade at n = 256) + n*n
// foam floats (the one foam state) + n*n J_sum floats.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <span>

#include "marea/foam.hpp"
#include "ocean_simulation_impl.hpp"

namespace marea::gl::detail {

void cpu_init(detail::OceanSimulationState& s) {
  s.cpu = std::make_unique<CpuSim>();
  const size_t texels = static_cast<size_t>(s.n) * static_cast<size_t>(s.n) * static_cast<size_t>(s.cascades);
  s.cpu->foam.assign(static_cast<size_t>(s.n) * static_cast<size_t>(s.n), 0.0f);  // one state, not per cascade
  s.cpu->displacement.assign(texels * 4, 0.0f);
  s.cpu->slope_foam.assign(texels * 4, 0.0f);
}

void cpu_reset_foam(detail::OceanSimulationState& s) { std::fill(s.cpu->foam.begin(), s.cpu->foam.end(), 0.0f); }

void cpu_step_foam(detail::OceanSimulationState& s, double time_s, double dt_foam_s) {
  CpuSim& cpu = *s.cpu;
  s.ocean->update(time_s);
  scroll_foam(cpu.foam, s.n, s.foam_window_held, s.foam_window);
  summed_jacobian(*s.ocean, s.foam_cascade, cpu.jacobian_sum, s.foam_window);
  integrate_foam(std::span(cpu.foam), cpu.jacobian_sum, s.desc.foam, foam_step(s.desc.foam, dt_foam_s));
}

void cpu_update(detail::OceanSimulationState& s, double time_s, double dt_foam_s) {
  CpuSim& cpu = *s.cpu;
  const auto start = std::chrono::steady_clock::now();
  // 1. The CPU synthesis of every cascade at t.
  s.ocean->update(time_s);
  // 2. Foam (marea/foam.hpp: J_sum of all cascades, one explicit step) and
  // interleaving into the texture layouts.
  const FoamStep step = foam_step(s.desc.foam, dt_foam_s);
  const size_t nn = static_cast<size_t>(s.n) * static_cast<size_t>(s.n);
  scroll_foam(cpu.foam, s.n, s.foam_window_held, s.foam_window);
  summed_jacobian(*s.ocean, s.foam_cascade, cpu.jacobian_sum, s.foam_window);
  integrate_foam(std::span(cpu.foam), cpu.jacobian_sum, s.desc.foam, step);
  for (int c = 0; c < s.cascades; ++c) {
    const CascadeFields& f = s.ocean->fields(c);
    const size_t base = nn * static_cast<size_t>(c);
    float* d = cpu.displacement.data() + base * 4;
    float* sf = cpu.slope_foam.data() + base * 4;
    // The one foam state goes to its cascade's layer; the others' alpha is 0.
    const float* foam = c == s.foam_cascade ? cpu.foam.data() : nullptr;
    for (size_t i = 0; i < nn; ++i) {
      const float J = f.jacobian[i];
      d[4 * i + 0] = f.displacement_x[i];
      d[4 * i + 1] = f.height[i];
      d[4 * i + 2] = f.displacement_z[i];
      d[4 * i + 3] = 0.0f;
      sf[4 * i + 0] = f.slope_x[i];
      sf[4 * i + 1] = f.slope_z[i];
      sf[4 * i + 2] = J;
      sf[4 * i + 3] = foam != nullptr ? foam[i] : 0.0f;
    }
  }
  s.timings.cpu_update_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  // 3. Upload (level 0 of all layers) and mipmaps.
  GLint unpack_buffer = 0, alignment = 4, row_length = 0, image_height = 0;
  glGetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &unpack_buffer);
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &alignment);
  glGetIntegerv(GL_UNPACK_ROW_LENGTH, &row_length);
  glGetIntegerv(GL_UNPACK_IMAGE_HEIGHT, &image_height);
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 0);
  s.timers.begin(stage_upload);
  glTextureSubImage3D(s.displacement.id(), 0, 0, 0, 0, s.n, s.n, s.cascades, GL_RGBA, GL_FLOAT,
                      cpu.displacement.data());
  glTextureSubImage3D(s.slope_foam.id(), 0, 0, 0, 0, s.n, s.n, s.cascades, GL_RGBA, GL_FLOAT, cpu.slope_foam.data());
  s.timers.begin(stage_mipmaps);
  glGenerateTextureMipmap(s.displacement.id());
  glGenerateTextureMipmap(s.slope_foam.id());
  s.timers.end();
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, static_cast<GLuint>(unpack_buffer));
  glPixelStorei(GL_UNPACK_ALIGNMENT, alignment);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, row_length);
  glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, image_height);
}

}  // namespace marea::gl::detail
