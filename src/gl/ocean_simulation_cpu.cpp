// ocean_simulation_cpu.cpp -- the cpu_upload path of OceanSimulation: the
// CPU core (marea::Ocean, the project's own FFT on its worker threads)
// synthesises the fields, the foam is integrated here with the same rule and
// step as shaders/ocean_sim/foam.comp (coverage from the summed Jacobian
// J_sum = 1 + sum_c (J_c - 1) at the texel's world position), and both
// textures are uploaded with one glTextureSubImage3D each (all layers), then
// mipmapped.
//
// Staging: 2 x n*n*C RGBA floats (2 MiB per cascade at n = 256) + n*n*C
// foam floats + n*n J_sum floats.
#include <algorithm>
#include <chrono>
#include <cmath>

#include "ocean_simulation_impl.hpp"

namespace marea::gl::detail {

void cpu_init(OceanSimulation::Impl& s) {
  s.cpu = std::make_unique<CpuSim>();
  const size_t texels = static_cast<size_t>(s.n) * static_cast<size_t>(s.n) * static_cast<size_t>(s.cascades);
  s.cpu->foam.assign(texels, 0.0f);
  s.cpu->displacement.assign(texels * 4, 0.0f);
  s.cpu->slope_foam.assign(texels * 4, 0.0f);
}

namespace {

// J_sum over cascade c's texels (row-major, texel (i, j) at world rest
// position (i, j) L_c / n): 1 + sum_c' (J_c'(x) - 1), the first-order
// Jacobian of the summed displacement, each J_c' bilinear and periodic at
// texel coordinates (i, j) L_c / L_c' -- the arithmetic of foam.comp.
void summed_jacobian(const OceanSimulation::Impl& s, int c, std::vector<float>& out) {
  const int n = s.n;
  const size_t nn = static_cast<size_t>(n) * static_cast<size_t>(n);
  out.assign(nn, 1.0f);
  for (int c2 = 0; c2 < s.cascades; ++c2) {
    const std::vector<float>& J = s.ocean->fields(c2).jacobian;
    if (c2 == c) {
      for (size_t i = 0; i < nn; ++i) out[i] += J[i] - 1.0f;
      continue;
    }
    const float ratio =
        static_cast<float>(s.patch_m[static_cast<size_t>(c)]) / static_cast<float>(s.patch_m[static_cast<size_t>(c2)]);
    auto at = [&](int x, int y) { return J[static_cast<size_t>(y) * static_cast<size_t>(n) + static_cast<size_t>(x)]; };
    for (int y = 0; y < n; ++y) {
      const float py = static_cast<float>(y) * ratio;
      const float fy = py - std::floor(py);
      const int y0 = static_cast<int>(std::floor(py)) % n, y1 = (y0 + 1) % n;
      for (int x = 0; x < n; ++x) {
        const float px = static_cast<float>(x) * ratio;
        const float fx = px - std::floor(px);
        const int x0 = static_cast<int>(std::floor(px)) % n, x1 = (x0 + 1) % n;
        const float a = at(x0, y0) + (at(x1, y0) - at(x0, y0)) * fx;
        const float b = at(x0, y1) + (at(x1, y1) - at(x0, y1)) * fx;
        out[static_cast<size_t>(y) * static_cast<size_t>(n) + static_cast<size_t>(x)] += a + (b - a) * fy - 1.0f;
      }
    }
  }
}

}  // namespace

void cpu_reset_foam(OceanSimulation::Impl& s) { std::fill(s.cpu->foam.begin(), s.cpu->foam.end(), 0.0f); }

void cpu_update(OceanSimulation::Impl& s, double time_s, double dt_foam_s) {
  CpuSim& cpu = *s.cpu;
  const auto start = std::chrono::steady_clock::now();
  // 1. The CPU synthesis of every cascade at t.
  s.ocean->update(time_s);
  // 2. Foam and interleaving into the texture layouts.
  const FoamStep step = foam_step(s.desc.foam, dt_foam_s);
  const float threshold = static_cast<float>(s.desc.foam.jacobian_threshold);
  const float inv_soft = static_cast<float>(1.0 / s.desc.foam.softness);
  const size_t nn = static_cast<size_t>(s.n) * static_cast<size_t>(s.n);
  for (int c = 0; c < s.cascades; ++c) {
    const CascadeFields& f = s.ocean->fields(c);
    const size_t base = nn * static_cast<size_t>(c);
    float* d = cpu.displacement.data() + base * 4;
    float* sf = cpu.slope_foam.data() + base * 4;
    float* foam = cpu.foam.data() + base;
    summed_jacobian(s, c, cpu.jacobian_sum);
    for (size_t i = 0; i < nn; ++i) {
      const float J = f.jacobian[i];
      const float coverage = std::clamp((threshold - cpu.jacobian_sum[i]) * inv_soft, 0.0f, 1.0f);
      foam[i] = std::min(1.0f, foam[i] * step.decay + step.gain * coverage);
      d[4 * i + 0] = f.displacement_x[i];
      d[4 * i + 1] = f.height[i];
      d[4 * i + 2] = f.displacement_z[i];
      d[4 * i + 3] = 0.0f;
      sf[4 * i + 0] = f.slope_x[i];
      sf[4 * i + 1] = f.slope_z[i];
      sf[4 * i + 2] = J;
      sf[4 * i + 3] = foam[i];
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
