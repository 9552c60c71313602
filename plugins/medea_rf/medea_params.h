// medea_params.h — the plugin's configuration keys and their validated values.
#pragma once

#include <cstdint>
#include <vector>

#include "energy.h"
#include "genome.h"
#include "learning.h"
#include "relative_fitness.h"
#include "swarmsim/config.h"
#include "swarmsim/world_params.h"

namespace swarmsim::medea {

enum class CommunicationCost { NewGenome, EveryNeighbour };
// what V_x of a consumed type-x token is (MODEL.md §8.3): the token's own value, or the robot's
// whole energy change over the step it was consumed in
enum class LearningValue { Token, Step };
// what δE counts under an energy cap: the capped net change, or energy gained minus energy
// lost (what the cap cuts off is not a loss)
enum class DeltaEnergy { Net, Flows };
// a life's energy at load: what the robot holds (refilled only after a death by energy loss),
// or the start energy every time
enum class EnergyAtLoad { Keep, Start };
// what an inbox entry is: a distinct genome, or a sender robot (Roborobo's mEDEA)
enum class InboxKey { Genome, Sender };

// every key the plugin reads, with type, default (MODEL.md §14.2), range and a one-line doc
std::vector<KeyDecl> medeaKeys();

struct MedeaParams {
  LearningMode mode = LearningMode::Baseline;
  double startEnergy = 500;
  int64_t maxLifetime = 2500;
  double communicationRange = 128;
  CommunicationCost communicationCost = CommunicationCost::NewGenome;
  EnergyCosts energy;
  double mutationSigma = 0.1;
  double rouletteEpsilon = 1e-6;
  RfOptions rf;
  LearningValue learningValue = LearningValue::Token;
  LearningOptions learning;  // gLearningUpdateValue, gMultiplierClamp, gInitialMultiplierDraw
  DeltaEnergy deltaEnergy = DeltaEnergy::Net;
  InboxKey inboxKey = InboxKey::Genome;
  EnergyAtLoad energyAtLoad = EnergyAtLoad::Keep;
  double valueMinStart = 0, valueMaxStart = 0;  // V_min and V_max at the start of a life
  double initialLearningRate = 1.02;
  bool randomInitialLearningRate = false;
  GeneRange learningRateRange{1.0, 1.5};
  GeneRange weightRange{-1.0, 1.0};
  int hiddenUnits = 16;
  int64_t endWindow = 10000;
  // from the world
  int robots = 100;
  int tokenTypes = 2;
  int rays = 8;
  float maxTranslation = 2;
  float maxRotationDeg = 30;
  int64_t maxIterations = 1000;
  int64_t logEpoch = 5000;
  int64_t seasonLength = 0;

  // reads CONFIG (validated against medeaKeys) and WORLD; throws ConfigError naming the key,
  // the value and what is expected when keys do not fit together
  static MedeaParams from(const Config& config, const WorldParams& world);
  // the cross-key checks alone (also used by tests that fill the struct by hand); with CONFIG
  // the message starts at the first key's file:line and says where the other was set
  void check(const Config* config = nullptr) const;
};

}  // namespace swarmsim::medea
