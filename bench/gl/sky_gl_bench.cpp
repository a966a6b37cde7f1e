// The sky's cost on whatever GL is present (llvmpipe in CI), physical
// against Preetham in the same run:
//   BM_OceanFrame/sky:N   one OceanRenderer frame at 960x540 (sky unchanged:
//                         the cube map is only read), N = 0 physical, 1 Preetham
//   BM_OceanFrameNoSkybox/sky:N  the same without the skybox pass
//   BM_SkySunChange/sky:N Sky::update for a new sun (the physical sky
//                         rebuilds its sky-view LUT, reusing the air's LUTs)
//   BM_SkyNewAir/sky:N    Sky::update for a new turbidity (all LUTs)
// Report the ratios physical / Preetham of each pair.
//
//   build/bench/sky_gl_bench --benchmark_min_time=1s
#include <benchmark/benchmark.h>
#include <epoxy/gl.h>

#include <memory>

#include "marea/gl/ocean_renderer.hpp"
#include "marea/gl/ocean_simulation.hpp"
#include "marea/gl/render_target.hpp"
#include "marea/gl/sky.hpp"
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

marea::SkyKind kind_of(const benchmark::State& state) {
  return state.range(0) == 1 ? marea::SkyKind::preetham : marea::SkyKind::physical;
}

void ocean_frame(benchmark::State& state, bool draw_sky) {
  if (!context()) {
    state.SkipWithError("no headless GL 4.5 context");
    return;
  }
  constexpr int kWidth = 960, kHeight = 540;
  const marea::gl::ShaderLibrary shaders;
  marea::gl::OceanSimDesc sd;
  sd.ocean = marea::sea_preset(marea::SeaPresetId::beaufort6).ocean_desc(128, 4, 7);
  sd.path = marea::gl::OceanSimPath::cpu_upload;
  sd.timers = false;
  marea::gl::OceanSimulation sim = marea::gl::OceanSimulation::create(sd, shaders, {});
  sim.update(20.0);
  marea::gl::OceanRenderer renderer(shaders, {}, {});
  auto target = marea::gl::RenderTarget::create(kWidth, kHeight, {});
  if (!target) {
    state.SkipWithError("no render target");
    return;
  }
  target->bind();
  marea::Camera cam;
  cam.position = {0.0f, 10.0f, 0.0f};
  cam.pitch_deg = -8.0f;
  marea::gl::OceanRenderSettings s;
  s.sky = kind_of(state);
  s.draw_sky = draw_sky;
  const marea::gl::FrameTarget ft{.viewport = {0, 0, kWidth, kHeight}, .clear = marea::gl::ClearMode::all};
  renderer.render(cam, s, sim, 20.0, ft);  // warm-up (JIT, the sky's cube map)
  glFinish();
  int sky_updates = 0;
  for (auto _ : state) {
    sky_updates += renderer.render(cam, s, sim, 20.0, ft).sky_updated ? 1 : 0;
    glFinish();
  }
  state.counters["sky_updates"] = sky_updates;  // 0: the frames only read the sky
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}
void BM_OceanFrame(benchmark::State& state) { ocean_frame(state, true); }
// The same frame without the skybox pass: the water alone (reflecting the sky's cube map).
void BM_OceanFrameNoSkybox(benchmark::State& state) { ocean_frame(state, false); }
BENCHMARK(BM_OceanFrameNoSkybox)->ArgName("sky")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_OceanFrame)->ArgName("sky")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void sky_update(benchmark::State& state, bool new_air) {
  if (!context()) {
    state.SkipWithError("no headless GL 4.5 context");
    return;
  }
  const marea::gl::ShaderLibrary shaders;
  marea::gl::Sky sky(shaders, {}, 128);
  marea::SkyModelDesc d{.sun_elevation_deg = 30, .turbidity = 2.5, .kind = kind_of(state)};
  sky.update(d);
  glFinish();
  int i = 0;
  for (auto _ : state) {
    // Alternate between two values so every update is a change.
    if (new_air) {
      d.turbidity = (++i & 1) ? 2.6 : 2.5;
    } else {
      d.sun_elevation_deg = (++i & 1) ? 31 : 30;
    }
    sky.update(d);
    glFinish();
  }
}
void BM_SkySunChange(benchmark::State& state) { sky_update(state, false); }
void BM_SkyNewAir(benchmark::State& state) { sky_update(state, true); }
BENCHMARK(BM_SkySunChange)->ArgName("sky")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SkyNewAir)->ArgName("sky")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
