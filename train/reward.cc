#include "train/reward.h"

#include <utility>

#include "common/error.h"

namespace locobench::train {

const char* RewardTermName(RewardTerm term) {
  switch (term) {
    case RewardTerm::kLinearVelocityTracking: return "tracking_lin_vel";
    case RewardTerm::kYawRateTracking: return "tracking_ang_vel";
    case RewardTerm::kTorques: return "torques";
    case RewardTerm::kJointAccelerations: return "dof_acc";
    case RewardTerm::kActionRate: return "action_rate";
    case RewardTerm::kBodyHeight: return "base_height";
    case RewardTerm::kCollisions: return "collision";
    case RewardTerm::kLinearVelocityZ: return "lin_vel_z";
    case RewardTerm::kAngularVelocityXY: return "ang_vel_xy";
    case RewardTerm::kOrientation: return "orientation";
    case RewardTerm::kRaibertFootPlacement: return "raibert_heuristic";
    case RewardTerm::kSwingFootForce: return "tracking_contacts_shaped_force";
    case RewardTerm::kStanceFootVelocity: return "tracking_contacts_shaped_vel";
    case RewardTerm::kSwingFootClearance:
      return "feet_clearance_cmd_linear";
    case RewardTerm::kSwingFootClearanceShortfall:
      return "feet_clearance_shortfall";
  }
  LOCO_DEMAND(false, "unknown reward term");
}

std::optional<RewardTerm> RewardTermByName(const std::string& name) {
  for (int k = 0; k < kNumRewardTerms; ++k) {
    const auto term = static_cast<RewardTerm>(k);
    if (name == RewardTermName(term)) return term;
  }
  return std::nullopt;
}

RewardBreakdown ComputeReward(const RewardInputs& in, const RewardWeights& weights) {
  LOCO_DEMAND(in.now != nullptr && in.before != nullptr && in.action != nullptr && in.previous_action != nullptr,
              "reward inputs incomplete");
  const robots::RobotState& s = *in.now;
  RewardBreakdown out;
  auto set = [&](RewardTerm term, double value) { out.raw[static_cast<size_t>(term)] = value; };
  set(RewardTerm::kLinearVelocityTracking, LinearVelocityTracking(in.command, s.v_WB_B, weights.tracking_sigma));
  set(RewardTerm::kYawRateTracking, YawRateTracking(in.command, s.w_WB_B, weights.tracking_sigma));
  set(RewardTerm::kTorques, TorqueSquared(s.tau));
  set(RewardTerm::kJointAccelerations, JointAccelerationSquared(s.qd, in.before->qd, in.control_dt_s));
  set(RewardTerm::kActionRate, ActionRateSquared(*in.action, *in.previous_action));
  set(RewardTerm::kBodyHeight, BodyHeightErrorSquared(in.commanded_body_height_m, in.base_height_m));
  set(RewardTerm::kCollisions, CollisionCount(s));
  set(RewardTerm::kLinearVelocityZ, VerticalVelocitySquared(s.v_WB_B));
  set(RewardTerm::kAngularVelocityXY, RollPitchRateSquared(s.w_WB_B));
  set(RewardTerm::kOrientation, TiltSquared(s.projected_gravity_B()));
  set(RewardTerm::kRaibertFootPlacement,
      RaibertFootPlacementError(
          RaibertDesiredFootPositions(in.command, in.gait_frequency_hz, in.foot_phases, weights.stance),
          FootPositionsInYawFrame(s)));
  set(RewardTerm::kSwingFootForce,
      SwingFootForceReward(in.desired_contact, s.foot_normal_force_N, weights.contact_force_sigma));
  set(RewardTerm::kStanceFootVelocity,
      StanceFootVelocityReward(in.desired_contact, s.v_WF, weights.contact_velocity_sigma));
  for (const auto& [term, sides] : {std::pair{RewardTerm::kSwingFootClearance, ClearanceSides::kBoth},
                                    std::pair{RewardTerm::kSwingFootClearanceShortfall, ClearanceSides::kBelowOnly}}) {
    set(term, SwingFootClearanceError(in.foot_phases, in.stance_ratio, in.desired_contact, in.foot_height_m,
                                      in.swing_height_m, in.foot_radius_m, sides));
  }
  for (size_t k = 0; k < out.raw.size(); ++k) {
    out.weighted[k] = weights.weight[k] * in.control_dt_s * out.raw[k];
    out.total += out.weighted[k];
  }
  return out;
}

}  // namespace locobench::train
