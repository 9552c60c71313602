// activation.h — tanh in single precision from our own expm1, identical on every machine and
// C library.
//
// The network computes in floats (elman_network.h) and needs 18 activations per robot-step;
// libm's tanhf is neither vectorised nor promised to give the same bits everywhere. This one
// is branch-free, written once as a template so that the scalar version (float) and the vector
// versions (GCC/Clang vector extension) perform the same IEEE operations in the same order and
// therefore give the same bits. Error below 2e-7 absolute and 4 ulp relative (tests).
#pragma once

#include <bit>
#include <cstdint>

namespace swarmsim::medea {

// V: float or a vector of floats; Bits: int32_t or the matching vector of int32_t
template <class V, class Bits>
[[gnu::always_inline]] inline void tanhInto(const V& x, V& out) {
  constexpr int32_t kSignBit = INT32_MIN;
  constexpr float kRoundMagic = 0x1.8p23f;  // adding it rounds to the nearest integer
  // |x|, capped at 9, where tanh is 1 to single precision (1 - 3e-8)
  const Bits bits = std::bit_cast<Bits>(x);
  const V magnitude = std::bit_cast<V>(bits & ~kSignBit);
  const V capped = magnitude < 9.0f ? magnitude : V{} + 9.0f;
  // y = -2|x| = n ln2 + r with |r| <= ln2 / 2 (ln 2 split so that n * hi is exact: hi has 15
  // significant bits and n is in [-26, 0])
  const V y = -2.0f * capped;
  const V shifted = y * 1.44269504f + kRoundMagic;
  const V n = shifted - kRoundMagic;
  const V r = (y - n * 0.693145751953125f) - n * 1.42860677e-6f;
  // e^r - 1: Taylor series to degree 7 (error below 2e-8 relative), short chains
  const V r2 = r * r;
  const V c23 = 0.5f + r * (1.0f / 6.0f);
  const V c45 = 1.0f / 24.0f + r * (1.0f / 120.0f);
  const V c67 = 1.0f / 720.0f + r * (1.0f / 5040.0f);
  const V expm1R = r + r2 * (c23 + r2 * (c45 + r2 * c67));
  // e^y - 1 = 2^n (e^r - 1) + (2^n - 1), 2^n written straight into the exponent bits: exact
  // for n = 0, where y is small and 1 - e^y would cancel
  const Bits k = std::bit_cast<Bits>(shifted) - std::bit_cast<int32_t>(kRoundMagic);
  const V scale = std::bit_cast<V>((k + 127) << 23);
  const V expm1Y = scale * expm1R + (scale - 1.0f);
  // tanh |x| = (1 - e^y) / (1 + e^y), then the sign of x (over its magnitude: at x = 0 the
  // quotient is -0)
  const V t = -expm1Y / (2.0f + expm1Y);
  out = std::bit_cast<V>((std::bit_cast<Bits>(t) & ~kSignBit) | (bits & kSignBit));
}

inline float activation(float x) {
  float out;
  tanhInto<float, int32_t>(x, out);
  return out;
}

}  // namespace swarmsim::medea
