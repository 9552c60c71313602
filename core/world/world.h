// world.h — the mutable state of a run (robots, tokens) and the engine's step phases.
//
// The model (WorldParams, Arena) is immutable; everything that changes lives here, in flat
// arrays. Each phase reads what earlier phases wrote and writes only its own outputs, so the
// result does not depend on robot order or thread count.
#pragma once

#include <atomic>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <deque>
#include <functional>
#include <limits>
#include <vector>

#include "sense/ray_caster.h"
#include "swarmsim/plugin.h"
#include "arena/arena.h"
#include "arena/ground.h"
#include "spatial/cell_order.h"
#include "spatial/close_pairs.h"
#include "spatial/grid.h"
#include "spatial/ray_grid.h"
#include "spatial/robot_proximity.h"

namespace swarmsim {

// robots, structure of arrays (per robot: 3 floats pose + 2 floats speeds + double energy +
// status byte = 29 bytes hot, plus the ray hits: rays x 16 bytes)
struct RobotArrays {
  std::vector<float> x, y, headingDeg;
  std::vector<float> translation, rotation;  // this step's clamped actuators
  std::vector<double> energy;
  std::vector<RobotStatus> status;
  std::vector<RayHit> hits;  // robot i's rays at [i * rays, (i + 1) * rays)
  // the ground sensor's readings (sense, with a floor image): colour 0xRRGGBB and zone
  std::vector<uint32_t> groundColour;
  std::vector<int32_t> groundZone;
  std::vector<Rng> rng;      // one stream per robot, for its controller
  // carrying: this step's grip (control writes it), the token held (-1 none)
  std::vector<Grip> grip;
  std::vector<int32_t> carrying;
};

// tokens, structure of arrays (per token: 2 floats + type + alive = 13 bytes)
struct TokenArrays {
  std::vector<float> x, y;
  std::vector<int32_t> type;
  std::vector<uint8_t> alive;
  std::vector<int32_t> carrier;  // the robot carrying it, -1 none
};

struct PendingRespawn {
  int64_t iteration;  // when the token comes back
  int32_t token;
};

// the arena cannot hold what must be placed: bad input. KEYS are the keys that decide it, the
// one to change first (the caller says where each was set)
class PlacementError : public ConfigError {
 public:
  PlacementError(const std::string& message, std::vector<std::string> keys)
      : ConfigError(message), keys_(std::move(keys)) {}
  const std::vector<std::string>& keys() const { return keys_; }

 private:
  std::vector<std::string> keys_;
};

// a signal arrived (STOP became nonzero) while the world was being built
class SetupInterrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class World {
 public:
  // places robots and tokens uniformly at random on free space, without overlap; throws
  // PlacementError when the arena is too full to place them (at once when their bodies alone
  // would cover too much of the free space), SetupInterrupted when STOP (if given) turns
  // nonzero during placement
  World(const WorldParams& params, const Arena& arena, uint64_t seed,
        const std::atomic<int>* stop = nullptr);

  const WorldParams& params() const { return params_; }
  const Arena& arena() const { return arena_; }
  int64_t iteration() const { return iteration_; }
  RobotArrays& robots() { return robots_; }
  const RobotArrays& robots() const { return robots_; }
  const TokenArrays& tokens() const { return tokens_; }
  int liveTokens(int type) const { return liveByType_[type]; }

  // sense: robots [begin, end) cast their rays against the state at this iteration, and read
  // the floor under their centres (with a ground, setGround)
  void sense(int begin, int end);
  // the same in two passes, for threads that split a large swarm by where its robots are:
  // the frames and floor readings of robots [begin, end), then, once every robot's frame is
  // done, the rays of the robots at [begin, end) of the cell order (each robot's readings
  // written by the one range that lists it). Only while sensesInOrder()
  void senseFrames(int begin, int end);
  void senseRaysInOrder(int begin, int end);
  bool sensesInOrder() const { return !senseOrder_.empty(); }
  // the floor the ground sensors read (nullptr: none; it must outlive the world)
  void setGround(const Ground* ground) { ground_ = ground; }
  const Ground* ground() const { return ground_; }
  // move: integrate the clamped actuators, resolve collisions (walls, robots). In two parts
  // for threads: the turns and proposed positions of robots [begin, end) (each robot's own:
  // ranges may run in parallel), then, once every robot's are in, the collisions
  void move();
  void proposeMoves(int begin, int end);
  void resolveMoves();
  // (after resolveMoves) the ray grid follows the moves: all at once; or in parts for threads,
  // the robots at [begin, end) of the cell order that stayed in their cells (ranges in
  // parallel, covering the order; only while sensesInOrder()), then the others
  void gridFollowsMoves();
  void gridFollowsMovesInOrder(int begin, int end);
  void gridFollowsMovesLeft();
  // consume: tokens under robot bodies; calls onEvent for each, ordered by robot then token.
  // In two parts for threads: the tokens robots [begin, end) claim (each robot's near list its
  // own; ranges may run in parallel, at most kClaimRanges between two settles), then, once
  // every robot's claims are in, each token to its nearest claimant and the events
  void consume(const std::function<void(const Consumption&)>& onEvent);
  static constexpr int kClaimRanges = 256;  // (gThreads' largest)
  void claimTokens(int begin, int end);
  void settleClaims(const std::function<void(const Consumption&)>& onEvent);
  // carry: robots whose grip asks drop the token they hold just behind them, where it fits,
  // then others pick up the nearest carryable token they touch (a token touched by several
  // goes to the nearest robot, ties the lowest index; a robot touching several takes its
  // nearest, ties the lowest index, the others wait); calls onEvent for each, drops first,
  // each in robot order. Carried tokens then follow their robots
  void carry(const std::function<void(const CarryEvent&)>& onEvent);
  // whether some token type is carryable (WorldParams::carryable)
  bool carrying() const { return anyCarryable_; }
  // world: tokens due by the next iteration reappear (a token consumed at t is back at
  // t + its type's respawn delay); seasons need no state: values follow tokenValueAt
  void respawn();
  // what a token of TYPE is worth at ITERATION: the value a plugin set, else the season's
  double tokenValueAt(int type, int64_t iteration) const {
    return valueSet_[static_cast<size_t>(type)] ? value_[static_cast<size_t>(type)]
                                                : params_.tokenValueAt(type, iteration);
  }

  // the plugins' edits (world_edit.cpp, WorldView's in plugin.h): each checked against the
  // state as it is, applied at once, WorldEditError with one line when refused
  bool tokenFits(float x, float y, int32_t ignore) const;
  bool robotFits(int robot, float x, float y) const;
  void placeToken(int32_t token, float x, float y);
  void moveToken(int32_t token, float x, float y);
  void removeToken(int32_t token, int64_t respawnAfter);
  void setTokenValue(int type, double value);
  void setRespawnDelay(int type, int64_t delay);
  void teleportRobot(int robot, float x, float y, float headingDeg);
  // edits made outside a step (onStart's): the caster's lane index catches up, as advance()
  void editsMade() {
    caster_.follow(rayGrid_);
    orderSense();
  }
  // the iteration counter moves on (after the observers saw this iteration), and the caster's
  // lane index catches up with the step's changes to the disc grid
  void advance();
  // what advance() does for the next sense, done now, before the observe phase, so that the
  // next iteration's sense can run beside it (advance() then leaves it as it is, unless an
  // edit came in between: the edits clear the mark)
  void prepareNextSense();
  // ON: from now on the sense functions write the readings (rays, floor) into a spare set,
  // so that the robots' own stay those of this iteration while the next one's are made; OFF:
  // into the robots' arrays again. takeReadingsAhead copies robots [begin, end)'s spare
  // readings into their arrays (at the next iteration, before its control phase)
  void senseAhead(bool on);
  void takeReadingsAhead(int begin, int end);
  // robots().headingDeg was written outside the phases (tests, tools): the next sense works
  // the headings' cos and sin out again
  void headingsEdited() { trigCurrent_ = false; }

  RayScene rayScene() const;
  // what the world promises the fast casters of its scene and rays (SceneGuarantees)
  const SceneGuarantees& rayPromises() const { return rayPromises_; }
  // FNV-1a over the whole mutable state, for determinism tests
  uint64_t stateHash() const;
  // swarms up to this size test overlaps through the close-pair list, larger ones through a
  // grid (by default every swarm uses the list: a large one makes it through cells; the same
  // moves either way, which the tests check by changing it)
  void setPairwiseOverlapRobots(int robots) { pairwiseOverlapRobots_ = robots; }

 private:
  void placeRobots();
  // token INDEX on the floor at a random free place (PlacementError when there is none)
  void placeTokenAtRandom(int32_t index);
  // token INDEX on the floor at (X, Y), known to fit
  void putToken(int32_t index, float x, float y);
  // token INDEX off the floor (the caller decides about its respawn)
  void takeToken(int32_t index);
  // token INDEX waits for its respawn at ITERATION (after those due no later)
  void queueRespawn(int32_t index, int64_t iteration);
  // the edit checks' "token 3", "robot 7": throws WorldEditError when out of range
  void checkToken(int32_t token, const char* edit) const;
  void checkRobot(int robot, const char* edit) const;
  void checkType(int type, const char* edit) const;
  // set-up checks: SetupInterrupted once STOP is set; PlacementError when TOTAL tokens cannot
  // fit beside the robots
  void checkNotStopped() const;
  void checkTokensFit(int total) const;
  size_t freePixels() const;
  bool tokenSpotFree(float x, float y) const;

  const WorldParams& params_;
  const Arena& arena_;
  const Ground* ground_ = nullptr;
  RayCaster caster_;
  int64_t iteration_ = 0;
  Rng placementRng_;
  Rng tokenRng_;
  const std::atomic<int>* stop_;  // nonzero: stop placing (a signal); nullptr: never
  RobotArrays robots_;
  TokenArrays tokens_;
  std::vector<int> liveByType_;
  std::deque<PendingRespawn> respawns_;  // by iteration, then in the order queued
  // per type: the plugin's value (valueSet_ nonzero) and respawn delay (-1: none)
  std::vector<double> value_;
  std::vector<uint8_t> valueSet_;
  std::vector<int64_t> respawnDelay_;
  bool anyCarryable_ = false;
  // carried tokens' centres to their robots'
  void followCarriers();
  UniformGrid robotGrid_;  // robot centres: placement; overlaps when the list is turned off
  ClosePairs closePairs_;  // the pairs that can touch
  int pairwiseOverlapRobots_ = std::numeric_limits<int>::max();
  // robot and live token discs in every cell they overlap: rays, consumption, placement
  RayGrid rayGrid_;
  // per robot: its heading's cos and sin (headingCosSin). move() computes them after the turn;
  // until the first move, or after headingsEdited(), sense() computes its own robots'
  std::vector<float> cosHeading_, sinHeading_;
  bool trigCurrent_ = false;  // cosHeading_ and sinHeading_ are those of robots_.headingDeg
  // prepareNextSense() ran, and no edit since
  bool nextSensePrepared_ = false;
  // the caster's lane index and the cell order made ready for ITERATION's sense
  void readyForSense(int64_t iteration);
  // senseAhead's spare readings, and whether the sense functions write them
  bool sensingAhead_ = false;
  std::vector<RayHit> hitsAhead_;
  std::vector<uint32_t> groundColourAhead_;
  std::vector<int32_t> groundZoneAhead_;
  RayHit* hitsOut() { return sensingAhead_ ? hitsAhead_.data() : robots_.hits.data(); }
  SceneGuarantees rayPromises_;  // what sense() promises the caster (set once)
  // the robots in the order sense() casts their rays: by cell of the ray grid (CellOrder), so
  // that a robot's rays walk cells its neighbours' rays have just read. Sorted again between
  // steps (advance); any order gives the same readings, a stale one only a colder cache
  // (none for a swarm of kPairwiseRobots or fewer: castFans in index order)
  CellOrder senseCells_;
  std::vector<int32_t> senseOrder_;
  static constexpr int kSenseOrderSteps = 4;
  void orderSense();
  // per ray of the layout: cos and sin of its angle to the heading
  std::vector<float> rayCos_, raySin_;
  // scratch buffers of the move and consume phases (kept to avoid allocation per step)
  std::vector<float> oldX_, oldY_;
  std::vector<uint8_t> moved_, check_, overlapping_;
  std::vector<uint8_t> gridLeft_;  // robots gridFollowsMovesInOrder left to gridFollowsMovesLeft
  std::vector<int> reverted_;
  // consumption: per robot, the live and dead tokens whose centres were within the body, a
  // token radius and kNearMargin px of where the list was made (its anchor). While the robot
  // stays within kNearDrift px of the anchor, every token its body can overlap is on the list
  // (a respawned token near the anchor is added to it), so a step tests the list instead of the
  // grid's cells. A count of -1: no list (made at the next step that needs one)
  static constexpr int kNearTokens = 24;
  // (16 and 14 px: a list lasts about seven steps at full speed; 8 and 6 px made one every
  // three and cost 1-2 ns more per robot-step, swarmsim_bench --phases)
  static constexpr float kNearMargin = 16.0f, kNearDrift = 14.0f;
  static constexpr float kAnchorCellSize = 64.0f;  // px (the study's reach, 36 px: 2x2 to 3x3 cells)
  std::vector<float> nearAnchorX_, nearAnchorY_;
  // a large swarm's anchors binned (each robot once it has made a list), so a respawned token
  // asks the few near it instead of every robot (kPairwiseRobots or fewer: every robot)
  UniformGrid anchorGrid_;
  bool anchorsBinned_ = false;
  std::vector<int32_t> nearCount_;
  // a list: its tokens and a copy of their centres, which a step tests four at a time without
  // reading the tokens' own arrays; NaN past the count and where the robot ate the token. A
  // copy may be stale (the token eaten elsewhere and back at a new place beyond the anchor's
  // reach), so a token it finds is tested again from the token's own centre and liveness
  struct NearList {
    alignas(16) float x[kNearTokens];
    alignas(16) float y[kNearTokens];
    int32_t token[kNearTokens];
  };
  std::vector<NearList> nearLists_;  // robot i's is nearLists_[i]
  void addNearToken(int32_t token, float x, float y);
  // TOKEN at (X, Y) onto LIST of COUNT tokens, once (a token already there gets the new
  // centre): the new count, or -1 when it is full
  static int addToNearList(NearList& list, int count, int32_t token, float x, float y);
  struct Claim {
    int32_t token;
    float distance2;
    int32_t robot;
  };
  std::vector<Claim> claims_;
  // claimTokens' ranges since the last settle: each range's first robot, its claims, and the
  // robots whose near list got a new anchor (binned at the settle, in robot order); a range
  // takes the next slot (claimRangesUsed_, counted atomically)
  struct ClaimRange {
    int begin = 0;
    std::vector<Claim> claims;
    std::vector<int32_t> anchored;
  };
  std::vector<ClaimRange> claimRanges_ = std::vector<ClaimRange>(kClaimRanges);
  int claimRangesUsed_ = 0;
  // CLAIMS reduced to one a token, its nearest robot's (ties: the lower robot index), in
  // token order (consume and carry share the rule)
  static void keepNearestClaims(std::vector<Claim>& claims);
};

}  // namespace swarmsim
