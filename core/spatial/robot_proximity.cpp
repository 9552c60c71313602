// robot_proximity.cpp — one robot against all others (robotsWithin) or every robot against
// every other (robotsWithinAll), sixteen at a time or one by one.
#include "spatial/robot_proximity.h"

#include <algorithm>
#include <limits>
#include <vector>

#include "simd/avx512_target.h"

namespace swarmsim {

namespace {

int withinScalar(const float* x, const float* y, int n, int i, float radius2, int32_t* out) {
  const float px = x[i], py = y[i];
  int found = 0;
  for (int j = 0; j < n; ++j) {
    const float dx = x[j] - px, dy = y[j] - py;
    out[found] = j;
    found += j != i && dx * dx + dy * dy <= radius2 ? 1 : 0;
  }
  return found;
}

void withinAllScalar(const float* x, const float* y, int n, float radius2, int words,
                     uint64_t* rows) {
  std::fill(rows, rows + static_cast<size_t>(n) * static_cast<size_t>(words), uint64_t{0});
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const float dx = x[j] - x[i], dy = y[j] - y[i];
      const uint64_t near = dx * dx + dy * dy <= radius2 ? 1 : 0;
      rows[static_cast<size_t>(i) * words + j / 64] |= near << (j % 64);
      rows[static_cast<size_t>(j) * words + i / 64] |= near << (i % 64);
    }
  }
}

int inRunScalar(const float* x, const float* y, const int32_t* id, int n, float px, float py,
                float radius2, int32_t self, int32_t* out) {
  // (each candidate written, kept by moving on only when within range: no branch on the
  // distance, which is a coin flip for the predictor)
  int found = 0;
  for (int k = 0; k < n; ++k) {
    const float dx = x[k] - px, dy = y[k] - py;
    out[found] = id[k];
    found += (dx * dx + dy * dy <= radius2) & (id[k] != self);
  }
  return found;
}

#if defined(SWARMSIM_AVX512_KERNELS)

SWARMSIM_AVX512 int inRunAvx512(const float* x, const float* y, const int32_t* id, int n, float px,
                                float py, float radius2, int32_t self, int32_t* out) {
  // sixteen at a time, the last ones masked (a masked load reads nothing past the run); the
  // ids kept packed in a register, then stored
  const __m512 vx = _mm512_set1_ps(px), vy = _mm512_set1_ps(py);
  const __m512 limit = _mm512_set1_ps(radius2);
  const __m512i own = _mm512_set1_epi32(self);
  int found = 0;
  for (int k = 0; k < n; k += 16) {
    const __mmask16 m =
        n - k >= 16 ? static_cast<__mmask16>(0xFFFF) : static_cast<__mmask16>((1u << (n - k)) - 1u);
    const __m512 dx = _mm512_sub_ps(_mm512_maskz_loadu_ps(m, x + k), vx);
    const __m512 dy = _mm512_sub_ps(_mm512_maskz_loadu_ps(m, y + k), vy);
    const __m512 d2 = _mm512_add_ps(_mm512_mul_ps(dx, dx), _mm512_mul_ps(dy, dy));
    const __m512i ids = _mm512_maskz_loadu_epi32(m, id + k);
    const __mmask16 keep = static_cast<__mmask16>(
        _mm512_mask_cmp_ps_mask(m, d2, limit, _CMP_LE_OQ) & ~_mm512_cmpeq_epi32_mask(ids, own));
    const int count = __builtin_popcount(keep);
    _mm512_mask_storeu_epi32(out + found, static_cast<__mmask16>((1u << count) - 1u),
                             _mm512_maskz_compress_epi32(keep, ids));
    found += count;
  }
  return found;
}

#endif

#if defined(SWARMSIM_AVX512_KERNELS)

// the robots J..J+15 (those below N) other than I, as a mask, their squared distances in D2
SWARMSIM_AVX512_INLINE __mmask16 othersFrom(const float* x, const float* y, int n, int i, int j,
                                            __m512 px, __m512 py, __m512& d2) {
  const __m512i lanes = _mm512_set_epi32(15, 14, 13, 12, 11, 10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0);
  const __mmask16 m =
      n - j >= 16 ? static_cast<__mmask16>(0xFFFF) : static_cast<__mmask16>((1u << (n - j)) - 1u);
  const __m512 dx = _mm512_sub_ps(_mm512_maskz_loadu_ps(m, x + j), px);
  const __m512 dy = _mm512_sub_ps(_mm512_maskz_loadu_ps(m, y + j), py);
  d2 = _mm512_add_ps(_mm512_mul_ps(dx, dx), _mm512_mul_ps(dy, dy));
  return static_cast<__mmask16>(
      m & ~_mm512_cmpeq_epi32_mask(_mm512_add_epi32(lanes, _mm512_set1_epi32(j)),
                                   _mm512_set1_epi32(i)));
}

SWARMSIM_AVX512 int withinAvx512(const float* x, const float* y, int n, int i, float radius2,
                                 int32_t* out) {
  const __m512 px = _mm512_set1_ps(x[i]), py = _mm512_set1_ps(y[i]);
  const __m512 limit = _mm512_set1_ps(radius2);
  const __m512i lanes = _mm512_set_epi32(15, 14, 13, 12, 11, 10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0);
  // the masks of sixteen robots at a time first (independent of each other), then the
  // robots' numbers packed in ascending order in a register and stored (a compressing store
  // to memory is slow on some processors)
  // (kBlocks vectors of robots at a time)
  constexpr int kBlocks = 16;
  int found = 0;
  for (int first = 0; first < n; first += 16 * kBlocks) {
    __mmask16 near[kBlocks];
    const int blocks = std::min(kBlocks, (n - first + 15) / 16);
    for (int b = 0; b < blocks; ++b) {
      __m512 d2;
      const __mmask16 others = othersFrom(x, y, n, i, first + 16 * b, px, py, d2);
      near[b] = _mm512_mask_cmp_ps_mask(others, d2, limit, _CMP_LE_OQ);
    }
    for (int b = 0; b < blocks; ++b) {
      const int count = __builtin_popcount(near[b]);
      const __m512i packed = _mm512_maskz_compress_epi32(
          near[b], _mm512_add_epi32(lanes, _mm512_set1_epi32(first + 16 * b)));
      _mm512_mask_storeu_epi32(out + found, static_cast<__mmask16>((1u << count) - 1u), packed);
      found += count;
    }
  }
  return found;
}

SWARMSIM_AVX512 void withinAllAvx512(const float* x, const float* y, int n, float radius2,
                                     int words, uint64_t* rows) {
  // the positions copied into whole vectors, NaN after the last robot (never within)
  const int blocks = (n + 15) / 16;
  thread_local std::vector<float> padded;
  padded.assign(static_cast<size_t>(blocks) * 32, std::numeric_limits<float>::quiet_NaN());
  float* px = padded.data();
  float* py = padded.data() + static_cast<size_t>(blocks) * 16;
  std::copy(x, x + n, px);
  std::copy(y, y + n, py);
  const __m512 limit = _mm512_set1_ps(radius2);
  for (int i = 0; i < n; ++i) {
    // robot i against every robot, sixteen at a time, its row's words as they come (each
    // gathered in a register, stored once), then its own bit cleared: each pair is tested
    // from both sides (the same float both ways), which costs less than testing it once and
    // setting bit i in each row found, whose loop mispredicted its exits
    const __m512 xi = _mm512_set1_ps(x[i]), yi = _mm512_set1_ps(y[i]);
    uint64_t* row = rows + static_cast<size_t>(i) * words;
    int b = 0;
    for (int w = 0; w < words; ++w) {
      uint64_t bits = 0;
      for (int k = 0; k < 4 && b < blocks; ++k, ++b) {
        const __m512 dx = _mm512_sub_ps(_mm512_loadu_ps(px + 16 * b), xi);
        const __m512 dy = _mm512_sub_ps(_mm512_loadu_ps(py + 16 * b), yi);
        const __m512 d2 = _mm512_add_ps(_mm512_mul_ps(dx, dx), _mm512_mul_ps(dy, dy));
        bits |= static_cast<uint64_t>(_mm512_cmp_ps_mask(d2, limit, _CMP_LE_OQ)) << (16 * k);
      }
      row[w] = bits;
    }
    row[i / 64] &= ~(uint64_t{1} << (i % 64));
  }
}

#endif

}  // namespace

void robotsWithinAll(const float* x, const float* y, int n, float radius2, int words,
                     uint64_t* rows) {
#if defined(SWARMSIM_AVX512_KERNELS)
  if (avx512Supported()) {
    withinAllAvx512(x, y, n, radius2, words, rows);
    return;
  }
#endif
  withinAllScalar(x, y, n, radius2, words, rows);
}

int robotsInRunWithin(const float* x, const float* y, const int32_t* id, int n, float px, float py,
                      float radius2, int32_t self, int32_t* out) {
#if defined(SWARMSIM_AVX512_KERNELS)
  if (avx512Supported()) return inRunAvx512(x, y, id, n, px, py, radius2, self, out);
#endif
  return inRunScalar(x, y, id, n, px, py, radius2, self, out);
}

int robotsWithin(const float* x, const float* y, int n, int i, float radius2, int32_t* out) {
#if defined(SWARMSIM_AVX512_KERNELS)
  if (avx512Supported()) return withinAvx512(x, y, n, i, radius2, out);
#endif
  return withinScalar(x, y, n, i, radius2, out);
}

}  // namespace swarmsim
