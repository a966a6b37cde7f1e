// Benchmarks of the surface flow (marea/surface_flow.hpp) beside our own FFT
// of the same size, as a ratio measured in the same loop (the pattern of
// wave_field_bench.cpp).
//
//   flow/step        one internal step: forces and margin, semi-Lagrangian
//                    self-advection, the spectral step (one forward and one
//                    inverse complex FFT), flux-form foam, no bodies
//   flow/step_boat   the same with one moving disturbance dragging the
//                    water and making foam, 16 debris points, wind
//   flow/tick60      advance(1/60 s) at the default 60 Hz step with the boat
//   fft/inverse      one complex inverse 2D FFT (marea::Fft2d)
//
// Arguments {n, threads}; the window is 0.5 m texels (n/2 m wide). Each
// flow/* iteration also times one marea::Fft2d inverse of the same size on
// the same pool right after the step and reports `ratio` = (time of the
// step) / (time of that inverse): the step's cost in complex inverse FFTs.
#include <benchmark/benchmark.h>

#include <chrono>
#include <complex>
#include <memory>
#include <vector>

#include "marea/fft.hpp"
#include "marea/surface_flow.hpp"
#include "marea/worker_pool.hpp"

namespace {

using cf = std::complex<float>;
using clock_type = std::chrono::steady_clock;

enum class Case { step, step_boat, tick60 };

void run(benchmark::State& state, Case c) {
  const int n = static_cast<int>(state.range(0));
  const auto threads = static_cast<unsigned>(state.range(1));
  const bool boat = c != Case::step;
  auto flow = marea::SurfaceFlow::create({.size_m = 0.5 * n,
                                          .resolution = n,
                                          .wind_speed_mps = boat ? 8.0 : 0.0,
                                          .wind_direction_deg = 60,
                                          .threads = threads});
  auto fft = marea::Fft2d::create(n);
  if (!flow || !fft) {
    state.SkipWithError("create");
    return;
  }
  std::unique_ptr<marea::WorkerPool> pool;
  if (threads > 1) pool = std::make_unique<marea::WorkerPool>(threads);
  std::vector<cf> z(static_cast<size_t>(n) * static_cast<size_t>(n), cf(0.5f, -0.25f));
  (void)flow->add_foam({.x_m = 1, .z_m = 1, .radius_m = 2, .amount = 1});
  if (boat) {
    const marea::WaveDisturbance d{.x_m = -0.2 * n, .velocity_x_mps = 2, .radius_m = 0.8, .start_s = 0};
    (void)flow->set_disturbances({&d, 1});
    std::vector<marea::FlowParticle> pts;
    for (int k = 0; k < 16; ++k) pts.push_back({.x_m = 0.5 * k, .z_m = -0.3 * k});
    (void)flow->add_debris(pts);
  }
  flow->step();
  double t_step = 0, t_fft = 0;
  for (auto _ : state) {
    const auto t0 = clock_type::now();
    if (c == Case::tick60) {
      (void)flow->advance(1.0 / 60.0);
    } else {
      flow->step();
    }
    const auto t1 = clock_type::now();
    fft->inverse(z.data(), pool.get());
    const auto t2 = clock_type::now();
    benchmark::DoNotOptimize(flow->fields().velocity_x.data());
    benchmark::DoNotOptimize(z.data());
    t_step += std::chrono::duration<double>(t1 - t0).count();
    t_fft += std::chrono::duration<double>(t2 - t1).count();
  }
  const double iters = static_cast<double>(state.iterations());
  state.counters["step_us"] = 1e6 * t_step / iters;
  state.counters["ifft_us"] = 1e6 * t_fft / iters;
  state.counters["ratio"] = t_fft > 0 ? t_step / t_fft : 0;
}

void BM_step(benchmark::State& state) { run(state, Case::step); }
void BM_step_boat(benchmark::State& state) { run(state, Case::step_boat); }
void BM_tick60(benchmark::State& state) { run(state, Case::tick60); }

void BM_fft_inverse(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto threads = static_cast<unsigned>(state.range(1));
  auto fft = marea::Fft2d::create(n);
  if (!fft) {
    state.SkipWithError("fft");
    return;
  }
  std::unique_ptr<marea::WorkerPool> pool;
  if (threads > 1) pool = std::make_unique<marea::WorkerPool>(threads);
  std::vector<cf> z(static_cast<size_t>(n) * static_cast<size_t>(n), cf(0.5f, -0.25f));
  for (auto _ : state) {
    fft->inverse(z.data(), pool.get());
    benchmark::DoNotOptimize(z.data());
  }
}

void sizes(benchmark::internal::Benchmark* b) {
  for (int threads : {1, 2})
    for (int n : {128, 256}) b->Args({n, threads});
  b->ArgNames({"n", "threads"})->Unit(benchmark::kMicrosecond)->UseRealTime();
}

}  // namespace

BENCHMARK(BM_step)->Apply(sizes)->Name("flow/step");
BENCHMARK(BM_step_boat)->Apply(sizes)->Name("flow/step_boat");
BENCHMARK(BM_tick60)->Apply(sizes)->Name("flow/tick60");
BENCHMARK(BM_fft_inverse)->Apply(sizes)->Name("fft/inverse");
