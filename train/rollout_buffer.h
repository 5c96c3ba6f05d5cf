// One PPO iteration's experience: T steps of E environments, filled by the environments and the policy, read by the
// update. Sample t·E + e is environment e at step t; every matrix holds one sample per column.
//
// Per step t the trainer: writes actor_obs, critic_obs and true_velocity for step t; calls Ppo::Act (actions,
// action_mean, log_probs, values); steps the environments with the actions; calls RecordStep with what they returned.
#pragma once

#include <Eigen/Core>

namespace locobench::train {

class RolloutBuffer {
 public:
  RolloutBuffer(int num_envs, int num_steps, int actor_input_size, int critic_input_size, int action_size,
                int velocity_size);

  int num_envs() const { return num_envs_; }
  int num_steps() const { return num_steps_; }
  int size() const { return num_envs_ * num_steps_; }
  // Step t's columns [t·E, (t + 1)·E) of a matrix or vector of this buffer.
  auto StepBlock(Eigen::MatrixXf& m, int t) { return m.middleCols(static_cast<Eigen::Index>(t) * num_envs_, num_envs_); }
  auto StepBlock(Eigen::VectorXf& v, int t) { return v.segment(static_cast<Eigen::Index>(t) * num_envs_, num_envs_); }

  // Step t's rewards (already scaled by dt), dones (terminated or timed out, 0/1) and time-outs (0/1). A time-out's
  // reward gets γ·V(s_t) added, the bootstrap of a state that did not end the task (rsl_rl, legged_gym).
  void RecordStep(int t, const Eigen::VectorXf& rewards, const Eigen::VectorXf& dones,
                  const Eigen::VectorXf& time_outs, double gamma);

  Eigen::MatrixXf actor_obs;      // (actor input × N)
  Eigen::MatrixXf critic_obs;     // (critic input × N)
  Eigen::MatrixXf true_velocity;  // v_B the estimator regresses on (velocity × N) [m/s]
  Eigen::MatrixXf actions;        // sampled actions, the policy's action space (action × N)
  Eigen::MatrixXf action_mean;    // μ when sampled (action × N)
  Eigen::VectorXf action_log_std;  // log σ when sampled (action): state independent
  Eigen::VectorXf log_probs, values, rewards, dones, time_outs;  // (N)

 private:
  int num_envs_ = 0, num_steps_ = 0;
};

}  // namespace locobench::train
