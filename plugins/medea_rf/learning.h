// learning.h — individual learning of MODEL.md §8: per-type token multipliers m_x.
//
// The four variants are one strategy object, LearningRule, chosen by gLearningMode:
//
//   variant    initial m_x               learns   LR                LS
//   baseline   1                         no       -                 -
//   il         uniform in [-1, 1]        yes      gInitialLearningRate  sign of the LS gene
//   evo        the m_x gene              no       -                 -
//   evo_il     the m_x gene              yes      the LR gene       sign of the LS gene
//
// A robot meets type x the first time a ray hits a type-x token or it consumes one: m_x gets
// its initial value, C_x = 0, V_x = 0. On consuming a type-x token of value v: C_x += 1,
// C_total += 1, V_x = v, V_min = min(V_min, v), V_max = max(V_max, v) (both start at 0, or at
// gLearningValueMinStart and gLearningValueMaxStart), then
// every known m_y <- clamp(m_y + LS (LR - C_y / C_total) V_y / (V_max - V_min), -1, 1).
// LS = +1 when the gene is >= 0, else -1. Nothing is written back to the genome.
//
// Three readings of the paper are options (LearningOptions, one key each, the defaults above):
// the update's value V_y is each type's own last value or, for every m_y, the value of the
// token just consumed (gLearningUpdateValue); the clamp to [-1, 1] is applied or not
// (gMultiplierClamp); a type is met at first sight or every type when the genome is loaded
// (gInitialMultiplierDraw: il's random draws then come from the load's stream); LS is the
// sign of its gene or the gene's value itself (gLearningSign).
#pragma once

#include <cstdint>
#include <vector>

#include "genome.h"
#include "swarmsim/rng.h"

namespace swarmsim::medea {

// the readings of the update the paper leaves open (defaults: the rule above)
struct LearningOptions {
  bool updateByConsumedValue = false;  // gLearningUpdateValue = consumed: every m_y moves by V_x
  bool clamp = true;                   // gMultiplierClamp: m_y held to [-1, 1] after each update
  bool meetAllAtLoad = false;          // gInitialMultiplierDraw = load: every type met at load
  bool signIsGene = false;             // gLearningSign = gene: LS is the gene's value, not its sign
};

// the variant's rule (immutable, shared by all robots)
struct LearningRule {
  enum class Initial { One, Uniform, Gene };
  LearningMode mode = LearningMode::Baseline;
  Initial initial = Initial::One;
  bool learns = false;
  double fixedLearningRate = 1.02;  // il: LR (evo_il reads its gene)
  LearningOptions options;

  static LearningRule of(LearningMode mode, double fixedLearningRate,
                         LearningOptions options = {});
};

// one robot's learning state over one life
class LearningState {
 public:
  explicit LearningState(int tokenTypes);
  // a new life: nothing known, counters at 0, V_min and V_max at VALUEMIN and VALUEMAX
  // (MODEL.md §8.3: both 0), LR and LS from the genome; with meetAllAtLoad every type is met
  // now, il drawing from LOADRNG (required then)
  void startLife(const LearningRule& rule, const GenomeLayout& layout,
                 const std::vector<double>& genes, double valueMin = 0, double valueMax = 0,
                 Rng* loadRng = nullptr);
  // the token input for a ray that hits a type-X token (meets X if it is new; il draws from RNG)
  double multiplierSeen(int type, Rng& rng) {
    see(type, rng);
    return multiplier_[static_cast<size_t>(type)];
  }
  // type X seen (by a ray or a consumption): met now if it is new (il draws from RNG)
  void see(int type, Rng& rng) {
    if (!known_[static_cast<size_t>(type)]) meet(type, rng);
  }
  // a type-X token of VALUE was consumed
  void consume(int type, double value, Rng& rng) {
    if (!rule_->learns) return;
    see(type, rng);
    learn(type, value);
  }
  // the update of a consumption of a type-X token, met already, with V_x = VALUE (consume's
  // second half: with gLearningValue = step it runs at the end of the step)
  void learn(int type, double value);

  bool known(int type) const { return known_[static_cast<size_t>(type)] != 0; }
  // every type met already (multiplierSeen then draws nothing), and the multipliers by type
  bool knowsAll() const { return unknown_ == 0; }
  const double* multipliers() const { return multiplier_.data(); }
  double multiplier(int type) const { return multiplier_[static_cast<size_t>(type)]; }
  double count(int type) const { return count_[static_cast<size_t>(type)]; }
  double lastValue(int type) const { return lastValue_[static_cast<size_t>(type)]; }
  double total() const { return total_; }
  double minValue() const { return minValue_; }
  double maxValue() const { return maxValue_; }
  double learningRate() const { return learningRate_; }
  double learningSign() const { return learningSign_; }

 private:
  void meet(int type, Rng& rng);

  const LearningRule* rule_ = nullptr;
  const GenomeLayout* layout_ = nullptr;
  const std::vector<double>* genes_ = nullptr;
  std::vector<uint8_t> known_;
  int unknown_ = 0;  // types not met yet
  std::vector<double> multiplier_;
  std::vector<double> count_;
  std::vector<double> lastValue_;
  double total_ = 0;
  double minValue_ = 0;
  double maxValue_ = 0;
  double learningRate_ = 0;
  double learningSign_ = 1;
};

}  // namespace swarmsim::medea
