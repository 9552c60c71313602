// snapshot_observer.cpp — the world state handed to the renderer.
#include "sim/snapshot_observer.h"

#include <cstdio>

namespace swarmsim {

SnapshotObserver::SnapshotObserver(Simulation& sim, std::filesystem::path folder, int64_t every,
                                   bool rays)
    : sim_(sim),
      folder_(std::move(folder)),
      every_(every),
      rays_(rays),
      renderer_(sim.world().arena(), sim.params().groundImage.empty()
                                         ? sim.params().backgroundImage
                                         : sim.params().groundImage) {}

std::string SnapshotObserver::fileName(int64_t done) {
  char name[32];
  std::snprintf(name, sizeof name, "it_%09lld.png", static_cast<long long>(done));
  return name;
}

void SnapshotObserver::snap(int64_t done) {
  if (done == last_) return;
  last_ = done;
  World& world = sim_.world();
  const WorldParams& p = sim_.params();
  // rays are re-cast for the state being drawn (the step's readings predate the move)
  if (rays_) world.sense(0, p.robotCount);
  positive_.assign(p.tokenTypes, 0);
  for (int t = 0; t < p.tokenTypes; ++t) positive_[t] = world.tokenValueAt(t, done) > 0 ? 1 : 0;
  const RobotArrays& r = world.robots();
  const TokenArrays& k = world.tokens();
  SnapshotScene scene;
  scene.robotX = r.x;
  scene.robotY = r.y;
  scene.robotHeadingDeg = r.headingDeg;
  scene.robotStatus = r.status;
  scene.robotColour = std::span<const uint32_t>(sim_.robotColour(), r.x.size());
  scene.robotRadius = p.robotRadius;
  scene.tokenX = k.x;
  scene.tokenY = k.y;
  scene.tokenType = k.type;
  scene.tokenAlive = k.alive;
  if (world.carrying()) scene.tokenCarrier = k.carrier;
  scene.tokenRadius = p.tokenRadius;
  scene.typePositive = positive_;
  if (rays_) {
    scene.raySpecs = p.rays;
    scene.rayHits = r.hits;
  }
  renderer_.render(scene);
  renderer_.savePng(folder_ / fileName(done));
}

void SnapshotObserver::onStart(WorldView&) { snap(0); }

void SnapshotObserver::onStep(WorldView& world) {
  const int64_t done = world.iteration() + 1;
  if (done % every_ == 0) snap(done);
}

void SnapshotObserver::onEnd(WorldView& world) { snap(world.iteration()); }

}  // namespace swarmsim
