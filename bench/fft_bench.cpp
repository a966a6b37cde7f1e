// Benchmarks of marea::Fft2d beside FFTW (the reference, only here: FFTW is
// GPL and never linked into the library).
//
//   ours/fftw  inverse   complex 2D inverse, in place, n x n
//              two_real  two Hermitian spectra -> two real fields; FFTW does
//                        the same packing (z = A + iB), one in-place complex
//                        inverse and the unpacking (a = Re z, b = Im z)
//              c2r       half spectrum -> one real field
// at n = 128, 256, 512, 1024 with 1 and 2 threads. FFTW plans with
// FFTW_MEASURE; its threads come from libfftw3f_threads, loaded at run time
// (dlopen) because the benchmark target links only fftw3f; without it FFTW
// runs one thread and the 2-thread FFTW rows are skipped.
//
// Arguments of each benchmark: {n, threads}; ours also run with an ISA cap
// at 512 (ours_isa/...: {n, threads, isa}, isa 0 portable, 1 avx2, 2 avx512).
// Items per second count n*n output points per transform call.
//
// On a shared or loaded machine compare cpu_time (the main thread's CPU
// time; with 2 threads it is about the wall time an idle machine would
// show if the work splits evenly) rather than real_time.
#include <benchmark/benchmark.h>

#include <complex>
#include <cstring>
#include <map>
#include <memory>
#include <random>
#include <vector>

#include "marea/fft.hpp"
#include "marea/worker_pool.hpp"

#if MAREA_HAVE_FFTW
#include <fftw3.h>
#if __has_include(<dlfcn.h>)
#include <dlfcn.h>
#define MAREA_BENCH_DLOPEN 1
#endif
#endif

namespace {

using cf = std::complex<float>;

std::vector<cf> random_spectrum(size_t count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<cf> v(count);
  for (auto& z : v) z = cf(u(rng), u(rng));
  return v;
}

// One pool per thread count, kept for the whole run (threads persist).
marea::WorkerPool* pool_for(unsigned threads) {
  static std::map<unsigned, std::unique_ptr<marea::WorkerPool>> pools;
  if (threads <= 1) return nullptr;
  auto& p = pools[threads];
  if (!p) p = std::make_unique<marea::WorkerPool>(threads);
  return p.get();
}

void set_items(benchmark::State& state, int n) {
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * n * n);
}

// ---- ours -------------------------------------------------------------------

template <int Kind>  // 0 inverse, 1 two_real, 2 c2r
void BM_ours(benchmark::State& state, marea::FftIsa isa) {
  const int n = static_cast<int>(state.range(0));
  const unsigned threads = static_cast<unsigned>(state.range(1));
  const size_t un = static_cast<size_t>(n);
  auto made = marea::Fft2d::create(n, {}, isa);
  if (!made) {
    state.SkipWithError(made.error().message.c_str());
    return;
  }
  const marea::Fft2d& fft = *made;
  marea::WorkerPool* pool = pool_for(threads);
  state.SetLabel(marea::to_string(fft.isa()));
  if (Kind == 0) {
    auto data = random_spectrum(un * un, 1);
    for (auto _ : state) {
      fft.inverse(data.data(), pool);
      benchmark::ClobberMemory();
    }
  } else if (Kind == 1) {
    const auto A = random_spectrum(un * un, 2), B = random_spectrum(un * un, 3);
    std::vector<float> a(un * un), b(un * un);
    for (auto _ : state) {
      fft.inverse_two_real(A.data(), B.data(), a.data(), b.data(), pool);
      benchmark::ClobberMemory();
    }
  } else {
    const auto H = random_spectrum(un * (un / 2 + 1), 4);
    std::vector<float> out(un * un);
    for (auto _ : state) {
      fft.inverse_c2r(H.data(), out.data(), pool);
      benchmark::ClobberMemory();
    }
  }
  set_items(state, n);
}

void BM_ours_inverse(benchmark::State& s) { BM_ours<0>(s, marea::FftIsa::avx512); }
void BM_ours_two_real(benchmark::State& s) { BM_ours<1>(s, marea::FftIsa::avx512); }
void BM_ours_c2r(benchmark::State& s) { BM_ours<2>(s, marea::FftIsa::avx512); }
void BM_ours_isa_inverse(benchmark::State& s) { BM_ours<0>(s, static_cast<marea::FftIsa>(s.range(2))); }
void BM_ours_isa_two_real(benchmark::State& s) { BM_ours<1>(s, static_cast<marea::FftIsa>(s.range(2))); }

void sizes_and_threads(benchmark::internal::Benchmark* b) {
  for (int threads : {1, 2})
    for (int n : {128, 256, 512, 1024}) b->Args({n, threads});
  b->Unit(benchmark::kMicrosecond);
}
void isas(benchmark::internal::Benchmark* b) {
  for (int isa : {0, 1, 2}) b->Args({512, 1, isa});
  b->Unit(benchmark::kMicrosecond);
}

BENCHMARK(BM_ours_inverse)->Apply(sizes_and_threads);
BENCHMARK(BM_ours_two_real)->Apply(sizes_and_threads);
BENCHMARK(BM_ours_c2r)->Apply(sizes_and_threads);
BENCHMARK(BM_ours_isa_inverse)->Apply(isas);
BENCHMARK(BM_ours_isa_two_real)->Apply(isas);

// ---- FFTW ---------------------------------------------------------------------

#if MAREA_HAVE_FFTW

// FFTW's threads, if libfftw3f_threads can be loaded; returns the largest
// thread count it may use (1 without it).
bool fftw_threads_ready() {
#if MAREA_BENCH_DLOPEN
  static const bool ready = [] {
    void* lib = dlopen("libfftw3f_threads.so.3", RTLD_NOW | RTLD_GLOBAL);
    if (!lib) return false;
    auto init = reinterpret_cast<int (*)()>(dlsym(lib, "fftwf_init_threads"));
    return init && init() != 0;
  }();
  return ready;
#else
  return false;
#endif
}

bool fftw_set_threads(benchmark::State& state, unsigned threads) {
  if (threads <= 1 && !fftw_threads_ready()) return true;
  if (!fftw_threads_ready()) {
    state.SkipWithError("libfftw3f_threads not available: FFTW runs one thread only");
    return false;
  }
#if MAREA_BENCH_DLOPEN
  auto with = reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, "fftwf_plan_with_nthreads"));
  if (!with) {
    state.SkipWithError("fftwf_plan_with_nthreads not found");
    return false;
  }
  with(static_cast<int>(threads));
#endif
  return true;
}

struct FftwBuffer {
  explicit FftwBuffer(size_t count) : p(static_cast<fftwf_complex*>(fftwf_malloc(sizeof(fftwf_complex) * count))) {}
  ~FftwBuffer() { fftwf_free(p); }
  FftwBuffer(const FftwBuffer&) = delete;
  FftwBuffer& operator=(const FftwBuffer&) = delete;
  fftwf_complex* p;
};

void fill(fftwf_complex* dst, const std::vector<cf>& src) { std::memcpy(dst, src.data(), sizeof(cf) * src.size()); }

void BM_fftw_inverse(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const size_t un = static_cast<size_t>(n);
  if (!fftw_set_threads(state, static_cast<unsigned>(state.range(1)))) return;
  FftwBuffer data(un * un);
  fftwf_plan plan = fftwf_plan_dft_2d(n, n, data.p, data.p, FFTW_BACKWARD, FFTW_MEASURE);
  fill(data.p, random_spectrum(un * un, 1));
  for (auto _ : state) {
    fftwf_execute(plan);
    benchmark::ClobberMemory();
  }
  fftwf_destroy_plan(plan);
  set_items(state, n);
}

// The same work as inverse_two_real: pack, one complex inverse, unpack.
void BM_fftw_two_real(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const size_t un = static_cast<size_t>(n), count = un * un;
  if (!fftw_set_threads(state, static_cast<unsigned>(state.range(1)))) return;
  FftwBuffer z(count);
  fftwf_plan plan = fftwf_plan_dft_2d(n, n, z.p, z.p, FFTW_BACKWARD, FFTW_MEASURE);
  const auto A = random_spectrum(count, 2), B = random_spectrum(count, 3);
  std::vector<float> a(count), b(count);
  for (auto _ : state) {
    for (size_t i = 0; i < count; ++i) {  // z = A + iB
      z.p[i][0] = A[i].real() - B[i].imag();
      z.p[i][1] = A[i].imag() + B[i].real();
    }
    fftwf_execute(plan);
    for (size_t i = 0; i < count; ++i) a[i] = z.p[i][0], b[i] = z.p[i][1];
    benchmark::ClobberMemory();
  }
  fftwf_destroy_plan(plan);
  set_items(state, n);
}

// FFTW's multi-dimensional c2r destroys its input (FFTW_PRESERVE_INPUT is
// not supported there), so the input is restored before every call with
// the timers paused (PauseTiming costs well under a microsecond a call,
// which counts against FFTW: under 2% at 128, negligible above).
void BM_fftw_c2r(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const size_t un = static_cast<size_t>(n), hcount = un * (un / 2 + 1);
  if (!fftw_set_threads(state, static_cast<unsigned>(state.range(1)))) return;
  FftwBuffer half(hcount);
  std::vector<float> out(un * un);
  fftwf_plan plan = fftwf_plan_dft_c2r_2d(n, n, half.p, out.data(), FFTW_MEASURE);
  const auto H = random_spectrum(hcount, 4);
  for (auto _ : state) {
    state.PauseTiming();
    fill(half.p, H);
    state.ResumeTiming();
    fftwf_execute(plan);
    benchmark::ClobberMemory();
  }
  fftwf_destroy_plan(plan);
  set_items(state, n);
}

BENCHMARK(BM_fftw_inverse)->Apply(sizes_and_threads);
BENCHMARK(BM_fftw_two_real)->Apply(sizes_and_threads);
BENCHMARK(BM_fftw_c2r)->Apply(sizes_and_threads);

#endif  // MAREA_HAVE_FFTW

}  // namespace
