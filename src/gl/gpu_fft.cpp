// gpu_fft.cpp -- see gpu_fft.hpp.
#include "gpu_fft.hpp"

#include <epoxy/gl.h>

#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

namespace marea::gl::detail {

Result<GpuFft> GpuFft::create(int n, const ShaderLibrary& shaders, const Logger& log) {
  GpuFft fft;
  fft.n_ = n;
  while ((1 << fft.log2n_) < n) ++fft.log2n_;
  fft.horizontal_ = Program::build(
      {.name = "ocean_sim.fft_horizontal", .stages = {"ocean_sim/fft_horizontal.comp"}, .defines = {}}, shaders, log);
  if (!fft.horizontal_.ok()) return *fft.horizontal_.last_error();
  fft.vertical_ = Program::build(
      {.name = "ocean_sim.fft_vertical", .stages = {"ocean_sim/fft_vertical.comp"}, .defines = {}}, shaders, log);
  if (!fft.vertical_.ok()) return *fft.vertical_.last_error();

  // Twiddles w_s(i) = e^{+i pi k / p}, p = 2^s, k = i mod p, in double.
  const int half = n / 2;
  std::vector<float> tw(static_cast<size_t>(half) * static_cast<size_t>(fft.log2n_) * 2);
  for (int s = 0; s < fft.log2n_; ++s) {
    const int p = 1 << s;
    for (int i = 0; i < half; ++i) {
      const double angle = std::numbers::pi * static_cast<double>(i & (p - 1)) / static_cast<double>(p);
      const size_t at = (static_cast<size_t>(s) * static_cast<size_t>(half) + static_cast<size_t>(i)) * 2;
      tw[at] = static_cast<float>(std::cos(angle));
      tw[at + 1] = static_cast<float>(std::sin(angle));
    }
  }
  GLuint id = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &id);
  fft.twiddle_ = GlObject(id, GlObjectKind::texture);
  glTextureStorage2D(id, 1, GL_RG32F, half, fft.log2n_);
  glTextureSubImage2D(id, 0, 0, 0, half, fft.log2n_, GL_RG, GL_FLOAT, tw.data());
  return fft;
}

bool GpuFft::reload_if_changed() {
  const bool h = horizontal_.reload_if_changed();
  const bool v = vertical_.reload_if_changed();
  return h || v;
}

void GpuFft::inverse_2d(unsigned data, unsigned scratch, int layers) const {
  const GLuint groups_x = static_cast<GLuint>((n_ / 2 + 7) / 8);
  const GLuint groups_y = static_cast<GLuint>((n_ + 7) / 8);
  glBindImageTexture(2, twiddle_.id(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_RG32F);
  unsigned src = data, dst = scratch;
  for (const Program* pass : {&horizontal_, &vertical_}) {
    pass->use();
    pass->set("u_n", n_);
    for (int s = 0; s < log2n_; ++s) {
      pass->set("u_stage", s);
      glBindImageTexture(0, src, 0, GL_TRUE, 0, GL_READ_ONLY, GL_RGBA32F);
      glBindImageTexture(1, dst, 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA32F);
      glDispatchCompute(groups_x, groups_y, static_cast<GLuint>(layers));
      // The next stage reads what this one wrote.
      glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
      std::swap(src, dst);
    }
  }
}

}  // namespace marea::gl::detail
