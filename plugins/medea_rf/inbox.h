// inbox.h — a robot's list of received genomes (MODEL.md §7.3).
//
// One entry per distinct sender genome, identified by its unique id (never by comparing
// genes); a repeat only updates the stored rf to the newest value; the robot's own genome is
// never stored. Entries stay in the order they first arrived. With gInboxKey = sender an
// entry is a sender robot's instead, its genome replaced when that robot sends a new one.
//
// Nearly every offer repeats a genome already held (a neighbour offers its genome every step),
// so a small table of hints, indexed by a hash of the id, remembers which entry last held an
// id of that hash. A hint is only a guess, checked against the entry; when it misses, the
// entries are scanned as before. Hints never change which entry an offer reaches.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "genome.h"

namespace swarmsim::medea {

class Inbox {
 public:
  // stores GENOME with RF and returns true, or updates the rf of the entry already holding it
  // (or ignores the robot's own genome, id OWN) and returns false (gInboxKey = genome)
  bool offer(const GenomePtr& genome, double rf, uint64_t own) {
    return offerKeyed<false>(genome, genome->id, rf, own, genome->id);
  }
  // the same, ID being GENOME's id (a caller that knows it spares the read of the genome)
  bool offer(const GenomePtr& genome, uint64_t id, double rf, uint64_t own) {
    return offerKeyed<false>(genome, id, rf, own, id);
  }
  // gInboxKey = sender: one entry per SENDER robot, as Roborobo's mEDEA keeps them. A sender's
  // new genome replaces its entry in place (stored: true); its genome again only updates the rf
  bool offerFromSender(const GenomePtr& genome, double rf, uint64_t own, uint64_t sender) {
    return offerKeyed<true>(genome, genome->id, rf, own, sender);
  }
  bool offerFromSender(const GenomePtr& genome, uint64_t id, double rf, uint64_t own,
                       uint64_t sender) {
    return offerKeyed<true>(genome, id, rf, own, sender);
  }
  // empties the list (stale hints are harmless: each is checked before use)
  void clear() {
    ids_.clear();
    rf_.clear();
    genomes_.clear();
  }
  bool empty() const { return ids_.empty(); }
  size_t size() const { return ids_.size(); }
  std::span<const double> rf() const { return rf_; }
  const GenomePtr& genome(size_t entry) const { return genomes_[entry]; }

  // the lines an offer reads, asked for ahead of it (a large swarm's exchange, whose inboxes
  // do not stay in cache between steps): the hints and the lists' heads (the Inbox itself),
  // then, once those are in, the entry an offer of KEY is hinted at
  void prefetchSelf() const {
    __builtin_prefetch(hints_.data());
    __builtin_prefetch(&ids_);
  }
  void prefetchEntry(uint64_t key) const {
    const size_t hint = hints_[hintSlot(key)];
    if (hint >= ids_.size()) return;
    __builtin_prefetch(ids_.data() + hint);
    __builtin_prefetch(rf_.data() + hint, 1);
  }

  static constexpr int kHintBits = 6;
  // a hint names entries 0..254; 255 names 255 and every later one (which then are scanned
  // for): a byte, so the 64 hints are one cache line
  static constexpr size_t kLastHint = 255;
  // the hint slot of genome ID: the top bits of a multiplicative hash (ids differ in the
  // robot, high bits, and the life, low bits; the product mixes both into the top)
  static size_t hintSlot(uint64_t id) {
    return static_cast<size_t>((id * 0x9E3779B97F4A7C15ull) >> (64 - kHintBits));
  }

 private:
  // the entry keyed KEY (the genome id, or with BYSENDER the sender) takes GENOME (of id ID)
  // and RF
  template <bool kBySender>
  bool offerKeyed(const GenomePtr& genome, uint64_t id, double rf, uint64_t own, uint64_t key) {
    if (id == own) return false;
    // the hinted entry first (a stale hint points past the end or at another key)
    uint8_t& hint = hints_[hintSlot(key)];
    if (hint < ids_.size() && ids_[hint] == key) return update<kBySender>(hint, genome, id, rf);
    // else every entry; the hint now points at the one found, or at the new one
    for (size_t e = 0; e < ids_.size(); ++e) {
      if (ids_[e] == key) {
        hint = hintOf(e);
        return update<kBySender>(e, genome, id, rf);
      }
    }
    hint = hintOf(ids_.size());
    ids_.push_back(key);
    rf_.push_back(rf);
    genomes_.push_back(genome);
    return true;
  }
  static uint8_t hintOf(size_t entry) {
    return static_cast<uint8_t>(entry < kLastHint ? entry : kLastHint);
  }
  // ENTRY, of the same key, takes RF, and GENOME (of id ID) when it is another one (only by
  // sender)
  template <bool kBySender>
  bool update(size_t entry, const GenomePtr& genome, uint64_t id, double rf) {
    rf_[entry] = rf;
    if (!kBySender || genomes_[entry]->id == id) return false;
    genomes_[entry] = genome;
    return true;
  }

  // (the hints first, on a line of their own, the lists' heads on the next)
  alignas(64) std::array<uint8_t, size_t{1} << kHintBits> hints_{};  // entries, maybe stale
  std::vector<uint64_t> ids_;  // entry keys, searched on every receipt: kept apart, contiguous
  std::vector<double> rf_;
  std::vector<GenomePtr> genomes_;
};

}  // namespace swarmsim::medea
