// elman_network.h — the controller network of MODEL.md §5: an Elman recurrent network.
//
// inputs (+ a bias input fixed at 1) and the previous hidden activations (the context) feed
// one hidden layer of tanh units; the new hidden activations feed the tanh outputs.
//
// Weight layout in the genome (doubles, in this order):
//   for each hidden unit h = 0..H-1:  w(h, input 0..I-1), w(h, bias), w(h, context 0..H-1)
//   for each output o = 0..O-1:       w(o, hidden 0..H-1), w(o, bias)
// so there are H * (I + 1 + H) + O * (H + 1) weights (562 for I = 16, H = 16, O = 2).
//
// hidden h = tanh(sum_i w(h,i) in_i + w(h,bias)  +  sum_k w(h,k) context_k);
// output o = tanh(sum_h w(o,h) hidden_h + w(o,bias)).
//
// The network computes in single precision (floats: half the vector work of doubles and a
// shorter tanh; the study needs no more): the genome's weights are rounded to float once, when
// it is loaded, and every sum is added in one fixed order, which the fast step and the plain
// reference share, so both give the same bits:
//   a hidden unit's sum is (A + B) + (C + D), where A adds the products of the even-numbered
//   fed values (the inputs, then the bias as value I) in ascending order, B the odd-numbered,
//   C the even-numbered context values, D the odd-numbered (four short chains, not one long);
//   an output's sum is its H products folded in halves (while n > 1: m = ceil(n / 2), product
//   i += product i + m for i < n - m, then n = m), then + its bias.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "activation.h"
#include "line_aligned.h"

namespace swarmsim::medea {

struct NetworkShape {
  int inputs = 16;
  int hidden = 16;
  int outputs = 2;
  size_t weightCount() const {
    const size_t h = static_cast<size_t>(hidden);
    return h * static_cast<size_t>(inputs + 1 + hidden) + static_cast<size_t>(outputs) * (h + 1);
  }
};

class ElmanNetwork {
 public:
  // a network in a block of its own
  explicit ElmanNetwork(NetworkShape shape);
  // a network in the caller's BLOCK: blockFloats(shape) floats from a cache line's start, which
  // outlive it (a swarm's networks one after the other in one allocation, so that a step reads
  // them as one stream)
  ElmanNetwork(NetworkShape shape, std::span<float> block);
  // a copy is a network in a block of its own, whatever the block of the original
  ElmanNetwork(const ElmanNetwork& other);
  ElmanNetwork& operator=(const ElmanNetwork& other);
  ElmanNetwork(ElmanNetwork&&) noexcept = default;
  ElmanNetwork& operator=(ElmanNetwork&&) noexcept = default;
  // the floats of a network's block (whole cache lines)
  static size_t blockFloats(NetworkShape shape);
  const NetworkShape& shape() const { return shape_; }
  // takes the weights in genome order (above) and resets the context to 0
  void load(std::span<const double> weights);
  void resetContext();
  // one step: shape().inputs values in, shape().outputs values out; allocates nothing
  void step(const float* inputs, float* outputs);
  // the shape().inputs slots the next step(outputs) reads; a caller that fills them in place
  // saves the copy (they keep their values between steps; load() sets them to 0)
  float* inputSlots() { return inputs(); }
  // one step on the values in inputSlots()
  void step(float* outputs);
  // A.step(OUTPUTSA) and B.step(OUTPUTSB) at once, the two side by side (the same bits)
  static void stepPair(ElmanNetwork& a, float* outputsA, ElmanNetwork& b, float* outputsB);
  // NETWORKS[k].step(OUTPUTS[k]) for k < COUNT: four at a time side by side where they have
  // the study's shape, then two, then one (the same bits as one by one); while four step,
  // the processor is asked for the lines of the next four, of NETWORKS or after them of
  // UPCOMING[0..UPCOMINGCOUNT) (the networks a caller steps next), unless not FETCHAHEAD
  static void stepAll(ElmanNetwork* const* networks, float* const* outputs, int count,
                      const ElmanNetwork* const* upcoming = nullptr, int upcomingCount = 0,
                      bool fetchAhead = true);
  // the hidden activations of the last step (the next step's context)
  std::span<const float> hidden() const;

 private:
  float* hiddenColumns() { return block_; }
  float* outputWeights() { return block_ + outputAt_; }
  float* outputBiases() { return block_ + outputBiasAt_; }
  float* inputs() { return block_ + inputsAt_; }
  float* context() { return block_ + contextAt_; }
  const float* context() const { return block_ + contextAt_; }
  float* sums() { return block_ + sumsAt_; }
  // where the parts of the shape's block start, and its size (no block is touched)
  void layOut();

  NetworkShape shape_;
  int columns_;  // inputs + bias + context
  // one block from a cache line's start, each part from a line's start (line_aligned.h):
  //   hidden-layer weights, column by column (H per column: one line each for H = 16; the
  //   bias column is added as it is, w * 1 being w);
  //   output weights, row by row, each row from a line's start; the output biases;
  //   the inputs; the context (the previous hidden activations); the hidden units' weighted
  //   sums (the step for H != 16 only)
  // 38 lines read a step for the study's shape. BLOCK_ is the start of FLOATS_ where the
  // network owns its block, else of the caller's (FLOATS_ empty)
  std::vector<float, LineAligned<float>> floats_;
  float* block_ = nullptr;
  size_t blockSize_ = 0;  // floats
  size_t outputRow_;  // floats from one output row to the next
  size_t outputAt_, outputBiasAt_, inputsAt_, contextAt_, sumsAt_;  // where the parts start
};

// the same network written the plain way, straight from the genome layout, in the order above
// (for tests); CONTEXT holds the previous hidden activations
void referenceElmanStep(const NetworkShape& shape, std::span<const double> weights,
                        std::vector<float>& context, const float* inputs, float* outputs);

}  // namespace swarmsim::medea
