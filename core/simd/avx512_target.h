// avx512_target.h — what the AVX-512 kernels start with (the lane walk and finish, robot
// proximity, heading trigonometry). Not built in the scalar build (simd.h).
//
// Every kernel function is compiled for AVX-512F alone (SWARMSIM_AVX512) and called only after
// avx512Supported() said the processor has it; no kernel is inline code shared with the rest of
// the program, so no AVX-512 instruction reaches it through the linker.
#pragma once

namespace swarmsim {

// true when the processor has AVX-512F (always false where the kernels are not built)
bool avx512Supported();

}  // namespace swarmsim

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__)) && !defined(SWARMSIM_SIMD_SCALAR)
#define SWARMSIM_AVX512_KERNELS 1
#include <immintrin.h>
// (GCC 12's AVX-512 intrinsics start from _mm512_undefined_*(), which its uninitialised-use
// warnings flag at every call)
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#define SWARMSIM_AVX512 __attribute__((target("avx512f")))
#define SWARMSIM_AVX512_INLINE __attribute__((target("avx512f"), always_inline)) inline
#endif
