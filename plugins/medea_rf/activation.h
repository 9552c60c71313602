// activation.h — tanh in single precision, identical on every machine and C library.
//
// The network computes in floats (elman_network.h) and needs 18 activations per robot-step;
// libm's tanhf is neither vectorised nor promised to give the same bits everywhere. This one
// is a rational function, branch-free, written once as a template so that the scalar version
// (float) and the vector versions (GCC/Clang vector extension) perform the same IEEE operations
// in the same order and therefore give the same bits. Error below 4.1e-7 absolute and 7 ulps
// relative, never beyond +-1 (tests: every float of [0.5, 9.5], a sweep elsewhere).
//
// tanh x = x P(x^2) / Q(x^2) on |x| < 7.84 (P of degree 5, Q of degree 3: a minimax fit of the
// relative error on [0, 9], 6e-8 in exact arithmetic, rounded to float; tools/fit_tanh.py
// derives them); from 7.84 on, 1 (tanh is 1 - 3.1e-7 there). Against the exp-based form (range
// reduction, a polynomial, 2^n, a quotient) it is half the chain of dependent operations.
#pragma once

#include <bit>
#include <cstdint>

namespace swarmsim::medea {

// V: float or a vector of floats; Bits: int32_t or the matching vector of int32_t
template <class V, class Bits>
[[gnu::always_inline]] inline void tanhInto(const V& x, V& out) {
  constexpr int32_t kSignBit = INT32_MIN;
  // from kEnd on, 1 (the quotient would pass 1 a little beyond it)
  constexpr float kOne = 1.0f, kEnd = 7.84f;
  // the numerator's and the denominator's coefficients (of x^2k; both start at 1)
  constexpr float p1 = 0x1.0895f0p-3f, p2 = 0x1.7ed458p-9f, p3 = 0x1.36f636p-17f;
  constexpr float p4 = -0x1.b72114p-27f, p5 = 0x1.412560p-36f;
  constexpr float q1 = 0x1.d9a02cp-2f, q2 = 0x1.8555dep-6f, q3 = 0x1.de5c08p-13f;
  // |x|, capped at the end
  const Bits bits = std::bit_cast<Bits>(x);
  const V magnitude = std::bit_cast<V>(bits & ~kSignBit);
  const V a = magnitude < kEnd ? magnitude : V{} + kEnd;
  // P and Q in powers of z = x^2 by Estrin's scheme (short chains)
  const V z = a * a;
  const V z2 = z * z;
  const V z4 = z2 * z2;
  const V p = (kOne + p1 * z) + z2 * (p2 + p3 * z) + z4 * (p4 + p5 * z);
  const V q = (kOne + q1 * z) + z2 * (q2 + q3 * z);
  const V t = (a * p) / q;
  // 1 from the end on (below it the quotient never exceeds 1: every float checked); then the
  // sign of x
  const V capped = magnitude < kEnd ? t : V{} + kOne;
  out = std::bit_cast<V>(std::bit_cast<Bits>(capped) | (bits & kSignBit));
}

inline float activation(float x) {
  float out;
  tanhInto<float, int32_t>(x, out);
  return out;
}

}  // namespace swarmsim::medea
