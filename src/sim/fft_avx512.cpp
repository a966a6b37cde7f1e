// FFT kernels compiled for AVX-512F: 16 lanes, one zmm register per vector.
// The code is fft_kernel_impl.hpp; this file only sets the target.
// Selected at run time by fft.cpp only where __builtin_cpu_supports says
// the CPU has it, so the library still runs on a CPU without it.
#include <cstddef>

#include "fft_kernels.hpp"

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
// The 64-byte vector type crosses no ABI boundary: everything below has
// internal linkage.
#pragma GCC diagnostic ignored "-Wpsabi"
#pragma GCC push_options
#pragma GCC target("avx512f,avx512dq,avx2,fma")
#elif defined(__clang__)
#pragma clang attribute push(__attribute__((target("avx512f,avx512dq,avx2,fma"))), apply_to = function)
#endif

namespace marea::fft_detail {
namespace {
#define MAREA_FFT_LANES 16
#include "fft_kernel_impl.hpp"
#undef MAREA_FFT_LANES
}  // namespace
}  // namespace marea::fft_detail

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC pop_options
#pragma GCC diagnostic pop
#elif defined(__clang__)
#pragma clang attribute pop
#endif

// Outside the target region: taking the table's address needs no ISA.
namespace marea::fft_detail {
const FftKernels& kernels_avx512() { return kKernels; }
}  // namespace marea::fft_detail
