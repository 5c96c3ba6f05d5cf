// The teacher warm start's learning steps (issue 11): behaviour cloning of the teacher's labels by the student actor
// (the DAgger loop that collects them is the environments' business), with the estimator's velocity loss, and the
// critic fitted to the distilled policy's returns before PPO starts.
//
// Labels are the teacher's joint-target offsets in the policy's action space, a = (q_target − q_default)/scale. The
// actor's mean is tanh-bounded, so labels outside [−1, 1] are clipped to it first; how many were is counted, since
// many clipped labels mean the action scale is too small for the teacher's motion.
#pragma once

#include <Eigen/Core>

#include "train/actor_critic.h"
#include "train/adam.h"
#include "train/ppo.h"
#include "train/rollout_buffer.h"
#include "train/training_state.h"

namespace locobench::train {

// Clips every label to [−1, 1]; returns how many components were outside.
int ClipToActionRange(Eigen::MatrixXf* labels);

struct RegressionConfig {
  int epochs = 5;
  int minibatches = 4;
  double estimator_loss_coef = 1.0;  // behaviour cloning: the estimator learns alongside
  double max_grad_norm = 1.0;
  AdamSettings adam;
  int num_threads = 1;
};

// Aggregated DAgger data: every visited state's actor input, the teacher's label and the true base velocity.
struct DistillationData {
  Eigen::MatrixXf actor_obs;       // (actor input × N)
  Eigen::MatrixXf teacher_actions; // (action × N), clipped with ClipToActionRange
  Eigen::MatrixXf true_velocity;   // (velocity × N) [m/s]
};

struct RegressionLoss {
  double total = 0;      // action + estimator_loss_coef·estimator (or the value loss for the critic)
  double action = 0;     // mean over components of (μ − label)²
  double estimator = 0;  // mean over components of (v̂ − v)²
  Eigen::VectorXf gradient;
};

// Behaviour-cloning loss of samples `cols` of data at theta, and its gradient (actor group only).
RegressionLoss BehaviourCloningLoss(const ActorCritic& model, const RegressionConfig& config,
                                    const Eigen::VectorXf& theta, const DistillationData& data,
                                    const std::vector<int>& cols);
// Value loss mean (V − R)² of samples `cols` and its gradient (critic group only).
RegressionLoss ValueRegressionLoss(const ActorCritic& model, const RegressionConfig& config,
                                   const Eigen::VectorXf& theta, const Eigen::MatrixXf& critic_obs,
                                   const Eigen::VectorXf& returns, const std::vector<int>& cols);

struct RegressionStats {
  double action_loss = 0, estimator_loss = 0, value_loss = 0;  // means over the minibatch steps
};

// Epochs × minibatches of behaviour cloning over data (one permutation from state->rng), Adam at state->learning_rate
// on the actor group only (the critic, and its moments, are untouched).
RegressionStats DistillationUpdate(const ActorCritic& model, const RegressionConfig& config,
                                   const DistillationData& data, TrainingState* state);
// The critic regressed on the GAE(γ, λ) returns of a rollout of the (distilled) policy, bootstrapped with the current
// critic; Adam on the critic group only: the actor, and its moments from DAgger, are untouched.
RegressionStats CriticFitUpdate(const ActorCritic& model, const RegressionConfig& config, const PpoConfig& returns,
                                const RolloutBuffer& buffer, const Eigen::MatrixXf& last_critic_obs,
                                TrainingState* state);

}  // namespace locobench::train
