// OceanSimulation per-frame cost on whatever GL is present (llvmpipe in CI):
// the gpu_compute path with its GPU stage times from timer queries, and the
// cpu_upload path (CPU core update + foam + interleave, then upload and
// mipmaps), at n = 64, 128, 256 with 4 cascades.
//
// Each iteration is one update() followed by glFinish(), timed in real time,
// so the figure is what a frame really waits for. Counters (ms, mean over the
// run) split it: evolve / fft / foam / pack / mipmaps on the GPU path,
// cpu / upload / mipmaps on the CPU path.
//
//   build-*/bench/ocean_sim_gl_bench --benchmark_min_time=1s
#include <benchmark/benchmark.h>
#include <epoxy/gl.h>

#include <cstdio>
#include <memory>

#include "marea/gl/ocean_simulation.hpp"
#include "marea/platform/headless_context.hpp"

namespace {

using marea::gl::OceanSimPath;

marea::platform::HeadlessContext* context() {
  static std::unique_ptr<marea::platform::HeadlessContext> ctx = [] {
    auto c = marea::platform::HeadlessContext::create({});
    return c ? std::move(*c) : nullptr;
  }();
  return ctx.get();
}

void BM_OceanSim(benchmark::State& state) {
  if (!context()) {
    state.SkipWithError("no headless GL 4.5 context");
    return;
  }
  const int n = static_cast<int>(state.range(0));
  const auto path = static_cast<OceanSimPath>(state.range(1));
  const unsigned threads = static_cast<unsigned>(state.range(2));
  marea::OceanDesc ocean;
  ocean.spectrum.type = marea::SpectrumType::jonswap;
  ocean.spectrum.wind_speed_mps = 12;
  ocean.resolution = n;
  ocean.cascade_count = 4;
  ocean.velocity = false;
  ocean.threads = threads;
  auto sim = marea::gl::OceanSimulation::create({.ocean = ocean,
                                                 .path = path,
                                                 .foam = {},
                                                 .displacement_float32 = true,
                                                 .slope_foam_float32 = false,
                                                 .timers = true},
                                                marea::gl::ShaderLibrary(), {});
  if (sim.path() != path) {
    state.SkipWithError("path unavailable");
    return;
  }
  double t = 0;
  // Warm up: shader JIT, first timer results.
  for (int i = 0; i < 5; ++i) {
    sim.update(t += 1.0 / 60.0);
    glFinish();
  }
  double evolve = 0, fft = 0, foam = 0, pack = 0, mips = 0, cpu = 0, upload = 0;
  int64_t frames = 0;
  for (auto _ : state) {
    sim.update(t += 1.0 / 60.0);
    glFinish();
    const auto& tm = sim.timings();
    evolve += tm.evolve_ms;
    fft += tm.fft_ms;
    foam += tm.foam_ms;
    pack += tm.pack_ms;
    mips += tm.mipmaps_ms;
    cpu += tm.cpu_update_ms;
    upload += tm.upload_ms;
    ++frames;
  }
  const double f = static_cast<double>(frames);
  if (path == OceanSimPath::gpu_compute) {
    state.counters["evolve_ms"] = evolve / f;
    state.counters["fft_ms"] = fft / f;
    state.counters["foam_ms"] = foam / f;
    state.counters["pack_ms"] = pack / f;
  } else {
    state.counters["cpu_ms"] = cpu / f;
    state.counters["upload_ms"] = upload / f;
  }
  state.counters["mipmaps_ms"] = mips / f;
  state.SetLabel(std::string(marea::gl::to_string(path)) + " 4 cascades, " +
                 (threads == 0 ? std::string("all cores") : std::to_string(threads) + " thread(s)"));
}

void args(benchmark::internal::Benchmark* b) {
  for (int n : {64, 128, 256}) {
    b->Args({n, static_cast<int>(OceanSimPath::gpu_compute), 1});
    b->Args({n, static_cast<int>(OceanSimPath::cpu_upload), 1});
    b->Args({n, static_cast<int>(OceanSimPath::cpu_upload), 0});
  }
}

BENCHMARK(BM_OceanSim)->Apply(args)->ArgNames({"n", "path", "threads"})->UseRealTime()->Unit(benchmark::kMillisecond);

// Renderer string in the output, so the numbers say what produced them.
const int kPrintRenderer = [] {
  if (auto* c = context())
    std::fprintf(stderr, "GL_RENDERER: %s\nGL_VERSION: %s\n", c->renderer().c_str(), c->version().c_str());
  return 0;
}();

}  // namespace
