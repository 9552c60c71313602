// robot_overlap.cpp — one robot against all others, sixteen at a time or one by one.
#include "world/robot_overlap.h"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define SWARMSIM_OVERLAP_AVX512 1
// (GCC 12's AVX-512 intrinsics start from _mm512_undefined_*(), which its uninitialised-use
// warnings flag at every call)
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#endif

namespace swarmsim {

namespace {

bool overlapsScalar(const float* x, const float* y, int n, int i, float minDist2) {
  const float px = x[i], py = y[i];
  bool any = false;
  for (int j = 0; j < n; ++j) {
    const float dx = x[j] - px, dy = y[j] - py;
    any |= j != i && dx * dx + dy * dy < minDist2;
  }
  return any;
}

#if defined(SWARMSIM_OVERLAP_AVX512)
// compiled for AVX-512F alone, called only where the processor has it
__attribute__((target("avx512f"))) bool overlapsAvx512(const float* x, const float* y, int n, int i,
                                                       float minDist2) {
  const __m512 px = _mm512_set1_ps(x[i]), py = _mm512_set1_ps(y[i]);
  const __m512 limit = _mm512_set1_ps(minDist2);
  const __m512i lanes = _mm512_set_epi32(15, 14, 13, 12, 11, 10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0);
  const __m512i self = _mm512_set1_epi32(i);
  __mmask16 any = 0;
  for (int j = 0; j < n; j += 16) {
    const __mmask16 m =
        n - j >= 16 ? static_cast<__mmask16>(0xFFFF) : static_cast<__mmask16>((1u << (n - j)) - 1u);
    const __m512 dx = _mm512_sub_ps(_mm512_maskz_loadu_ps(m, x + j), px);
    const __m512 dy = _mm512_sub_ps(_mm512_maskz_loadu_ps(m, y + j), py);
    const __m512 d2 = _mm512_add_ps(_mm512_mul_ps(dx, dx), _mm512_mul_ps(dy, dy));
    const __mmask16 others = static_cast<__mmask16>(
        m & ~_mm512_cmpeq_epi32_mask(_mm512_add_epi32(lanes, _mm512_set1_epi32(j)), self));
    any = static_cast<__mmask16>(any | _mm512_mask_cmp_ps_mask(others, d2, limit, _CMP_LT_OQ));
  }
  return any != 0;
}

bool avx512Here() {
  static const bool here = __builtin_cpu_supports("avx512f");
  return here;
}
#endif

}  // namespace

bool overlapsAnyRobot(const float* x, const float* y, int n, int i, float minDist2) {
#if defined(SWARMSIM_OVERLAP_AVX512)
  if (avx512Here()) return overlapsAvx512(x, y, n, i, minDist2);
#endif
  return overlapsScalar(x, y, n, i, minDist2);
}

}  // namespace swarmsim
