// energy.h — the energy costs of MODEL.md §6.
#pragma once

#include <cmath>

namespace swarmsim::medea {

struct EnergyCosts {
  double stepBase = 0.5;          // gEnergyStepBase: paid every active step, even standing still
  double receive = 0.0305;        // gEnergyRx: a_rx, per genome received
  double transmit = 0.01379;      // gEnergyTx: a_tx, per transmission
  double transmitAmp = 0.000614;  // gEnergyTxAmp: a_tx_amp, per transmission and px^2
  bool absoluteSpeeds = true;     // gEnergyStepSpeeds: E_step on |v| (else on signed v)
  double cap = 0;                 // gEnergyMax: no robot holds more energy (0: no cap)
};

// E_step = base + (|v_rot| / v_rot_max + |v_trans| / v_trans_max) / 4, on the commanded
// speeds after clamping (or, with signed speeds, on v_rot and v_trans as they are: moving
// backwards or turning right then pays less than the base)
inline double stepCost(const EnergyCosts& costs, double translation, double rotation,
                       double maxTranslation, double maxRotation) {
  if (!costs.absoluteSpeeds) {
    return costs.stepBase + (rotation / maxRotation + translation / maxTranslation) / 4.0;
  }
  return costs.stepBase +
         (std::fabs(rotation) / maxRotation + std::fabs(translation) / maxTranslation) / 4.0;
}

// ENERGY held to the cap, when there is one
inline double capped(const EnergyCosts& costs, double energy) {
  return costs.cap > 0 && energy > costs.cap ? costs.cap : energy;
}

// what the receiver of one transmission pays: a_rx
inline double receiveCost(const EnergyCosts& costs) {
  return costs.receive;
}

// what the sender of one transmission over DISTANCE px pays: a_tx + a_tx_amp * d^2
inline double transmitCost(const EnergyCosts& costs, double distance) {
  return costs.transmit + costs.transmitAmp * distance * distance;
}

}  // namespace swarmsim::medea
