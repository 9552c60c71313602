// world.cpp — building the initial state: robot and token placement, and the state hash.
#include "world/world.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <string>

#include "simd/float4.h"
#include "simd/heading_trig.h"

namespace swarmsim {

namespace {

// random placement gives up after this many failed tries in a row for one object
constexpr int kPlacementAttemptsPerObject = 20000;
// random sequential packing of discs jams near 55% of the area: above this, refuse at once
constexpr double kMaxRobotAreaFraction = 0.5;
// the cell of the ray-casting grid, in px (callgrind on wander with the 4-wide disc tests,
// instructions and mispredicted branches per robot-step in cast(), 2x300 tokens: 32 px 5,600
// and 55, 48 px 5,000 and 40, 64 px 4,600 and 33, 96 px 4,300 and 32; 2x1150: 64 px 5,000,
// 96 px 5,400; wall time 64 px ~20% faster than the scalar 32 px caster; re-measured with the
// first group of every cell tested unconditionally: 32 px 10% slower, 48 px 3% faster with
// mEDEA_rf balanced and abundant but 2-4% slower with wander)
constexpr float kRayCellSize = 64.0f;

// how far a robot may stray from where the close-pair list was made: more than a step's
// travel (the list's anchors are where the robots would go, and where they were must be
// within it too), and enough for a few steps at full speed
float closePairSkin(const WorldParams& params) {
  return std::max(10.0f, 2.0f * params.maxTranslation + 1.0f);
}

}  // namespace

World::World(const WorldParams& params, const Arena& arena, uint64_t seed,
             const std::atomic<int>* stop)
    : params_(params),
      arena_(arena),
      caster_(arena, params.sensorRange, kRayCellSize),
      placementRng_(Rng::stream(seed, StreamKind::RobotPlacement)),
      tokenRng_(Rng::stream(seed, StreamKind::TokenPlacement)),
      stop_(stop),
      closePairs_(2 * params.robotRadius, closePairSkin(params)) {
  const int n = params.robotCount;
  const size_t rays = params.rays.size();
  // what the world promises its caster: the layout's origins well inside the body (as robots
  // never overlap and no token lies under a robot, no other disc holds one: not so when some
  // type is carried, whose tokens lie under the robots driving over them); every disc
  // inserted with the radius of its kind (placeToken, moveRobots); the tokens placed
  // type-major, token t of type t / gTokenCount (below)
  for (int type = 0; type < params.tokenTypes; ++type) anyCarryable_ |= params.carryableType(type);
  rayPromises_.clearOrigins =
      !anyCarryable_ && originsWellInside(params.rays, params.robotRadius);
  rayPromises_.sharedRadii = true;
  rayPromises_.tokensPerType = params.tokenCount;
  rayPromises_.tokenTypes = params.tokenTypes;
  // robots: arrays sized once
  robots_.x.resize(n);
  robots_.y.resize(n);
  robots_.headingDeg.resize(n);
  robots_.translation.assign(n, 0.0f);
  robots_.rotation.assign(n, 0.0f);
  robots_.energy.assign(n, 0.0);
  robots_.status.assign(n, RobotStatus::Active);
  robots_.hits.resize(static_cast<size_t>(n) * rays);
  robots_.groundColour.assign(n, 0xFFFFFFu);
  robots_.groundZone.assign(n, -1);
  robots_.grip.assign(n, Grip::Keep);
  robots_.carrying.assign(n, -1);
  robots_.rng.reserve(n);
  for (int i = 0; i < n; ++i) robots_.rng.push_back(Rng::stream(seed, StreamKind::Robot, i));
  // (the rays' angles to the heading as the headings: headingCosSin, the same on every machine)
  for (const RaySpec& ray : params.rays) {
    float c = 0, s = 0;
    headingCosSin(ray.angleDeg, c, s);
    rayCos_.push_back(c);
    raySin_.push_back(s);
  }
  cosHeading_.assign(n, 0.0f);
  sinHeading_.assign(n, 0.0f);
  oldX_.resize(n);
  oldY_.resize(n);
  moved_.resize(n);
  check_.resize(n);
  overlapping_.resize(n);
  gridLeft_.assign(n, 0);
  reverted_.reserve(n);
  nearAnchorX_.assign(n, 0.0f);
  nearAnchorY_.assign(n, 0.0f);
  nearCount_.assign(n, -1);
  nearLists_.resize(n);
  // grids: robot centres binned at a cell of one diameter; discs for rays at kRayCellSize
  const float w = static_cast<float>(params.width), h = static_cast<float>(params.height);
  robotGrid_.reset(w, h, std::max(2 * params.robotRadius, 8.0f));
  anchorsBinned_ = n > kPairwiseRobots;
  if (anchorsBinned_) anchorGrid_.reset(w, h, kAnchorCellSize);
  rayGrid_.reset(w, h, kRayCellSize);
  placeRobots();
  robotGrid_.rebuild(robots_.x.data(), robots_.y.data(), n);
  rayGrid_.moveRobots(robots_.x.data(), robots_.y.data(), n, params.robotRadius);
  // tokens: gTokenCount of each type, type-major order
  const int total = params.tokenTypes * params.tokenCount;
  tokens_.x.resize(total);
  tokens_.y.resize(total);
  tokens_.type.resize(total);
  tokens_.alive.assign(total, 0);
  tokens_.carrier.assign(total, -1);
  liveByType_.assign(params.tokenTypes, 0);
  value_.assign(params.tokenTypes, 0.0);
  valueSet_.assign(params.tokenTypes, 0);
  respawnDelay_.assign(params.tokenTypes, params.respawnDelay);
  checkTokensFit(total);
  for (int32_t t = 0; t < total; ++t) {
    tokens_.type[t] = t / params.tokenCount;
    checkNotStopped();
    placeTokenAtRandom(t);
  }
  caster_.follow(rayGrid_);
  // (a swarm of up to kPairwiseRobots robots: its grid is in the cache whatever the order)
  if (n > kPairwiseRobots) {
    senseCells_.reset(rayGrid_.layout());
    senseOrder_.resize(static_cast<size_t>(n));
    orderSense();
  }
}

void World::orderSense() {
  if (senseOrder_.empty()) return;
  senseCells_.sort(robots_.x.data(), robots_.y.data(), params_.robotCount, senseOrder_.data());
}

void World::checkNotStopped() const {
  if (stop_ && stop_->load(std::memory_order_relaxed) != 0) {
    throw SetupInterrupted("while placing robots and tokens");
  }
}

size_t World::freePixels() const {
  size_t count = 0;
  for (uint8_t wall : arena_.walls()) count += wall ? 0 : 1;
  return count;
}

void World::checkTokensFit(int total) const {
  // tokens and robots together would cover more free space than random placement can fill
  // (the robots' share is below the limit: placeRobots checked it)
  const double rt = params_.tokenRadius, rr = params_.robotRadius;
  const double tokenArea = static_cast<double>(total) * std::numbers::pi * rt * rt;
  const double robotArea = static_cast<double>(params_.robotCount) * std::numbers::pi * rr * rr;
  const size_t freeArea = freePixels();
  if (tokenArea + robotArea > kMaxRobotAreaFraction * static_cast<double>(freeArea)) {
    throw PlacementError(
        escapeText(params_.environmentImage.string()) + ": cannot place " +
            std::to_string(total) + " tokens of radius " + formatNumber(rt) +
            " px on free space: with the robots they need " +
            formatNumber(std::round(tokenArea + robotArea)) + " of " + std::to_string(freeArea) +
            " free px, and random placement fills at most half; the arena is too full; lower " +
            "gTokenCount or gTokenRadius",
        {"gTokenCount", "gTokenRadius", "gTokenTypes", "gEnvironmentImageFilename"});
  }
}

void World::placeRobots() {
  // uniform random positions with clearance from walls and from every robot placed so far
  const float r = params_.robotRadius;
  const float minDist2 = 4 * r * r;
  const int n = params_.robotCount;
  const auto tooFull = [&](int placed, const std::string& why) {
    return PlacementError(escapeText(params_.environmentImage.string()) + ": cannot place " +
                              std::to_string(n) + " robots of diameter " + formatNumber(2 * r) +
                              " px without overlap (" + why + std::to_string(placed) +
                              " placed): the arena is too full; lower gInitialNumberOfRobots",
                          {"gInitialNumberOfRobots", "gRobotDiameter",
                           "gEnvironmentImageFilename"});
  };
  // the bodies alone would cover more free space than random placement can fill
  const size_t freeArea = freePixels();
  const double bodyArea = static_cast<double>(n) * std::numbers::pi * r * r;
  if (bodyArea > kMaxRobotAreaFraction * static_cast<double>(freeArea)) {
    throw tooFull(0, "their bodies need " + formatNumber(std::round(bodyArea)) + " of " +
                         std::to_string(freeArea) + " free px; ");
  }
  UniformGrid placed(static_cast<float>(params_.width), static_cast<float>(params_.height),
                     2 * r);
  for (int i = 0; i < n; ++i) {
    checkNotStopped();
    for (int attempts = 0;; ++attempts) {
      if (attempts == kPlacementAttemptsPerObject) {
        throw tooFull(i, std::to_string(kPlacementAttemptsPerObject) + " tries failed after ");
      }
      const float x = static_cast<float>(placementRng_.uniform(r, static_cast<double>(params_.width) - r));
      const float y = static_cast<float>(placementRng_.uniform(r, static_cast<double>(params_.height) - r));
      if (!arena_.clearanceAtLeast(x, y, r)) continue;
      bool free = true;
      placed.forEachCandidate(x, y, 2 * r, [&](int32_t j) {
        const float dx = robots_.x[j] - x, dy = robots_.y[j] - y;
        if (dx * dx + dy * dy < minDist2) free = false;
      });
      if (!free) continue;
      robots_.x[i] = x;
      robots_.y[i] = y;
      robots_.headingDeg[i] = static_cast<float>(placementRng_.uniform(0.0, 360.0));
      placed.insert(i, x, y);
      break;
    }
  }
}

void World::addNearToken(int32_t token, float x, float y) {
  // onto the list of every robot that has one and whose anchor it is near (the grid query's
  // own test), once
  const float reach = params_.tokenRadius + (params_.robotRadius + kNearMargin);
  const float reach2 = reach * reach;
  const int n = params_.robotCount;
  const float* ax = nearAnchorX_.data();
  const float* ay = nearAnchorY_.data();
  const auto add = [&](int i) {
    nearCount_[i] = addToNearList(nearLists_[i], nearCount_[i], token, x, y);
  };
  // a large swarm: the anchors of the cells the square of the reach (1 px wider) touches, each
  // with the same test (the robots' lists do not depend on the order they are reached in)
  if (anchorsBinned_) {
    anchorGrid_.forEachCandidate(x, y, reach + 1.0f, [&](int32_t i) {
      const float dx = x - ax[i], dy = y - ay[i];
      if (nearCount_[i] >= 0 && dx * dx + dy * dy < reach2) add(i);
    });
    return;
  }
  // four robots at a time, then the rest one by one
  const simd::Float4 px = simd::splat(x), py = simd::splat(y), limit = simd::splat(reach2);
  int first = 0;
  for (; first + 4 <= n; first += 4) {
    const simd::Float4 dx = px - simd::load(ax + first), dy = py - simd::load(ay + first);
    const simd::Mask4 near = dx * dx + dy * dy < limit;
    const simd::Mask4 listed = simd::loadInt(nearCount_.data() + first) > simd::splatInt(-1);
    for (unsigned robots = simd::bits(near & listed); robots != 0; robots &= robots - 1) {
      add(first + __builtin_ctz(robots));
    }
  }
  for (int i = first; i < n; ++i) {
    const float dx = x - ax[i], dy = y - ay[i];
    if (nearCount_[i] >= 0 && dx * dx + dy * dy < reach2) add(i);
  }
}

int World::addToNearList(NearList& list, int count, int32_t token, float x, float y) {
  const int32_t* at = std::find(list.token, list.token + count, token);
  if (at == list.token + count) {
    if (count == kNearTokens) return -1;
    ++count;
  }
  const auto k = at - list.token;
  list.token[k] = token;
  list.x[k] = x;
  list.y[k] = y;
  return count;
}

bool World::tokenSpotFree(float x, float y) const {
  // not on a wall, not overlapping a live token, not under a robot
  const float rt = params_.tokenRadius;
  if (!arena_.clearanceAtLeast(x, y, rt)) return false;
  // (each disc's radius + the token's: 2 rt from tokens, rr + rt from robots)
  bool free = true;
  const auto taken = [&free](int32_t, float) { free = false; };
  rayGrid_.forEachOverlapping(x, y, rt, kTokenRank, taken);
  if (!free) return false;
  rayGrid_.forEachOverlapping(x, y, rt, kRobotRank, taken);
  return free;
}

void World::putToken(int32_t index, float x, float y) {
  tokens_.x[index] = x;
  tokens_.y[index] = y;
  tokens_.alive[index] = 1;
  ++liveByType_[tokens_.type[index]];
  rayGrid_.insert(RayGrid::tokenKey(index), x, y, params_.tokenRadius);
  addNearToken(index, x, y);
}

void World::takeToken(int32_t index) {
  // (a near list holding it tests its liveness again: it may stay there)
  tokens_.alive[index] = 0;
  --liveByType_[tokens_.type[index]];
  rayGrid_.remove(RayGrid::tokenKey(index));
}

void World::queueRespawn(int32_t index, int64_t iteration) {
  // (every delay the same, the default: always at the back)
  auto at = respawns_.end();
  if (!respawns_.empty() && respawns_.back().iteration > iteration) {
    at = std::upper_bound(respawns_.begin(), respawns_.end(), iteration,
                          [](int64_t due, const PendingRespawn& p) { return due < p.iteration; });
  }
  respawns_.insert(at, PendingRespawn{iteration, index});
}

void World::placeTokenAtRandom(int32_t index) {
  const float rt = params_.tokenRadius;
  for (int attempt = 0; attempt < kPlacementAttemptsPerObject; ++attempt) {
    const float x = static_cast<float>(tokenRng_.uniform(rt, static_cast<double>(params_.width) - rt));
    const float y = static_cast<float>(tokenRng_.uniform(rt, static_cast<double>(params_.height) - rt));
    if (!tokenSpotFree(x, y)) continue;
    putToken(index, x, y);
    return;
  }
  throw PlacementError(escapeText(params_.environmentImage.string()) + ": cannot place token " +
                           std::to_string(index) + " on free space after " +
                           std::to_string(kPlacementAttemptsPerObject) +
                           " attempts: the arena is too full; lower gTokenCount or gTokenRadius",
                       {"gTokenCount", "gTokenRadius", "gTokenTypes", "gEnvironmentImageFilename"});
}

RayScene World::rayScene() const {
  RayScene s;
  s.robotX = robots_.x.data();
  s.robotY = robots_.y.data();
  s.robotCount = params_.robotCount;
  s.robotRadius = params_.robotRadius;
  s.tokenX = tokens_.x.data();
  s.tokenY = tokens_.y.data();
  s.tokenType = tokens_.type.data();
  s.tokenCount = static_cast<int>(tokens_.x.size());
  s.tokenRadius = params_.tokenRadius;
  s.tokenAlive = tokens_.alive.data();
  s.grid = &rayGrid_;
  return s;
}

namespace {

struct Fnv1a {
  uint64_t h = 0xcbf29ce484222325ull;
  template <class T>
  void add(const std::vector<T>& v) {
    const auto* p = reinterpret_cast<const unsigned char*>(v.data());
    for (size_t i = 0; i < v.size() * sizeof(T); ++i) h = (h ^ p[i]) * 0x100000001b3ull;
  }
};

}  // namespace

uint64_t World::stateHash() const {
  Fnv1a f;
  f.add(std::vector<int64_t>{iteration_});
  f.add(robots_.x);
  f.add(robots_.y);
  f.add(robots_.headingDeg);
  f.add(robots_.energy);
  f.add(robots_.status);
  f.add(tokens_.x);
  f.add(tokens_.y);
  f.add(tokens_.alive);
  // (carrying only where it can happen: the hashes of runs without it stay as they were)
  if (anyCarryable_) {
    f.add(tokens_.carrier);
    f.add(robots_.carrying);
  }
  return f.h;
}

}  // namespace swarmsim
