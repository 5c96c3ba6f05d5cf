#include "episodes/randomisation.h"

#include "common/random.h"

namespace locobench::episodes {

Perturbations DrawPerturbations(const Randomisation& r, std::uint64_t episode_seed) {
  Rng rng(MixSeed(episode_seed, HashName("episode.randomisation")));
  Perturbations p;
  // One statement per draw: the order must not depend on the compiler's evaluation order.
  p.friction = rng.Uniform(r.friction_min, r.friction_max);
  p.added_base_mass_kg = rng.Uniform(r.added_base_mass_min_kg, r.added_base_mass_max_kg);
  p.motor_strength = rng.Uniform(r.motor_strength_min, r.motor_strength_max);
  return p;
}

}  // namespace locobench::episodes
