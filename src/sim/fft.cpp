// 2D FFT driver: plans (Stockham stages and their twiddles), the choice of
// instruction set, and the two passes of every 2D transform -- rows, then
// columns -- each split into lane blocks (L rows or columns, L = 16, 8 or 4
// by instruction set) that the worker pool shares out.
//
// A 2D transform is separable: F = (1D DFT along x) then (1D DFT along y).
// Both passes copy L rows (transposed) or L columns into a small lane
// block, transform it there with the kernels of fft_kernels.hpp and copy it
// back. A block's result depends on nothing but its own input, so any
// thread count gives the same bits.
#include "marea/fft.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "fft_kernels.hpp"

namespace marea {

namespace fd = fft_detail;

const char* to_string(FftIsa isa) {
  switch (isa) {
    case FftIsa::portable:
      return "portable";
    case FftIsa::avx2:
      return "avx2";
    case FftIsa::avx512:
      return "avx512";
  }
  return "?";
}

namespace {

constexpr int kMinSize = 16;
constexpr int kMaxSize = 2048;

bool cpu_has(FftIsa isa) {
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
  switch (isa) {
    case FftIsa::portable:
      return true;
    case FftIsa::avx2:
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case FftIsa::avx512:
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq");
  }
  return false;
#else
  return isa == FftIsa::portable;
#endif
}

const fd::FftKernels& kernels_for(FftIsa isa) {
  switch (isa) {
    case FftIsa::avx512:
      return fd::kernels_avx512();
    case FftIsa::avx2:
      return fd::kernels_avx2();
    case FftIsa::portable:
      break;
  }
  return fd::kernels_portable();
}

// A 1D plan and the twiddles it points into (kept together so that moving
// the Fft2d never invalidates the pointers: the vector's buffer stays put).
struct Plan {
  fd::FftPlan1d plan;
  std::vector<float> twiddles;
};

// Stockham stages for length n = 2^m: as many radix-8 stages as fit, the
// remaining factor 2 or 4 first (at ns = 1 it needs no twiddles). Twiddles
// w^(r p), w = e^{-2 pi i/(ns R)}, are evaluated in double and rounded once,
// so their error is half an ulp and does not grow along the table.
void make_plan(int n, Plan* out) {
  int m = 0;
  while ((1 << m) < n) ++m;
  std::vector<int> radices;
  if (m % 3 == 1) radices.push_back(2);
  if (m % 3 == 2) radices.push_back(4);
  for (int i = 0; i < m / 3; ++i) radices.push_back(8);

  size_t total = 0;
  for (int ns = 1, i = 0; i < static_cast<int>(radices.size()); ns *= radices[static_cast<size_t>(i)], ++i) {
    total += static_cast<size_t>(ns) * static_cast<size_t>(radices[static_cast<size_t>(i)] - 1) * 2;
  }
  out->twiddles.assign(total, 0.0f);
  out->plan = fd::FftPlan1d{};
  out->plan.n = n;
  out->plan.stage_count = static_cast<int>(radices.size());
  size_t offset = 0;
  int ns = 1;
  for (size_t i = 0; i < radices.size(); ++i) {
    const int radix = radices[i];
    float* tw = out->twiddles.data() + offset;
    for (int p = 0; p < ns; ++p) {
      for (int r = 1; r < radix; ++r) {
        const double angle = -2.0 * std::numbers::pi * static_cast<double>(r * p) / static_cast<double>(ns * radix);
        tw[2 * (p * (radix - 1) + r - 1)] = static_cast<float>(std::cos(angle));
        tw[2 * (p * (radix - 1) + r - 1) + 1] = static_cast<float>(std::sin(angle));
      }
    }
    out->plan.stages[i] = fd::FftStage{radix, ns, tw};
    offset += static_cast<size_t>(ns) * static_cast<size_t>(radix - 1) * 2;
    ns *= radix;
  }
}

// Per-thread scratch, reused across calls (the Fft2d is const and shared,
// so scratch cannot live in it): two sets of `blocks` lane blocks of `len`
// elements, the Stockham ping-pong pair; 64-byte aligned.
struct Scratch {
  float* a;
  float* b;
};
Scratch thread_scratch(int len, int blocks) {
  thread_local std::vector<float> storage;
  const size_t set = static_cast<size_t>(len) * 2 * fd::kMaxLanes * static_cast<size_t>(blocks);
  const size_t need = 2 * set + 16;
  if (storage.size() < need) storage.assign(need, 0.0f);
  const auto addr = reinterpret_cast<std::uintptr_t>(storage.data());
  float* base = storage.data() + ((64 - addr % 64) % 64) / sizeof(float);
  return Scratch{base, base + set};
}

// Whether [p, p + pb) and [q, q + qb) share a byte (for the asserts).
[[maybe_unused]] bool overlap(const void* p, size_t pb, const void* q, size_t qb) {
  const auto a = reinterpret_cast<std::uintptr_t>(p), b = reinterpret_cast<std::uintptr_t>(q);
  return a < b + qb && b < a + pb;
}

float* as_floats(std::complex<float>* p) { return reinterpret_cast<float*>(p); }
const float* as_floats(const std::complex<float>* p) { return reinterpret_cast<const float*>(p); }

}  // namespace

struct detail::Fft2dState {
  int n = 0;
  FftIsa isa = FftIsa::portable;
  const fd::FftKernels* k = nullptr;
  Plan full;                        // length n: rows and columns
  Plan half;                        // length n/2: rows of the c2r trick
  std::vector<float> c2r_twiddles;  // e^{+2 pi i k/n}, k in 0..n/2-1, (re, im)

  // Lane blocks per column panel: up to 4 (64 columns of 8 bytes = 512
  // bytes per row with AVX-512), so that each row of the panel is a long
  // run of whole cache lines, but few enough that the panel's scratch
  // (16 * blocks * n * L bytes) stays around 512 KiB, within L2.
  int panel_blocks() const {
    const int fit = 32768 / (n * k->lanes);
    return std::max(1, std::min({4, fit, n / k->lanes}));
  }

  // Row pass: L rows per lane block, transposed in and out by load/store.
  template <class Load, class Store>
  void row_pass(size_t rows, const Plan& plan, WorkerPool* pool, Load load, Store store) const {
    const size_t lanes = static_cast<size_t>(k->lanes);
    parallel_for(pool, rows / lanes, [&](size_t begin, size_t end) {
      const Scratch s = thread_scratch(plan.plan.n, 1);
      for (size_t b = begin; b < end; ++b) {
        load(b * lanes, s.a);
        store(b * lanes, k->transform(plan.plan, s.a, s.b));
      }
    });
  }

  // Column pass over `columns` columns of length n, in panels of
  // panel_blocks() lane blocks; load(x0, valid, blocks, dst) and
  // store(x0, valid, blocks, src) move one panel.
  template <class Load, class Store>
  void column_pass(size_t columns, WorkerPool* pool, Load load, Store store) const {
    const int per_panel = panel_blocks();
    const size_t panel_cols = static_cast<size_t>(per_panel * k->lanes);
    const size_t panels = (columns + panel_cols - 1) / panel_cols;
    const size_t bstep = static_cast<size_t>(n) * 2 * static_cast<size_t>(k->lanes);
    parallel_for(pool, panels, [&](size_t begin, size_t end) {
      const Scratch s = thread_scratch(n, per_panel);
      for (size_t p = begin; p < end; ++p) {
        const size_t x0 = p * panel_cols;
        const int valid = static_cast<int>(std::min(panel_cols, columns - x0));
        const int blocks = (valid + k->lanes - 1) / k->lanes;
        load(x0, valid, blocks, s.a);
        // Same plan, same stage count: every block's result lands in the
        // same set (a or b).
        const float* result = s.a;
        for (int b = 0; b < blocks; ++b) {
          const float* r =
              k->transform(full.plan, s.a + static_cast<size_t>(b) * bstep, s.b + static_cast<size_t>(b) * bstep);
          if (b == 0) result = r;
        }
        store(x0, valid, blocks, result);
      }
    });
  }

  // Complex 2D transform in place; inverse = swap(forward(swap(x))).
  void complex2d(float* data, bool inverse, WorkerPool* pool) const {
    const size_t un = static_cast<size_t>(n);
    row_pass(
        un, full, pool, [&](size_t y0, float* dst) { k->load_rows(data + 2 * y0 * un, un, n, dst, inverse); },
        [&](size_t y0, const float* src) { k->store_rows(src, data + 2 * y0 * un, un, n, inverse); });
    column_pass(
        un, pool,
        [&](size_t x0, int valid, int blocks, float* dst) {
          k->load_cols(data + 2 * x0, un, n, valid, blocks, dst, inverse);
        },
        [&](size_t x0, int valid, int blocks, const float* src) {
          k->store_cols(src, data + 2 * x0, un, n, valid, blocks, inverse);
        });
  }
};

Fft2d::Fft2d(std::unique_ptr<detail::Fft2dState> impl) : impl_(std::move(impl)) {}
Fft2d::Fft2d(Fft2d&&) noexcept = default;
Fft2d& Fft2d::operator=(Fft2d&&) noexcept = default;
Fft2d::~Fft2d() = default;

Result<Fft2d> Fft2d::create(int n, const Logger& log, FftIsa isa) {
  if (n < kMinSize || n > kMaxSize || (n & (n - 1)) != 0) {
    Error e{"fft.bad_size", "FFT size n = " + std::to_string(n) + " is not supported: it must be a power of two in [" +
                                std::to_string(kMinSize) + ", " + std::to_string(kMaxSize) + "]"};
    log.error(e.id, e.message);
    return e;
  }
  // The best instruction set the CPU has, up to the cap.
  FftIsa chosen = FftIsa::portable;
  for (FftIsa candidate : {FftIsa::avx512, FftIsa::avx2}) {
    if (static_cast<int>(candidate) <= static_cast<int>(isa) && cpu_has(candidate)) {
      chosen = candidate;
      break;
    }
  }
  auto impl = std::make_unique<detail::Fft2dState>();
  impl->n = n;
  impl->isa = chosen;
  impl->k = &kernels_for(chosen);
  make_plan(n, &impl->full);
  make_plan(n / 2, &impl->half);
  impl->c2r_twiddles.resize(static_cast<size_t>(n));
  for (int i = 0; i < n / 2; ++i) {
    const double angle = 2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n);
    impl->c2r_twiddles[2 * static_cast<size_t>(i)] = static_cast<float>(std::cos(angle));
    impl->c2r_twiddles[2 * static_cast<size_t>(i) + 1] = static_cast<float>(std::sin(angle));
  }
  log.debug("fft.created", "FFT " + std::to_string(n) + "x" + std::to_string(n) + " uses the " + to_string(chosen) +
                               " kernels (cap: " + to_string(isa) + ")");
  return Fft2d(std::move(impl));
}

int Fft2d::size() const { return impl_->n; }
FftIsa Fft2d::isa() const { return impl_->isa; }

void Fft2d::forward(std::complex<float>* data, WorkerPool* pool) const {
  assert(data && "Fft2d::forward: data is null");
  impl_->complex2d(as_floats(data), false, pool);
}

void Fft2d::inverse(std::complex<float>* data, WorkerPool* pool) const {
  assert(data && "Fft2d::inverse: data is null");
  impl_->complex2d(as_floats(data), true, pool);
}

void Fft2d::inverse_two_real(const std::complex<float>* A, const std::complex<float>* B, float* a, float* b,
                             WorkerPool* pool) const {
  const detail::Fft2dState& m = *impl_;
  const int n = m.n;
  const size_t un = static_cast<size_t>(n);
  assert(A && B && a && b && "Fft2d::inverse_two_real: null buffer");
  assert(!overlap(a, un * un * 4, A, un * un * 8) && !overlap(a, un * un * 4, B, un * un * 8) &&
         !overlap(b, un * un * 4, A, un * un * 8) && !overlap(b, un * un * 4, B, un * un * 8) &&
         !overlap(a, un * un * 4, b, un * un * 4) && "Fft2d::inverse_two_real: outputs overlap inputs or each other");
  const float* fa = as_floats(A);
  const float* fb = as_floats(B);
  // Rows of z = A + iB, inverse (swapped) 1D transforms; the intermediate
  // complex rows are parked in the output planes: real part in a, imaginary
  // part in b.
  m.row_pass(
      un, m.full, pool,
      [&](size_t y0, float* dst) { m.k->load_rows_pack2(fa + 2 * y0 * un, fb + 2 * y0 * un, un, n, dst); },
      [&](size_t y0, const float* src) { m.k->store_rows_planes(src, a + y0 * un, b + y0 * un, un, n, true); });
  // Columns, in place in the planes: afterwards a = Re z = IFFT(A) and
  // b = Im z = IFFT(B), both real because A and B are Hermitian.
  m.column_pass(
      un, pool,
      [&](size_t x0, int, int blocks, float* dst) { m.k->load_cols_planes(a + x0, b + x0, un, n, blocks, dst, true); },
      [&](size_t x0, int, int blocks, const float* src) {
        m.k->store_cols_planes(src, a + x0, b + x0, un, n, blocks, true);
      });
}

void Fft2d::inverse_c2r(const std::complex<float>* half, float* out, WorkerPool* pool) const {
  const detail::Fft2dState& m = *impl_;
  const int n = m.n;
  const int h = n / 2;
  const size_t un = static_cast<size_t>(n);
  const size_t uh = static_cast<size_t>(h);
  const size_t lanes = static_cast<size_t>(m.k->lanes);
  assert(half && out && "Fft2d::inverse_c2r: null buffer");
  assert(!overlap(out, un * un * 4, half, un * (uh + 1) * 8) && "Fft2d::inverse_c2r: out overlaps half");
  const float* src = as_floats(half);
  // out, seen as n rows of h complex, holds G(kx, y) for kx < h after the
  // column pass; the Nyquist column kx = h has no room there and goes to
  // `nyquist` (n complex, per call: the Fft2d stays shareable).
  std::vector<float> nyquist(2 * un);
  float* g = out;

  // Columns kx in 0..h of the half spectrum (h + 1 of them, the last
  // panel partly filled): inverse 1D transforms along y.
  const size_t bstep = un * 2 * lanes;
  m.column_pass(
      uh + 1, pool,
      [&](size_t x0, int valid, int blocks, float* dst) {
        m.k->load_cols(src + 2 * x0, uh + 1, n, valid, blocks, dst, true);
      },
      [&](size_t x0, int valid, int blocks, const float* r) {
        const int in_g = static_cast<int>(std::min(static_cast<size_t>(valid), uh - std::min(uh, x0)));
        if (in_g > 0) m.k->store_cols(r, g + 2 * x0, uh, n, in_g, blocks, true);
        if (x0 + static_cast<size_t>(valid) == uh + 1) {  // this panel holds the Nyquist column
          const size_t col = uh - x0;
          const float* blk = r + (col / lanes) * bstep;
          const size_t lane = col % lanes;
          for (size_t y = 0; y < un; ++y) {  // swapped back: the real part sits in the imaginary half
            nyquist[2 * y] = blk[y * 2 * lanes + lanes + lane];
            nyquist[2 * y + 1] = blk[y * 2 * lanes + lane];
          }
        }
      });

  // Rows: each row y of G is the half spectrum of a real row; the
  // half-length trick turns it into one h-point inverse transform, whose
  // complex output z[m] = (f[2m], f[2m+1]) is the real row.
  m.row_pass(
      un, m.half, pool,
      [&](size_t y0, float* dst) {
        m.k->load_rows_c2r(g + 2 * y0 * uh, nyquist.data() + 2 * y0, uh, h, m.c2r_twiddles.data(), dst);
      },
      [&](size_t y0, const float* r) { m.k->store_rows(r, g + 2 * y0 * uh, uh, h, true); });
}

}  // namespace marea
