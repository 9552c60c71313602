#include "swarmsim/rng.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

using swarmsim::Rng;
using swarmsim::StreamKind;
using swarmsim::ZigguratLayers;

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

TEST(Rng, ZigguratLayersCloseUp) {
  // the 256 layers of Marsaglia and Tsang's constants: the base layer (its rectangle to kRight
  // plus the tail, sqrt(pi/2) erfc(R/sqrt 2)) and every other layer have the same area, and the
  // recurrence from kRight ends at the top of the curve (layer 255 reaches density 1)
  const ZigguratLayers& z = ZigguratLayers::get();
  const double r = ZigguratLayers::kRight, v = ZigguratLayers::kArea;
  const double tail = std::sqrt(std::acos(-1.0) / 2.0) * std::erfc(r / std::sqrt(2.0));
  EXPECT_NEAR(r * std::exp(-0.5 * r * r) + tail, v, 1e-12);
  EXPECT_DOUBLE_EQ(z.edge[0] * z.density[1], v);
  EXPECT_EQ(z.edge[1], r);
  for (int i = 1; i < 256; ++i) {
    ASSERT_GT(z.edge[i], z.edge[i + 1]) << "layer " << i;
    ASSERT_NEAR(z.edge[i] * (z.density[i + 1] - z.density[i]), v, 1e-9) << "layer " << i;
  }
  EXPECT_EQ(z.edge[256], 0.0);
  EXPECT_EQ(z.density[256], 1.0);
  EXPECT_GT(z.edge[255], 0.0);
}

TEST(Rng, ZigguratNormalIsStandardNormal) {
  // a million draws: moments, the tail beyond kRight (drawn by its own path), and a chi-square
  // of 40 bins of [-4, 4) and the two beyond against the normal distribution
  Rng r(11);
  const int n = 1000000;
  const int bins = 40;
  std::vector<int> counts(bins + 2, 0);
  double s = 0, s2 = 0, s4 = 0;
  int tail = 0, beyondFour = 0;
  for (int i = 0; i < n; ++i) {
    const double z = r.zigguratNormal();
    s += z;
    s2 += z * z;
    s4 += z * z * z * z;
    tail += std::fabs(z) > ZigguratLayers::kRight;
    beyondFour += std::fabs(z) > 4.0;
    const int bin = z < -4.0   ? 0
                    : z >= 4.0 ? bins + 1
                               : std::min(bins, 1 + static_cast<int>((z + 4.0) * 5.0));
    ++counts[static_cast<size_t>(bin)];
  }
  EXPECT_NEAR(s / n, 0.0, 0.005);
  EXPECT_NEAR(s2 / n, 1.0, 0.005);
  EXPECT_NEAR(s4 / n, 3.0, 0.03);
  // P(|z| > 3.6542) = erfc(3.6542 / sqrt 2) = 2.58e-4: 258 expected, sd 16
  const double tailExpected = n * std::erfc(ZigguratLayers::kRight / std::sqrt(2.0));
  EXPECT_NEAR(tail, tailExpected, 5 * std::sqrt(tailExpected));
  EXPECT_GT(beyondFour, 30);  // 63 expected
  const auto cdf = [](double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); };
  double chi2 = 0;
  for (int b = 0; b < bins + 2; ++b) {
    const double lo = b == 0 ? -INFINITY : -4.0 + (b - 1) * 0.2;
    const double hi = b == bins + 1 ? INFINITY : -4.0 + b * 0.2;
    const double expected = n * (cdf(hi) - cdf(lo));
    const double off = counts[static_cast<size_t>(b)] - expected;
    chi2 += off * off / expected;
  }
  // 41 degrees of freedom: p = 0.001 at 74.7
  EXPECT_LT(chi2, 80.0);
}

TEST(Rng, ZigguratNormalIsTheStreamsOwn) {
  // the same stream gives the same values
  Rng a(21), b(21);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.zigguratNormal(), b.zigguratNormal());
}
