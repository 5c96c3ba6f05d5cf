// builtin:stand — holds the default pose with the joint PD and adds the static joint torques that carry the robot's
// weight on its four feet: τ = ∂V/∂q − Σ_feet J_footᵀ f_foot, V the potential energy of every link, f_foot vertical
// forces that carry m·g with no moment about the centre of mass (the minimum-norm solution). Without it a Go1-sized
// robot sags from 0.33 m to about 0.24 m at Kp 20 (docs/bullet.md §14). It works from the robot's kinematic
// tree, so any robot with four feet (robot.json foot_links) stands, whatever its leg layout.
// Observes: joint positions, projected gravity (IMU attitude). Nothing privileged.
#pragma once

#include <Eigen/Geometry>

#include "common/gravity.h"
#include "policies/builtin/trot_params.h"
#include "policies/policy.h"
#include "robots/robot_model.h"

namespace locobench::policies::builtin {

// The feed-forward of builtin:stand for base attitude R_WB (its yaw does not matter) and joint positions q (nq).
// Needs four feet when `gravity_mps2` > 0.
Eigen::VectorXd StandingTorques(const robots::RobotModel& model, const Eigen::Matrix3d& R_WB, const Eigen::VectorXd& q,
                                double gravity_mps2);

class StandPolicy final : public Policy {
 public:
  StandPolicy(const robots::RobotModel& model, const StandParams& params, double gravity_mps2 = kDefaultGravity_mps2);

  std::string name() const override { return "builtin:stand"; }
  std::vector<ObsTerm> required_terms() const override;
  double control_dt_s() const override { return 1.0 / params_.control_rate_hz; }
  void Reset(std::uint64_t seed) override;
  Action Act(const Observation& observation) override;

 private:
  const robots::RobotModel* model_;
  StandParams params_;
  double gravity_mps2_;
};

}  // namespace locobench::policies::builtin
