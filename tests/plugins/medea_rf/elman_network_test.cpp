// elman_network_test.cpp — the fast network against the plain reference and a hand-worked one.
#include "elman_network.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "swarmsim/rng.h"

namespace swarmsim::medea {
namespace {

TEST(Activation, MatchesTanhEverywhere) {
  // a fine sweep over the range that matters, plus far out and exact zero
  for (double x = -25.0; x <= 25.0; x += 0.001) {
    ASSERT_NEAR(activation(x), std::tanh(x), 1e-15) << "x = " << x;
  }
  EXPECT_EQ(activation(0.0), 0.0);
  EXPECT_EQ(activation(40.0), 1.0);
  EXPECT_EQ(activation(-40.0), -1.0);
  EXPECT_EQ(activation(-0.5), -activation(0.5));
}

TEST(ElmanNetwork, WeightCountOfTheStudy) {
  // 16 x (16 + 1 + 16) hidden weights + 2 x (16 + 1) output weights
  EXPECT_EQ(NetworkShape{}.weightCount(), 16u * 33u + 2u * 17u);
  EXPECT_EQ(NetworkShape{}.weightCount(), 562u);
}

TEST(ElmanNetwork, HandWorkedOneUnit) {
  // 1 input, 1 hidden unit, 1 output; genome: w_in 0.5, bias 0.25, w_ctx -1, w_out 2, b_out -0.5
  ElmanNetwork net({1, 1, 1});
  const std::vector<double> weights = {0.5, 0.25, -1.0, 2.0, -0.5};
  net.load(weights);
  double out = 0;
  // step 1, input 1, context 0: h = tanh(0.5 + 0.25) = tanh(0.75); out = tanh(2h - 0.5)
  const double input = 1.0;
  net.step(&input, &out);
  const double h1 = std::tanh(0.75);
  EXPECT_NEAR(net.hidden()[0], h1, 1e-15);
  EXPECT_NEAR(out, std::tanh(2 * h1 - 0.5), 1e-15);
  // step 2, same input, context h1: h = tanh(0.75 - h1)
  net.step(&input, &out);
  const double h2 = std::tanh(0.75 - h1);
  EXPECT_NEAR(net.hidden()[0], h2, 1e-15);
  EXPECT_NEAR(out, std::tanh(2 * h2 - 0.5), 1e-15);
  // loading a genome resets the context: step 1 again
  net.load(weights);
  net.step(&input, &out);
  EXPECT_NEAR(net.hidden()[0], h1, 1e-15);
}

// random weights in [-1, 1], random inputs in [0, 1], many steps: fast == reference
void expectMatchesReference(NetworkShape shape, uint64_t seed) {
  Rng rng(seed);
  std::vector<double> weights(shape.weightCount());
  for (double& w : weights) w = rng.uniform(-1.0, 1.0);
  ElmanNetwork net(shape);
  net.load(weights);
  std::vector<double> context(static_cast<size_t>(shape.hidden), 0.0);
  std::vector<double> inputs(static_cast<size_t>(shape.inputs));
  std::vector<double> fast(static_cast<size_t>(shape.outputs));
  std::vector<double> plain(static_cast<size_t>(shape.outputs));
  for (int step = 0; step < 5000; ++step) {
    for (double& value : inputs) value = rng.uniform();
    net.step(inputs.data(), fast.data());
    referenceElmanStep(shape, weights, context, inputs.data(), plain.data());
    for (size_t o = 0; o < fast.size(); ++o) {
      ASSERT_NEAR(fast[o], plain[o], 1e-12) << "step " << step << " output " << o;
    }
    for (size_t h = 0; h < context.size(); ++h) {
      ASSERT_NEAR(net.hidden()[h], context[h], 1e-12) << "step " << step << " hidden " << h;
    }
  }
}

TEST(ElmanNetwork, MatchesReferenceForTheStudyShape) {
  for (uint64_t seed = 1; seed <= 5; ++seed) expectMatchesReference({16, 16, 2}, seed);
}

TEST(ElmanNetwork, HiddenLayerHasTheReferenceBits) {
  // the hidden sums add in the reference's order, and the vector tanh does the scalar's
  // operations: the context is bit for bit the same, step after step
  const NetworkShape shape;
  Rng rng(21);
  std::vector<double> weights(shape.weightCount());
  for (double& w : weights) w = rng.uniform(-1.0, 1.0);
  ElmanNetwork net(shape);
  net.load(weights);
  std::vector<double> context(16, 0.0), inputs(16);
  double fast[2], plain[2];
  for (int step = 0; step < 2000; ++step) {
    for (double& value : inputs) value = rng.uniform();
    net.step(inputs.data(), fast);
    referenceElmanStep(shape, weights, context, inputs.data(), plain);
    for (size_t h = 0; h < 16; ++h) ASSERT_EQ(net.hidden()[h], context[h]) << "step " << step;
  }
}

TEST(ElmanNetwork, MatchesReferenceForOtherShapes) {
  expectMatchesReference({16, 7, 2}, 11);
  expectMatchesReference({4, 32, 3}, 12);
}

TEST(ElmanNetwork, InputsWrittenInPlaceGiveTheSameBits) {
  // filling inputSlots() and stepping is the copying step, bit for bit; load() zeroes the slots
  const NetworkShape shape;
  Rng rng(31);
  std::vector<double> weights(shape.weightCount());
  for (double& w : weights) w = rng.uniform(-1.0, 1.0);
  ElmanNetwork copying(shape), inPlace(shape);
  copying.load(weights);
  inPlace.load(weights);
  for (int i = 0; i < shape.inputs; ++i) EXPECT_EQ(inPlace.inputSlots()[i], 0.0);
  std::vector<double> inputs(16);
  double a[2], b[2];
  for (int step = 0; step < 500; ++step) {
    for (double& value : inputs) value = rng.uniform();
    copying.step(inputs.data(), a);
    std::copy(inputs.begin(), inputs.end(), inPlace.inputSlots());
    inPlace.step(b);
    ASSERT_EQ(a[0], b[0]) << "step " << step;
    ASSERT_EQ(a[1], b[1]) << "step " << step;
  }
}

TEST(ElmanNetwork, RejectsAWrongWeightCount) {
  ElmanNetwork net({16, 16, 2});
  EXPECT_THROW(net.load(std::vector<double>(561, 0.0)), std::invalid_argument);
}

}  // namespace
}  // namespace swarmsim::medea
