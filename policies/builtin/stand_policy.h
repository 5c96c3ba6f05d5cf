// builtin:stand — holds the default pose with the joint PD and adds the torques −Jᵀ f that carry the body weight
// (f: the weight m·g distributed over the four feet about the centre of mass, StanceForce), so that the robot stands at
// its default-pose height instead of sagging (bullet-multibody note 14).
// Observes: joint positions, projected gravity (IMU attitude). Nothing privileged.
#pragma once

#include "policies/builtin/quadruped.h"
#include "policies/builtin/trot_params.h"
#include "policies/policy.h"

namespace locobench::policies::builtin {

class StandPolicy final : public Policy {
 public:
  StandPolicy(const robots::RobotModel& model, const StandParams& params);

  std::string name() const override { return "builtin:stand"; }
  std::vector<ObservationTerm> required_terms() const override;
  double control_dt_s() const override { return 1.0 / params_.control_rate_hz; }
  void Reset(std::uint64_t seed) override;
  Action Act(const Observation& observation) override;

 private:
  Quadruped robot_;
  StandParams params_;
};

}  // namespace locobench::policies::builtin
