// medea_params.cpp — key declarations and cross-key validation.
#include "medea_params.h"

#include <string>

#include "swarmsim/output.h"

namespace swarmsim::medea {

std::vector<KeyDecl> medeaKeys() {
  constexpr double kBig = 1e12;
  return {
      choiceKey("gLearningMode", "baseline", {"baseline", "il", "evo", "evo_il"},
                "individual learning variant (MODEL.md §8.1): baseline, il, evo or evo_il"),
      realKey("gStartEnergy", 500.0, 1e-9, kBig, "energy of a robot at the start of a life"),
      intKey("gMaxLifetime", 2500, 1, kBig, "a life ends when its lifetime exceeds this"),
      realKey("gCommunicationRange", 128.0, 0.0, kBig,
              "px: robots within it exchange genomes and form the rf neighbourhood"),
      choiceKey("gCommunicationCost", "new-genome", {"new-genome", "every-neighbour"},
                "what counts as a paid transmission: only a genome the receiver did not "
                "hold, or every genome sent to every neighbour"),
      realKey("gEnergyStepBase", 0.5, 0.0, kBig, "energy paid every active step"),
      realKey("gEnergyRx", 0.0305, 0.0, kBig, "a_rx: energy per genome received"),
      realKey("gEnergyTx", 0.01379, 0.0, kBig, "a_tx: energy per transmission"),
      realKey("gEnergyTxAmp", 0.000614, 0.0, kBig,
              "a_tx_amp: energy per transmission and squared px of distance"),
      choiceKey("gEnergyStepSpeeds", "absolute", {"absolute", "signed"},
                "E_step on the speeds' absolute values (|v_rot|, |v_trans|) or on the signed "
                "speeds"),
      realKey("gEnergyMax", 0.0, 0.0, kBig,
              "energy cap: tokens never lift a robot's energy above it (0: no cap)"),
      realKey("gMutationSigma", 0.1, 0.0, kBig, "sd of the Gaussian mutation of every gene"),
      boolKey("gRfIncludeSelf", true,
              "the rf neighbourhood includes the robot itself (else only its active neighbours)"),
      choiceKey("gRfDeviation", "population", {"population", "sample"},
                "standard deviation of rf: population (divide by n) or sample (n - 1)"),
      realKey("gRouletteEpsilon", 1e-6, 0.0, kBig, "roulette weights are rf - min(rf) + this"),
      choiceKey("gLearningValue", "token", {"token", "step"},
                "V_x of a consumed token: its own value, or the robot's whole energy change "
                "over that step (E_step, E_com and every token of the step)"),
      choiceKey("gLearningUpdateValue", "own", {"own", "consumed"},
                "the value that moves each multiplier m_y: its own type's last value V_y, or "
                "for every m_y the value of the token just consumed"),
      boolKey("gMultiplierClamp", true,
              "multipliers are held to [-1, 1] after each update (false: the update as "
              "printed, unbounded)"),
      choiceKey("gInitialMultiplierDraw", "first-sight", {"first-sight", "load"},
                "when a type gets its initial multiplier (il's random draw, evo_il's gene): "
                "at its first sight in a life, or for every type when the genome is loaded; "
                "no effect in baseline and evo"),
      choiceKey("gLearningSign", "sign", {"sign", "gene"},
                "LS of il and evo_il: the sign of the LS gene (+1 or -1), or the gene's value "
                "in [-1, 1] itself"),
      choiceKey("gDeltaEnergy", "net", {"net", "flows"},
                "delta E under an energy cap: the capped net change since the load, or energy "
                "gained minus energy lost (needs gEnergyMax > 0)"),
      choiceKey("gEnergyAtLoad", "keep", {"keep", "start"},
                "energy when a genome is loaded: what the robot holds (the start energy only "
                "after a death by energy loss, or at or below 0), or the start energy always"),
      choiceKey("gInboxKey", "genome", {"genome", "sender"},
                "one inbox entry per distinct genome, or per sender robot (a sender's new "
                "genome replaces its entry, as in Roborobo's mEDEA)"),
      realKey("gLearningValueMinStart", 0.0, -kBig, kBig, "V_min at the start of a life"),
      realKey("gLearningValueMaxStart", 0.0, -kBig, kBig, "V_max at the start of a life"),
      realKey("gInitialLearningRate", 1.02, 0.0, kBig,
              "LR of il, and the starting LR gene of evo_il"),
      boolKey("gRandomInitialLearningRate", false,
              "evo_il: initial LR genes uniform in their range instead of gInitialLearningRate"),
      realKey("gLearningRateMin", 1.0, -kBig, kBig, "lower bound of the evo_il LR gene"),
      realKey("gLearningRateMax", 1.5, -kBig, kBig, "upper bound of the evo_il LR gene"),
      realKey("gGeneMin", -1.0, -kBig, kBig, "lower bound of a network weight gene"),
      realKey("gGeneMax", 1.0, -kBig, kBig, "upper bound of a network weight gene"),
      intKey("gHiddenUnits", 16, 1, 1024, "hidden (and context) units of the Elman network"),
      intKey("gEndWindow", 10000, 1, kBig,
             "iterations at the end of the run over which end_total_token_ratio is taken"),
  };
}

namespace {

std::string text(double value) {
  return formatNumber(value);
}

// "file:line: " where KEY was set, when the configuration is known and holds it
std::string at(const Config* config, const char* key) {
  return config && config->has(key) ? config->where(key).str() + ": " : std::string();
}

// " (set at file:line)" for the other key of a two-key check
std::string setAt(const Config* config, const char* key) {
  if (!config || !config->has(key)) return "";
  return std::string(" (") + key + " set at " + config->where(key).str() + ")";
}

}  // namespace

MedeaParams MedeaParams::from(const Config& config, const WorldParams& world) {
  MedeaParams p;
  p.mode = parseLearningMode(config.getString("gLearningMode"));
  p.startEnergy = config.getReal("gStartEnergy");
  p.maxLifetime = config.getInt("gMaxLifetime");
  p.communicationRange = config.getReal("gCommunicationRange");
  p.communicationCost = config.getString("gCommunicationCost") == "every-neighbour"
                            ? CommunicationCost::EveryNeighbour
                            : CommunicationCost::NewGenome;
  p.energy.stepBase = config.getReal("gEnergyStepBase");
  p.energy.receive = config.getReal("gEnergyRx");
  p.energy.transmit = config.getReal("gEnergyTx");
  p.energy.transmitAmp = config.getReal("gEnergyTxAmp");
  p.energy.absoluteSpeeds = config.getString("gEnergyStepSpeeds") == "absolute";
  p.energy.cap = config.getReal("gEnergyMax");
  p.mutationSigma = config.getReal("gMutationSigma");
  p.rouletteEpsilon = config.getReal("gRouletteEpsilon");
  p.rf.includeSelf = config.getBool("gRfIncludeSelf");
  p.rf.sampleSd = config.getString("gRfDeviation") == "sample";
  p.learningValue =
      config.getString("gLearningValue") == "step" ? LearningValue::Step : LearningValue::Token;
  p.learning.updateByConsumedValue = config.getString("gLearningUpdateValue") == "consumed";
  p.learning.clamp = config.getBool("gMultiplierClamp");
  p.learning.meetAllAtLoad = config.getString("gInitialMultiplierDraw") == "load";
  p.learning.signIsGene = config.getString("gLearningSign") == "gene";
  p.deltaEnergy =
      config.getString("gDeltaEnergy") == "flows" ? DeltaEnergy::Flows : DeltaEnergy::Net;
  p.inboxKey = config.getString("gInboxKey") == "sender" ? InboxKey::Sender : InboxKey::Genome;
  p.energyAtLoad =
      config.getString("gEnergyAtLoad") == "start" ? EnergyAtLoad::Start : EnergyAtLoad::Keep;
  p.valueMinStart = config.getReal("gLearningValueMinStart");
  p.valueMaxStart = config.getReal("gLearningValueMaxStart");
  p.initialLearningRate = config.getReal("gInitialLearningRate");
  p.randomInitialLearningRate = config.getBool("gRandomInitialLearningRate");
  p.learningRateRange = {config.getReal("gLearningRateMin"), config.getReal("gLearningRateMax")};
  p.weightRange = {config.getReal("gGeneMin"), config.getReal("gGeneMax")};
  p.hiddenUnits = static_cast<int>(config.getInt("gHiddenUnits"));
  p.endWindow = config.getInt("gEndWindow");
  p.robots = world.robotCount;
  p.tokenTypes = world.tokenTypes;
  p.rays = static_cast<int>(world.rays.size());
  p.maxTranslation = world.maxTranslation;
  p.maxRotationDeg = world.maxRotationDeg;
  p.maxIterations = world.maxIterations;
  p.logEpoch = world.logEpoch;
  p.seasonLength = world.seasonLength;
  p.check(&config);
  return p;
}

void MedeaParams::check(const Config* config) const {
  // MODEL.md §5.1: 16 network inputs, two per ray (proximity, token input)
  if (rays != 8) {
    throw ConfigError(at(config, "gSensorLayout") + "key 'gSensorLayout': " + std::to_string(rays) +
                      " rays give " + std::to_string(2 * rays) +
                      " network inputs; medea_rf expects 8 rays (16 inputs, 2 per ray)");
  }
  if (weightRange.min >= weightRange.max) {
    throw ConfigError(at(config, "gGeneMin") + "key 'gGeneMin': " + text(weightRange.min) +
                      " is not below gGeneMax = " + text(weightRange.max) +
                      setAt(config, "gGeneMax") + "; expected a non-empty gene range");
  }
  if (learningRateRange.min >= learningRateRange.max) {
    throw ConfigError(
        at(config, "gLearningRateMin") + "key 'gLearningRateMin': " + text(learningRateRange.min) +
        " is not below gLearningRateMax = " + text(learningRateRange.max) +
        setAt(config, "gLearningRateMax") + "; expected a non-empty learning rate range");
  }
  if (mode == LearningMode::EvoIl && !randomInitialLearningRate &&
      (initialLearningRate < learningRateRange.min ||
       initialLearningRate > learningRateRange.max)) {
    throw ConfigError(at(config, "gInitialLearningRate") +
                      "key 'gInitialLearningRate': " + text(initialLearningRate) +
                      " lies outside [gLearningRateMin, gLearningRateMax] = [" +
                      text(learningRateRange.min) + ", " + text(learningRateRange.max) + "]" +
                      setAt(config, "gLearningRateMin") + setAt(config, "gLearningRateMax") +
                      "; expected a starting LR gene inside its range");
  }
  if (energy.cap > 0 && energy.cap < startEnergy) {
    throw ConfigError(at(config, "gEnergyMax") + "key 'gEnergyMax': " + text(energy.cap) +
                      " is below gStartEnergy = " + text(startEnergy) +
                      setAt(config, "gStartEnergy") +
                      "; expected 0 (no cap) or a cap of at least the "
                      "start energy");
  }
  if (deltaEnergy == DeltaEnergy::Flows && energy.cap <= 0) {
    throw ConfigError(at(config, "gDeltaEnergy") +
                      "key 'gDeltaEnergy': flows differs from net only under an energy cap, "
                      "and gEnergyMax is 0" + setAt(config, "gEnergyMax") +
                      "; expected net, or a cap (gEnergyMax >= gStartEnergy)");
  }
  if (valueMinStart > valueMaxStart) {
    throw ConfigError(at(config, "gLearningValueMinStart") +
                      "key 'gLearningValueMinStart': " + text(valueMinStart) +
                      " is above gLearningValueMaxStart = " + text(valueMaxStart) +
                      setAt(config, "gLearningValueMaxStart") +
                      "; expected V_min to start no higher than V_max");
  }
  if (maxTranslation <= 0 || maxRotationDeg <= 0) {
    throw ConfigError(at(config, "gMaxTranslationalSpeed") +
                      "key 'gMaxTranslationalSpeed': medea_rf needs positive maximum speeds "
                      "(E_step divides by them), got " +
                      text(maxTranslation) + " and " + text(maxRotationDeg));
  }
}

}  // namespace swarmsim::medea
