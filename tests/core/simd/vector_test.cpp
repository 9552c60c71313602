// vector_test.cpp — the folds of vector.h, worked by hand: eight vectors folded at once give
// each one's foldSixteen, to the bit.
#include "simd/vector.h"

#include <gtest/gtest.h>

#include <random>

namespace swarmsim {
namespace {

using simd::Float16;
using simd::Float8;

TEST(Vector, FoldSixteenAddsInHalves) {
  // 2^24, 1 and 1 in lanes 0, 1 and 9: the halves add 1 + 1 first (lane 1), so the sum is
  // 2^24 + 2; added in lane order it would be 2^24 (each + 1 rounds away)
  Float16 p = {};
  p[0] = 0x1p24f;
  p[1] = 1.0f;
  p[9] = 1.0f;
  EXPECT_EQ(simd::foldSixteen(p), 16777218.0f);
}

TEST(Vector, EightFoldedAtOnceEachInHalves) {
  // vector k: 2^24 in lane 0, k in lanes 1 and 9, and -k in lane 15 (lanes 1 + 9 and 7 + 15
  // pair first, then 7 joins 3 and that joins 1: 2k - k): the sum is 2^24 + k, rounded
  Float16 p[8];
  for (int k = 0; k < 8; ++k) {
    p[k] = Float16{};
    p[k][0] = 0x1p24f;
    p[k][1] = static_cast<float>(k);
    p[k][9] = static_cast<float>(k);
    p[k][15] = -static_cast<float>(k);
  }
  Float8 sums;
  simd::foldSixteenEight(p, sums);
  // 2^24 + k: exact for even k, for odd k a tie, rounded to the even 2^24 + 4j
  const float expected[8] = {16777216.0f, 16777216.0f, 16777218.0f, 16777220.0f,
                             16777220.0f, 16777220.0f, 16777222.0f, 16777224.0f};
  for (int k = 0; k < 8; ++k) {
    EXPECT_EQ(sums[k], expected[k]) << "vector " << k;
    EXPECT_EQ(sums[k], simd::foldSixteen(p[k])) << "vector " << k;
  }
}

TEST(Vector, EightFoldedAtOnceMatchFoldSixteenOnRandomValues) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> value(-1e4f, 1e4f);
  for (int round = 0; round < 2000; ++round) {
    Float16 p[8];
    for (auto& v : p) {
      for (int lane = 0; lane < 16; ++lane) v[lane] = value(rng);
    }
    Float8 sums;
    simd::foldSixteenEight(p, sums);
    for (int k = 0; k < 8; ++k) ASSERT_EQ(sums[k], simd::foldSixteen(p[k])) << round << ", " << k;
  }
}

}  // namespace
}  // namespace swarmsim
