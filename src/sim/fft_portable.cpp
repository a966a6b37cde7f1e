// FFT kernels compiled for the baseline target (SSE2 on x86-64): 4 lanes,
// one xmm register per vector; any GCC/Clang target builds it.
// The code is fft_kernel_impl.hpp; this file only sets the lane count.
#include <cstddef>

#include "fft_kernels.hpp"

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
// The 64-byte vector type crosses no ABI boundary: everything below has
// internal linkage.
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

namespace marea::fft_detail {
namespace {
#define MAREA_FFT_LANES 4
#include "fft_kernel_impl.hpp"
#undef MAREA_FFT_LANES
}  // namespace
}  // namespace marea::fft_detail

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

// Outside the target region: taking the table's address needs no ISA.
namespace marea::fft_detail {
const FftKernels& kernels_portable() { return kKernels; }
}  // namespace marea::fft_detail
