// float4_test.cpp — Float4's lane functions, worked by hand; in the scalar build the same
// tests check the plain loops.
#include "simd/float4.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <limits>

namespace swarmsim {
namespace {

using simd::Float4;

Float4 four(float a, float b, float c, float d) {
  alignas(16) const float v[4] = {a, b, c, d};
  return simd::loadAligned(v);
}

void expectLanes(Float4 got, float a, float b, float c, float d) {
  alignas(16) float v[4];
  simd::storeAligned(v, got);
  EXPECT_EQ(v[0], a);
  EXPECT_EQ(v[1], b);
  EXPECT_EQ(v[2], c);
  EXPECT_EQ(v[3], d);
}

TEST(Float4, ComparisonsAreLaneByLaneAndFalseForNaN) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const Float4 a = four(1, 2, 3, nan), b = four(2, 2, 2, 2);
  EXPECT_EQ(simd::bits(a <= b), 0b0011u);
  EXPECT_EQ(simd::bits(a >= b), 0b0110u);
  EXPECT_EQ(simd::bits(a == b), 0b0010u);
  EXPECT_EQ(simd::bits(a < b), 0b0001u);
  // ~a & b
  EXPECT_EQ(simd::bits(simd::andNot(a <= b, a >= b)), 0b0100u);
}

TEST(Float4, SquareRootsAndTheLeastLane) {
  expectLanes(simd::sqrt(four(4, 9, 0, 2.25f)), 2, 3, 0, 1.5f);
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_EQ(simd::minAcross(four(5, 3, 7, inf)), 3.0f);
  EXPECT_EQ(simd::minAcross(four(inf, inf, inf, -1)), -1.0f);
  // min(a, b) is a < b ? a : b: of +0 and -0 the second, in the pairing (a0, a2), (a1, a3),
  // then the two: min(min(+0, -0), min(+0, +0)) = min(-0, +0) = +0
  EXPECT_EQ(std::bit_cast<uint32_t>(simd::minAcross(four(0.0f, 0.0f, -0.0f, 0.0f))), 0u);
  EXPECT_EQ(std::bit_cast<uint32_t>(simd::minAcross(four(0.0f, -0.0f, 0.0f, 0.0f))),
            std::bit_cast<uint32_t>(0.0f));
}

TEST(Float4, AlignedIntegerLoads) {
  alignas(16) const int32_t v[4] = {7, -1, 7, 3};
  EXPECT_EQ(simd::bits(simd::loadIntAligned(v) == simd::splatInt(7)), 0b0101u);
}

}  // namespace
}  // namespace swarmsim
