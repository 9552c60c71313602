// world_step.cpp — the engine's phases of one iteration: sense, move, consume, world.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "simd/float4.h"
#include "simd/heading_trig.h"
#include "spatial/robot_proximity.h"
#include "world/world.h"

namespace swarmsim {

namespace {

// a near list's place past its count, or of a token its robot ate: within reach of nothing
constexpr float kNoCentre = std::numeric_limits<float>::quiet_NaN();

// the entries k of a near list (centres LX[k], LY[k], NaN for none) within reach of (X, Y), as
// bit k: dx * dx + dy * dy < REACH2, four at a time
template <int N>
inline uint32_t nearListWithin(const float (&lx)[N], const float (&ly)[N], float x, float y,
                               float reach2) {
  static_assert(N % 4 == 0 && N <= 32, "whole vectors of four, as bits of one word");
  uint32_t bits = 0;
  const simd::Float4 px = simd::splat(x), py = simd::splat(y), limit = simd::splat(reach2);
  for (int k = 0; k < N; k += 4) {
    const simd::Float4 dx = simd::loadAligned(lx + k) - px, dy = simd::loadAligned(ly + k) - py;
    bits |= static_cast<uint32_t>(simd::bits(dx * dx + dy * dy < limit)) << k;
  }
  return bits;
}

}  // namespace

void World::sense(int begin, int end) {
  senseFrames(begin, end);
  // the rays: a small swarm's in index order; a large one's in the order of the robots'
  // cells (senseOrder_), all of it for every robot, else the range's robots picked out of it,
  // so that each thread writes its own robots' readings only
  const int rays = static_cast<int>(params_.rays.size());
  if (senseOrder_.empty()) {
    caster_.castFans(rayScene(), rayPromises_, begin, end, robots_.x.data(), robots_.y.data(),
                     cosHeading_.data(), sinHeading_.data(), params_.rays.data(), rayCos_.data(),
                     raySin_.data(), rays, params_.sensorRange,
                     hitsOut() + static_cast<size_t>(begin) * static_cast<size_t>(rays));
    return;
  }
  if (end - begin == params_.robotCount) {
    senseRaysInOrder(0, end - begin);
    return;
  }
  thread_local std::vector<int32_t> picked;
  picked.clear();
  for (const int32_t i : senseOrder_) {
    if (i >= begin && i < end) picked.push_back(i);
  }
  caster_.castFansInOrder(rayScene(), rayPromises_, picked.data(), 0,
                          static_cast<int>(picked.size()), robots_.x.data(), robots_.y.data(),
                          cosHeading_.data(), sinHeading_.data(), params_.rays.data(),
                          rayCos_.data(), raySin_.data(), rays, params_.sensorRange, hitsOut());
}

void World::senseFrames(int begin, int end) {
  // the robot frames: heading direction (c, s), lateral direction (-s, c), which move has
  // computed after the turn (this range's own before the first move; ranges run in parallel,
  // so the flag is move's alone to set)
  if (!trigCurrent_ && end > begin) {
    const float* heading = robots_.headingDeg.data();
    headingCosSin(heading + begin, end - begin, cosHeading_.data() + begin,
                  sinHeading_.data() + begin);
  }
  // the ground sensors: the floor under each centre
  if (ground_ != nullptr) {
    uint32_t* colour = sensingAhead_ ? groundColourAhead_.data() : robots_.groundColour.data();
    int32_t* zone = sensingAhead_ ? groundZoneAhead_.data() : robots_.groundZone.data();
    for (int i = begin; i < end; ++i) {
      colour[i] = ground_->colour(robots_.x[i], robots_.y[i]);
      zone[i] = ground_->zone(robots_.x[i], robots_.y[i]);
    }
  }
}

void World::senseAhead(bool on) {
  if (on && hitsAhead_.size() != robots_.hits.size()) {
    hitsAhead_.resize(robots_.hits.size());
    groundColourAhead_.resize(robots_.groundColour.size());
    groundZoneAhead_.resize(robots_.groundZone.size());
  }
  sensingAhead_ = on;
}

void World::takeReadingsAhead(int begin, int end) {
  if (end <= begin) return;
  const size_t rays = params_.rays.size();
  const size_t b = static_cast<size_t>(begin), e = static_cast<size_t>(end);
  std::copy(hitsAhead_.begin() + static_cast<std::ptrdiff_t>(b * rays),
            hitsAhead_.begin() + static_cast<std::ptrdiff_t>(e * rays),
            robots_.hits.begin() + static_cast<std::ptrdiff_t>(b * rays));
  if (ground_ != nullptr) {
    std::copy(groundColourAhead_.begin() + begin, groundColourAhead_.begin() + end,
              robots_.groundColour.begin() + begin);
    std::copy(groundZoneAhead_.begin() + begin, groundZoneAhead_.begin() + end,
              robots_.groundZone.begin() + begin);
  }
}

void World::senseRaysInOrder(int begin, int end) {
  // a band of cells' robots: their rays walk the cells the band's other rays bring in
  const int rays = static_cast<int>(params_.rays.size());
  caster_.castFansInOrder(rayScene(), rayPromises_, senseOrder_.data(), begin, end,
                          robots_.x.data(), robots_.y.data(), cosHeading_.data(),
                          sinHeading_.data(), params_.rays.data(), rayCos_.data(), raySin_.data(),
                          rays, params_.sensorRange, hitsOut());
}

void World::readyForSense(int64_t iteration) {
  // (a serial point after every phase and plugin that changes the grid this step, before the
  // next sense: the few cells whose groups in use changed)
  caster_.follow(rayGrid_);
  // (and the robots by cell again, for the next sense, every kSenseOrderSteps: a robot
  // moves a few px a step, a cell is 64)
  if (iteration % kSenseOrderSteps == 0) orderSense();
}

void World::prepareNextSense() {
  readyForSense(iteration_ + 1);
  nextSensePrepared_ = true;
}

void World::advance() {
  ++iteration_;
  if (nextSensePrepared_) {
    nextSensePrepared_ = false;
    return;
  }
  readyForSense(iteration_);
}

void World::move() {
  proposeMoves(0, params_.robotCount);
  resolveMoves();
  gridFollowsMoves();
}

void World::gridFollowsMoves() {
  rayGrid_.moveRobots(robots_.x.data(), robots_.y.data(), params_.robotCount,
                      params_.robotRadius);
}

void World::gridFollowsMovesInOrder(int begin, int end) {
  rayGrid_.moveRobotsInPlace(senseOrder_.data(), begin, end, robots_.x.data(), robots_.y.data(),
                             params_.robotRadius, gridLeft_.data());
}

void World::gridFollowsMovesLeft() {
  rayGrid_.moveRobotsLeft(robots_.x.data(), robots_.y.data(), params_.robotCount,
                          params_.robotRadius, gridLeft_.data());
}

void World::proposeMoves(int begin, int end) {
  const float r = params_.robotRadius;
  // rotate (into [0, 360); fmod, exact, only when the turn left that range)
  for (int i = begin; i < end; ++i) {
    float heading = robots_.headingDeg[i] + robots_.rotation[i];
    if (!(heading >= 0.0f && heading < 360.0f)) {
      heading = std::fmod(heading, 360.0f);
      if (heading < 0) heading += 360.0f;
    }
    robots_.headingDeg[i] = heading;
  }
  headingCosSin(robots_.headingDeg.data() + begin, end - begin, cosHeading_.data() + begin,
                sinHeading_.data() + begin);
  // then propose the translated position; a move into a wall is refused outright
  for (int i = begin; i < end; ++i) {
    oldX_[i] = robots_.x[i];
    oldY_[i] = robots_.y[i];
    moved_[i] = 0;
    const float v = robots_.translation[i];
    if (v == 0) continue;
    const float nx = robots_.x[i] + v * cosHeading_[i];
    const float ny = robots_.y[i] + v * sinHeading_[i];
    if (!arena_.clearanceAtLeast(nx, ny, r)) continue;
    robots_.x[i] = nx;
    robots_.y[i] = ny;
    moved_[i] = 1;
  }
}

void World::resolveMoves() {
  const int n = params_.robotCount;
  const float r = params_.robotRadius;
  const float minDist2 = 4 * r * r;
  trigCurrent_ = true;
  // robots that now overlap another robot go back, in rounds, until nobody overlaps: a round
  // decides from one snapshot, so the outcome does not depend on robot order. The first round
  // checks every robot that moved; a later one only the moved robots near a place a robot just
  // went back to (nothing changed around the others). The robots test the pairs of the
  // close-pair list (made again when a robot strayed from where it was then; the first round
  // each pair once), or, when it is turned off, go through the robot grid
  const bool pairwise = n <= pairwiseOverlapRobots_;
  // (not restrict: the rounds below put robots back through robots_.x and .y)
  const float* px = robots_.x.data();
  const float* py = robots_.y.data();
  if (pairwise) {
    closePairs_.update(px, py, oldX_.data(), oldY_.data(), n);
  } else {
    robotGrid_.rebuild(px, py, n);
  }
  const auto overlaps = [&](int i) {
    if (pairwise) {
      bool any = false;
      for (const int32_t j : closePairs_.partners(i)) {
        const float dx = px[j] - px[i], dy = py[j] - py[i];
        any |= dx * dx + dy * dy < minDist2;
      }
      return any;
    }
    const float x = robots_.x[i], y = robots_.y[i];
    bool any = false;
    robotGrid_.forEachCandidate(x, y, 2 * r, [&](int32_t j) {
      if (j == i) return;
      const float dx = robots_.x[j] - x, dy = robots_.y[j] - y;
      if (dx * dx + dy * dy < minDist2) any = true;
    });
    return any;
  };
  for (int i = 0; i < n; ++i) check_[i] = moved_[i];
  for (bool first = true;; first = false) {
    reverted_.clear();
    if (first && pairwise) {
      // (each listed pair once, as dx = x[j] - x[i] for i < j: the same squared distance both
      // ways; a pair touching marks those of its two that moved)
      std::fill(overlapping_.begin(), overlapping_.end(), uint8_t{0});
      for (const ClosePairs::Pair& pair : closePairs_.pairs()) {
        const int i = pair.i, j = pair.j;
        if ((check_[i] | check_[j]) == 0) continue;
        const float dx = px[j] - px[i], dy = py[j] - py[i];
        if (!(dx * dx + dy * dy < minDist2)) continue;
        overlapping_[i] |= check_[i];
        overlapping_[j] |= check_[j];
      }
      for (int i = 0; i < n; ++i) {
        check_[i] = 0;
        if (overlapping_[i]) reverted_.push_back(i);
      }
    }
    for (int i = 0; i < n; ++i) {
      if (!check_[i]) continue;
      check_[i] = 0;
      if (overlaps(i)) reverted_.push_back(i);
    }
    if (reverted_.empty()) break;
    // back where they were, then the moved robots near those places are checked again
    for (const int i : reverted_) {
      robots_.x[i] = oldX_[i];
      robots_.y[i] = oldY_[i];
      moved_[i] = 0;
      if (pairwise) continue;
      robotGrid_.remove(i);
      robotGrid_.insert(i, oldX_[i], oldY_[i]);
    }
    if (pairwise) {
      // (the moved partners that overlap a place a robot went back to)
      for (const int i : reverted_) {
        const float x = oldX_[i], y = oldY_[i];
        for (const int32_t j : closePairs_.partners(i)) {
          const float dx = px[j] - x, dy = py[j] - y;
          check_[j] |= static_cast<uint8_t>(moved_[j] & (dx * dx + dy * dy < minDist2 ? 1 : 0));
        }
      }
      continue;
    }
    for (const int i : reverted_) {
      robotGrid_.forEachCandidate(oldX_[i], oldY_[i], 2 * r, [&](int32_t j) {
        if (moved_[j]) check_[j] = 1;
      });
    }
  }
}

void World::keepNearestClaims(std::vector<Claim>& claims) {
  // by token, then distance, then robot: the first of each token's run is the one it goes to
  std::sort(claims.begin(), claims.end(), [](const Claim& a, const Claim& b) {
    if (a.token != b.token) return a.token < b.token;
    if (a.distance2 != b.distance2) return a.distance2 < b.distance2;
    return a.robot < b.robot;
  });
  claims.erase(std::unique(claims.begin(), claims.end(),
                           [](const Claim& a, const Claim& b) { return a.token == b.token; }),
               claims.end());
}

void World::consume(const std::function<void(const Consumption&)>& onEvent) {
  claimTokens(0, params_.robotCount);
  settleClaims(onEvent);
}

void World::claimTokens(int begin, int end) {
  // this range's slot (ranges may run on several threads at once)
  const int slot = std::atomic_ref<int>(claimRangesUsed_).fetch_add(1);
  if (slot >= kClaimRanges) {
    throw std::logic_error("World::claimTokens: more than kClaimRanges ranges in one step");
  }
  ClaimRange& range = claimRanges_[static_cast<size_t>(slot)];
  range.begin = begin;
  range.claims.clear();
  range.anchored.clear();
  std::vector<Claim>& claims = range.claims;
  // every (token, robot) overlap of a robot that moved (tokens never appear under a robot):
  // the tokens of its near list, or, when it has none or drifted too far from its anchor, those
  // of the grid's cells, which make a new list
  const float reach = params_.tokenRadius + params_.robotRadius;
  // a claimed token that is not carryable is eaten this step (by its nearest claimant), so
  // each claimant takes it off its near list at once, while the list is in the cache: it would
  // otherwise find it again at every step the robot still covers the place (a list marks a
  // token gone by a NaN centre; a token back near the anchor gets its new centre again)
  const auto consumedOnClaim = [this](int32_t t) {
    return !anyCarryable_ || !params_.carryableType(tokens_.type[t]);
  };
  const float drift2 = kNearDrift * kNearDrift;
  // (in index order: the near lists one after the other; by cell, as sense, was 20% slower at
  // 10,000 robots, the lists then a miss each)
  for (int i = begin; i < end; ++i) {
    if (!moved_[i]) continue;
    const float x = robots_.x[i], y = robots_.y[i];
    const float ax = x - nearAnchorX_[i], ay = y - nearAnchorY_[i];
    NearList& list = nearLists_[i];
    if (nearCount_[i] >= 0 && ax * ax + ay * ay <= drift2) {
      // the copies within reach, all of the list at once (no branch per token, whose outcome
      // the predictor cannot guess), then each of those from the token's own centre (each as
      // the grid tests it: dx * dx + dy * dy below (token radius + body)^2)
      uint32_t within = nearListWithin(list.x, list.y, x, y, reach * reach);
      while (within != 0) {
        const int k = __builtin_ctz(within);
        const int32_t t = list.token[k];
        within &= within - 1;
        const float dx = tokens_.x[t] - x, dy = tokens_.y[t] - y;
        const float d2 = dx * dx + dy * dy;
        if (!(tokens_.alive[t] && d2 < reach * reach)) continue;
        claims.push_back({t, d2, i});
        // (off the list now: see below)
        if (consumedOnClaim(t)) list.x[k] = list.y[k] = kNoCentre;
      }
      continue;
    }
    // (a token may come from several cells: duplicate claims are merged below, the list
    // holds it once; a list that does not fit is none. The centres are the grid's copies,
    // the tokens' own: the line just tested, where the token arrays are a miss each)
    int count = 0;
    const size_t claimed = claims.size();
    rayGrid_.forEachOverlappingDisc(x, y, params_.robotRadius + kNearMargin, kTokenRank,
                                    [&](int32_t key, float d2, float tx, float ty) {
                                      const int32_t t = RayGrid::indexOf(key);
                                      if (d2 < reach * reach) claims.push_back({t, d2, i});
                                      if (count >= 0) count = addToNearList(list, count, t, tx, ty);
                                    });
    for (int k = std::max(count, 0); k < kNearTokens; ++k) list.x[k] = list.y[k] = kNoCentre;
    // (the tokens it claims off the list, once the list is whole)
    for (size_t c = claimed; c < claims.size() && count > 0; ++c) {
      const int32_t t = claims[c].token;
      const int32_t* at = std::find(list.token, list.token + count, t);
      if (at != list.token + count && consumedOnClaim(t)) list.x[at - list.token] = kNoCentre;
    }
    nearCount_[i] = count;
    nearAnchorX_[i] = x;
    nearAnchorY_[i] = y;
    if (anchorsBinned_) range.anchored.push_back(i);
  }
}

void World::settleClaims(const std::function<void(const Consumption&)>& onEvent) {
  // the ranges' claims and new anchors in robot order, as one range gives them
  const int used = std::exchange(claimRangesUsed_, 0);
  std::sort(claimRanges_.begin(), claimRanges_.begin() + used,
            [](const ClaimRange& a, const ClaimRange& b) { return a.begin < b.begin; });
  claims_.clear();
  for (int k = 0; k < used; ++k) {
    const ClaimRange& range = claimRanges_[static_cast<size_t>(k)];
    claims_.insert(claims_.end(), range.claims.begin(), range.claims.end());
    for (const int32_t i : range.anchored) anchorGrid_.move(i, nearAnchorX_[i], nearAnchorY_[i]);
  }
  if (claims_.empty()) return;
  // a token under several robots goes to the nearest one (ties: the lowest index)
  keepNearestClaims(claims_);
  // events in robot order, then token order; each token leaves and waits for its respawn
  std::sort(claims_.begin(), claims_.end(), [](const Claim& a, const Claim& b) {
    return a.robot != b.robot ? a.robot < b.robot : a.token < b.token;
  });
  for (const Claim& c : claims_) {
    const int type = tokens_.type[c.token];
    // (a carryable token is picked up, never consumed: carry())
    if (anyCarryable_ && params_.carryableType(type)) continue;
    const double value = tokenValueAt(type, iteration_);
    takeToken(c.token);
    const int64_t delay = respawnDelay_[static_cast<size_t>(type)];
    if (delay > 0) queueRespawn(c.token, iteration_ + delay);
    robots_.energy[c.robot] += value;
    onEvent(Consumption{c.robot, type, c.token, value, iteration_});
  }
}

void World::respawn() {
  // tokens whose delay is over reappear at a new random free place, in consumption order
  while (!respawns_.empty() && respawns_.front().iteration <= iteration_ + 1) {
    placeTokenAtRandom(respawns_.front().token);
    respawns_.pop_front();
  }
}

}  // namespace swarmsim
