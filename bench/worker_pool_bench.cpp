// The worker pool's own cost (marea/worker_pool.hpp): how long one
// parallel_for takes when its chunks do (almost) nothing, i.e. the wake-up
// and the join, and the same with chunks of a few microseconds of work.
//
//   pool/dispatch  {threads, work}: a loop of `threads` chunks, each summing
//                  `work` floats (0: an empty body), back to back; the
//                  time is the wall time of one loop. With work 0 it is
//                  the overhead a step pays per loop.
#include <benchmark/benchmark.h>

#include <vector>

#include "marea/worker_pool.hpp"

namespace {

void BM_dispatch(benchmark::State& state) {
  const auto threads = static_cast<unsigned>(state.range(0));
  const auto work = static_cast<size_t>(state.range(1));
  marea::WorkerPool pool(threads);
  std::vector<float> data(threads * (work + 16), 1.0f);
  std::vector<float> sums(threads * 16, 0.0f);  // one cache line per chunk
  for (auto _ : state) {
    pool.parallel_for(threads, [&](size_t b, size_t e) {
      for (size_t c = b; c < e; ++c) {
        float s = 0;
        const float* d = data.data() + c * (work + 16);
        for (size_t i = 0; i < work; ++i) s += d[i];
        sums[c * 16] += s;
      }
    });
  }
  benchmark::DoNotOptimize(sums.data());
}

}  // namespace

BENCHMARK(BM_dispatch)
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({2, 4096})
    ->ArgNames({"threads", "work"})
    ->Name("pool/dispatch")
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();
