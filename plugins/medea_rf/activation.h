// activation.h — tanh from our own exp, identical on every machine and C library.
//
// libm's tanh costs ~16 ns here and is not vectorised; the network needs 18 per robot-step.
// This one is branch-free, written once as a template so the scalar version (double) and the
// vector version (four lanes, GCC/Clang vector extension) perform the same IEEE operations in
// the same order and therefore give the same bits. Absolute error below 1e-15.
#pragma once

#include <bit>
#include <cstdint>

namespace swarmsim::medea {

// V: double or a vector of doubles; Bits: int64_t or the matching vector of int64_t
template <class V, class Bits>
[[gnu::always_inline]] inline void tanhInto(const V& x, V& out) {
  constexpr int64_t kSignBit = INT64_MIN;
  constexpr double kRoundMagic = 0x1.8p52;  // adding it rounds to the nearest integer
  // |x|, capped at 22 where tanh is 1 to double precision
  const Bits bits = std::bit_cast<Bits>(x);
  const V magnitude = std::bit_cast<V>(bits & ~kSignBit);
  const V capped = magnitude < 22.0 ? magnitude : V{} + 22.0;
  // e = e^y, y = -2|x| = n ln2 + r with |r| <= ln2 / 2 (ln 2 split so n * hi is exact)
  const V y = -2.0 * capped;
  const V shifted = y * 1.4426950408889634 + kRoundMagic;
  const V n = shifted - kRoundMagic;
  const V r = (y - n * 6.93147180369123816490e-01) - n * 1.90821492927058770002e-10;
  // e^r: Taylor series to degree 13 (error below 2e-16) by Estrin's scheme (short chains)
  const V r2 = r * r;
  const V r4 = r2 * r2;
  const V r8 = r4 * r4;
  const V c01 = 1.0 + r;
  const V c23 = 0.5 + r * (1.0 / 6.0);
  const V c45 = 1.0 / 24.0 + r * (1.0 / 120.0);
  const V c67 = 1.0 / 720.0 + r * (1.0 / 5040.0);
  const V c89 = 1.0 / 40320.0 + r * (1.0 / 362880.0);
  const V c1011 = 1.0 / 3628800.0 + r * (1.0 / 39916800.0);
  const V c1213 = 1.0 / 479001600.0 + r * (1.0 / 6227020800.0);
  const V low = (c01 + c23 * r2) + (c45 + c67 * r2) * r4;
  const V high = (c89 + c1011 * r2) + c1213 * r4;
  const V expR = low + high * r8;
  // 2^n written straight into the exponent bits (n is in [-64, 0])
  const Bits k = std::bit_cast<Bits>(shifted) - std::bit_cast<int64_t>(kRoundMagic);
  const V e = expR * std::bit_cast<V>((k + 1023) << 52);
  // tanh |x| = (1 - e) / (1 + e), then the sign of x
  const V t = (1.0 - e) / (1.0 + e);
  out = std::bit_cast<V>(std::bit_cast<Bits>(t) | (bits & kSignBit));
}

inline double activation(double x) {
  double out;
  tanhInto<double, int64_t>(x, out);
  return out;
}

}  // namespace swarmsim::medea
