// close_pairs_test.cpp — the close-pair list holds every pair that can touch while the robots
// stay within the skin of where it was made, and is made again as soon as one strays.
#include "spatial/close_pairs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <utility>
#include <vector>

#include "swarmsim/rng.h"

namespace swarmsim {
namespace {

// the pairs i < j of the list, and robot by robot its partners, agree with each other
void expectConsistent(const ClosePairs& list, int n) {
  std::set<std::pair<int, int>> fromPairs, fromPartners;
  for (const ClosePairs::Pair& p : list.pairs()) {
    ASSERT_LT(p.i, p.j);
    fromPairs.insert({p.i, p.j});
  }
  for (int i = 0; i < n; ++i) {
    const auto partners = list.partners(i);
    ASSERT_TRUE(std::is_sorted(partners.begin(), partners.end())) << "robot " << i;
    for (const int32_t j : partners) {
      ASSERT_NE(j, i);
      fromPartners.insert({std::min(i, j), std::max(i, j)});
    }
  }
  EXPECT_EQ(fromPairs, fromPartners);
}

TEST(ClosePairs, ListsPairsWithinReachAndTwiceTheSkinAndAPixel) {
  // reach 32, skin 10: listed up to 32 + 20 + 1 = 53 px, edge included
  ClosePairs list(32, 10);
  const std::vector<float> x = {0, 53, 53.01f, 200, 200}, y = {0, 0, 0, 0, 0};
  EXPECT_TRUE(list.update(x.data(), y.data(), x.data(), y.data(), 5));
  std::vector<std::pair<int, int>> pairs;
  for (const ClosePairs::Pair& p : list.pairs()) pairs.push_back({p.i, p.j});
  // (0, 1) at 53 exactly; (0, 2) beyond; (1, 2) 0.01 apart; (3, 4) on one spot
  EXPECT_EQ(pairs, (std::vector<std::pair<int, int>>{{0, 1}, {1, 2}, {3, 4}}));
  EXPECT_EQ(std::vector<int32_t>(list.partners(1).begin(), list.partners(1).end()),
            (std::vector<int32_t>{0, 2}));
  expectConsistent(list, 5);
  // nobody moved: the list is kept
  EXPECT_FALSE(list.update(x.data(), y.data(), x.data(), y.data(), 5));
}

TEST(ClosePairs, ALargeSwarmListsThePairsOfBruteForce) {
  // 3,000 robots (over kPairwiseRobots: made through cells) in a 4000 px box, a tenth of them
  // crowded into 150 px and some on one spot: exactly the pairs within 53 px (edge included,
  // dx = x[j] - x[i] as robotsWithinAll computes it), in ascending order
  const int n = 3000;
  ClosePairs list(32, 10);
  Rng rng(12);
  std::vector<float> x(n), y(n);
  for (int i = 0; i < n; ++i) {
    const bool crowd = i % 10 == 0;
    x[i] = static_cast<float>((crowd ? 1000 : 0) + rng.uniform() * (crowd ? 150 : 4000));
    y[i] = i % 97 == 0 ? 2000.0f : static_cast<float>((crowd ? 1000 : 0) + rng.uniform() * (crowd ? 150 : 4000));
  }
  x[7] = x[8] + 53;  // a pair at exactly the listed distance
  y[7] = y[8];
  ASSERT_TRUE(list.update(x.data(), y.data(), x.data(), y.data(), n));
  std::vector<std::pair<int, int>> want, got;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const float dx = x[j] - x[i], dy = y[j] - y[i];
      if (dx * dx + dy * dy <= 53.0f * 53.0f) want.push_back({i, j});
    }
  }
  for (const ClosePairs::Pair& p : list.pairs()) got.push_back({p.i, p.j});
  EXPECT_EQ(got, want);
  EXPECT_GT(want.size(), 5000u);  // the crowd: 300 robots in 150 x 150 px
  expectConsistent(list, n);
}

TEST(ClosePairs, EveryPairThatCanTouchIsListedWhileNobodyStrays) {
  // 60 robots in a 300 px box moving up to 2 px a step at random: at every step every pair
  // closer than the reach, where the robots were or would go, is on the list; the list is
  // made again exactly when a robot's place or proposal left the skin of its anchor
  const float reach = 32, skin = 10;
  ClosePairs list(reach, skin);
  Rng rng(8);
  const int n = 60;
  std::vector<float> x(n), y(n);
  for (int i = 0; i < n; ++i) {
    x[i] = static_cast<float>(rng.uniform(0, 300));
    y[i] = static_cast<float>(rng.uniform(0, 300));
  }
  std::vector<float> anchorX, anchorY;
  int made = 0, kept = 0;
  for (int step = 0; step < 2000; ++step) {
    const std::vector<float> oldX = x, oldY = y;
    for (int i = 0; i < n; ++i) {
      x[i] = std::clamp(x[i] + static_cast<float>(rng.uniform(-1.4, 1.4)), 0.0f, 300.0f);
      y[i] = std::clamp(y[i] + static_cast<float>(rng.uniform(-1.4, 1.4)), 0.0f, 300.0f);
    }
    bool strayed = anchorX.empty();
    for (int i = 0; i < n && !strayed; ++i) {
      for (const auto& [px, py] : {std::pair{x[i], y[i]}, std::pair{oldX[i], oldY[i]}}) {
        const float dx = px - anchorX[i], dy = py - anchorY[i];
        strayed = strayed || dx * dx + dy * dy > skin * skin;
      }
    }
    const bool remade = list.update(x.data(), y.data(), oldX.data(), oldY.data(), n);
    ASSERT_EQ(remade, strayed) << "step " << step;
    if (remade) {
      anchorX = x;
      anchorY = y;
      expectConsistent(list, n);
      ++made;
    } else {
      ++kept;
    }
    std::set<std::pair<int, int>> listed;
    for (const ClosePairs::Pair& p : list.pairs()) listed.insert({p.i, p.j});
    // (any mix of old and new places: a robot that goes back is tested where it was)
    const std::vector<float>* xs[2] = {&oldX, &x};
    const std::vector<float>* ys[2] = {&oldY, &y};
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        for (int a = 0; a < 2; ++a) {
          for (int b = 0; b < 2; ++b) {
            const float dx = (*xs[b])[j] - (*xs[a])[i], dy = (*ys[b])[j] - (*ys[a])[i];
            if (dx * dx + dy * dy < reach * reach) {
              ASSERT_TRUE(listed.count({i, j})) << "step " << step << ": " << i << ", " << j;
            }
          }
        }
      }
    }
  }
  // (robots strayed from time to time, and the list was kept in between)
  EXPECT_GT(made, 50);
  EXPECT_GT(kept, 500);
}

}  // namespace
}  // namespace swarmsim
