// ray_inputs.cpp — the network's inputs from a robot's readings: ray by ray, and eight at once.
#include "ray_inputs.h"

#include <bit>
#include <cstdint>

#include "simd/vector.h"

namespace swarmsim::medea {

namespace {

// A if C else B, by the bits (compilers turn a ?: on floats into a branch here)
inline float select(bool c, float a, float b) {
  const uint32_t mask = uint32_t{0} - static_cast<uint32_t>(c);
  return std::bit_cast<float>((std::bit_cast<uint32_t>(a) & mask) |
                              (std::bit_cast<uint32_t>(b) & ~mask));
}

using Sixteen = simd::Float16;
using SixteenBits = simd::Int16;

}  // namespace

void rayInputs(const RayHit* hits, int rays, const double* multiplier, float perRange,
               float* inputs) {
  // (the same values as selects, without a branch on what each ray hit, which is a coin flip
  // for the branch predictor; a ray off a token reads type 0's slot)
  for (int r = 0; r < rays; ++r) {
    const RayHit& hit = hits[r];
    const float quotient = hit.distance * perRange;
    const float ratio = select(quotient < 1.0f, quotient, 1.0f);  // std::min(1.0f, quotient)
    const bool token = hit.kind == HitKind::Token;
    const float seen = static_cast<float>(multiplier[hit.type & -static_cast<int32_t>(token)]);
    inputs[2 * r] = select(hit.kind == HitKind::Nothing, 1.0f, ratio);
    inputs[2 * r + 1] = select(token, seen, 0.0f);
  }
}

// (the readings read as two vectors of four, each word spread to its ray's two lanes; built
// for AVX-512 and the baseline, picked when the plugin loads)
SWARMSIM_CLONES_AVX512 void eightRayInputs(
    const RayHit* __restrict hits, const double* __restrict multiplier, int types, float perRange,
    float* __restrict inputs) {
  SixteenBits first, second;
  __builtin_memcpy(&first, hits, sizeof first);
  __builtin_memcpy(&second, hits + 4, sizeof second);
  // each reading's words in both of its lanes: the distance, the kind, the type
  SixteenBits distanceBits, kindWord, type;
  simd::spreadWord<0>(first, second, distanceBits);
  simd::spreadWord<1>(first, second, kindWord);
  simd::spreadWord<2>(first, second, type);
  const Sixteen distance = __builtin_bit_cast(Sixteen, distanceBits);
  const SixteenBits kind = kindWord & 0xFF;
  // the multiplier of each ray's type, as float bits, chosen by comparisons (GCC's variable
  // shuffle has no clang equivalent); a ray off a token gets 0
  const SixteenBits isToken = kind == static_cast<int32_t>(HitKind::Token);
  SixteenBits seen{};
  for (int t = 0; t < types; ++t) {
    const SixteenBits value =
        SixteenBits{} + __builtin_bit_cast(int32_t, static_cast<float>(multiplier[t]));
    seen |= value & (type == t);
  }
  seen &= isToken;
  // proximity: distance / range, at most 1, 1 for nothing, in integer and bit operations (the
  // quotient is >= 0, whose bits order as the floats do; GCC made sixteen scalar compares of
  // a select on "<", float or integer)
  const SixteenBits quotient = __builtin_bit_cast(SixteenBits, distance * perRange);
  const SixteenBits one = SixteenBits{} + __builtin_bit_cast(int32_t, 1.0f);
  const SixteenBits over = quotient - one;
  const SixteenBits ratio = one + (over & (over >> 31));  // min(quotient, one)
  const SixteenBits nothing = kind == static_cast<int32_t>(HitKind::Nothing);
  const SixteenBits proximity = (one & nothing) | (ratio & ~nothing);
  const SixteenBits odd = {0, -1, 0, -1, 0, -1, 0, -1, 0, -1, 0, -1, 0, -1, 0, -1};
  const SixteenBits values = (seen & odd) | (proximity & ~odd);
  __builtin_memcpy(inputs, &values, sizeof values);
}

}  // namespace swarmsim::medea
