// lane_target.h — what the AVX-512 kernels (lane_walk.cpp, lane_finish.cpp) start with.
//
// Every function of those files is compiled for AVX-512F alone and called only after
// laneWalkSupported() said the processor has it; nothing there is inline code shared with the
// rest of the program, so no AVX-512 instruction reaches it through the linker.
#pragma once

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define SWARMSIM_LANE_WALK 1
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
