// heading_trig_test.cpp — cos and sin of headings in degrees: exact quarter turns, correctly
// rounded floats, and the vector kernel equal to the scalar one to the bit.
#include "simd/heading_trig.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "swarmsim/rng.h"

namespace swarmsim {
namespace {

uint32_t bitsOf(float f) {
  return std::bit_cast<uint32_t>(f);
}

TEST(HeadingTrig, QuarterTurnsAreExactAndNeverMinusZero) {
  // (cos 90 from radians would be 6.1e-17; here it is +0, as are the other axis components)
  const float headings[] = {0, 90, 180, 270, 360, -90, 450};
  const float cosines[] = {1, 0, -1, 0, 1, 0, 0};
  const float sines[] = {0, 1, 0, -1, 0, -1, 1};
  for (int k = 0; k < 7; ++k) {
    float c = 7, s = 7;
    headingCosSin(headings[k], c, s);
    SCOPED_TRACE(headings[k]);
    EXPECT_EQ(bitsOf(c), bitsOf(cosines[k]));
    EXPECT_EQ(bitsOf(s), bitsOf(sines[k]));
  }
}

TEST(HeadingTrig, WorkedAngles) {
  // cos 60 = 0.5 and sin 30 = 0.5 exactly as floats; 45: sqrt(1/2) = 0.70710678118...,
  // whose nearest float is 0.707106769084930419921875; 135 and 225 by symmetry
  float c = 0, s = 0;
  headingCosSin(60, c, s);
  EXPECT_EQ(c, 0.5f);
  EXPECT_EQ(s, std::sqrt(3.0f) / 2.0f);  // 0.866025388240814208984375, the nearest float
  headingCosSin(30, c, s);
  EXPECT_EQ(s, 0.5f);
  headingCosSin(45, c, s);
  EXPECT_EQ(c, 0.707106769084930419921875f);
  EXPECT_EQ(s, 0.707106769084930419921875f);
  headingCosSin(135, c, s);
  EXPECT_EQ(c, -0.707106769084930419921875f);
  EXPECT_EQ(s, 0.707106769084930419921875f);
  headingCosSin(225, c, s);
  EXPECT_EQ(c, -0.707106769084930419921875f);
  EXPECT_EQ(s, -0.707106769084930419921875f);
}

TEST(HeadingTrig, CorrectlyRoundedAgainstLongDouble) {
  // random headings over [0, 360) and beyond: every float is the nearest float of the exact
  // value (long double as the reference) or, at a near-tie, its neighbour
  Rng rng(5);
  int exact = 0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    const float h = static_cast<float>(rng.uniform(-720.0, 1080.0));
    float c = 0, s = 0;
    headingCosSin(h, c, s);
    const long double a =
        static_cast<long double>(h) * 3.14159265358979323846264338327950288L / 180;
    const float rc = static_cast<float>(std::cos(a)), rs = static_cast<float>(std::sin(a));
    EXPECT_LE(std::abs(static_cast<int64_t>(bitsOf(c)) - static_cast<int64_t>(bitsOf(rc))), 1) << h;
    EXPECT_LE(std::abs(static_cast<int64_t>(bitsOf(s)) - static_cast<int64_t>(bitsOf(rs))), 1) << h;
    if (c == rc && s == rs) ++exact;
  }
  EXPECT_GE(exact, n - 20);
}

TEST(HeadingTrig, ManyAtOnceEqualOneByOne) {
  // the batch (the AVX-512 kernel where the processor has it) for counts that do and do not
  // fill whole vectors, against the scalar function, to the bit
  Rng rng(9);
  for (const int n : {0, 1, 7, 8, 9, 100, 257}) {
    std::vector<float> h(static_cast<size_t>(n)), c(h.size()), s(h.size());
    for (int i = 0; i < n; ++i) {
      h[static_cast<size_t>(i)] =
          i % 5 == 0 ? static_cast<float>(90 * (i % 9)) : static_cast<float>(rng.uniform(0, 360));
    }
    headingCosSin(h.data(), n, c.data(), s.data());
    for (int i = 0; i < n; ++i) {
      float c1 = 0, s1 = 0;
      headingCosSin(h[static_cast<size_t>(i)], c1, s1);
      EXPECT_EQ(bitsOf(c[static_cast<size_t>(i)]), bitsOf(c1)) << h[static_cast<size_t>(i)];
      EXPECT_EQ(bitsOf(s[static_cast<size_t>(i)]), bitsOf(s1)) << h[static_cast<size_t>(i)];
    }
  }
}

}  // namespace
}  // namespace swarmsim
