// Everything a training run changes, apart from its environments: what a checkpoint holds (checkpoint.h).
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "common/random.h"
#include "train/actor_critic.h"
#include "train/adam.h"

namespace locobench::train {

struct TrainingState {
  Eigen::VectorXf theta;         // every parameter of the actor-critic (ActorCritic's layout)
  AdamState adam;
  double learning_rate = 1e-3;   // PPO adapts it to the KL target
  Rng rng{0};          // action noise and minibatch order
  // DAgger's moving average of the actor group, theta[0, critic_offset) (empty when the run keeps none).
  Eigen::VectorXf actor_average;
  std::int64_t iteration = 0;    // updates done
  std::int64_t samples = 0;      // environment steps learned from
};

// Fresh parameters from Rng(MixSeed(seed, 0)); the learner's generator is Rng(MixSeed(seed, 1)).
TrainingState MakeTrainingState(const ActorCritic& model, std::uint64_t seed, double learning_rate);

}  // namespace locobench::train
