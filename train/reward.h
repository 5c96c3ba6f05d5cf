// The seed paper's total reward r_t = r^g + r^l + r^s + r^c (equation 6, Table III) at the control rate: each term of
// reward_terms.h times its weight times the control dt (legged_gym scales every reward by dt), logged by name.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>

#include "policies/policy.h"
#include "robots/robot_state.h"
#include "train/reward_terms.h"

namespace locobench::train {

// clang-format off
enum class RewardTerm {
  kLinearVelocityTracking, kYawRateTracking,                       // r^g
  kTorques, kJointAccelerations, kActionRate, kBodyHeight, kCollisions,
  kLinearVelocityZ, kAngularVelocityXY, kOrientation,              // r^l
  kRaibertFootPlacement,                                           // r^s
  kSwingFootForce, kStanceFootVelocity,                            // r^c
  // Not in Table III (weight 0 unless a config sets it): walk-these-ways' swing height term, and its one-sided form.
  kSwingFootClearance, kSwingFootClearanceShortfall,
};
// clang-format on
inline constexpr int kNumRewardTerms = 15;

// The log name of a term ("tracking_lin_vel", ... as in docs/training.md).
const char* RewardTermName(RewardTerm term);
// The term of a log name, or nullopt.
std::optional<RewardTerm> RewardTermByName(const std::string& name);

struct RewardWeights {
  // Table III, with the sign that makes each penalty a penalty (docs/training.md: the table writes signs twice).
  std::array<double, kNumRewardTerms> weight{1.0,   0.5,  -1e-4, -2.5e-7, -0.1, -1.0, -0.1, -0.5,
                                             -0.05, -0.5, -1.0,  1.0,     1.0,  0.0,  0.0};
  double tracking_sigma = 0.15;        // Table III
  double contact_force_sigma = 100.0;  // σ_cf [N²] (walk-these-ways gait_force_sigma)
  double contact_velocity_sigma = 10.0;  // [m²/s²] (walk-these-ways gait_vel_sigma)
  RaibertStance stance;
};

// What one control step's reward reads. All pointers must be set.
struct RewardInputs {
  const robots::RobotState* now = nullptr;     // after this control step
  const robots::RobotState* before = nullptr;  // after the previous one
  VelocityCommand command;           // c_t
  double gait_frequency_hz = 2.0;              // f of g_t
  double commanded_body_height_m = 0.0;        // h_b^cmd (absolute)
  double base_height_m = 0.0;                  // h_b: base above the terrain under it
  FootArray foot_phases{};                     // raw foot phases t_i of the gait clock
  FootArray desired_contact{};                 // C_i(θ, t)
  double stance_ratio = 0.5;                   // d of g_t
  double swing_height_m = 0.0;                 // the commanded swing height of g_t
  FootArray foot_height_m{};                   // each foot sphere's centre above the terrain under it
  double foot_radius_m = 0.0;
  const Eigen::VectorXd* action = nullptr;     // a_t, policy space
  const Eigen::VectorXd* previous_action = nullptr;
  double control_dt_s = 0.02;
};

struct RewardBreakdown {
  std::array<double, kNumRewardTerms> raw{};       // each term's value
  std::array<double, kNumRewardTerms> weighted{};  // weight · dt · value
  double total = 0.0;                              // Σ weighted
};

RewardBreakdown ComputeReward(const RewardInputs& inputs, const RewardWeights& weights);

}  // namespace locobench::train
