// FFT kernels compiled for the baseline target (SSE2 on x86-64, or whatever the compiler targets): the 16-float vectors
// are split into the widest registers it has. The code is fft_kernel_impl.hpp; this file only sets the target.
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
#include "fft_kernel_impl.hpp"
}  // namespace
}  // namespace marea::fft_detail

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

// Outside the target region: taking the table's address needs no ISA.
namespace marea::fft_detail {
const FftKernels& kernels_portable() { return kKernels; }
}  // namespace marea::fft_detail
