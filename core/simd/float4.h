// float4.h — four floats in one value: SSE2 registers in the native build, plain arrays in the
// scalar build (simd.h), the same bits either way.
//
// A thin layer in the manner of Box2D's b2FloatW: each function is one SSE2 instruction and
// says what it computes per lane, and the scalar version does exactly that, with the SSE
// rules where IEEE leaves a choice (min(a, b) is a < b ? a : b, so NaN or equal zeros give b).
// A Mask4 lane is all ones (true) or all zeros (false).
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

#include "simd/simd.h"

namespace swarmsim::simd {

#if SWARMSIM_SIMD_SSE2
struct Float4 {
  __m128 v;
};
struct Mask4 {
  __m128 v;
};
struct Int4 {
  __m128i v;
};

// loads and stores (ALIGNED: the address is a multiple of 16 bytes)
inline Float4 splat(float x) { return {_mm_set1_ps(x)}; }
inline Float4 zero4() { return {_mm_setzero_ps()}; }
inline Float4 loadAligned(const float* p) { return {_mm_load_ps(p)}; }
inline Float4 load(const float* p) { return {_mm_loadu_ps(p)}; }
inline void storeAligned(float* p, Float4 a) { _mm_store_ps(p, a.v); }
inline Int4 splatInt(int32_t x) { return {_mm_set1_epi32(x)}; }
inline Int4 loadInt(const int32_t* p) {
  return {_mm_loadu_si128(reinterpret_cast<const __m128i*>(p))};
}
inline Int4 loadIntAligned(const int32_t* p) {
  return {_mm_load_si128(reinterpret_cast<const __m128i*>(p))};
}
// the first two 32-bit words of four 16-byte records R0..R3, as columns: the floats at offset
// 0 into FIRST, the integers at offset 4 into SECOND (one record per lane)
inline void loadColumns(const void* r0, const void* r1, const void* r2, const void* r3,
                        Float4& first, Int4& second) {
  const __m128 h0 = _mm_loadu_ps(static_cast<const float*>(r0));
  const __m128 h1 = _mm_loadu_ps(static_cast<const float*>(r1));
  const __m128 h2 = _mm_loadu_ps(static_cast<const float*>(r2));
  const __m128 h3 = _mm_loadu_ps(static_cast<const float*>(r3));
  const __m128 low01 = _mm_unpacklo_ps(h0, h1), low23 = _mm_unpacklo_ps(h2, h3);
  first.v = _mm_movelh_ps(low01, low23);
  second.v = _mm_castps_si128(_mm_movehl_ps(low23, low01));
}

// arithmetic, lane by lane (IEEE, one rounding each)
inline Float4 operator+(Float4 a, Float4 b) { return {_mm_add_ps(a.v, b.v)}; }
inline Float4 operator-(Float4 a, Float4 b) { return {_mm_sub_ps(a.v, b.v)}; }
inline Float4 operator*(Float4 a, Float4 b) { return {_mm_mul_ps(a.v, b.v)}; }
inline Float4 operator/(Float4 a, Float4 b) { return {_mm_div_ps(a.v, b.v)}; }
inline Float4 sqrt(Float4 a) { return {_mm_sqrt_ps(a.v)}; }
// a < b ? a : b and a > b ? a : b
inline Float4 min(Float4 a, Float4 b) { return {_mm_min_ps(a.v, b.v)}; }
inline Float4 max(Float4 a, Float4 b) { return {_mm_max_ps(a.v, b.v)}; }
// the least of the four lanes, as min(min(a0, a2), min(a1, a3)) (two shuffles and mins)
inline float minAcross(Float4 a) {
  const __m128 pairs = _mm_min_ps(a.v, _mm_shuffle_ps(a.v, a.v, _MM_SHUFFLE(1, 0, 3, 2)));
  return _mm_cvtss_f32(_mm_min_ps(pairs, _mm_shuffle_ps(pairs, pairs, _MM_SHUFFLE(2, 3, 0, 1))));
}

// comparisons (false where either side is NaN)
inline Mask4 operator<(Float4 a, Float4 b) { return {_mm_cmplt_ps(a.v, b.v)}; }
inline Mask4 operator>(Float4 a, Float4 b) { return {_mm_cmpgt_ps(a.v, b.v)}; }
inline Mask4 operator<=(Float4 a, Float4 b) { return {_mm_cmple_ps(a.v, b.v)}; }
inline Mask4 operator>=(Float4 a, Float4 b) { return {_mm_cmpge_ps(a.v, b.v)}; }
inline Mask4 operator==(Float4 a, Float4 b) { return {_mm_cmpeq_ps(a.v, b.v)}; }
inline Mask4 operator==(Int4 a, Int4 b) { return {_mm_castsi128_ps(_mm_cmpeq_epi32(a.v, b.v))}; }
inline Mask4 operator>(Int4 a, Int4 b) { return {_mm_castsi128_ps(_mm_cmpgt_epi32(a.v, b.v))}; }
inline Int4 operator&(Int4 a, Int4 b) { return {_mm_and_si128(a.v, b.v)}; }
inline Mask4 operator&(Mask4 a, Mask4 b) { return {_mm_and_ps(a.v, b.v)}; }
inline Mask4 operator|(Mask4 a, Mask4 b) { return {_mm_or_ps(a.v, b.v)}; }
// b where a does not hold: ~a & b
inline Mask4 andNot(Mask4 a, Mask4 b) { return {_mm_andnot_ps(a.v, b.v)}; }
// a mask of one value for every lane
inline Mask4 maskAll(bool on) { return {_mm_castsi128_ps(_mm_set1_epi32(on ? -1 : 0))}; }

// A where the mask holds, else +0
inline Float4 keep(Mask4 m, Float4 a) { return {_mm_and_ps(m.v, a.v)}; }
// A where the mask holds, else B
inline Float4 select(Mask4 m, Float4 a, Float4 b) {
  return {_mm_or_ps(_mm_and_ps(m.v, a.v), _mm_andnot_ps(m.v, b.v))};
}
// the lanes that hold, as bits: lane j is 1 << j
inline unsigned bits(Mask4 m) { return static_cast<unsigned>(_mm_movemask_ps(m.v)); }

#else
struct Float4 {
  float v[4];
};
struct Mask4 {
  uint32_t v[4];
};
struct Int4 {
  int32_t v[4];
};

namespace detail {
template <class R, class A, class F>
inline R lanes(A a, F f) {
  R r;
  for (int j = 0; j < 4; ++j) r.v[j] = f(a.v[j]);
  return r;
}
template <class R, class A, class B, class F>
inline R lanes(A a, B b, F f) {
  R r;
  for (int j = 0; j < 4; ++j) r.v[j] = f(a.v[j], b.v[j]);
  return r;
}
inline uint32_t truth(bool on) { return on ? ~0u : 0u; }
}  // namespace detail

inline Float4 splat(float x) { return {{x, x, x, x}}; }
inline Float4 zero4() { return splat(0.0f); }
inline Float4 load(const float* p) { return {{p[0], p[1], p[2], p[3]}}; }
inline Float4 loadAligned(const float* p) { return load(p); }
inline void storeAligned(float* p, Float4 a) {
  for (int j = 0; j < 4; ++j) p[j] = a.v[j];
}
inline Int4 splatInt(int32_t x) { return {{x, x, x, x}}; }
inline Int4 loadInt(const int32_t* p) { return {{p[0], p[1], p[2], p[3]}}; }
inline Int4 loadIntAligned(const int32_t* p) { return loadInt(p); }
inline void loadColumns(const void* r0, const void* r1, const void* r2, const void* r3,
                        Float4& first, Int4& second) {
  const void* records[4] = {r0, r1, r2, r3};
  for (int j = 0; j < 4; ++j) {
    const auto* words = static_cast<const unsigned char*>(records[j]);
    __builtin_memcpy(&first.v[j], words, 4);
    __builtin_memcpy(&second.v[j], words + 4, 4);
  }
}

inline Float4 operator+(Float4 a, Float4 b) {
  return detail::lanes<Float4>(a, b, [](float x, float y) { return x + y; });
}
inline Float4 operator-(Float4 a, Float4 b) {
  return detail::lanes<Float4>(a, b, [](float x, float y) { return x - y; });
}
inline Float4 operator*(Float4 a, Float4 b) {
  return detail::lanes<Float4>(a, b, [](float x, float y) { return x * y; });
}
inline Float4 operator/(Float4 a, Float4 b) {
  return detail::lanes<Float4>(a, b, [](float x, float y) { return x / y; });
}
inline Float4 sqrt(Float4 a) {
  return detail::lanes<Float4>(a, [](float x) { return std::sqrt(x); });
}
inline Float4 min(Float4 a, Float4 b) {
  return detail::lanes<Float4>(a, b, [](float x, float y) { return x < y ? x : y; });
}
inline float minAcross(Float4 a) {
  const auto least = [](float x, float y) { return x < y ? x : y; };
  return least(least(a.v[0], a.v[2]), least(a.v[1], a.v[3]));
}
inline Float4 max(Float4 a, Float4 b) {
  return detail::lanes<Float4>(a, b, [](float x, float y) { return x > y ? x : y; });
}

inline Mask4 operator<(Float4 a, Float4 b) {
  return detail::lanes<Mask4>(a, b, [](float x, float y) { return detail::truth(x < y); });
}
inline Mask4 operator>(Float4 a, Float4 b) {
  return detail::lanes<Mask4>(a, b, [](float x, float y) { return detail::truth(x > y); });
}
inline Mask4 operator<=(Float4 a, Float4 b) {
  return detail::lanes<Mask4>(a, b, [](float x, float y) { return detail::truth(x <= y); });
}
inline Mask4 operator>=(Float4 a, Float4 b) {
  return detail::lanes<Mask4>(a, b, [](float x, float y) { return detail::truth(x >= y); });
}
inline Mask4 operator==(Float4 a, Float4 b) {
  return detail::lanes<Mask4>(a, b, [](float x, float y) { return detail::truth(x == y); });
}
inline Mask4 operator==(Int4 a, Int4 b) {
  return detail::lanes<Mask4>(a, b, [](int32_t x, int32_t y) { return detail::truth(x == y); });
}
inline Mask4 operator>(Int4 a, Int4 b) {
  return detail::lanes<Mask4>(a, b, [](int32_t x, int32_t y) { return detail::truth(x > y); });
}
inline Int4 operator&(Int4 a, Int4 b) {
  return detail::lanes<Int4>(a, b, [](int32_t x, int32_t y) { return x & y; });
}
inline Mask4 operator&(Mask4 a, Mask4 b) {
  return detail::lanes<Mask4>(a, b, [](uint32_t x, uint32_t y) { return x & y; });
}
inline Mask4 operator|(Mask4 a, Mask4 b) {
  return detail::lanes<Mask4>(a, b, [](uint32_t x, uint32_t y) { return x | y; });
}
inline Mask4 andNot(Mask4 a, Mask4 b) {
  return detail::lanes<Mask4>(a, b, [](uint32_t x, uint32_t y) { return ~x & y; });
}
inline Mask4 maskAll(bool on) {
  const uint32_t t = detail::truth(on);
  return {{t, t, t, t}};
}

inline Float4 keep(Mask4 m, Float4 a) {
  return detail::lanes<Float4>(m, a, [](uint32_t k, float x) {
    return std::bit_cast<float>(k & std::bit_cast<uint32_t>(x));
  });
}
inline Float4 select(Mask4 m, Float4 a, Float4 b) {
  Float4 r;
  for (int j = 0; j < 4; ++j) {
    r.v[j] = std::bit_cast<float>((m.v[j] & std::bit_cast<uint32_t>(a.v[j])) |
                                  (~m.v[j] & std::bit_cast<uint32_t>(b.v[j])));
  }
  return r;
}
inline unsigned bits(Mask4 m) {
  unsigned r = 0;
  for (int j = 0; j < 4; ++j) r |= (m.v[j] >> 31) << j;
  return r;
}
#endif

}  // namespace swarmsim::simd
