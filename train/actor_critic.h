// The seed paper's asymmetric actor-critic (Table II) as trainable networks over one flat float32 parameter vector.
//
//   actor input  = [ history (history_frames × proprio, the layout ask1_actor.h writes), command, gait ]
//   h  = encoder(history), v̂ = estimator(history)     [256, 128, 64] ELU, linear outputs (32 and 3)
//   μ  = tanh(actor([h, v̂, command, gait]))           [256, 128, 64] ELU → 12
//   a ~ N(μ, diag(exp(log_std)²))                     log_std learned, one per action (rsl_rl's "log" std)
//   V  = critic(critic input)                           [512, 256, 128] ELU → 1
//
// v̂ enters the actor as an input with its gradient stopped: the estimator learns from the supervised velocity loss
// alone (as in [17] of the paper, Ji et al. 2022), so PPO cannot bend it away from the velocity. The encoder learns
// through the actor, end to end.
//
// Flat layout: encoder, estimator, actor, log_std, critic. [0, critic_offset()) is the actor group and
// [critic_offset(), num_parameters()) the critic group: rsl_rl clips the two groups' gradient norms separately.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "policies/neural/ask1_actor.h"
#include "common/random.h"
#include "train/mlp.h"

namespace locobench::train {

struct ActorCriticConfig {
  policies::neural::Ask1ActorConfig actor;  // Table II sizes and the actor's observation layout
  // Critic input: o^p (30), command (3), gait (12), privileged state (base linear velocity 3, foot normal forces 4,
  // friction 1, added mass 1, motor strength 1) and 187 terrain heights = 242 by default; the environment fills it.
  int critic_input_size = 242;
  std::vector<int> critic_hidden{512, 256, 128};
  double initial_std = 1.0;         // rsl_rl init_noise_std
  float actor_output_gain = 1.0f;   // scales the actor's initial output layer (1: torch's default)
};

// One batched actor pass (B samples, one per column).
struct ActorPass {
  MlpActivations encoder, estimator, actor;
  const Eigen::MatrixXf& mean() const { return actor.output(); }                    // μ (action × B)
  const Eigen::MatrixXf& estimated_velocity() const { return estimator.output(); }  // v̂ (velocity × B)
};

class ActorCritic {
 public:
  explicit ActorCritic(const ActorCriticConfig& config);

  const ActorCriticConfig& config() const { return config_; }
  int actor_input_size() const { return config_.actor.obs_size(); }
  int critic_input_size() const { return config_.critic_input_size; }
  int action_size() const { return config_.actor.action_size; }
  int velocity_size() const { return config_.actor.velocity_size; }
  int num_parameters() const { return critic_.end(); }
  int critic_offset() const { return critic_.offset(); }
  int log_std_offset() const { return log_std_offset_; }
  const Mlp& encoder() const { return encoder_; }
  const Mlp& estimator() const { return estimator_; }
  const Mlp& actor() const { return actor_; }
  const Mlp& critic() const { return critic_; }

  // Fresh parameters: torch's default initialisation from `rng`, log_std = log(initial_std).
  Eigen::VectorXf Initialize(Rng* rng) const;

  Eigen::Map<const Eigen::VectorXf> log_std(const Eigen::VectorXf& theta) const;

  // obs: (actor_input_size × B).
  void ActorForward(const Eigen::VectorXf& theta, const Eigen::Ref<const Eigen::MatrixXf>& obs, ActorPass* pass) const;
  // Adds into *gradient the parameter gradient of a loss with dL/dμ = d_mean (action × B) and dL/dv̂ = d_velocity
  // (velocity × B; an empty matrix when the loss has no estimator term).
  void ActorBackward(const Eigen::VectorXf& theta, const ActorPass& pass, const Eigen::MatrixXf& d_mean,
                     const Eigen::MatrixXf& d_velocity, Eigen::VectorXf* gradient) const;

  // critic_obs (critic_input_size × B) → activations->output() (1 × B).
  void CriticForward(const Eigen::VectorXf& theta, const Eigen::Ref<const Eigen::MatrixXf>& critic_obs,
                     MlpActivations* activations) const;
  void CriticBackward(const Eigen::VectorXf& theta, const MlpActivations& activations, const Eigen::MatrixXf& d_value,
                      Eigen::VectorXf* gradient) const;

  // The deterministic actor (encoder, estimator, actor MLP) as the ONNX writer's weights, and back.
  policies::neural::Ask1ActorWeights ToAsk1ActorWeights(const Eigen::VectorXf& theta) const;
  void SetFromAsk1ActorWeights(const policies::neural::Ask1ActorWeights& weights, Eigen::VectorXf* theta) const;

 private:
  ActorCriticConfig config_;
  Mlp encoder_, estimator_, actor_, critic_;
  int log_std_offset_ = 0;
};

}  // namespace locobench::train
