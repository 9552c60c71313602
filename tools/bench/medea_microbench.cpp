// medea_microbench.cpp — the cost of one mEDEA_rf control() per robot-step, in isolation.
//
// A swarm of 100 evo_il agents with random genomes; every robot sees a fixed mix of walls,
// robots, tokens and nothing. One benchmark iteration = one robot-step (control of one robot,
// robots taken in turn, so the weights of all 100 stream through the cache as in a run).
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "elman_network.h"
#include "robot_agent.h"

namespace {

using namespace swarmsim;
using namespace swarmsim::medea;

MedeaParams benchParams() {
  MedeaParams params;
  params.mode = LearningMode::EvoIl;
  params.robots = 100;
  return params;
}

// eight readings: two tokens of each type, a wall, a robot, two rays that hit nothing
std::vector<RayHit> benchRays() {
  return {{40, HitKind::Token, 0, 1},  {120, HitKind::Token, 1, 2}, {196, HitKind::Nothing, -1, -1},
          {60, HitKind::Wall, -1, -1}, {30, HitKind::Robot, -1, 5}, {196, HitKind::Nothing, -1, -1},
          {150, HitKind::Token, 1, 3}, {90, HitKind::Token, 0, 4}};
}

void BM_MedeaControl(benchmark::State& state) {
  const auto setup = std::make_unique<SwarmSetup>(SwarmSetup::make(benchParams()));
  std::vector<RobotAgent> agents;
  std::vector<Rng> rngs;
  std::vector<double> energy(100, 1e9);
  std::vector<RobotStatus> status(100, RobotStatus::Active);
  // (the networks one after the other, as the plugin lays them out)
  const size_t block = ElmanNetwork::blockFloats(setup->shape);
  std::vector<float, LineAligned<float>> networks(100 * block);
  agents.reserve(100);
  for (int robot = 0; robot < 100; ++robot) {
    Rng rng = Rng::stream(1, StreamKind::PluginWorld, static_cast<uint64_t>(robot));
    auto genome = std::make_shared<Genome>();
    genome->id = genomeId(robot, 0);
    genome->genes = randomGenes(setup->layout, 1.02, false, rng);
    agents.emplace_back(
        *setup, std::move(genome), rng,
        std::span<float>(networks).subspan(static_cast<size_t>(robot) * block, block));
    rngs.push_back(Rng::stream(1, StreamKind::Robot, static_cast<uint64_t>(robot)));
  }
  const std::vector<RayHit> rays = benchRays();
  const RobotSensors sensors{rays.data(), static_cast<int>(rays.size()), 196.0f};
  Actuators out;
  size_t robot = 0;
  for (auto _ : state) {
    RobotContext ctx{static_cast<int>(robot), 0, &rngs[robot], &energy[robot], &status[robot]};
    agents[robot].control(sensors, out, ctx);
    benchmark::DoNotOptimize(out);
    robot = robot + 1 == agents.size() ? 0 : robot + 1;
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_MedeaControl);

// a hundred networks of the study's shape with random weights in [-1, 1] from RNG
std::vector<ElmanNetwork> randomNetworks(Rng& rng) {
  const NetworkShape shape;
  std::vector<ElmanNetwork> networks(100, ElmanNetwork(shape));
  for (auto& network : networks) {
    std::vector<double> weights(shape.weightCount());
    for (double& w : weights) w = rng.uniform(-1.0, 1.0);
    network.load(weights);
  }
  return networks;
}

void BM_ElmanStep(benchmark::State& state) {
  Rng rng(3);
  std::vector<ElmanNetwork> networks = randomNetworks(rng);
  std::vector<float> inputs(16);
  for (float& value : inputs) value = static_cast<float>(rng.uniform());
  float outputs[2];
  size_t n = 0;
  for (auto _ : state) {
    networks[n].step(inputs.data(), outputs);
    benchmark::DoNotOptimize(outputs);
    n = n + 1 == networks.size() ? 0 : n + 1;
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_ElmanStep);

// two networks a step, side by side (ElmanNetwork::stepPair); items are network steps
void BM_ElmanStepPair(benchmark::State& state) {
  Rng rng(3);
  std::vector<ElmanNetwork> networks = randomNetworks(rng);
  for (auto& network : networks) {
    for (int i = 0; i < network.shape().inputs; ++i) {
      network.inputSlots()[i] = static_cast<float>(rng.uniform());
    }
  }
  float outputs[4];
  size_t n = 0;
  for (auto _ : state) {
    ElmanNetwork::stepPair(networks[n], outputs, networks[n + 1], outputs + 2);
    benchmark::DoNotOptimize(outputs);
    n = n + 2 == networks.size() ? 0 : n + 2;
  }
  state.SetItemsProcessed(2 * static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_ElmanStepPair);

// eight networks a step, four side by side (ElmanNetwork::stepAll); items are network steps
void BM_ElmanStepAll(benchmark::State& state) {
  Rng rng(3);
  std::vector<ElmanNetwork> networks = randomNetworks(rng);
  for (auto& network : networks) {
    for (int i = 0; i < network.shape().inputs; ++i) {
      network.inputSlots()[i] = static_cast<float>(rng.uniform());
    }
  }
  float outputs[8][2];
  float* outputsOf[8];
  for (int k = 0; k < 8; ++k) outputsOf[k] = outputs[k];
  ElmanNetwork* group[8];
  size_t n = 0;
  for (auto _ : state) {
    for (int k = 0; k < 8; ++k) group[k] = &networks[n + static_cast<size_t>(k)];
    ElmanNetwork::stepAll(group, outputsOf, 8);
    benchmark::DoNotOptimize(outputs);
    n = n + 16 > networks.size() ? 0 : n + 8;
  }
  state.SetItemsProcessed(8 * static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_ElmanStepAll);

}  // namespace
