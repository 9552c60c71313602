// elman_network.cpp — the fast network step and its plain reference.
#include "elman_network.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "simd/vector.h"

namespace swarmsim::medea {

namespace {

// where the parts of a network's block start (elman_network.h), in floats from its start
struct Offsets {
  size_t outputRow, output, biases, inputs, context, sums, size;
};
[[gnu::always_inline]] inline Offsets offsetsOf(int inputs, int hidden, int outputs) {
  const size_t h = static_cast<size_t>(hidden);
  Offsets at;
  at.outputRow = wholeLines(h);
  at.output = wholeLines(static_cast<size_t>(inputs + 1 + hidden) * h);
  at.biases = at.output + static_cast<size_t>(outputs) * at.outputRow;
  at.inputs = at.biases + wholeLines(static_cast<size_t>(outputs));
  at.context = at.inputs + wholeLines(static_cast<size_t>(inputs));
  at.sums = at.context + wholeLines(h);
  at.size = at.sums + wholeLines(h);
  return at;
}

}  // namespace

size_t ElmanNetwork::blockFloats(NetworkShape shape) {
  return offsetsOf(shape.inputs, shape.hidden, shape.outputs).size;
}

void ElmanNetwork::layOut() {
  const Offsets at = offsetsOf(shape_.inputs, shape_.hidden, shape_.outputs);
  outputRow_ = at.outputRow;
  outputAt_ = at.output;
  outputBiasAt_ = at.biases;
  inputsAt_ = at.inputs;
  contextAt_ = at.context;
  sumsAt_ = at.sums;
  blockSize_ = at.size;
}

ElmanNetwork::ElmanNetwork(NetworkShape shape)
    : shape_(shape), columns_(shape.inputs + 1 + shape.hidden) {
  layOut();
  floats_.assign(blockSize_, 0.0f);
  block_ = floats_.data();
}

ElmanNetwork::ElmanNetwork(NetworkShape shape, std::span<float> block)
    : shape_(shape), columns_(shape.inputs + 1 + shape.hidden) {
  layOut();
  const uintptr_t offset = reinterpret_cast<uintptr_t>(block.data()) % kCacheLine;
  if (block.size() != blockSize_ || offset != 0) {
    throw std::invalid_argument("ElmanNetwork: a block of " + std::to_string(blockSize_) +
                                " floats from a cache line's start is needed, not " +
                                std::to_string(block.size()) + " floats at offset " +
                                std::to_string(offset));
  }
  block_ = block.data();
  std::fill(block_, block_ + blockSize_, 0.0f);
}

ElmanNetwork::ElmanNetwork(const ElmanNetwork& other)
    : shape_(other.shape_), columns_(other.columns_) {
  layOut();
  floats_.assign(other.block_, other.block_ + other.blockSize_);
  block_ = floats_.data();
}

ElmanNetwork& ElmanNetwork::operator=(const ElmanNetwork& other) {
  // (a copy of its own, moved in: the copy constructor's block, and safe for self-assignment)
  if (this != &other) *this = ElmanNetwork(other);
  return *this;
}

void ElmanNetwork::load(std::span<const double> weights) {
  if (weights.size() != shape_.weightCount()) {
    throw std::invalid_argument("ElmanNetwork::load: " + std::to_string(weights.size()) +
                                " weights, expected " + std::to_string(shape_.weightCount()));
  }
  // the hidden rows of the genome are stored transposed (and rounded to float), so the step's
  // inner loop runs over hidden units: independent sums the compiler vectorises
  const size_t hidden = static_cast<size_t>(shape_.hidden);
  const size_t columns = static_cast<size_t>(columns_);
  for (size_t h = 0; h < hidden; ++h) {
    for (size_t j = 0; j < columns; ++j) {
      hiddenColumns()[j * hidden + h] = static_cast<float>(weights[h * columns + j]);
    }
  }
  // each output row from a line's start, its bias apart
  const double* output = weights.data() + hidden * columns;
  for (size_t o = 0; o < static_cast<size_t>(shape_.outputs); ++o, output += hidden + 1) {
    for (size_t h = 0; h < hidden; ++h) {
      outputWeights()[o * outputRow_ + h] = static_cast<float>(output[h]);
    }
    outputBiases()[o] = static_cast<float>(output[hidden]);
  }
  std::fill(inputs(), inputs() + shape_.inputs, 0.0f);
  resetContext();
}

void ElmanNetwork::resetContext() {
  std::fill(context(), context() + shape_.hidden, 0.0f);
}

namespace {

// sixteen, eight and four floats as one vector (core/simd/vector.h): one AVX-512 register, two
// AVX registers or four SSE registers, whichever target the function is built for
using Sixteen = simd::Float16;
using Eight = simd::Float8;
using Four = simd::Float4v;
using EightBits = simd::Int8;
using FourBits = simd::Int4v;
using SixteenBits = simd::Int16;
using simd::foldSixteen;
using simd::foldSixteenEight;
using simd::loadVector;
using simd::storeVector;

// one network's parts, as the 16-unit kernels read them
struct Parts {
  const float* columns;  // the hidden columns, one line each
  const float* output;   // the output rows, one line each
  const float* biases;   // the output biases
  const float* inputs;
  float* context;        // the previous hidden activations, overwritten with the new
  float* result;         // the outputs
};

// the parts of the 16-unit network of INPUTS inputs and OUTPUTS outputs in BLOCK (the
// kernels work them out in registers from the block: a structure passed in memory was copied
// through vector stores and read back, 1.7x slower)
[[gnu::always_inline]] inline Parts partsOf(float* block, int inputs, int outputs,
                                            float* result) {
  const Offsets at = offsetsOf(inputs, 16, outputs);
  return {block, block + at.output, block + at.biases, block + at.inputs, block + at.context,
          result};
}

// the OUTPUTS outputs of 16 hidden units HIDDEN into RESULT: each output's sixteen products
// folded in halves, plus its bias, then the activations of up to four at once
[[gnu::always_inline]] inline void outputsOf(const Parts& net, const Sixteen& hidden,
                                             int outputs) {
  for (int first = 0; first < outputs; first += 4) {
    Four sums4 = {};
    const int here = std::min(4, outputs - first);
    for (int o = 0; o < here; ++o) {
      Sixteen w;
      loadVector(net.output + 16 * (first + o), w);
      sums4[o] = foldSixteen(w * hidden) + net.biases[first + o];
    }
    Four activations;
    tanhInto<Four, FourBits>(sums4, activations);
    for (int o = 0; o < here; ++o) net.result[first + o] = activations[o];
  }
}

// the new hidden activations of N 16-unit networks of INPUTS inputs, their chains side by side
// (independent chains for the processor to overlap), each network's four chains of each
// hidden unit's sum (even and odd fed columns, even and odd context columns) as
// elman_network.h orders them, sixteen units per vector, in registers while the columns
// stream past; then the tanh of all sixteen, which overwrites the context
template <int N>
[[gnu::always_inline]] inline void hiddenStep(const Parts (&net)[N], int inputs,
                                              Sixteen (&hidden)[N], const float* const* ahead) {
  // line LINE of network N of the next ones, asked for as the same line of this one is read
  // (spread over the step: a burst of them at its start filled the miss buffers and was 20%
  // slower than none)
  const auto fetch = [&](int n, int line) __attribute__((always_inline)) {
    if (ahead != nullptr) __builtin_prefetch(ahead[n] + 16 * line);
  };
  Sixteen evenFed[N] = {}, oddFed[N] = {}, evenContext[N] = {}, oddContext[N] = {};
  // the inputs J and J + 1 of each network into its fed chains
#pragma GCC unroll 16
  for (int j = 0; j + 1 < inputs; j += 2) {
    for (int n = 0; n < N; ++n) {
      Sixteen first, second;
      loadVector(net[n].columns + 16 * j, first);
      loadVector(net[n].columns + 16 * (j + 1), second);
      evenFed[n] += first * net[n].inputs[j];
      oddFed[n] += second * net[n].inputs[j + 1];
      fetch(n, j);
      fetch(n, j + 1);
    }
  }
  // the last input of an odd count, then the bias column (fed value INPUTS, times 1)
  for (int n = 0; n < N; ++n) {
    Sixteen last, bias;
    loadVector(net[n].columns + 16 * inputs, bias);
    if (inputs % 2 == 1) {
      loadVector(net[n].columns + 16 * (inputs - 1), last);
      evenFed[n] += last * net[n].inputs[inputs - 1];
      oddFed[n] += bias;
    } else {
      evenFed[n] += bias;
    }
  }
  // the context columns K and K + 1 into the context chains
  const int fed = inputs + 1;
#pragma GCC unroll 16
  for (int k = 0; k < 16; k += 2) {
    for (int n = 0; n < N; ++n) {
      Sixteen first, second;
      loadVector(net[n].columns + 16 * (fed + k), first);
      loadVector(net[n].columns + 16 * (fed + k + 1), second);
      evenContext[n] += first * net[n].context[k];
      oddContext[n] += second * net[n].context[k + 1];
      fetch(n, fed + k);
      fetch(n, fed + k + 1);
    }
  }
  for (int n = 0; n < N; ++n) {
    tanhInto<Sixteen, SixteenBits>((evenFed[n] + oddFed[n]) + (evenContext[n] + oddContext[n]),
                                   hidden[n]);
    storeVector(hidden[n], net[n].context);
  }
}

// the 16-unit networks' step: the hidden layer (hiddenStep), then each output as sixteen
// products folded in halves. The study's 16 inputs and 2 outputs as constants (the loops
// unrolled whole), any other counts as they are.
template <int N, class Finish>
[[gnu::always_inline]] inline void step16Of(float* const* blocks, float* const* results,
                                            int inputs, int outputs, Finish finish,
                                            const float* const* ahead = nullptr) {
  const auto run = [&](int fed, int out) __attribute__((always_inline)) {
    Parts net[N];
    for (int n = 0; n < N; ++n) net[n] = partsOf(blocks[n], fed, out, results[n]);
    Sixteen hidden[N];
    hiddenStep<N>(net, fed, hidden, ahead);
    // the next ones' other lines: the bias column, the outputs, the inputs and the context
    if (ahead != nullptr) {
      const Offsets at = offsetsOf(fed, 16, out);
      for (int n = 0; n < N; ++n) {
        __builtin_prefetch(ahead[n] + 16 * fed);
        for (size_t line = at.output; line < at.sums; line += 16) {
          __builtin_prefetch(ahead[n] + line);
        }
      }
    }
    finish(net, hidden, out);
  };
  if (inputs == 16 && outputs == 2) {
    run(16, 2);
  } else {
    run(inputs, outputs);
  }
}

// one network: the activations of up to four outputs at once. Built for AVX-512, AVX2 and the
// x86-64 baseline, picked when the plugin loads.
SWARMSIM_CLONES_AVX512_AVX2 void step16(float* const* blocks, float* const* results, int inputs,
                                        int outputs) {
  step16Of<1>(blocks, results, inputs, outputs,
              [](const Parts(&net)[1], const Sixteen(&hidden)[1], int out)
                  __attribute__((always_inline)) { outputsOf(net[0], hidden[0], out); });
}

// two networks side by side: the same operations on each, so the same bits as two step16
// calls; with two outputs each, the four in one tanh
SWARMSIM_CLONES_AVX512_AVX2 void step16Pair(float* const* blocks, float* const* results,
                                            int inputs, int outputs) {
  step16Of<2>(blocks, results, inputs, outputs,
              [](const Parts(&net)[2], const Sixteen(&hidden)[2], int out)
                  __attribute__((always_inline)) {
                    if (out != 2) {
                      outputsOf(net[0], hidden[0], out);
                      outputsOf(net[1], hidden[1], out);
                      return;
                    }
                    const Parts &a = net[0], &b = net[1];
                    Sixteen wA0, wA1, wB0, wB1;
                    loadVector(a.output, wA0);
                    loadVector(a.output + 16, wA1);
                    loadVector(b.output, wB0);
                    loadVector(b.output + 16, wB1);
                    Four sums4 = {foldSixteen(wA0 * hidden[0]) + a.biases[0],
                                  foldSixteen(wA1 * hidden[0]) + a.biases[1],
                                  foldSixteen(wB0 * hidden[1]) + b.biases[0],
                                  foldSixteen(wB1 * hidden[1]) + b.biases[1]};
                    Four activations;
                    tanhInto<Four, FourBits>(sums4, activations);
                    a.result[0] = activations[0];
                    a.result[1] = activations[1];
                    b.result[0] = activations[2];
                    b.result[1] = activations[3];
                  });
}

// four networks side by side; with two outputs each, the eight outputs' products folded
// together (foldSixteenEight: the same sums as foldSixteen) and their activations in one tanh
SWARMSIM_CLONES_AVX512_AVX2 void step16Four(float* const* blocks, float* const* results,
                                            int inputs, int outputs, const float* const* ahead) {
  step16Of<4>(blocks, results, inputs, outputs,
              [](const Parts(&net)[4], const Sixteen(&hidden)[4], int out)
                  __attribute__((always_inline)) {
                    if (out != 2) {
                      for (int n = 0; n < 4; ++n) outputsOf(net[n], hidden[n], out);
                      return;
                    }
                    Sixteen products[8];
                    Eight biases;
                    for (int n = 0; n < 4; ++n) {
                      Sixteen w0, w1;
                      loadVector(net[n].output, w0);
                      loadVector(net[n].output + 16, w1);
                      products[2 * n] = w0 * hidden[n];
                      products[2 * n + 1] = w1 * hidden[n];
                      biases[2 * n] = net[n].biases[0];
                      biases[2 * n + 1] = net[n].biases[1];
                    }
                    Eight sums, activations;
                    foldSixteenEight(products, sums);
                    tanhInto<Eight, EightBits>(sums + biases, activations);
                    for (int n = 0; n < 4; ++n) {
                      net[n].result[0] = activations[2 * n];
                      net[n].result[1] = activations[2 * n + 1];
                    }
                  }, ahead);
}

// the H products P folded in halves, in place (the order of elman_network.h); returns the sum
float foldInHalves(float* p, int n) {
  while (n > 1) {
    const int m = (n + 1) / 2;
    for (int i = 0; i < n - m; ++i) p[i] = p[i] + p[i + m];
    n = m;
  }
  return n == 1 ? p[0] : 0.0f;
}

// the step for any number of hidden units, in the same order (SUMS: H floats of room; ROW:
// floats from one output row to the next)
void stepAny(const float* __restrict hiddenColumns, const float* __restrict outputWeights,
             size_t row, const float* __restrict outputBiases, const float* __restrict inputs,
             float* __restrict context, float* __restrict sums, const NetworkShape& shape,
             float* __restrict result) {
  const int hidden = shape.hidden;
  const int fed = shape.inputs + 1;
  const float* biasColumn = hiddenColumns + shape.inputs * hidden;
  const float* contextColumns = hiddenColumns + fed * hidden;
  for (int h = 0; h < hidden; ++h) {
    float part[4] = {0.0f, 0.0f, 0.0f, 0.0f};  // even fed, odd fed, even context, odd context
    for (int j = 0; j < shape.inputs; ++j) part[j % 2] += hiddenColumns[j * hidden + h] * inputs[j];
    part[shape.inputs % 2] += biasColumn[h];  // (times the bias input, 1)
    for (int k = 0; k < hidden; ++k) {
      part[2 + k % 2] += contextColumns[k * hidden + h] * context[k];
    }
    sums[h] = (part[0] + part[1]) + (part[2] + part[3]);
  }
  for (int h = 0; h < hidden; ++h) context[h] = activation(sums[h]);
  for (int o = 0; o < shape.outputs; ++o, outputWeights += row) {
    for (int h = 0; h < hidden; ++h) sums[h] = outputWeights[h] * context[h];
    result[o] = activation(foldInHalves(sums, hidden) + outputBiases[o]);
  }
}

}  // namespace

void ElmanNetwork::step(const float* inputs, float* outputs) {
  // only the inputs change here
  std::copy(inputs, inputs + shape_.inputs, this->inputs());
  step(outputs);
}

void ElmanNetwork::step(float* outputs) {
  if (shape_.hidden == 16) {
    float* blocks[1] = {block_};
    float* results[1] = {outputs};
    step16(blocks, results, shape_.inputs, shape_.outputs);
  } else {
    stepAny(hiddenColumns(), outputWeights(), outputRow_, outputBiases(), inputs(), context(),
            sums(), shape_, outputs);
  }
}

void ElmanNetwork::stepPair(ElmanNetwork& a, float* outputsA, ElmanNetwork& b, float* outputsB) {
  if (a.shape_.hidden != 16 || b.shape_.hidden != 16 || a.shape_.inputs != b.shape_.inputs ||
      a.shape_.outputs != b.shape_.outputs) {
    a.step(outputsA);
    b.step(outputsB);
    return;
  }
  float* blocks[2] = {a.block_, b.block_};
  float* results[2] = {outputsA, outputsB};
  step16Pair(blocks, results, a.shape_.inputs, a.shape_.outputs);
}

void ElmanNetwork::stepAll(ElmanNetwork* const* networks, float* const* outputs, int count,
                           const ElmanNetwork* const* upcoming, int upcomingCount,
                           bool fetchAhead) {
  int k = 0;
  // (four side by side while the next four share the first one's 16-unit shape)
  for (; k + 3 < count; k += 4) {
    const NetworkShape& shape = networks[k]->shape_;
    bool same = shape.hidden == 16;
    for (int n = 1; n < 4; ++n) {
      const NetworkShape& other = networks[k + n]->shape_;
      same = same && other.hidden == 16 && other.inputs == shape.inputs &&
             other.outputs == shape.outputs;
    }
    if (!same) break;
    // (the four after these, of this call's or the upcoming ones; a missing one's lines are
    // this network's own, which are there already)
    float* blocks[4];
    const float* ahead[4];
    for (int n = 0; n < 4; ++n) {
      blocks[n] = networks[k + n]->block_;
      const int next = k + 4 + n;
      ahead[n] = next < count                   ? networks[next]->block_
                 : next - count < upcomingCount ? upcoming[next - count]->block_
                                                : blocks[n];
    }
    step16Four(blocks, outputs + k, shape.inputs, shape.outputs,
               fetchAhead && count + upcomingCount > k + 4 ? ahead : nullptr);
  }
  for (; k + 1 < count; k += 2) stepPair(*networks[k], outputs[k], *networks[k + 1], outputs[k + 1]);
  if (k < count) networks[k]->step(outputs[k]);
}

std::span<const float> ElmanNetwork::hidden() const {
  return {context(), static_cast<size_t>(shape_.hidden)};
}

void referenceElmanStep(const NetworkShape& shape, std::span<const double> weights,
                        std::vector<float>& context, const float* inputs, float* outputs) {
  // the genome's weights, rounded to float
  std::vector<float> w(weights.begin(), weights.end());
  size_t at = 0;
  // each hidden unit: tanh((A + B) + (C + D)), A and B the products of the even and odd
  // fed values (the inputs, then the bias), C and D those of the even and odd context values
  std::vector<float> next(static_cast<size_t>(shape.hidden));
  for (int h = 0; h < shape.hidden; ++h) {
    float a = 0.0f, b = 0.0f, c = 0.0f, d = 0.0f;
    for (int i = 0; i <= shape.inputs; ++i) {
      const float value = i < shape.inputs ? inputs[i] : 1.0f;
      const float product = w[at++] * value;
      if (i % 2 == 0) {
        a += product;
      } else {
        b += product;
      }
    }
    for (int k = 0; k < shape.hidden; ++k) {
      const float product = w[at++] * context[static_cast<size_t>(k)];
      if (k % 2 == 0) {
        c += product;
      } else {
        d += product;
      }
    }
    next[static_cast<size_t>(h)] = activation((a + b) + (c + d));
  }
  context = next;
  // each output: the products with the new hidden activations folded in halves, then its bias
  std::vector<float> products(static_cast<size_t>(shape.hidden));
  for (int o = 0; o < shape.outputs; ++o) {
    for (int k = 0; k < shape.hidden; ++k) {
      products[static_cast<size_t>(k)] = w[at++] * context[static_cast<size_t>(k)];
    }
    const float sum = foldInHalves(products.data(), shape.hidden);
    outputs[o] = activation(sum + w[at++]);
  }
}

}  // namespace swarmsim::medea
