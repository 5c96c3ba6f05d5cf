// The episode's draws from its randomisation ranges: one generator per episode, seeded from the episode seed alone, so
// every robot and policy of a paired comparison meets the same ground friction, added mass and motor strength.
#pragma once

#include <cstdint>

#include "episodes/episode_setup.h"

namespace locobench::episodes {

Perturbations DrawPerturbations(const Randomisation& ranges, std::uint64_t episode_seed);

}  // namespace locobench::episodes
