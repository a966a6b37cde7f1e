// Benchmark of one full ocean cascade update beside FFTW doing only the
// inverse transforms (FFTW is GPL: benchmarks only, never the library).
//
//   ours/update       marea::Ocean with one cascade, velocity off: evolve
//                     h~(k,t) for every bin (phase in double, sincos), pack
//                     8 Hermitian spectra into 4 complex ones, 4 in-place
//                     inverse FFTs, unpack into 8 real fields and form the
//                     Jacobian
//   ours/update_vel   the same with the velocity fields (5 complex + 1 c2r)
//   ours/ifft4        our 4 inverse complex FFTs alone (the share of the FFT)
//   fftw/ifft4        FFTW (FFTW_MEASURE): the same 4 in-place complex 2D
//                     inverse transforms, nothing else
//   fftw/c2r8         FFTW: 8 complex-to-real 2D inverse transforms
// at n = 128, 256, 512, 1024 with 1 and 2 threads. FFTW threads come from
// libfftw3f_threads, loaded at run time when present (the target links only
// fftw3f); without it the 2-thread FFTW rows are skipped.
// Items per second count n*n texels per update.
#include <benchmark/benchmark.h>

#include <complex>
#include <map>
#include <memory>
#include <random>
#include <vector>

#include "marea/fft.hpp"
#include "marea/ocean.hpp"
#include "marea/worker_pool.hpp"

#if MAREA_HAVE_FFTW
#include <fftw3.h>
#if __has_include(<dlfcn.h>)
#include <dlfcn.h>
#define MAREA_CASCADE_BENCH_DLOPEN 1
#endif
#endif

namespace {

using cf = std::complex<float>;

void set_items(benchmark::State& state, int n) {
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * n * n);
}

void update(benchmark::State& state, bool velocity) {
  const int n = static_cast<int>(state.range(0));
  const auto threads = static_cast<unsigned>(state.range(1));
  marea::OceanDesc d{.spectrum = {.type = marea::SpectrumType::jonswap, .wind_speed_mps = 12, .fetch_km = 100},
                     .resolution = n,
                     .cascade_count = 1,
                     .patch_sizes_m = {500.0},
                     .threads = threads,
                     .velocity = velocity};
  auto ocean = marea::Ocean::create(d);
  if (!ocean) {
    state.SkipWithError(ocean.error().message.c_str());
    return;
  }
  double t = 0;
  for (auto _ : state) {
    ocean->update(t);
    t += 1.0 / 60.0;
    benchmark::DoNotOptimize(ocean->fields(0).jacobian.data());
  }
  set_items(state, n);
}

void BM_ours_update(benchmark::State& state) { update(state, false); }
void BM_ours_update_vel(benchmark::State& state) { update(state, true); }

void BM_ours_ifft4(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto threads = static_cast<unsigned>(state.range(1));
  auto fft = marea::Fft2d::create(n);
  if (!fft) {
    state.SkipWithError("fft");
    return;
  }
  std::unique_ptr<marea::WorkerPool> pool;
  if (threads > 1) pool = std::make_unique<marea::WorkerPool>(threads);
  std::vector<std::vector<cf>> a(4, std::vector<cf>(static_cast<size_t>(n) * static_cast<size_t>(n), cf(0.5f, -0.25f)));
  for (auto _ : state) {
    for (auto& z : a) fft->inverse(z.data(), pool.get());
    benchmark::DoNotOptimize(a[3].data());
  }
  set_items(state, n);
}

#if MAREA_HAVE_FFTW
// Sets FFTW's planner thread count; false if threads are unavailable.
bool fftw_threads(int threads) {
#if MAREA_CASCADE_BENCH_DLOPEN
  static bool ready = [] {
    void* lib = dlopen("libfftw3f_threads.so.3", RTLD_NOW | RTLD_GLOBAL);
    if (!lib) return false;
    auto init = reinterpret_cast<int (*)()>(dlsym(lib, "fftwf_init_threads"));
    return init && init() != 0;
  }();
  if (threads <= 1) {
    if (ready) reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, "fftwf_plan_with_nthreads"))(1);
    return true;
  }
  if (!ready) return false;
  auto with = reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, "fftwf_plan_with_nthreads"));
  if (!with) return false;
  with(threads);
  return true;
#else
  return threads <= 1;
#endif
}

void BM_fftw_ifft4(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  if (!fftw_threads(static_cast<int>(state.range(1)))) {
    state.SkipWithError("libfftw3f_threads not available");
    return;
  }
  const size_t nn = static_cast<size_t>(n) * static_cast<size_t>(n);
  std::vector<fftwf_complex*> bufs(4);
  std::vector<fftwf_plan> plans(4);
  for (int i = 0; i < 4; ++i) {
    bufs[static_cast<size_t>(i)] = fftwf_alloc_complex(nn);
    plans[static_cast<size_t>(i)] = fftwf_plan_dft_2d(n, n, bufs[static_cast<size_t>(i)], bufs[static_cast<size_t>(i)],
                                                      FFTW_BACKWARD, FFTW_MEASURE);
    for (size_t k = 0; k < nn; ++k) {
      bufs[static_cast<size_t>(i)][k][0] = 0.5f;
      bufs[static_cast<size_t>(i)][k][1] = -0.25f;
    }
  }
  for (auto _ : state) {
    for (auto& p : plans) fftwf_execute(p);
    benchmark::DoNotOptimize(bufs[3]);
  }
  for (int i = 0; i < 4; ++i) {
    fftwf_destroy_plan(plans[static_cast<size_t>(i)]);
    fftwf_free(bufs[static_cast<size_t>(i)]);
  }
  set_items(state, n);
}

void BM_fftw_c2r8(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  if (!fftw_threads(static_cast<int>(state.range(1)))) {
    state.SkipWithError("libfftw3f_threads not available");
    return;
  }
  const size_t half = static_cast<size_t>(n) * static_cast<size_t>(n / 2 + 1);
  const size_t nn = static_cast<size_t>(n) * static_cast<size_t>(n);
  std::vector<fftwf_complex*> in(8);
  std::vector<float*> out(8);
  std::vector<fftwf_plan> plans(8);
  for (size_t i = 0; i < 8; ++i) {
    in[i] = fftwf_alloc_complex(half);
    out[i] = fftwf_alloc_real(nn);
    // c2r destroys its input; FFTW_MEASURE overwrites the arrays while planning.
    plans[i] = fftwf_plan_dft_c2r_2d(n, n, in[i], out[i], FFTW_MEASURE | FFTW_DESTROY_INPUT);
    for (size_t k = 0; k < half; ++k) {
      in[i][k][0] = 0.5f;
      in[i][k][1] = -0.25f;
    }
  }
  for (auto _ : state) {
    for (auto& p : plans) fftwf_execute(p);
    benchmark::DoNotOptimize(out[7]);
  }
  for (size_t i = 0; i < 8; ++i) {
    fftwf_destroy_plan(plans[i]);
    fftwf_free(in[i]);
    fftwf_free(out[i]);
  }
  set_items(state, n);
}
#endif

void sizes(benchmark::internal::Benchmark* b) {
  for (int threads : {1, 2})
    for (int n : {128, 256, 512, 1024}) b->Args({n, threads});
  b->ArgNames({"n", "threads"})->Unit(benchmark::kMicrosecond)->UseRealTime();
}

}  // namespace

BENCHMARK(BM_ours_update)->Apply(sizes)->Name("ours/update");
BENCHMARK(BM_ours_update_vel)->Apply(sizes)->Name("ours/update_vel");
BENCHMARK(BM_ours_ifft4)->Apply(sizes)->Name("ours/ifft4");
#if MAREA_HAVE_FFTW
BENCHMARK(BM_fftw_ifft4)->Apply(sizes)->Name("fftw/ifft4");
BENCHMARK(BM_fftw_c2r8)->Apply(sizes)->Name("fftw/c2r8");
#endif
