// robot_agent.cpp — one robot's control step, token consumption and life cycle.
#include "robot_agent.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>

#include "energy.h"
#include "ray_inputs.h"

namespace swarmsim::medea {

SwarmSetup SwarmSetup::make(const MedeaParams& params) {
  SwarmSetup setup;
  setup.params = params;
  setup.shape = NetworkShape{2 * params.rays, params.hiddenUnits, 2};
  setup.layout = GenomeLayout::make(params.mode, setup.shape.weightCount(), params.tokenTypes,
                                    params.weightRange, params.learningRateRange);
  setup.rule = LearningRule::of(params.mode, params.initialLearningRate, params.learning);
  return setup;
}

RobotAgent::RobotAgent(const SwarmSetup& setup, GenomePtr genome, Rng rng,
                       std::span<float> networkBlock)
    : setup_(&setup),
      network_(setup.shape, networkBlock),
      learning_(setup.params.tokenTypes),
      rng_(rng),
      networkRays_(setup.shape.inputs / 2) {
  if (setup.shape.outputs != 2) {
    throw std::invalid_argument("RobotAgent: the network must have 2 outputs (the two speeds)");
  }
  startLife(std::move(genome), setup.params.startEnergy);
}

void RobotAgent::control(const RobotSensors& sensors, Actuators& out, RobotContext& ctx) {
  if (!beginControl(sensors, out, ctx)) return;
  float outputs[2];
  network_.step(outputs);
  endControl(outputs, out, ctx);
}

void RobotAgent::controlGroup(RobotAgent* agents, const RobotSensors* sensors, Actuators* out,
                              RobotContext* ctx, int count, const RobotAgent* upcoming,
                              int upcomingCount, int furtherCount, bool fetchNetworks) {
  // the agents after the next group: the lines of what control reads and writes of them
  for (int k = kGroup; k < kGroup + furtherCount; ++k) {
    const RobotAgent& a = upcoming[k];
    for (const void* line : {static_cast<const void*>(&a.genome_),
                             static_cast<const void*>(&a.network_),
                             static_cast<const void*>(&a.learning_),
                             static_cast<const void*>(&a.lifetime_),
                             static_cast<const void*>(&a.energyAtStepStart_),
                             static_cast<const void*>(&a.networkRays_)}) {
      __builtin_prefetch(line, 1);
    }
  }
  // the next group's multipliers and networks (these are asked for while the networks step)
  const ElmanNetwork* next[kGroup] = {};
  for (int k = 0; k < upcomingCount; ++k) {
    __builtin_prefetch(upcoming[k].learning_.multipliers());
    next[k] = &upcoming[k].network_;
  }
  // the inputs of every robot with a genome, then their networks, then their actuators
  ElmanNetwork* networks[kGroup] = {};
  float outputs[kGroup][2];
  float* outputsOf[kGroup] = {};
  int active[kGroup];
  int n = 0;
  for (int k = 0; k < count; ++k) {
    if (!agents[k].beginControl(sensors[k], out[k], ctx[k])) continue;
    networks[n] = &agents[k].network_;
    outputsOf[n] = outputs[n];
    active[n++] = k;
  }
  ElmanNetwork::stepAll(networks, outputsOf, n, next, upcomingCount, fetchNetworks);
  for (int j = 0; j < n; ++j) {
    const int k = active[j];
    agents[k].endControl(outputs[j], out[k], ctx[k]);
  }
}

bool RobotAgent::beginControl(const RobotSensors& sensors, Actuators& out, RobotContext& ctx) {
  // a stopped robot waits for a genome: no movement, no E_step
  if (!active()) {
    *ctx.status = RobotStatus::Stopped;
    out.translation = 0;
    out.rotation = 0;
    return false;
  }
  *ctx.status = RobotStatus::Active;
  lifetime_ += 1;
  energyAtStepStart_ = *ctx.energy;

  // inputs, per ray r: [2r] proximity = distance / range (1 when nothing is hit),
  // [2r + 1] the hit token type's multiplier m_x (0 when the ray does not hit a token)
  // (written straight into the network's input slots)
  float* inputs = network_.inputSlots();
  const int rays = std::min(sensors.count, networkRays_);
  // (distance / range as distance times 1 / range: one division per step instead of one per ray)
  const float perRange = 1.0f / sensors.range;
  if (learning_.knowsAll() && rays == 8 && setup_->params.tokenTypes <= 4) {
    // (the study's eight rays, all at once)
    eightRayInputs(sensors.rays, learning_.multipliers(), setup_->params.tokenTypes, perRange,
                   inputs);
  } else if (learning_.knowsAll()) {
    rayInputs(sensors.rays, rays, learning_.multipliers(), perRange, inputs);
  } else {
    for (int r = 0; r < rays; ++r) {
      const RayHit& hit = sensors[r];
      const float proximity =
          hit.kind == HitKind::Nothing ? 1.0f : std::min(1.0f, hit.distance * perRange);
      inputs[2 * r] = proximity;
      inputs[2 * r + 1] = hit.kind == HitKind::Token
                              ? static_cast<float>(learning_.multiplierSeen(hit.type, *ctx.rng))
                              : 0.0f;
    }
  }

  return true;
}

void RobotAgent::endControl(const float* outputs, Actuators& out, RobotContext& ctx) {
  // outputs scaled to the speeds, clamped as the engine will clamp them
  const MedeaParams& p = setup_->params;
  out.translation = std::clamp(outputs[0] * p.maxTranslation, -p.maxTranslation, p.maxTranslation);
  out.rotation = std::clamp(outputs[1] * p.maxRotationDeg, -p.maxRotationDeg, p.maxRotationDeg);

  // E_step on the commanded speeds
  *ctx.energy -=
      stepCost(p.energy, out.translation, out.rotation, p.maxTranslation, p.maxRotationDeg);
}

void RobotAgent::consume(const Consumption& event, RobotContext& ctx) {
  const MedeaParams& p = setup_->params;
  // (what the cap cuts off, which gDeltaEnergy = flows does not count as a loss)
  const double uncapped = *ctx.energy;
  *ctx.energy = capped(p.energy, uncapped);
  cutByCap_ += uncapped - *ctx.energy;
  if (!active()) return;
  if (p.learningValue == LearningValue::Token) {
    learning_.consume(event.tokenType, event.value, *ctx.rng);
    return;
  }
  // (met now, so that the draw of il's initial multiplier comes from the controller's stream)
  learning_.see(event.tokenType, *ctx.rng);
  consumed_.push_back(event.tokenType);
}

void RobotAgent::learnFromStep(double energy) {
  if (!active()) return;
  const double change = energy - energyAtStepStart_;
  for (int32_t type : consumed_) learning_.learn(type, change);
  consumed_.clear();
}

void RobotAgent::endLife(bool starved) {
  genome_.reset();
  diedStarving_ = starved;
  consumed_.clear();
}

void RobotAgent::load(GenomePtr genome, double& energy) {
  if (active()) throw std::logic_error("RobotAgent::load: the robot still holds a genome");
  const MedeaParams& p = setup_->params;
  if (p.energyAtLoad == EnergyAtLoad::Start || diedStarving_ || energy <= 0) {
    energy = p.startEnergy;
  }
  startLife(std::move(genome), energy);
  inbox_.clear();
}

void RobotAgent::startLife(GenomePtr genome, double energy) {
  genome_ = std::move(genome);
  genomeId_ = genome_->id;
  lifetime_ = 0;
  energyAtLoad_ = energy;
  cutByCap_ = 0;
  diedStarving_ = false;
  network_.load(std::span<const double>(genome_->genes.data(), setup_->layout.weights));
  consumed_.clear();
  learning_.startLife(setup_->rule, setup_->layout, genome_->genes, setup_->params.valueMinStart,
                      setup_->params.valueMaxStart, &rng_);
}

}  // namespace swarmsim::medea
