// ray_inputs.h — the network inputs from a robot's readings (MODEL.md §5.1), once every token type
// has been met (before that, RobotAgent::control asks its learning state ray by ray).
//
// Per ray r: input 2r the proximity, distance / range (as distance times PERRANGE = 1 / range)
// capped at 1, and 1 when the ray hit nothing; input 2r + 1 the multiplier of the token type
// the ray hit, 0 when it hit no token.
#pragma once

#include "swarmsim/sensors.h"

namespace swarmsim::medea {

// the 2 * RAYS inputs of readings HITS, ray by ray; MULTIPLIER by token type
void rayInputs(const RayHit* hits, int rays, const double* multiplier, float perRange,
               float* inputs);

// the same sixteen values for eight readings at once (at most four token types, TYPES of them):
// the readings read as two vectors, no loop over rays (25% of a control step in
// BM_MedeaControl); rayInputs' bits (tested)
void eightRayInputs(const RayHit* hits, const double* multiplier, int types, float perRange,
                    float* inputs);

}  // namespace swarmsim::medea
