// OceanRenderer frame cost on whatever GL is present (llvmpipe in CI): one
// render() of a Beaufort 6 sea followed by glFinish(), timed in real time,
// at altitudes 2 m to 5 km (the mesh's vertex and triangle counts as
// counters: the same at every altitude) and for the test-sized and default
// meshes (M = 16 and 32).
//
//   build-*/bench/ocean_render_gl_bench --benchmark_min_time=1s
#include <benchmark/benchmark.h>
#include <epoxy/gl.h>

#include <memory>

#include "marea/gl/ocean_renderer.hpp"
#include "marea/gl/ocean_simulation.hpp"
#include "marea/gl/render_target.hpp"
#include "marea/ocean_presets.hpp"
#include "marea/platform/headless_context.hpp"

namespace {

marea::platform::HeadlessContext* context() {
  static std::unique_ptr<marea::platform::HeadlessContext> ctx = [] {
    auto c = marea::platform::HeadlessContext::create({});
    return c ? std::move(*c) : nullptr;
  }();
  return ctx.get();
}

void BM_OceanRender(benchmark::State& state) {
  if (!context()) {
    state.SkipWithError("no headless GL 4.5 context");
    return;
  }
  const int half_cells = static_cast<int>(state.range(0));
  const float altitude = static_cast<float>(state.range(1));
  const int width = static_cast<int>(state.range(2)), height = width * 9 / 16;
  const marea::gl::ShaderLibrary shaders;
  marea::gl::OceanSimDesc sd;
  sd.ocean = marea::sea_preset(marea::SeaPresetId::beaufort6).ocean_desc(128, 4, 7);
  sd.path = marea::gl::OceanSimPath::cpu_upload;
  sd.timers = false;
  marea::gl::OceanSimulation sim = marea::gl::OceanSimulation::create(sd, shaders, {});
  sim.update(20.0);
  marea::gl::OceanSceneDesc scene;
  scene.mesh.ring_half_cells = half_cells;
  marea::gl::OceanRenderer renderer(shaders, {}, scene);
  auto target = marea::gl::RenderTarget::create(width, height, {});
  if (!target) {
    state.SkipWithError("no render target");
    return;
  }
  target->bind();
  marea::Camera cam;
  cam.position = {0.0f, altitude, 0.0f};
  cam.pitch_deg = -10.0f;
  marea::gl::OceanRenderSettings s;
  marea::gl::OceanFrameStats st = renderer.render(cam, s, sim, 20.0, {.viewport = {0, 0, width, height}, .clear = marea::gl::ClearMode::all});  // warm-up (JIT)
  glFinish();
  for (auto _ : state) {
    st = renderer.render(cam, s, sim, 20.0, {.viewport = {0, 0, width, height}, .clear = marea::gl::ClearMode::all});
    glFinish();
  }
  state.counters["vertices"] = static_cast<double>(st.vertices);
  state.counters["triangles"] = static_cast<double>(st.triangles);
  state.counters["finest_cell_m"] = st.finest_cell_m;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}
BENCHMARK(BM_OceanRender)
    ->ArgNames({"M", "altitude_m", "width"})
    ->ArgsProduct({{16, 32}, {2, 50, 500, 5000}, {320}})
    ->Args({32, 10, 960})  // the default mesh at 960x540, the CLI's default size
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
