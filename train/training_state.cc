#include "train/training_state.h"

namespace locobench::train {

TrainingState MakeTrainingState(const ActorCritic& model, std::uint64_t seed, double learning_rate) {
  Rng init(MixSeed(seed, 0));
  TrainingState state;
  state.theta = model.Initialize(&init);
  state.adam = MakeAdamState(model.num_parameters());
  state.learning_rate = learning_rate;
  state.rng = Rng(MixSeed(seed, 1));
  return state;
}

}  // namespace locobench::train
