// inbox_test.cpp — one entry per genome id (or per sender), in order of first arrival; hints
// never misdirect.
#include "inbox.h"

#include <gtest/gtest.h>

#include <memory>
#include <utility>
#include <vector>

#include "swarmsim/rng.h"

namespace swarmsim::medea {
namespace {

GenomePtr genomeWithId(uint64_t id) {
  auto genome = std::make_shared<Genome>();
  genome->id = id;
  return genome;
}

// the inbox written the plain way: a scan of every entry on every offer
struct PlainInbox {
  std::vector<uint64_t> ids;
  std::vector<double> rf;
  bool offer(uint64_t id, double value, uint64_t own) {
    if (id == own) return false;
    for (size_t e = 0; e < ids.size(); ++e) {
      if (ids[e] == id) {
        rf[e] = value;
        return false;
      }
    }
    ids.push_back(id);
    rf.push_back(value);
    return true;
  }
};

// two ids of the given robot whose hint slots are the same
std::pair<uint64_t, uint64_t> collidingIds(int robot) {
  const uint64_t first = genomeId(robot, 0);
  for (uint64_t life = 1;; ++life) {
    const uint64_t other = genomeId(robot, life);
    if (Inbox::hintSlot(other) == Inbox::hintSlot(first)) return {first, other};
  }
}

TEST(Inbox, RepeatsUpdateTheRfAndTheOwnGenomeIsIgnored) {
  Inbox inbox;
  const GenomePtr a = genomeWithId(genomeId(1, 0)), b = genomeWithId(genomeId(2, 0));
  EXPECT_TRUE(inbox.offer(a, 0.5, genomeId(0, 0)));
  EXPECT_TRUE(inbox.offer(b, -1.0, genomeId(0, 0)));
  EXPECT_FALSE(inbox.offer(a, 2.0, genomeId(0, 0)));
  EXPECT_FALSE(inbox.offer(b, 3.0, genomeId(2, 0)));  // b is this robot's own genome now
  ASSERT_EQ(inbox.size(), 2u);
  EXPECT_EQ(inbox.genome(0), a);
  EXPECT_EQ(inbox.genome(1), b);
  EXPECT_EQ(inbox.rf()[0], 2.0);
  EXPECT_EQ(inbox.rf()[1], -1.0);
}

TEST(Inbox, IdsSharingAHintSlotKeepTheirOwnEntries) {
  const auto [first, second] = collidingIds(3);
  Inbox inbox;
  const GenomePtr a = genomeWithId(first), b = genomeWithId(second);
  EXPECT_TRUE(inbox.offer(a, 1.0, ~uint64_t{0}));
  EXPECT_TRUE(inbox.offer(b, 2.0, ~uint64_t{0}));
  // each repeat finds its own entry, whichever the hint points at
  for (int round = 0; round < 3; ++round) {
    EXPECT_FALSE(inbox.offer(a, 10.0 + round, ~uint64_t{0}));
    EXPECT_FALSE(inbox.offer(b, 20.0 + round, ~uint64_t{0}));
  }
  ASSERT_EQ(inbox.size(), 2u);
  EXPECT_EQ(inbox.rf()[0], 12.0);
  EXPECT_EQ(inbox.rf()[1], 22.0);
}

TEST(Inbox, HintsFromBeforeAClearDoNotMisdirect) {
  Inbox inbox;
  const GenomePtr a = genomeWithId(genomeId(1, 0)), b = genomeWithId(genomeId(2, 0));
  inbox.offer(a, 1.0, ~uint64_t{0});
  inbox.offer(b, 2.0, ~uint64_t{0});
  inbox.clear();
  EXPECT_TRUE(inbox.empty());
  // b's hint points at entry 1, past the end, then at a's genome
  EXPECT_TRUE(inbox.offer(b, 3.0, ~uint64_t{0}));
  EXPECT_TRUE(inbox.offer(a, 4.0, ~uint64_t{0}));
  EXPECT_FALSE(inbox.offer(b, 5.0, ~uint64_t{0}));
  ASSERT_EQ(inbox.size(), 2u);
  EXPECT_EQ(inbox.genome(0), b);
  EXPECT_EQ(inbox.rf()[0], 5.0);
  EXPECT_EQ(inbox.rf()[1], 4.0);
}

TEST(Inbox, MatchesThePlainScanOnRandomOffers) {
  // a few senders, each moving on to new lives, with clears and changing own ids: the same
  // entries, in the same order, with the same rf
  Rng rng(41);
  std::vector<GenomePtr> genomes;
  for (int robot = 0; robot < 12; ++robot) {
    for (uint64_t life = 0; life < 8; ++life)
      genomes.push_back(genomeWithId(genomeId(robot, life)));
  }
  Inbox inbox;
  PlainInbox plain;
  for (int step = 0; step < 20000; ++step) {
    if (rng.below(500) == 0) {
      inbox.clear();
      plain = PlainInbox{};
    }
    const GenomePtr& genome = genomes[rng.below(genomes.size())];
    const uint64_t own = genomes[rng.below(genomes.size())]->id;
    const double rf = rng.uniform(-2.0, 2.0);
    ASSERT_EQ(inbox.offer(genome, rf, own), plain.offer(genome->id, rf, own)) << "step " << step;
    ASSERT_EQ(inbox.size(), plain.ids.size());
  }
  for (size_t e = 0; e < inbox.size(); ++e) {
    EXPECT_EQ(inbox.genome(e)->id, plain.ids[e]);
    EXPECT_EQ(inbox.rf()[e], plain.rf[e]);
  }
}

TEST(Inbox, BySenderASendersNewGenomeReplacesItsEntry) {
  // gInboxKey = sender: robot 5 sends its life-0 genome, then again, then its life-1 genome
  Inbox inbox;
  const uint64_t own = genomeId(0, 0);
  const GenomePtr first = genomeWithId(genomeId(5, 0)), next = genomeWithId(genomeId(5, 1));
  const GenomePtr seven = genomeWithId(genomeId(7, 0));
  EXPECT_TRUE(inbox.offerFromSender(first, 0.5, own, 5));
  EXPECT_TRUE(inbox.offerFromSender(seven, -1.0, own, 7));
  EXPECT_FALSE(inbox.offerFromSender(first, 0.7, own, 5));  // the same genome: only the rf
  EXPECT_EQ(inbox.rf()[0], 0.7);
  EXPECT_TRUE(inbox.offerFromSender(next, 0.9, own, 5));  // new genome: stored, in place
  ASSERT_EQ(inbox.size(), 2u);
  EXPECT_EQ(inbox.genome(0), next);
  EXPECT_EQ(inbox.rf()[0], 0.9);
  EXPECT_EQ(inbox.genome(1), seven);
  // by genome the same offers keep both of robot 5's genomes
  Inbox byGenome;
  byGenome.offer(first, 0.5, own);
  byGenome.offer(seven, -1.0, own);
  byGenome.offer(next, 0.9, own);
  EXPECT_EQ(byGenome.size(), 3u);
  // the receiver's own genome is refused either way
  EXPECT_FALSE(inbox.offerFromSender(genomeWithId(own), 1.0, own, 9));
  EXPECT_EQ(inbox.size(), 2u);
}

}  // namespace
}  // namespace swarmsim::medea
