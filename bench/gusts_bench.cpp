// Benchmark of the gust texture (marea/gusts.hpp) beside our own FFT of
// the same size, as a ratio measured in the same loop.
//
//   gusts/fill  GustField::fill_texture of an n x n texture over a square
//               of side extent_m (the viewer: 2048 m at 256^2 on the ocean,
//               256 m at 128^2 on the lake), default gusts at U = 6.7 m/s,
//               a new time each iteration
//
// Each iteration also times one single-threaded marea::Fft2d inverse of
// the same n right after the fill and reports the counter `ratio` = (time
// of the fill) / (time of that inverse): the fill's cost in complex inverse
// FFTs, insensitive to the machine's load drifting between benchmarks.
#include <benchmark/benchmark.h>

#include <chrono>
#include <complex>
#include <vector>

#include "marea/fft.hpp"
#include "marea/gusts.hpp"

namespace {

using cf = std::complex<float>;
using clock_type = std::chrono::steady_clock;

void BM_fill(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const double extent = static_cast<double>(state.range(1));
  auto gusts = marea::GustField::create({.wind_speed_mps = 6.7});
  auto fft = marea::Fft2d::create(n);
  if (!gusts || !fft) {
    state.SkipWithError("create");
    return;
  }
  std::vector<cf> z(static_cast<size_t>(n) * static_cast<size_t>(n), cf(0.5f, -0.25f));
  std::vector<float> rgba;
  const marea::GustGrid grid{.origin_m = {-0.5 * extent, -0.5 * extent}, .size_m = {extent, extent}, .resolution = n};
  double t = 10.0, t_fill = 0, t_fft = 0;
  for (auto _ : state) {
    const auto t0 = clock_type::now();
    if (!gusts->fill_texture(grid, t, rgba)) state.SkipWithError("fill");
    const auto t1 = clock_type::now();
    fft->inverse(z.data());
    const auto t2 = clock_type::now();
    benchmark::DoNotOptimize(rgba.data());
    benchmark::DoNotOptimize(z.data());
    t_fill += std::chrono::duration<double>(t1 - t0).count();
    t_fft += std::chrono::duration<double>(t2 - t1).count();
    t += 1.0 / 60.0;
  }
  const double iters = static_cast<double>(state.iterations());
  state.counters["fill_us"] = 1e6 * t_fill / iters;
  state.counters["ifft_us"] = 1e6 * t_fft / iters;
  state.counters["ratio"] = t_fft > 0 ? t_fill / t_fft : 0;
}

}  // namespace

BENCHMARK(BM_fill)
    ->Args({256, 2048})
    ->Args({128, 256})
    ->ArgNames({"n", "extent_m"})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime()
    ->Name("gusts/fill");
