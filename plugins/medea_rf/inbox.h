// inbox.h — a robot's list of received genomes (SPEC 6.3).
//
// One entry per distinct sender genome, identified by its unique id (never by comparing
// genes); a repeat only updates the stored rf to the newest value; the robot's own genome is
// never stored. Entries stay in the order they first arrived.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "genome.h"

namespace swarmsim::medea {

class Inbox {
 public:
  // stores GENOME with RF and returns true, or updates the rf of the entry already holding it
  // (or ignores the robot's own genome, id OWN) and returns false
  bool offer(const GenomePtr& genome, double rf, uint64_t own) {
    if (genome->id == own) return false;
    for (size_t e = 0; e < ids_.size(); ++e) {
      if (ids_[e] == genome->id) {
        rf_[e] = rf;
        return false;
      }
    }
    ids_.push_back(genome->id);
    rf_.push_back(rf);
    genomes_.push_back(genome);
    return true;
  }
  void clear() {
    ids_.clear();
    rf_.clear();
    genomes_.clear();
  }
  bool empty() const { return ids_.empty(); }
  size_t size() const { return ids_.size(); }
  std::span<const double> rf() const { return rf_; }
  const GenomePtr& genome(size_t entry) const { return genomes_[entry]; }

 private:
  std::vector<uint64_t> ids_;  // searched on every receipt: kept apart, contiguous
  std::vector<double> rf_;
  std::vector<GenomePtr> genomes_;
};

}  // namespace swarmsim::medea
