// simd.h — which instruction set this build's vector code uses, in one place.
//
// The SIMD wall: intrinsics (<*intrin.h>, _mm*_, __m128 ...), inline asm and target attributes
// appear only in core/simd/ (this thin layer), core/spatial/ and core/sense/ (the kernels);
// tools/check_layout.py checks it. Everything else writes its vector code with simd::Float4
// (float4.h) or the GCC vector types of vector.h.
//
// Two builds:
//   native  (default) SSE2 for the 4-wide code, the AVX-512 kernels where the processor has
//           AVX-512F (avx512_target.h), picked at run time;
//   scalar  (cmake -DSWARMSIM_SIMD=scalar, the `scalar` preset) every #if below false: the
//           4-wide code runs as plain loops, no AVX-512 kernel is built. CI builds and tests it,
//           so that every #else branch compiles and gives the same bits.
#pragma once

#if defined(__SSE2__) && !defined(SWARMSIM_SIMD_SCALAR)
#define SWARMSIM_SIMD_SSE2 1
#include <emmintrin.h>
#else
#define SWARMSIM_SIMD_SSE2 0
#endif

namespace swarmsim::simd {

// the name of this build's vector code: "SSE2" or "scalar"
constexpr const char* kBaseline = SWARMSIM_SIMD_SSE2 ? "SSE2" : "scalar";

// a hint in a spin-wait loop (the pause instruction; nothing in the scalar build)
inline void cpuRelax() {
#if SWARMSIM_SIMD_SSE2
  _mm_pause();
#endif
}

}  // namespace swarmsim::simd
