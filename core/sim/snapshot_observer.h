// snapshot_observer.h — writes snapshots/it_<iteration>.png: the first state, every N
// iterations, and the last.
#pragma once

#include <filesystem>
#include <vector>

#include "render/snapshot_renderer.h"
#include "sim/simulation.h"

namespace swarmsim {

class SnapshotObserver final : public Observer {
 public:
  SnapshotObserver(Simulation& sim, std::filesystem::path folder, int64_t every, bool rays);

  void onStart(WorldView& world) override;
  void onStep(WorldView& world) override;
  void onEnd(WorldView& world) override;

  // the file for the state after DONE iterations
  static std::string fileName(int64_t done);

 private:
  void snap(int64_t done);

  Simulation& sim_;
  std::filesystem::path folder_;
  int64_t every_;
  bool rays_;
  int64_t last_ = -1;
  SnapshotRenderer renderer_;
  std::vector<uint8_t> positive_;
};

}  // namespace swarmsim
