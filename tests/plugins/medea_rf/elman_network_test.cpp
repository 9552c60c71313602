// elman_network_test.cpp — the fast network against the plain reference and a hand-worked one.
#include "elman_network.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <span>
#include <stdexcept>
#include <vector>

#include "swarmsim/rng.h"

namespace swarmsim::medea {
namespace {

// how far activation(x) is from tanh x: in absolute terms, in float ulps of tanh x, and how far
// |activation(x)| exceeds 1 (the worst so far kept, with where it was)
struct TanhError {
  double absolute = 0, ulps = 0, beyondOne = 0;
  float worstX = 0;
  void add(float x) {
    const double exact = std::tanh(static_cast<double>(x));
    const double got = activation(x);
    const double off = std::fabs(got - exact);
    const double ulp = exact == 0 ? 1e-45 : std::fabs(exact) * 0x1p-24;
    if (off / ulp > ulps) worstX = x;
    absolute = std::max(absolute, off);
    ulps = std::max(ulps, off / ulp);
    beyondOne = std::max(beyondOne, std::fabs(got) - 1.0);
  }
};

TEST(Activation, MatchesTanhEverywhere) {
  // every float of [0.5, 9.5] (where the rational function meets 1), then a sweep of the rest
  // of [-25, 25]: within 4.1e-7 and 7 float ulps of tanh, never beyond 1
  TanhError error;
  for (float x = 0.5f; x <= 9.5f; x = std::nextafter(x, 10.0f)) error.add(x);
  for (double x = -25.0; x <= 25.0; x += 0.0005) error.add(static_cast<float>(x));
  EXPECT_LT(error.absolute, 4.1e-7) << "worst at " << error.worstX;
  EXPECT_LT(error.ulps, 7.0) << "worst at " << error.worstX;
  EXPECT_LE(error.beyondOne, 0.0);
  for (float x : {1e-30f, 1e-8f, 3e-6f, 1e-3f, 0.2f}) {
    EXPECT_NEAR(activation(x), std::tanh(static_cast<double>(x)), 7.0 * x * 0x1p-24) << x;
  }
  // hand-worked: tanh 0.5 = 0.46211716, tanh 1 = 0.76159416, tanh 3 = 0.99505475
  EXPECT_NEAR(activation(0.5f), 0.46211716, 2e-7);
  EXPECT_NEAR(activation(1.0f), 0.76159416, 2e-7);
  EXPECT_NEAR(activation(3.0f), 0.99505475, 2e-7);
  EXPECT_EQ(activation(0.0f), 0.0f);
  EXPECT_FALSE(std::signbit(activation(0.0f)));
  EXPECT_TRUE(std::signbit(activation(-0.0f)));
  EXPECT_LT(activation(std::nextafter(7.84f, 0.0f)), 1.0f);
  EXPECT_EQ(activation(7.84f), 1.0f);
  EXPECT_EQ(activation(9.0f), 1.0f);
  EXPECT_EQ(activation(40.0f), 1.0f);
  EXPECT_EQ(activation(-40.0f), -1.0f);
  EXPECT_EQ(activation(-0.5f), -activation(0.5f));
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
  float out = 0;
  // step 1, input 1, context 0: h = tanh(0.5 + 0.25) = tanh(0.75) = 0.635149; out = tanh(2h - 0.5)
  const float input = 1.0f;
  net.step(&input, &out);
  const double h1 = std::tanh(0.75);
  EXPECT_NEAR(h1, 0.635149, 1e-6);
  EXPECT_NEAR(net.hidden()[0], h1, 2e-7);
  EXPECT_NEAR(out, std::tanh(2 * h1 - 0.5), 4e-7);
  // step 2, same input, context h1: h = tanh(0.75 - h1)
  net.step(&input, &out);
  const double h2 = std::tanh(0.75 - h1);
  EXPECT_NEAR(net.hidden()[0], h2, 4e-7);
  EXPECT_NEAR(out, std::tanh(2 * h2 - 0.5), 1e-6);
  // loading a genome resets the context: step 1 again
  net.load(weights);
  net.step(&input, &out);
  EXPECT_NEAR(net.hidden()[0], h1, 2e-7);
}

TEST(ElmanNetwork, SumsInTheDocumentedOrder) {
  // 4 inputs, 1 hidden unit, 1 output, with values whose float sum depends on the order:
  // fed products 2^25, 1, -2^25, 1 and the bias 0 (inputs 1): A = 2^25 + -2^25 = 0 (even
  // columns 0, 2, and the bias, column 4), B = 1 + 1 = 2; in genome order the ones would be
  // lost ((2^25 + 1) rounds to 2^25). The unit's sum is 2: h = tanh(2) = 0.964028.
  ElmanNetwork net({4, 1, 1});
  const std::vector<double> weights = {0x1p25, 1.0, -0x1p25, 1.0, 0.0, 0.0, 1.0, 0.0};
  net.load(weights);
  const float inputs[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  float out = 0;
  net.step(inputs, &out);
  EXPECT_EQ(net.hidden()[0], activation(2.0f));
  EXPECT_NEAR(net.hidden()[0], 0.964028, 1e-6);
  // the reference agrees
  std::vector<float> context(1, 0.0f);
  float plain = 0;
  referenceElmanStep({4, 1, 1}, weights, context, inputs, &plain);
  EXPECT_EQ(context[0], net.hidden()[0]);
  EXPECT_EQ(plain, out);
}

TEST(ElmanNetwork, OutputsFoldInHalves) {
  // 1 input (weight 0, bias 20: every hidden unit saturates at exactly 1), 5 hidden units,
  // output weights 2^25, 1, 1, -2^25, 1: folded, (p0 + p3) + ... : m = 3, p0 += p3 (0),
  // p1 += p4 (2); m = 2, p0 += p2 (1); m = 1, p0 += p1 (3); plus the bias 0: tanh(3)
  const int hidden = 5;
  std::vector<double> weights;
  for (int h = 0; h < hidden; ++h) {
    weights.push_back(0.0);   // input
    weights.push_back(20.0);  // bias
    for (int k = 0; k < hidden; ++k) weights.push_back(0.0);
  }
  for (double w : {0x1p25, 1.0, 1.0, -0x1p25, 1.0, 0.0}) weights.push_back(w);
  ElmanNetwork net({1, hidden, 1});
  net.load(weights);
  const float input = 0.5f;
  float out = 0;
  net.step(&input, &out);
  for (int h = 0; h < hidden; ++h) EXPECT_EQ(net.hidden()[h], 1.0f);
  EXPECT_EQ(out, activation(3.0f));
}

// random weights in [-1, 1], random inputs in [0, 1], many steps: fast == reference, to the bit
void expectMatchesReference(NetworkShape shape, uint64_t seed) {
  Rng rng(seed);
  std::vector<double> weights(shape.weightCount());
  for (double& w : weights) w = rng.uniform(-1.0, 1.0);
  ElmanNetwork net(shape);
  net.load(weights);
  std::vector<float> context(static_cast<size_t>(shape.hidden), 0.0f);
  std::vector<float> inputs(static_cast<size_t>(shape.inputs));
  std::vector<float> fast(static_cast<size_t>(shape.outputs));
  std::vector<float> plain(static_cast<size_t>(shape.outputs));
  for (int step = 0; step < 5000; ++step) {
    for (float& value : inputs) value = static_cast<float>(rng.uniform());
    net.step(inputs.data(), fast.data());
    referenceElmanStep(shape, weights, context, inputs.data(), plain.data());
    for (size_t o = 0; o < fast.size(); ++o) {
      ASSERT_EQ(fast[o], plain[o]) << "step " << step << " output " << o;
    }
    for (size_t h = 0; h < context.size(); ++h) {
      ASSERT_EQ(net.hidden()[h], context[h]) << "step " << step << " hidden " << h;
    }
  }
}

TEST(ElmanNetwork, MatchesReferenceForTheStudyShape) {
  for (uint64_t seed = 1; seed <= 5; ++seed) expectMatchesReference({16, 16, 2}, seed);
}

TEST(ElmanNetwork, MatchesReferenceForOtherShapes) {
  expectMatchesReference({16, 7, 2}, 11);
  expectMatchesReference({4, 32, 3}, 12);
  expectMatchesReference({15, 16, 5}, 13);  // an even fed count; more than four outputs
}

TEST(ElmanNetwork, SinglePrecisionStaysCloseToExactArithmetic) {
  // one step from the float network's own context, against the same step in doubles with
  // libm's tanh: floats lose nothing the controller could notice (< 1e-5 on every value)
  const NetworkShape shape;
  Rng rng(41);
  std::vector<double> weights(shape.weightCount());
  for (double& w : weights) w = rng.uniform(-1.0, 1.0);
  ElmanNetwork net(shape);
  net.load(weights);
  std::vector<float> inputs(16);
  float out[2];
  for (int step = 0; step < 2000; ++step) {
    const std::vector<float> context(net.hidden().begin(), net.hidden().end());
    for (float& value : inputs) value = static_cast<float>(rng.uniform());
    net.step(inputs.data(), out);
    size_t at = 0;
    std::vector<double> hidden(16);
    for (size_t h = 0; h < 16; ++h) {
      double sum = 0;
      for (size_t i = 0; i < 16; ++i) sum += weights[at++] * inputs[i];
      sum += weights[at++];
      for (size_t k = 0; k < 16; ++k) sum += weights[at++] * context[k];
      hidden[h] = std::tanh(sum);
      ASSERT_NEAR(net.hidden()[h], hidden[h], 1e-5) << "step " << step;
    }
    for (size_t o = 0; o < 2; ++o) {
      double sum = 0;
      for (size_t k = 0; k < 16; ++k) sum += weights[at++] * hidden[k];
      ASSERT_NEAR(out[o], std::tanh(sum + weights[at++]), 1e-5) << "step " << step;
    }
  }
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
  for (int i = 0; i < shape.inputs; ++i) EXPECT_EQ(inPlace.inputSlots()[i], 0.0f);
  std::vector<float> inputs(16);
  float a[2], b[2];
  for (int step = 0; step < 500; ++step) {
    for (float& value : inputs) value = static_cast<float>(rng.uniform());
    copying.step(inputs.data(), a);
    std::copy(inputs.begin(), inputs.end(), inPlace.inputSlots());
    inPlace.step(b);
    ASSERT_EQ(a[0], b[0]) << "step " << step;
    ASSERT_EQ(a[1], b[1]) << "step " << step;
  }
}

TEST(ElmanNetwork, InACallersBlockStepsLikeInItsOwn) {
  // two networks in one allocation, one after the other, give what networks in their own
  // blocks give, to the bit; a copy of one takes a block of its own, so stepping it leaves
  // the original (and its neighbour in the allocation) as they were
  const NetworkShape shape;
  const size_t block = ElmanNetwork::blockFloats(shape);
  EXPECT_EQ(block % 16, 0u);  // whole lines
  std::vector<float, LineAligned<float>> storage(2 * block, 1.0f);
  std::span<float> all(storage);
  ElmanNetwork own[2] = {ElmanNetwork(shape), ElmanNetwork(shape)};
  ElmanNetwork inBlock[2] = {ElmanNetwork(shape, all.first(block)),
                             ElmanNetwork(shape, all.subspan(block, block))};
  EXPECT_TRUE(std::all_of(storage.begin(), storage.end(), [](float v) { return v == 0.0f; }));
  Rng rng(47);
  for (int n = 0; n < 2; ++n) {
    std::vector<double> weights(shape.weightCount());
    for (double& w : weights) w = rng.uniform(-1.0, 1.0);
    own[n].load(weights);
    inBlock[n].load(weights);
  }
  float a[2], b[2];
  for (int step = 0; step < 300; ++step) {
    for (int n = 0; n < 2; ++n) {
      for (int i = 0; i < shape.inputs; ++i) {
        const float value = static_cast<float>(rng.uniform());
        own[n].inputSlots()[i] = value;
        inBlock[n].inputSlots()[i] = value;
      }
      own[n].step(a);
      inBlock[n].step(b);
      ASSERT_EQ(a[0], b[0]) << "step " << step << " network " << n;
      ASSERT_EQ(a[1], b[1]) << "step " << step << " network " << n;
    }
  }
  const std::vector<float, LineAligned<float>> before = storage;
  ElmanNetwork copy = inBlock[0];
  for (int i = 0; i < shape.inputs; ++i) copy.inputSlots()[i] = 0.25f;
  copy.step(a);
  EXPECT_TRUE(std::equal(storage.begin(), storage.end(), before.begin()));
  ElmanNetwork assigned(shape);
  assigned = inBlock[1];  // likewise a copy assigned
  for (int i = 0; i < shape.inputs; ++i) assigned.inputSlots()[i] = 0.5f;
  assigned.step(a);
  EXPECT_TRUE(std::equal(storage.begin(), storage.end(), before.begin()));
  inBlock[0].step(b);  // the original's inputs are its own: the copy's step changed none of them
  own[0].step(a);
  EXPECT_EQ(a[0], b[0]);
  EXPECT_EQ(a[1], b[1]);
}

TEST(ElmanNetwork, RefusesABlockOfAnotherSizeOrOffALine) {
  const NetworkShape shape;
  const size_t block = ElmanNetwork::blockFloats(shape);
  std::vector<float, LineAligned<float>> storage(block + 16);
  std::span<float> all(storage);
  EXPECT_THROW(ElmanNetwork(shape, all.first(block - 16)), std::invalid_argument);
  EXPECT_THROW(ElmanNetwork(shape, all.first(block + 16)), std::invalid_argument);
  EXPECT_THROW(ElmanNetwork(shape, all.subspan(1, block)), std::invalid_argument);
  EXPECT_NO_THROW(ElmanNetwork(shape, all.subspan(16, block)));
}

// two networks stepped side by side give each what its own step gives, to the bit: the
// study's shape (both outputs of both in one tanh), more outputs, and shapes that fall back
void expectPairMatchesSteps(NetworkShape shape, uint64_t seed) {
  Rng rng(seed);
  std::vector<ElmanNetwork> alone(2, ElmanNetwork(shape)), paired(2, ElmanNetwork(shape));
  for (int n = 0; n < 2; ++n) {
    std::vector<double> weights(shape.weightCount());
    for (double& w : weights) w = rng.uniform(-1.0, 1.0);
    alone[n].load(weights);
    paired[n].load(weights);
  }
  const size_t outputs = static_cast<size_t>(shape.outputs);
  std::vector<float> a0(outputs), a1(outputs), p0(outputs), p1(outputs);
  for (int step = 0; step < 2000; ++step) {
    for (int n = 0; n < 2; ++n) {
      for (int i = 0; i < shape.inputs; ++i) {
        const float value = static_cast<float>(rng.uniform());
        alone[n].inputSlots()[i] = value;
        paired[n].inputSlots()[i] = value;
      }
    }
    alone[0].step(a0.data());
    alone[1].step(a1.data());
    ElmanNetwork::stepPair(paired[0], p0.data(), paired[1], p1.data());
    ASSERT_EQ(std::memcmp(a0.data(), p0.data(), outputs * sizeof(float)), 0) << "step " << step;
    ASSERT_EQ(std::memcmp(a1.data(), p1.data(), outputs * sizeof(float)), 0) << "step " << step;
    for (int n = 0; n < 2; ++n) {
      ASSERT_TRUE(std::equal(alone[n].hidden().begin(), alone[n].hidden().end(),
                             paired[n].hidden().begin()))
          << "step " << step << " network " << n;
    }
  }
}

TEST(ElmanNetwork, TwoSideBySideStepLikeEachAlone) {
  expectPairMatchesSteps({16, 16, 2}, 51);
  expectPairMatchesSteps({16, 16, 5}, 52);
  expectPairMatchesSteps({15, 16, 1}, 53);
  expectPairMatchesSteps({16, 7, 2}, 54);
}

// COUNT networks stepped by stepAll (four side by side, then two, then one; the next ones'
// lines asked for unless not FETCHAHEAD) give each what its own step gives, to the bit; SHAPES
// cycles over the networks (a mix makes stepAll fall back)
void expectAllMatchSteps(const std::vector<NetworkShape>& shapes, int count, uint64_t seed,
                         bool upcoming, bool fetchAhead = true) {
  Rng rng(seed);
  std::vector<ElmanNetwork> alone, together;
  for (int n = 0; n < count + 3; ++n) {
    const NetworkShape& shape = shapes[static_cast<size_t>(n) % shapes.size()];
    std::vector<double> weights(shape.weightCount());
    for (double& w : weights) w = rng.uniform(-1.0, 1.0);
    alone.emplace_back(shape);
    together.emplace_back(shape);
    alone.back().load(weights);
    together.back().load(weights);
  }
  std::vector<ElmanNetwork*> networks;
  std::vector<const ElmanNetwork*> next;
  for (int n = 0; n < count; ++n) networks.push_back(&together[static_cast<size_t>(n)]);
  for (int n = count; n < count + 3; ++n) next.push_back(&together[static_cast<size_t>(n)]);
  std::vector<std::vector<float>> a(static_cast<size_t>(count)), t(static_cast<size_t>(count));
  std::vector<float*> outputs;
  for (int n = 0; n < count; ++n) {
    const size_t k = static_cast<size_t>(n);
    a[k].resize(static_cast<size_t>(together[k].shape().outputs));
    t[k].resize(a[k].size());
    outputs.push_back(t[k].data());
  }
  for (int step = 0; step < 300; ++step) {
    for (int n = 0; n < count; ++n) {
      const size_t k = static_cast<size_t>(n);
      for (int i = 0; i < alone[k].shape().inputs; ++i) {
        const float value = static_cast<float>(rng.uniform());
        alone[k].inputSlots()[i] = value;
        together[k].inputSlots()[i] = value;
      }
      alone[k].step(a[k].data());
    }
    ElmanNetwork::stepAll(networks.data(), outputs.data(), count,
                          upcoming ? next.data() : nullptr, upcoming ? 3 : 0, fetchAhead);
    for (int n = 0; n < count; ++n) {
      const size_t k = static_cast<size_t>(n);
      ASSERT_EQ(std::memcmp(a[k].data(), t[k].data(), a[k].size() * sizeof(float)), 0)
          << "step " << step << " network " << n << " of " << count;
      ASSERT_TRUE(std::equal(alone[k].hidden().begin(), alone[k].hidden().end(),
                             together[k].hidden().begin()))
          << "step " << step << " network " << n << " of " << count;
    }
  }
}

TEST(ElmanNetwork, AllSideBySideStepLikeEachAlone) {
  for (int count = 0; count <= 9; ++count) {
    expectAllMatchSteps({{16, 16, 2}}, count, 60 + static_cast<uint64_t>(count), count % 2 == 0);
  }
  expectAllMatchSteps({{16, 16, 2}}, 8, 71, true);
  expectAllMatchSteps({{16, 16, 2}}, 8, 75, true, false);
  expectAllMatchSteps({{16, 16, 5}}, 9, 72, true);
  expectAllMatchSteps({{15, 16, 1}}, 8, 73, false);
  expectAllMatchSteps({{16, 7, 2}}, 5, 74, true);
  // a mix: the fours fall back to pairs and single steps
  expectAllMatchSteps({{16, 16, 2}, {16, 16, 2}, {16, 7, 2}, {16, 16, 3}}, 9, 75, true);
}

TEST(ElmanNetwork, RejectsAWrongWeightCount) {
  ElmanNetwork net({16, 16, 2});
  EXPECT_THROW(net.load(std::vector<double>(561, 0.0)), std::invalid_argument);
}

}  // namespace
}  // namespace swarmsim::medea
