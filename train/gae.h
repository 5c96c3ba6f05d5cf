// Generalised advantage estimation as rsl_rl computes it: a rollout of T steps × E environments, sample t·E + e.
//   δ_t = r_t + γ (1 − done_t) V_{t+1} − V_t,   A_t = δ_t + γ λ (1 − done_t) A_{t+1},   R_t = A_t + V_t
// with V_T the bootstrap values of the states after the last step. A time-out is a done like a termination here: its
// bootstrap, r_t += γ V(s_t), is added to the reward when the step is recorded (rsl_rl, legged_gym), see
// RolloutBuffer::RecordStep.
#pragma once

#include <Eigen/Core>

namespace locobench::train {

struct GaeResult {
  Eigen::VectorXf returns, advantages;  // (T·E)
};

GaeResult ComputeGae(const Eigen::VectorXf& rewards, const Eigen::VectorXf& values, const Eigen::VectorXf& dones,
                     const Eigen::VectorXf& last_values, int num_envs, double gamma, double lambda);

// (x − mean)/(std + 1e-8) over all samples, std with Bessel's correction as torch.std: rsl_rl's advantage normalisation.
void NormalizeAdvantages(Eigen::VectorXf* advantages);

}  // namespace locobench::train
