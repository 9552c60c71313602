// core_keys.h — the keys the engine itself reads, and the WorldParams built from them.
#pragma once

#include <vector>

#include "swarmsim/config.h"
#include "swarmsim/world_params.h"

namespace swarmsim {

std::vector<KeyDecl> coreKeys();

// typed world description from a validated Config (cross-key checks throw ConfigError naming
// the key and where it was set). The seed is the configured one: -1 means "draw one".
WorldParams worldParamsFrom(const Config& config);

}  // namespace swarmsim
