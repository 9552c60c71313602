// elman_network.cpp — the fast network step and its plain reference.
#include "elman_network.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "simd/vector.h"

namespace swarmsim::medea {

ElmanNetwork::ElmanNetwork(NetworkShape shape)
    : shape_(shape),
      columns_(shape.inputs + 1 + shape.hidden) {
  const size_t hidden = static_cast<size_t>(shape.hidden);
  const size_t columns = static_cast<size_t>(columns_);
  outputAt_ = wholeLines(columns * hidden);
  columnAt_ = outputAt_ + wholeLines(static_cast<size_t>(shape.outputs) * (hidden + 1));
  sumsAt_ = columnAt_ + wholeLines(columns);
  floats_.assign(sumsAt_ + wholeLines(hidden), 0.0f);
  resetContext();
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
  // the output rows keep the genome order
  const size_t outputStart = hidden * columns;
  for (size_t w = outputStart; w < weights.size(); ++w) {
    outputWeights()[w - outputStart] = static_cast<float>(weights[w]);
  }
  resetContext();
}

void ElmanNetwork::resetContext() {
  std::fill(column(), column() + columns_, 0.0f);
  column()[shape_.inputs] = 1.0f;  // the bias input
}

namespace {

// sixteen, eight and four floats as one vector (core/simd/vector.h): one AVX-512 register, two
// AVX registers or four SSE registers, whichever target the function is built for
using Sixteen = simd::Float16;
using Four = simd::Float4v;
using FourBits = simd::Int4v;
using SixteenBits = simd::Int16;
using simd::foldSixteen;
using simd::loadVector;
using simd::storeVector;

// the OUTPUTS outputs of 16 hidden units HIDDEN into RESULT: each output's sixteen products
// folded in halves, plus its bias, then the activations of up to four at once
[[gnu::always_inline]] inline void outputsOf(const float* __restrict outputWeights,
                                             const Sixteen& hidden, int outputs,
                                             float* __restrict result) {
  for (int first = 0; first < outputs; first += 4) {
    Four sums4 = {};
    const int here = std::min(4, outputs - first);
    for (int o = 0; o < here; ++o, outputWeights += 17) {
      Sixteen w;
      loadVector(outputWeights, w);
      sums4[o] = foldSixteen(w * hidden) + outputWeights[16];
    }
    Four activations;
    tanhInto<Four, FourBits>(sums4, activations);
    for (int o = 0; o < here; ++o) result[first + o] = activations[o];
  }
}

// the new hidden activations of N 16-unit networks, their chains side by side (N = 2: two
// independent chains for the processor to overlap), each network's four chains of each hidden
// unit's sum (even and odd fed columns, even and odd context columns) as elman_network.h
// orders them, sixteen units per vector, in registers while the columns stream past; then
// the tanh of all sixteen, which overwrites the context
template <int N>
[[gnu::always_inline]] inline void hiddenStep(const float* const (&hiddenColumns)[N],
                                              float* const (&column)[N], int fed,
                                              Sixteen (&hidden)[N]) {
  Sixteen evenFed[N] = {}, oddFed[N] = {}, evenContext[N] = {}, oddContext[N] = {};
  // columns J and J + 1 of each network into its EVEN and ODD chains
  const auto addPair = [&](int j, Sixteen(&even)[N], Sixteen(&odd)[N])
      __attribute__((always_inline)) {
    for (int n = 0; n < N; ++n) {
      Sixteen first, second;
      loadVector(hiddenColumns[n] + 16 * j, first);
      loadVector(hiddenColumns[n] + 16 * (j + 1), second);
      even[n] += first * column[n][j];
      odd[n] += second * column[n][j + 1];
    }
  };
  int j = 0;
  for (; j + 1 < fed; j += 2) addPair(j, evenFed, oddFed);
  if (j < fed) {
    for (int n = 0; n < N; ++n) {
      Sixteen even;
      loadVector(hiddenColumns[n] + 16 * j, even);
      evenFed[n] += even * column[n][j];
    }
  }
  for (int k = fed; k < fed + 16; k += 2) addPair(k, evenContext, oddContext);
  for (int n = 0; n < N; ++n) {
    tanhInto<Sixteen, SixteenBits>((evenFed[n] + oddFed[n]) + (evenContext[n] + oddContext[n]),
                                   hidden[n]);
    storeVector(hidden[n], column[n] + fed);
  }
}

// the 16-unit network step: the hidden layer (hiddenStep), then each output as sixteen
// products folded in halves; the activations of up to four outputs at once. Built for
// AVX-512, AVX2 and the x86-64 baseline, picked when the plugin loads.
SWARMSIM_CLONES_AVX512_AVX2 void step16(
    const float* __restrict hiddenColumns, const float* __restrict outputWeights,
    float* __restrict column, int inputs, int outputs, float* __restrict result) {
  Sixteen hidden[1];
  hiddenStep<1>({hiddenColumns}, {column}, inputs + 1, hidden);
  outputsOf(outputWeights, hidden[0], outputs, result);
}

// step16 for two networks side by side: the same operations on each, so the same bits as two
// step16 calls
SWARMSIM_CLONES_AVX512_AVX2 void step16Pair(
    const float* __restrict hiddenA, const float* __restrict outputA, float* __restrict columnA,
    float* __restrict resultA, const float* __restrict hiddenB, const float* __restrict outputB,
    float* __restrict columnB, float* __restrict resultB, int inputs, int outputs) {
  Sixteen hidden[2];
  hiddenStep<2>({hiddenA, hiddenB}, {columnA, columnB}, inputs + 1, hidden);
  if (outputs == 2) {
    // both networks' two outputs in one tanh
    Sixteen wA0, wA1, wB0, wB1;
    loadVector(outputA, wA0);
    loadVector(outputA + 17, wA1);
    loadVector(outputB, wB0);
    loadVector(outputB + 17, wB1);
    Four sums4 = {
        foldSixteen(wA0 * hidden[0]) + outputA[16], foldSixteen(wA1 * hidden[0]) + outputA[33],
        foldSixteen(wB0 * hidden[1]) + outputB[16], foldSixteen(wB1 * hidden[1]) + outputB[33]};
    Four activations;
    tanhInto<Four, FourBits>(sums4, activations);
    resultA[0] = activations[0];
    resultA[1] = activations[1];
    resultB[0] = activations[2];
    resultB[1] = activations[3];
    return;
  }
  outputsOf(outputA, hidden[0], outputs, resultA);
  outputsOf(outputB, hidden[1], outputs, resultB);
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

// the step for any number of hidden units, in the same order (SUMS: H floats of room)
void stepAny(const float* __restrict hiddenColumns, const float* __restrict outputWeights,
             float* __restrict column, float* __restrict sums, const NetworkShape& shape,
             float* __restrict result) {
  const int hidden = shape.hidden;
  const int fed = shape.inputs + 1;
  const float* contextColumns = hiddenColumns + fed * hidden;
  float* context = column + fed;
  for (int h = 0; h < hidden; ++h) {
    float part[4] = {0.0f, 0.0f, 0.0f, 0.0f};  // even fed, odd fed, even context, odd context
    for (int j = 0; j < fed; ++j) part[j % 2] += hiddenColumns[j * hidden + h] * column[j];
    for (int k = 0; k < hidden; ++k) {
      part[2 + k % 2] += contextColumns[k * hidden + h] * context[k];
    }
    sums[h] = (part[0] + part[1]) + (part[2] + part[3]);
  }
  for (int h = 0; h < hidden; ++h) context[h] = activation(sums[h]);
  for (int o = 0; o < shape.outputs; ++o, outputWeights += hidden + 1) {
    for (int h = 0; h < hidden; ++h) sums[h] = outputWeights[h] * context[h];
    result[o] = activation(foldInHalves(sums, hidden) + outputWeights[hidden]);
  }
}

}  // namespace

void ElmanNetwork::step(const float* inputs, float* outputs) {
  // the column holds [inputs, 1, previous hidden]; only the inputs change here
  std::copy(inputs, inputs + shape_.inputs, column());
  step(outputs);
}

void ElmanNetwork::step(float* outputs) {
  if (shape_.hidden == 16) {
    step16(hiddenColumns(), outputWeights(), column(), shape_.inputs, shape_.outputs, outputs);
  } else {
    stepAny(hiddenColumns(), outputWeights(), column(), sums(), shape_, outputs);
  }
}

void ElmanNetwork::stepPair(ElmanNetwork& a, float* outputsA, ElmanNetwork& b, float* outputsB) {
  if (a.shape_.hidden != 16 || b.shape_.hidden != 16 || a.shape_.inputs != b.shape_.inputs ||
      a.shape_.outputs != b.shape_.outputs) {
    a.step(outputsA);
    b.step(outputsB);
    return;
  }
  step16Pair(a.hiddenColumns(), a.outputWeights(), a.column(), outputsA, b.hiddenColumns(),
             b.outputWeights(), b.column(), outputsB, a.shape_.inputs, a.shape_.outputs);
}

std::span<const float> ElmanNetwork::hidden() const {
  return {column() + shape_.inputs + 1, static_cast<size_t>(shape_.hidden)};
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
