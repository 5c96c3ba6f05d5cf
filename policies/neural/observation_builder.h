// The network input of a policy package, built from Observations: each declared term read in the policy's joint
// order, shaped (value = clip(scale ⊙ (x + offset + noise))), and stacked with its history, oldest → newest, term by
// term in the spec's order. NeuralPolicy evaluates it; the trainer builds its networks' inputs with the same object, so
// a policy is trained on exactly the input its exported package will see.
//
// Per-episode state (history, noise generator, gait clock, last action): Reset at the start of every episode.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "common/random.h"
#include "policies/gait_clock.h"
#include "policies/neural/policy_binding.h"
#include "policies/neural/policy_spec.h"
#include "policies/policy.h"

namespace locobench::policies::neural {

class ObservationBuilder {
 public:
  // `spec` and `binding` are copied what is needed of; observation_noise adds each term's declared noise.
  ObservationBuilder(const PolicySpec& spec, const PolicyBinding& binding, bool observation_noise);

  void Reset(std::uint64_t seed);
  // One control step: appends this step's frame of every term to its history and returns the network input
  // (observation_size float32 values). The first step of an episode fills every history slot with its frame.
  const std::vector<float>& Build(const Observation& observation);
  // The action the network chose at this step (policy order, after clipping): the next step's last_action term.
  void SetLastAction(const Eigen::VectorXd& action_policy_order) { last_action_ = action_policy_order; }

  const std::vector<float>& input() const { return input_; }
  const GaitClock& gait_clock() const { return gait_clock_; }

 private:
  // One frame of a term, before shaping, in the policy's order.
  void RawTerm(const ObsTermSpec& term, const Observation& obs, Eigen::VectorXd* out) const;

  std::vector<ObsTermSpec> terms_;
  std::vector<int> q_index_;
  Eigen::VectorXd default_q_policy_;
  double nominal_base_height_m_ = 0.0;
  int nq_ = 0;
  double control_dt_s_ = 0.02;
  bool observation_noise_ = false;

  Rng rng_{0};
  GaitClock gait_clock_;
  std::vector<std::vector<float>> history_;  // per term: history × size values, oldest first
  bool first_step_ = true;
  Eigen::VectorXd last_action_;
  std::vector<Eigen::VectorXd> frame_;  // per-term scratch
  std::vector<float> input_;
};

}  // namespace locobench::policies::neural
