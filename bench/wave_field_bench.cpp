// Benchmarks of the dynamic wave field (marea/waves.hpp) beside our own
// FFT of the same size, as a ratio measured in the same loop.
//
//   waves/evolve     one internal step without slope fields (desc.slopes =
//                    false): the evolution alone, forward + inverse FFT
//   waves/step       one internal step and the refresh of the fields
//                    (height, vertical velocity, slopes): the default desc
//                    (finite-difference slopes), margin on, no sources
//   waves/step_spectral  the same with spectral slopes (slope_method =
//                    spectral: one forward and one packed inverse FFT more)
//   waves/step_boat  the same with one moving pressure disturbance (one
//                    more forward FFT: its pressure head)
//   waves/tick60     advance(1/60 s): two internal steps at 120 Hz, one
//                    refresh, one disturbance -- the cost per 60 Hz frame
//   fft/inverse      one complex inverse 2D FFT (marea::Fft2d)
//
// Arguments {n, threads}; the window is 0.25 m texels (n/4 m wide). Each
// waves/* iteration also times one marea::Fft2d inverse of the same size
// on the same pool right after the step, and reports the counter
// `ratio` = (time of the step) / (time of that inverse) over the run: the
// step's cost in complex inverse FFTs, insensitive to the machine's load
// drifting between benchmarks. The aim is ratio <= 3 for a step.
#include <benchmark/benchmark.h>

#include <chrono>
#include <complex>
#include <memory>
#include <vector>

#include "marea/fft.hpp"
#include "marea/waves.hpp"
#include "marea/worker_pool.hpp"

namespace {

using cf = std::complex<float>;
using clock_type = std::chrono::steady_clock;

enum class Case { evolve, step, step_spectral, step_boat, tick60 };

void run(benchmark::State& state, Case c) {
  const int n = static_cast<int>(state.range(0));
  const auto threads = static_cast<unsigned>(state.range(1));
  auto field = marea::WaveField::create(
      {.size_m = 0.25 * n,
       .resolution = n,
       .slopes = c != Case::evolve,
       .slope_method = c == Case::step_spectral ? marea::WaveSlopeMethod::spectral
                                                : marea::WaveSlopeMethod::finite_difference,
       .threads = threads});
  auto fft = marea::Fft2d::create(n);
  if (!field || !fft) {
    state.SkipWithError("create");
    return;
  }
  std::unique_ptr<marea::WorkerPool> pool;
  if (threads > 1) pool = std::make_unique<marea::WorkerPool>(threads);
  std::vector<cf> z(static_cast<size_t>(n) * static_cast<size_t>(n), cf(0.5f, -0.25f));
  // Some waves, and the boat for the cases that have one.
  (void)field->add_impulse({.x_m = 1, .z_m = 1, .radius_m = 0.5, .strength_m = 0.05});
  if (c == Case::step_boat || c == Case::tick60)
    (void)field->add_disturbance({.x_m = -0.1 * n, .velocity_x_mps = 2, .radius_m = 0.4, .strength_m = 0.02});
  field->step();
  double t_step = 0, t_fft = 0;
  for (auto _ : state) {
    const auto t0 = clock_type::now();
    if (c == Case::tick60) {
      (void)field->advance(1.0 / 60.0);
    } else {
      field->step();
    }
    const auto t1 = clock_type::now();
    fft->inverse(z.data(), pool.get());
    const auto t2 = clock_type::now();
    benchmark::DoNotOptimize(field->fields().height.data());
    benchmark::DoNotOptimize(z.data());
    t_step += std::chrono::duration<double>(t1 - t0).count();
    t_fft += std::chrono::duration<double>(t2 - t1).count();
  }
  const double iters = static_cast<double>(state.iterations());
  state.counters["step_us"] = 1e6 * t_step / iters;
  state.counters["ifft_us"] = 1e6 * t_fft / iters;
  state.counters["ratio"] = t_fft > 0 ? t_step / t_fft : 0;
}

void BM_evolve(benchmark::State& state) { run(state, Case::evolve); }
void BM_step(benchmark::State& state) { run(state, Case::step); }
void BM_step_spectral(benchmark::State& state) { run(state, Case::step_spectral); }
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
    for (int n : {256, 512}) b->Args({n, threads});
  b->ArgNames({"n", "threads"})->Unit(benchmark::kMicrosecond)->UseRealTime();
}

}  // namespace

BENCHMARK(BM_evolve)->Apply(sizes)->Name("waves/evolve");
BENCHMARK(BM_step)->Apply(sizes)->Name("waves/step");
BENCHMARK(BM_step_spectral)->Apply(sizes)->Name("waves/step_spectral");
BENCHMARK(BM_step_boat)->Apply(sizes)->Name("waves/step_boat");
BENCHMARK(BM_tick60)->Apply(sizes)->Name("waves/tick60");
BENCHMARK(BM_fft_inverse)->Apply(sizes)->Name("fft/inverse");
