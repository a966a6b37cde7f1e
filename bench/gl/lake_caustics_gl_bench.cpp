// The cost of the lake's caustics (marea/gl/caustics.hpp) on whatever GL is
// present (llvmpipe in CI): one LakeRenderer::render() of the default scene
// at 960x540 from the default camera followed by glFinish(), with caustics
// off, on, and on with dispersion (2: three passes; compare them in the same run: the issue allows the frame
// with everything on at most 2x the frame before), and the caustics pass
// alone at the renderer's default grid and texture (256, 512), a finer and a coarser one.
//
//   build/bench/lake_caustics_gl_bench --benchmark_min_time=2
#include <benchmark/benchmark.h>
#include <epoxy/gl.h>

#include <memory>
#include <vector>

#include "marea/gl/caustics.hpp"
#include "marea/gl/render_target.hpp"
#include "marea/gl/renderer.hpp"
#include "marea/platform/headless_context.hpp"

namespace {

marea::platform::HeadlessContext* context() {
  static std::unique_ptr<marea::platform::HeadlessContext> ctx = [] {
    auto c = marea::platform::HeadlessContext::create({});
    return c ? std::move(*c) : nullptr;
  }();
  return ctx.get();
}

void BM_LakeFrame(benchmark::State& state) {
  if (!context()) {
    state.SkipWithError("no headless GL 4.5 context");
    return;
  }
  constexpr int kW = 960, kH = 540;
  const marea::gl::ShaderLibrary shaders;
  marea::gl::LakeRenderer renderer(shaders, {});
  auto target = marea::gl::RenderTarget::create(kW, kH, {});
  if (!target) {
    state.SkipWithError("no render target");
    return;
  }
  target->bind();
  const marea::Camera cam;  // the default view (0, 3, 76), as `marea render`
  marea::gl::LakeSettings s;
  s.caustics = state.range(0) != 0;
  s.dispersion = state.range(0) == 2;  // the caustics per RGB channel too (three passes)
  double t = 1.0;
  renderer.render(cam, s, t, {.viewport = {0, 0, kW, kH}, .clear = marea::gl::ClearMode::all});  // warm-up (JIT)
  glFinish();
  for (auto _ : state) {
    t += 1.0 / 60.0;
    renderer.render(cam, s, t, {.viewport = {0, 0, kW, kH}, .clear = marea::gl::ClearMode::all});
    glFinish();
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}
BENCHMARK(BM_LakeFrame)->ArgNames({"caustics"})->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CausticsPass(benchmark::State& state) {
  if (!context()) {
    state.SkipWithError("no headless GL 4.5 context");
    return;
  }
  const int grid = static_cast<int>(state.range(0)), size = static_cast<int>(state.range(1));
  const marea::gl::ShaderLibrary shaders;
  marea::gl::Caustics caustics(shaders, {}, {.grid = grid, .texture_size = size});
  // A flat bed 2 m down.
  std::vector<float> h(16, -2.0f);
  GLuint bed = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &bed);
  glTextureStorage2D(bed, 1, GL_R32F, 4, 4);
  glTextureSubImage2D(bed, 0, 0, 0, 4, 4, GL_RED, GL_FLOAT, h.data());
  marea::gl::CausticsParams p;
  p.rect = {-3.0f, -3.0f, 6.0f, 6.0f};
  p.ripple_strength = 0.6f;
  p.sun_dir = marea::gl::LakeRenderer::sun_direction(18.0f, 200.0f);
  p.heightmap = {bed, GL_TEXTURE_2D};
  p.heightmap_rect = {-100.0f, -100.0f, 1.0f / 200.0f, 1.0f / 200.0f};
  caustics.update(p);
  glFinish();
  for (auto _ : state) {
    p.time_s += 1.0 / 60.0;
    caustics.update(p);
    glFinish();
  }
  glDeleteTextures(1, &bed);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}
BENCHMARK(BM_CausticsPass)
    ->ArgNames({"grid", "texture"})
    ->Args({256, 512})
    ->Args({384, 768})
    ->Args({128, 256})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
