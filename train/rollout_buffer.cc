#include "train/rollout_buffer.h"

#include "common/error.h"

namespace locobench::train {

RolloutBuffer::RolloutBuffer(int num_envs, int num_steps, int actor_input_size, int critic_input_size,
                             int action_size, int velocity_size)
    : num_envs_(num_envs), num_steps_(num_steps) {
  LOCO_DEMAND(num_envs > 0 && num_steps > 0, "a rollout needs environments and steps");
  const Eigen::Index n = size();
  actor_obs = Eigen::MatrixXf::Zero(actor_input_size, n);
  critic_obs = Eigen::MatrixXf::Zero(critic_input_size, n);
  true_velocity = Eigen::MatrixXf::Zero(velocity_size, n);
  actions = Eigen::MatrixXf::Zero(action_size, n);
  action_mean = Eigen::MatrixXf::Zero(action_size, n);
  action_log_std = Eigen::VectorXf::Zero(action_size);
  for (Eigen::VectorXf* v : {&log_probs, &values, &rewards, &dones, &time_outs}) *v = Eigen::VectorXf::Zero(n);
}

void RolloutBuffer::RecordStep(int t, const Eigen::VectorXf& step_rewards, const Eigen::VectorXf& step_dones,
                               const Eigen::VectorXf& step_time_outs, double gamma) {
  LOCO_DEMAND(0 <= t && t < num_steps_, "rollout step out of range");
  LOCO_DEMAND(step_rewards.size() == num_envs_ && step_dones.size() == num_envs_ &&
                  step_time_outs.size() == num_envs_,
              "one value per environment expected");
  StepBlock(rewards, t) = step_rewards + static_cast<float>(gamma) * StepBlock(values, t).cwiseProduct(step_time_outs);
  StepBlock(dones, t) = step_dones;
  StepBlock(time_outs, t) = step_time_outs;
}

}  // namespace locobench::train
