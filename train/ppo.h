// PPO for the asymmetric actor-critic, with rsl_rl's algorithm and defaults (rsl_rl/algorithms/ppo.py), plus the
// supervised loss of the velocity estimator:
//   loss = surrogate + value_loss_coef·value − entropy_coef·entropy + estimator_loss_coef·MSE(v̂, v_B)
// surrogate = mean max(−A·r, −A·clip(r, 1 ± clip)), r = exp(log π(a) − log π_old(a)), A normalised over the rollout;
// value = mean max((V − R)², (V_old + clip(V − V_old, ±clip) − R)²); epochs × minibatches over one permutation of the
// rollout drawn per update (rsl_rl draws it once for all epochs); before each step the learning rate is divided by 1.5
// when the minibatch's mean KL exceeds 2·desired_kl and multiplied by 1.5 below desired_kl/2 (within [1e-5, 1e-2]);
// the actor group's and the critic group's gradient norms are clipped separately to max_grad_norm; Adam.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "train/actor_critic.h"
#include "train/adam.h"
#include "train/gae.h"
#include "train/rollout_buffer.h"
#include "train/training_state.h"

namespace locobench::train {

struct PpoConfig {
  double clip = 0.2;
  double gamma = 0.99;
  double lambda = 0.95;
  int epochs = 5;
  int minibatches = 4;
  double desired_kl = 0.01;         // ≤ 0: fixed learning rate
  double min_learning_rate = 1e-5, max_learning_rate = 1e-2;
  double entropy_coef = 0.01;
  double value_loss_coef = 1.0;
  double estimator_loss_coef = 1.0;  // MSE(v̂, v_B); 0 leaves the estimator untrained
  bool clipped_value_loss = true;
  double max_grad_norm = 1.0;
  AdamSettings adam;
  int num_threads = 1;               // gradient workers; results do not depend on it
};

struct PpoStats {
  double surrogate_loss = 0, value_loss = 0, entropy = 0, estimator_loss = 0;  // means over the update's minibatches
  double kl = 0;                 // mean KL(old ‖ new) per minibatch, averaged
  double clip_fraction = 0;      // share of samples with |r − 1| > clip
  double learning_rate = 0;      // after the update
  double actor_grad_norm = 0, critic_grad_norm = 0;  // before clipping, averaged
  double mean_return = 0;        // mean GAE return of the rollout
};

// The loss of one minibatch (buffer columns `cols`, advantages already normalised) at theta and its gradient; the
// update's inner step, exposed so that tests can check the gradient against finite differences.
struct MinibatchLoss {
  double total = 0;  // surrogate + value_loss_coef·value − entropy_coef·entropy + estimator_loss_coef·estimator
  double surrogate = 0, value = 0, entropy = 0, estimator = 0, kl = 0, clip_fraction = 0;
  Eigen::VectorXf gradient;  // d total / dθ
};
MinibatchLoss PpoMinibatchLoss(const ActorCritic& model, const PpoConfig& config, const Eigen::VectorXf& theta,
                               const RolloutBuffer& buffer, const GaeResult& gae, const std::vector<int>& cols);

class Ppo {
 public:
  Ppo(const ActorCritic& model, const PpoConfig& config);

  const ActorCritic& model() const { return model_; }
  const PpoConfig& config() const { return config_; }

  // Step t of the rollout: samples actions for buffer->actor_obs's step-t columns from N(μ, σ) with state->rng and
  // writes actions, action_mean, action_log_std, log_probs and values (critic on critic_obs).
  void Act(TrainingState* state, RolloutBuffer* buffer, int t) const;
  // V(critic_obs), one per column.
  Eigen::VectorXf Values(const TrainingState& state, const Eigen::MatrixXf& critic_obs) const;
  // The deterministic action μ (what the exported policy outputs).
  Eigen::MatrixXf MeanActions(const Eigen::VectorXf& theta, const Eigen::MatrixXf& actor_obs) const;

  // GAE from the buffer and V(last_critic_obs), then the epochs; advances state (θ, Adam, learning rate, rng,
  // iteration, samples).
  PpoStats Update(TrainingState* state, const RolloutBuffer& buffer, const Eigen::MatrixXf& last_critic_obs) const;

 private:
  const ActorCritic& model_;
  PpoConfig config_;
};

}  // namespace locobench::train
