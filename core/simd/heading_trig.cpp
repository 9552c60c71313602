// heading_trig.cpp — cos and sin of headings in degrees: one template, scalar and vector.
#include "simd/heading_trig.h"

#include <bit>
#include <cstdint>
#include <numbers>

#include "simd/avx512_target.h"

// (the 64-byte vectors never cross a function boundary outside this file, so the ABI GCC
// warns about is never used)
#if defined(__GNUC__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

namespace swarmsim {

namespace {

// eight doubles (GCC/Clang vector extension), and the 64-bit integers of their bits
using Oct = double __attribute__((vector_size(64)));
using OctBits = int64_t __attribute__((vector_size(64)));

// V: double or Oct; Bits: int64_t or OctBits. Every step is an IEEE operation on each lane,
// written once, so both instantiations give the same bits.
template <class V, class Bits>
[[gnu::always_inline]] inline void cosSinOf(const V& d, V& c, V& s) {
  constexpr double kRoundMagic = 0x1.8p52;  // adding it rounds to the nearest whole number
  constexpr int64_t kSignBit = INT64_MIN;
  // the quarter turn and the rest (exact: both are multiples of the heading's last bit)
  const V shifted = d * (1.0 / 90.0) + kRoundMagic;
  const V q = shifted - kRoundMagic;
  const V r = d - q * 90.0;
  // cos and sin of the rest, x = r in radians, |x| <= pi / 4 (Taylor to x^16 and x^17)
  const V x = r * (std::numbers::pi / 180.0);
  const V x2 = x * x;
  const V sinX =
      x + x * x2 *
              (-1.0 / 6 +
               x2 * (1.0 / 120 + x2 * (-1.0 / 5040 +
                                       x2 * (1.0 / 362880 +
                                             x2 * (-1.0 / 39916800 +
                                                   x2 * (1.0 / 6227020800 +
                                                         x2 * (-1.0 / 1307674368000 +
                                                               x2 * (1.0 / 355687428096000))))))));
  const V cosX =
      1.0 +
      x2 * (-1.0 / 2 +
            x2 * (1.0 / 24 +
                  x2 * (-1.0 / 720 +
                        x2 * (1.0 / 40320 +
                              x2 * (-1.0 / 3628800 + x2 * (1.0 / 479001600 +
                                                           x2 * (-1.0 / 87178291200 +
                                                                 x2 * (1.0 / 20922789888000))))))));
  // the quarter turn k = q mod 4: odd k swaps cos and sin, k = 1, 2 negate cos, k = 2, 3 sin
  const Bits k = std::bit_cast<Bits>(shifted) & 3;
  const Bits odd = -(k & 1);                                // all ones where k is odd
  const Bits negateCos = -(((k + 1) >> 1) & 1) & kSignBit;  // the sign bit where k is 1 or 2
  const Bits negateSin = -((k >> 1) & 1) & kSignBit;        // the sign bit where k is 2 or 3
  const Bits cosBits = std::bit_cast<Bits>(cosX), sinBits = std::bit_cast<Bits>(sinX);
  const Bits cosPart = (cosBits & ~odd) | (sinBits & odd);
  const Bits sinPart = (sinBits & ~odd) | (cosBits & odd);
  // (+ 0.0 turns a -0 into +0: a heading along an axis has a component of exactly +0)
  c = std::bit_cast<V>(cosPart ^ negateCos) + 0.0;
  s = std::bit_cast<V>(sinPart ^ negateSin) + 0.0;
}

#if defined(SWARMSIM_AVX512_KERNELS)
// eight headings per vector
SWARMSIM_AVX512 void cosSinAvx512(const float* headingDeg, int n, float* c, float* s) {
  int i = 0;
  for (; i + 8 <= n; i += 8) {
    Oct d, cosV, sinV;
    for (int k = 0; k < 8; ++k) d[k] = static_cast<double>(headingDeg[i + k]);
    cosSinOf<Oct, OctBits>(d, cosV, sinV);
    for (int k = 0; k < 8; ++k) {
      c[i + k] = static_cast<float>(cosV[k]);
      s[i + k] = static_cast<float>(sinV[k]);
    }
  }
  for (; i < n; ++i) headingCosSin(headingDeg[i], c[i], s[i]);
}
#endif

}  // namespace

void headingCosSin(float headingDeg, float& c, float& s) {
  double cosD, sinD;
  cosSinOf<double, int64_t>(static_cast<double>(headingDeg), cosD, sinD);
  c = static_cast<float>(cosD);
  s = static_cast<float>(sinD);
}

void headingCosSin(const float* headingDeg, int n, float* c, float* s) {
#if defined(SWARMSIM_AVX512_KERNELS)
  if (avx512Supported()) {
    cosSinAvx512(headingDeg, n, c, s);
    return;
  }
#endif
  for (int i = 0; i < n; ++i) headingCosSin(headingDeg[i], c[i], s[i]);
}

}  // namespace swarmsim
