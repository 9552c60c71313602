// vector.h — GCC/Clang vector types, for kernels written once for every vector width (the
// compiler maps a Float16 to one AVX-512 register, two AVX ones or four SSE ones, whichever
// target a function is built for), and the attribute that builds a function for several.
//
// Plain IEEE arithmetic lane by lane and no fused multiply-add (the build passes
// -ffp-contract=off), so every target gives the same bits. mEDEA_rf's network and reading
// kernels are written with these (plugins/medea_rf/elman_network.cpp, ray_inputs.cpp,
// relative_fitness.cpp).
#pragma once

#include <cstdint>

namespace swarmsim::simd {

using Float16 = float __attribute__((vector_size(64)));
using Float8 = float __attribute__((vector_size(32)));
using Float4v = float __attribute__((vector_size(16)));
using Int16 = int32_t __attribute__((vector_size(64)));
using Int8 = int32_t __attribute__((vector_size(32)));
using Int4v = int32_t __attribute__((vector_size(16)));
using Double8 = double __attribute__((vector_size(64)));
using Long8 = int64_t __attribute__((vector_size(64)));  // a Double8's comparisons

// a vector from and to any float's address (memcpy: clang emits aligned moves through a
// pointer to an under-aligned vector type)
template <class V, class T>
[[gnu::always_inline]] inline void loadVector(const T* from, V& to) {
  __builtin_memcpy(&to, from, sizeof to);
}
template <class V, class T>
[[gnu::always_inline]] inline void storeVector(const V& from, T* to) {
  __builtin_memcpy(to, &from, sizeof from);
}

// the sum of sixteen lanes folded in halves: lanes i and i + 8, then i and i + 4, then
// (0 + 2) + (1 + 3)
[[gnu::always_inline]] inline float foldSixteen(const Float16& p) {
  const Float8 p8 = __builtin_shufflevector(p, p, 0, 1, 2, 3, 4, 5, 6, 7) +
                    __builtin_shufflevector(p, p, 8, 9, 10, 11, 12, 13, 14, 15);
  const Float4v p4 =
      __builtin_shufflevector(p8, p8, 0, 1, 2, 3) + __builtin_shufflevector(p8, p8, 4, 5, 6, 7);
  return (p4[0] + p4[2]) + (p4[1] + p4[3]);
}

// the sums of eight vectors P[0..7], each folded in halves as foldSixteen folds one, into
// lanes 0..7 of SUMS (lane k: P[k]'s sum, the same bits as foldSixteen(P[k])): at each level two
// vectors' halves side by side in one, so that the eight folds take eight vector additions
[[gnu::always_inline]] inline void foldSixteenEight(const Float16 (&p)[8], Float8& sums) {
  // lanes i and i + 8 of P[2k] and P[2k + 1]: q[k] is their eight sums, then the other's
  Float16 q[4];
  for (int k = 0; k < 4; ++k) {
    q[k] = __builtin_shufflevector(p[2 * k], p[2 * k + 1], 0, 1, 2, 3, 4, 5, 6, 7, 16, 17, 18,
                                   19, 20, 21, 22, 23) +
           __builtin_shufflevector(p[2 * k], p[2 * k + 1], 8, 9, 10, 11, 12, 13, 14, 15, 24, 25,
                                   26, 27, 28, 29, 30, 31);
  }
  // lanes i and i + 4 of each eight: four sums of four vectors per vector
  Float16 r[2];
  for (int k = 0; k < 2; ++k) {
    r[k] = __builtin_shufflevector(q[2 * k], q[2 * k + 1], 0, 1, 2, 3, 8, 9, 10, 11, 16, 17, 18,
                                   19, 24, 25, 26, 27) +
           __builtin_shufflevector(q[2 * k], q[2 * k + 1], 4, 5, 6, 7, 12, 13, 14, 15, 20, 21,
                                   22, 23, 28, 29, 30, 31);
  }
  // lanes i and i + 2 of each four, then the two that are left
  const Float16 s = __builtin_shufflevector(r[0], r[1], 0, 1, 4, 5, 8, 9, 12, 13, 16, 17, 20, 21,
                                            24, 25, 28, 29) +
                    __builtin_shufflevector(r[0], r[1], 2, 3, 6, 7, 10, 11, 14, 15, 18, 19, 22,
                                            23, 26, 27, 30, 31);
  sums = __builtin_shufflevector(s, s, 0, 2, 4, 6, 8, 10, 12, 14) +
         __builtin_shufflevector(s, s, 1, 3, 5, 7, 9, 11, 13, 15);
}

// into OUT, word W (0..3) of eight 16-byte records, four in FIRST and four in SECOND, each in
// two adjacent lanes: record k's word in lanes 2k and 2k + 1. (Out by reference: clang refuses
// a 64-byte vector returned by value where AVX-512 is not enabled, the baseline clone's case)
template <int W>
[[gnu::always_inline]] inline void spreadWord(const Int16& first, const Int16& second, Int16& out) {
  out = __builtin_shufflevector(first, second, W, W, 4 + W, 4 + W, 8 + W, 8 + W, 12 + W, 12 + W,
                                16 + W, 16 + W, 20 + W, 20 + W, 24 + W, 24 + W, 28 + W, 28 + W);
}

}  // namespace swarmsim::simd

// a function built for AVX-512F, AVX2 and the x86-64 baseline, the version picked when the
// library loads (SWARMSIM_CLONES_AVX512: AVX-512F and the baseline); the baseline alone in the
// scalar build (simd.h)
#if defined(__x86_64__) && !defined(SWARMSIM_SIMD_SCALAR)
#define SWARMSIM_CLONES_AVX512_AVX2 __attribute__((target_clones("avx512f", "avx2", "default")))
#define SWARMSIM_CLONES_AVX512 __attribute__((target_clones("avx512f", "default")))
#else
#define SWARMSIM_CLONES_AVX512_AVX2
#define SWARMSIM_CLONES_AVX512
#endif
