#include "swarmsim/rng.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using swarmsim::Rng;
using swarmsim::StreamKind;

TEST(Rng, SameSeedSameStream) {
  Rng a(42), b(42);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.next(), b.next());
}

TEST(Rng, StreamsDifferByKindAndIndex) {
  std::set<uint64_t> firsts;
  for (uint64_t i = 0; i < 100; ++i) {
    firsts.insert(Rng::stream(7, StreamKind::Robot, i).next());
    firsts.insert(Rng::stream(7, StreamKind::TokenPlacement, i).next());
  }
  EXPECT_EQ(firsts.size(), 200u);
  EXPECT_NE(Rng::stream(7, StreamKind::Robot, 0).next(), Rng::stream(8, StreamKind::Robot, 0).next());
}

TEST(Rng, KnownFirstValuesPinTheGenerator) {
  // splitmix64 of seed 0 gives 0xE220A8397B1DCDAF as its first output (Vigna's reference)
  uint64_t s = 0;
  EXPECT_EQ(swarmsim::splitmix64(s), 0xE220A8397B1DCDAFull);
}

TEST(Rng, UniformAndBelowStayInRange) {
  Rng r(1);
  double sum = 0;
  for (int i = 0; i < 100000; ++i) {
    double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    ASSERT_LT(r.below(7), 7u);
  }
  EXPECT_NEAR(sum / 100000, 0.5, 0.01);
}

TEST(Rng, NormalHasUnitVariance) {
  Rng r(3);
  double s = 0, s2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    double z = r.normal();
    s += z;
    s2 += z * z;
  }
  EXPECT_NEAR(s / n, 0.0, 0.01);
  EXPECT_NEAR(s2 / n, 1.0, 0.02);
}

TEST(Rng, NormalPairIsNormalsFirstValueAndAnIndependentSecond) {
  // the first of a pair is what normal() gives from the same state, the second is a normal of
  // its own, uncorrelated with the first
  Rng a(5), b(5);
  double s = 0, s2 = 0, cross = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    double first = 0, second = 0;
    a.normalPair(first, second);
    ASSERT_EQ(first, b.normal());
    s += second;
    s2 += second * second;
    cross += first * second;
  }
  EXPECT_NEAR(s / n, 0.0, 0.01);
  EXPECT_NEAR(s2 / n, 1.0, 0.02);
  EXPECT_NEAR(cross / n, 0.0, 0.01);
}
