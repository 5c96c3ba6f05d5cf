// builtin:trot — a model-based trot controller: WTW gait clock, Raibert foot placement (seed equations (2)–(4)),
// minimum-jerk/raised-cosine swing trajectories, analytic leg IK, and stance feet that carry the body through
// ground-reaction forces applied as −Jᵀ f feed-forward on top of the joint PD. See docs/trot.md.
//
// Observes what the robot has: gyro ω_B, projected gravity (IMU roll/pitch), joint positions and velocities, the
// velocity command (and the gait command when TrotParams::use_gait_command). The base velocity is estimated from leg
// kinematics (VelocityEstimator); TrotParams::privileged replaces it with the simulator's true v_B, and only then is
// kBaseLinearVelocity declared. TrotParams::perceptive (privileged as well, only then is kTerrainMap declared) plans
// from the terrain: footholds off edges and out of gaps, swings that clear the terrain along their path, body height
// and pitch that follow the ground under the support polygon.
#pragma once

#include <array>

#include "common/gravity.h"
#include "policies/builtin/foot_placement.h"
#include "policies/builtin/perceptive_swing.h"
#include "policies/builtin/quadruped.h"
#include "policies/builtin/trot_params.h"
#include "policies/builtin/velocity_estimator.h"
#include "policies/gait_clock.h"
#include "policies/policy.h"

namespace locobench::policies::builtin {

class TrotPolicy final : public Policy {
 public:
  TrotPolicy(const robots::RobotModel& model, const TrotParams& params, double gravity_mps2 = kDefaultGravity_mps2);

  std::string name() const override { return "builtin:trot"; }
  std::vector<ObsTerm> required_terms() const override;
  double control_dt_s() const override { return 1.0 / params_.control_rate_hz; }
  void Reset(std::uint64_t seed) override;
  Action Act(const Observation& observation) override;

  // Introspection for tests and records. params(): as the policy runs them, the perceptive mode's own values applied.
  const TrotParams& params() const { return params_; }
  const std::array<FootSchedule, kNumFeet>& schedule() const { return clock_.schedule(); }
  const Eigen::Vector3d& estimated_v_H() const { return v_H_; }
  const std::array<Eigen::Vector3d, kNumFeet>& foot_targets_H() const { return p_target_H_; }
  double desired_foot_z_H() const;

 private:
  // Perceptive: where each foot stands (measured) or, swinging, its planned foothold, in H.
  std::array<Eigen::Vector2d, kNumFeet> SupportPoints_H(const Attitude& att,
                                                        const std::array<Eigen::Vector3d, kNumFeet>& p_BF_B) const;

  Quadruped robot_;
  TrotParams params_;
  double gravity_mps2_;
  StanceShape stance_;
  double body_height_m_ = 0.0;

  // Per-episode state.
  GaitClock clock_;
  VelocityEstimator estimator_;
  bool first_step_ = true;
  VelocityCommand command_;  // the ramped command
  Eigen::Vector3d v_H_ = Eigen::Vector3d::Zero();
  Eigen::Vector2d v_integral_ = Eigen::Vector2d::Zero();  // ∫(v_cmd − v) dt [m]
  double yaw_integral_ = 0.0;                              // ∫(ω_cmd − ω) dt [rad]
  std::array<Eigen::Vector3d, kNumFeet> p_last_stance_H_;  // where each foot last stood (measured, in H)
  std::array<bool, kNumFeet> has_stood_{false, false, false, false};
  Eigen::Vector2d ground_slope_ = Eigen::Vector2d::Zero();  // (∂z/∂x, ∂z/∂y) of the ground plane in H
  std::array<bool, kNumFeet> was_stance_{true, true, true, true};
  std::array<Eigen::Vector3d, kNumFeet> p_target_H_;
  std::array<Eigen::Vector3d, kNumFeet> p_liftoff_H_;
  // Perceptive mode: the low-passed slope of the ground under the support polygon, and each foot's swing.
  Eigen::Vector2d terrain_slope_ = Eigen::Vector2d::Zero();
  std::array<PerceptiveSwing, kNumFeet> swings_;
};

}  // namespace locobench::policies::builtin
