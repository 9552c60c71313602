// elman_network.cpp — the fast network step and its plain reference.
#include "elman_network.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace swarmsim::medea {

ElmanNetwork::ElmanNetwork(NetworkShape shape)
    : shape_(shape),
      columns_(shape.inputs + 1 + shape.hidden),
      hiddenColumns_(static_cast<size_t>(columns_) * static_cast<size_t>(shape.hidden), 0.0),
      outputWeights_(static_cast<size_t>(shape.outputs) * static_cast<size_t>(shape.hidden + 1),
                     0.0),
      column_(static_cast<size_t>(columns_), 0.0),
      sums_(static_cast<size_t>(shape.hidden), 0.0) {
  resetContext();
}

void ElmanNetwork::load(std::span<const double> weights) {
  if (weights.size() != shape_.weightCount()) {
    throw std::invalid_argument("ElmanNetwork::load: " + std::to_string(weights.size()) +
                                " weights, expected " + std::to_string(shape_.weightCount()));
  }
  // the hidden rows of the genome are stored transposed, so the step's inner loop runs over
  // hidden units (independent sums the compiler vectorises) in the genome's summation order
  const size_t hidden = static_cast<size_t>(shape_.hidden);
  const size_t columns = static_cast<size_t>(columns_);
  for (size_t h = 0; h < hidden; ++h) {
    for (size_t j = 0; j < columns; ++j) hiddenColumns_[j * hidden + h] = weights[h * columns + j];
  }
  // the output rows keep the genome order
  std::copy(weights.begin() + static_cast<std::ptrdiff_t>(hidden * columns), weights.end(),
            outputWeights_.begin());
  resetContext();
}

void ElmanNetwork::resetContext() {
  std::fill(column_.begin(), column_.end(), 0.0);
  column_[static_cast<size_t>(shape_.inputs)] = 1.0;  // the bias input
}

namespace {

// four and eight doubles as one vector (GCC/Clang vector extension): one AVX-512 register, two
// AVX registers or four SSE registers, whichever target the clone is built for. Plain IEEE
// arithmetic per lane and no fused multiply-add (the build passes -ffp-contract=off), so every
// target gives the same bits.
using Quad = double __attribute__((vector_size(32)));
using QuadBits = int64_t __attribute__((vector_size(32)));
using Oct = double __attribute__((vector_size(64)));
using OctBits = int64_t __attribute__((vector_size(64)));
// a vector from and to any double's address (the context starts at column 17); memcpy, because
// clang emits aligned moves through a pointer to an under-aligned vector type
template <class V>
[[gnu::always_inline]] inline void loadVector(const double* from, V& to) {
  __builtin_memcpy(&to, from, sizeof to);
}
template <class V>
[[gnu::always_inline]] inline void storeVector(const V& from, double* to) {
  __builtin_memcpy(to, &from, sizeof from);
}
// the low and high four lanes of an Oct (out-parameters: clang refuses a function returning a
// 32-byte vector in the clone built without AVX, even inlined)
[[gnu::always_inline]] inline void halves(const Oct& v, Quad& low, Quad& high) {
  low = Quad{v[0], v[1], v[2], v[3]};
  high = Quad{v[4], v[5], v[6], v[7]};
}

// the 16-unit network step. A hidden unit's sum is (inputs and bias) + (context), each part
// added in genome order, exactly as the reference does; the two parts are independent chains
// the processor overlaps. The sums (2 vectors of 8 per part) stay in registers while the
// columns stream past. The two outputs are summed four lanes at a time and then across the
// lanes (an order the reference does not share; outputs are not fed back, so that difference
// stays ~1e-16). Built for AVX-512, AVX2 and the x86-64 baseline, picked when the plugin loads.
__attribute__((target_clones("avx512f", "avx2", "default"))) void step16(
    const double* __restrict hiddenColumns, const double* __restrict outputWeights,
    double* __restrict column, int inputs, int outputs, double* __restrict result) {
  const int fed = inputs + 1;  // the inputs and the bias
  const int columns = fed + 16;
  // (the sums as named values, not an array: the compiler keeps them in registers instead of
  // zeroing a copy on the stack)
  Oct fed0 = {}, fed1 = {};
  for (int j = 0; j < fed; ++j, hiddenColumns += 16) {
    const double value = column[j];
    Oct w0, w1;
    loadVector(hiddenColumns, w0);
    loadVector(hiddenColumns + 8, w1);
    fed0 += w0 * value;
    fed1 += w1 * value;
  }
  Oct context0 = {}, context1 = {};
  for (int j = fed; j < columns; ++j, hiddenColumns += 16) {
    const double value = column[j];
    Oct w0, w1;
    loadVector(hiddenColumns, w0);
    loadVector(hiddenColumns + 8, w1);
    context0 += w0 * value;
    context1 += w1 * value;
  }
  // the new hidden activations overwrite the context (both halves computed, then stored)
  Oct hidden0, hidden1;
  tanhInto<Oct, OctBits>(fed0 + context0, hidden0);
  tanhInto<Oct, OctBits>(fed1 + context1, hidden1);
  storeVector(hidden0, column + inputs + 1);
  storeVector(hidden1, column + inputs + 1 + 8);
  Quad hidden[4];
  halves(hidden0, hidden[0], hidden[1]);
  halves(hidden1, hidden[2], hidden[3]);
  // each output: four partial sums over the hidden units, added up, plus the bias; then the
  // activations of up to four outputs at once (the same operations per lane as activation())
  for (int first = 0; first < outputs; first += 4) {
    Quad sums4 = {};
    const int here = std::min(4, outputs - first);
    for (int o = 0; o < here; ++o, outputWeights += 17) {
      Quad partial = {};
      for (int k = 0; k < 4; ++k) {
        Quad weights;
        loadVector(outputWeights + 4 * k, weights);
        partial += weights * hidden[k];
      }
      sums4[o] = ((partial[0] + partial[1]) + (partial[2] + partial[3])) + outputWeights[16];
    }
    Quad activations;
    tanhInto<Quad, QuadBits>(sums4, activations);
    for (int o = 0; o < here; ++o) result[first + o] = activations[o];
  }
}

// the step for any number of hidden units, in the reference's order
void stepAny(const double* __restrict hiddenColumns, const double* __restrict outputWeights,
             double* __restrict column, double* __restrict sums, const NetworkShape& shape,
             double* __restrict result) {
  const int hidden = shape.hidden;
  const int fed = shape.inputs + 1;
  const double* contextColumns = hiddenColumns + fed * hidden;
  double* context = column + fed;
  for (int h = 0; h < hidden; ++h) {
    double fedSum = 0.0;
    for (int j = 0; j < fed; ++j) fedSum += hiddenColumns[j * hidden + h] * column[j];
    double contextSum = 0.0;
    for (int k = 0; k < hidden; ++k) contextSum += contextColumns[k * hidden + h] * context[k];
    sums[h] = fedSum + contextSum;
  }
  for (int h = 0; h < hidden; ++h) context[h] = activation(sums[h]);
  for (int o = 0; o < shape.outputs; ++o, outputWeights += hidden + 1) {
    double sum = 0.0;
    for (int h = 0; h < hidden; ++h) sum += outputWeights[h] * context[h];
    sum += outputWeights[hidden];
    result[o] = activation(sum);
  }
}

}  // namespace

void ElmanNetwork::step(const double* inputs, double* outputs) {
  // the column holds [inputs, 1, previous hidden]; only the inputs change here
  std::copy(inputs, inputs + shape_.inputs, column_.data());
  step(outputs);
}

void ElmanNetwork::step(double* outputs) {
  double* column = column_.data();
  if (shape_.hidden == 16) {
    step16(hiddenColumns_.data(), outputWeights_.data(), column, shape_.inputs, shape_.outputs,
           outputs);
  } else {
    stepAny(hiddenColumns_.data(), outputWeights_.data(), column, sums_.data(), shape_, outputs);
  }
}

std::span<const double> ElmanNetwork::hidden() const {
  return {column_.data() + shape_.inputs + 1, static_cast<size_t>(shape_.hidden)};
}

void referenceElmanStep(const NetworkShape& shape, std::span<const double> weights,
                        std::vector<double>& context, const double* inputs, double* outputs) {
  // each hidden unit: tanh((inputs and bias) + (previous hidden activations))
  std::vector<double> next(static_cast<size_t>(shape.hidden));
  size_t at = 0;
  for (int h = 0; h < shape.hidden; ++h) {
    double fed = 0.0;
    for (int i = 0; i < shape.inputs; ++i) fed += weights[at++] * inputs[i];
    fed += weights[at++] * 1.0;
    double recurrent = 0.0;
    for (int k = 0; k < shape.hidden; ++k) {
      recurrent += weights[at++] * context[static_cast<size_t>(k)];
    }
    next[static_cast<size_t>(h)] = activation(fed + recurrent);
  }
  context = next;
  // each output: the new hidden activations, then its bias
  for (int o = 0; o < shape.outputs; ++o) {
    double sum = 0.0;
    for (int k = 0; k < shape.hidden; ++k) sum += weights[at++] * context[static_cast<size_t>(k)];
    sum += weights[at++];
    outputs[o] = activation(sum);
  }
}

}  // namespace swarmsim::medea
