// One 60 Hz tick of everything a scenario runs, the issue's budget (2 ms per
// 60 Hz tick at 256^2 on 2 cores): a ScenarioRunner with a 64 m, 256^2
// wave window (its 128^2 surface flow, the waves' own foam, a moving
// disturbance dragging the water and making wake foam, wind 8 m/s with
// gusts), advanced by 1/60 s, then what a renderer takes from it each
// frame: the flow's foam resampled onto the waves' texels and the gusts'
// texture over four windows (128^2), as `marea render --scenario` does.
//
//   scenario/tick60   {threads}: wall time per tick (the counter `tick_ms`)
//                     and, measured in the same loop, one 256^2 complex
//                     inverse FFT on the same number of threads: `ratio`.
//                     `cpu_ratio` is the same ratio of the process's CPU
//                     time (all its threads): on a shared machine the
//                     wall time of a preempted run is inflated, its CPU time
//                     much less, so on one thread it is the steadier figure;
//                     on two it counts the work of both cores (the pool's
//                     waiting included), not the wall time.
//                     `coupling_cpu_ratio`: the same for the coupling ticks
//                     alone (every 15th: the one that starts at a multiple
//                     of kScenarioCouplingS, where the flow's mean becomes
//                     the waves' current and the waves' breaking foam is
//                     resampled for the flow), the dearest tick.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <complex>
#include <ctime>
#include <memory>
#include <vector>

#include "marea/fft.hpp"
#include "marea/scenario.hpp"
#include "marea/worker_pool.hpp"

namespace {

using clock_type = std::chrono::steady_clock;

double process_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void BM_tick60(benchmark::State& state) {
  const auto threads = static_cast<unsigned>(state.range(0));
  auto sc = marea::parse_scenario(R"({
    "water": {"scene": "ocean", "sea": "still"},
    "waves": {"window_m": 64, "resolution": 256},
    "wind": {"speed_mps": 8, "direction_deg": 90, "gusts": true},
    "disturbances": [{"type": "moving", "t_s": 0, "position_m": [-24, 0], "velocity_mps": [2, 0],
                      "radius_m": 0.4, "strength_m": 0.05}]})",
                                  "bench");
  auto run = marea::ScenarioRunner::create(*sc, {}, threads);
  auto fft = marea::Fft2d::create(256);
  if (!sc || !run || !fft) {
    state.SkipWithError("create");
    return;
  }
  std::unique_ptr<marea::WorkerPool> pool;
  if (threads > 1) pool = std::make_unique<marea::WorkerPool>(threads);
  (void)run->advance_to(2.0);  // the wake and its foam exist
  std::vector<float> foam(256 * 256), gust_rgba(128 * 128 * 4);
  std::vector<std::complex<float>> z(256 * 256, {0.5f, -0.25f});
  double t = run->field().time_s(), t_tick = 0, t_fft = 0, c_tick = 0, c_fft = 0, c_couple = 0;
  const int64_t couple = std::llround(marea::kScenarioCouplingS / run->field().desc().time_step_s);
  int64_t couplings = 0;
  for (auto _ : state) {
    const bool coupling = run->field().steps() % couple == 0;
    const double c0 = process_cpu_s();
    const auto t0 = clock_type::now();
    t += 1.0 / 60.0;
    (void)run->advance_to(t);
    (void)run->flow().resample_foam(run->field().window(), foam);
    const marea::WaveWindow w = run->field().window();
    (void)run->gusts()->fill_texture({.origin_m = {w.origin_x_m - 1.5 * w.size_m, w.origin_z_m - 1.5 * w.size_m},
                                      .size_m = {4 * w.size_m, 4 * w.size_m},
                                      .resolution = 128},
                                     t, gust_rgba);
    const auto t1 = clock_type::now();
    const double c1 = process_cpu_s();
    fft->inverse(z.data(), pool.get());
    const auto t2 = clock_type::now();
    const double c2 = process_cpu_s();
    c_tick += c1 - c0;
    if (coupling) {
      c_couple += c1 - c0;
      ++couplings;
    }
    c_fft += c2 - c1;
    benchmark::DoNotOptimize(foam.data());
    benchmark::DoNotOptimize(gust_rgba.data());
    t_tick += std::chrono::duration<double>(t1 - t0).count();
    t_fft += std::chrono::duration<double>(t2 - t1).count();
  }
  const double it = static_cast<double>(state.iterations());
  state.counters["tick_ms"] = 1e3 * t_tick / it;
  state.counters["ifft_us"] = 1e6 * t_fft / it;
  state.counters["ratio"] = t_fft > 0 ? t_tick / t_fft : 0;
  state.counters["cpu_ratio"] = c_fft > 0 ? c_tick / c_fft : 0;
  state.counters["coupling_cpu_ratio"] =
      c_fft > 0 && couplings > 0 ? (c_couple / static_cast<double>(couplings)) / (c_fft / it) : 0;
}

}  // namespace

BENCHMARK(BM_tick60)->Arg(1)->Arg(2)->ArgName("threads")->Name("scenario/tick60")->Unit(benchmark::kMillisecond)->UseRealTime();
