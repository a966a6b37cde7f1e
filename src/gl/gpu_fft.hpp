// gpu_fft.hpp (internal) -- the ocean's inverse 2D FFT on the GPU: radix-2
// Stockham stages as compute dispatches (shaders/ocean_sim/fft_*.comp),
// rows then columns, on n x n RGBA32F 2D-array images holding two complex
// numbers per texel.
//
// Sizes: twiddle image (n/2) x log2(n) RG32F (8 B each): 4 KiB at n = 256.
// Work per transform: 2 log2(n) dispatches of (n/2) x n x layers invocations.
#pragma once

#include "marea/gl/gl_object.hpp"
#include "marea/gl/program.hpp"
#include "marea/log.hpp"
#include "marea/result.hpp"

namespace marea::gl::detail {

class GpuFft {
 public:
  // Builds the two stage programs and the twiddle table for size n (a power
  // of two >= 16). Error: the failing program's Error ("shader.*"), when
  // either stage program falls back.
  static Result<GpuFft> create(int n, const ShaderLibrary& shaders, const Logger& log);

  // Unscaled inverse DFT, f(x) = sum_k F(k) e^{+2 pi i k.x / n}, of every
  // complex pair of layers [0, layers) of `data` (GL_TEXTURE_2D_ARRAY,
  // RGBA32F, n x n). `scratch` has the same shape. 2 log2(n) stages (an
  // even number), so the result ends in `data`. Issues image barriers
  // between stages and before returning.
  void inverse_2d(unsigned data, unsigned scratch, int layers) const;

  // Hot reload of both stage programs; true when one was rebuilt.
  bool reload_if_changed();

  int n() const { return n_; }
  int stages() const { return log2n_; }

 private:
  GpuFft() = default;
  Program horizontal_, vertical_;
  GlObject twiddle_;
  int n_ = 0, log2n_ = 0;
};

}  // namespace marea::gl::detail
