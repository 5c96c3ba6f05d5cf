// The seed paper's reward terms (Table III), one pure function each, of constructed inputs: robot states now and one
// control step before, the command c_t, the gait g_t and its desired contacts C(θ, t), actions, torques.
// Each returns the term's raw value; reward.h weights them (Table III) and scales them by the control dt.
// Formulas, weights, the paper's equation numbers and the choices where the paper is ambiguous: docs/training.md.
// Foot order FL, FR, RL, RR everywhere.
#pragma once

#include <Eigen/Core>
#include <array>

#include "policies/policy.h"
#include "robots/robot_state.h"

namespace locobench::train {

using FootArray = std::array<double, 4>;

// r^g: exp(−‖c_xy − v_xy‖²/σ), v in the base frame [m/s], σ 0.15 (Table III).
double LinearVelocityTracking(const VelocityCommand& command, const Eigen::Vector3d& v_B, double sigma);
// r^g: exp(−(c_ωz − ω_z)²/σ), ω in the base frame [rad/s], σ 0.15.
double YawRateTracking(const VelocityCommand& command, const Eigen::Vector3d& w_B, double sigma);

// r^l penalties, all ≥ 0 (the weight carries the sign):
double TorqueSquared(const Eigen::VectorXd& tau);                                        // Σ τ² [N²m²]
double JointAccelerationSquared(const Eigen::VectorXd& qd_now, const Eigen::VectorXd& qd_before, double dt_s);
double ActionRateSquared(const Eigen::VectorXd& action_now, const Eigen::VectorXd& action_before);  // Σ (a_t − a_{t−1})²
double BodyHeightErrorSquared(double commanded_height_m, double base_height_m);           // (h_cmd − h)²
double CollisionCount(const robots::RobotState& state);   // links other than feet touching the ground
double VerticalVelocitySquared(const Eigen::Vector3d& v_B);                               // v_z²
double RollPitchRateSquared(const Eigen::Vector3d& w_B);                                  // ω_x² + ω_y²
double TiltSquared(const Eigen::Vector3d& projected_gravity_B);                           // g_x² + g_y²

// r^s, equations (2)–(5) with walk-these-ways' phase and timing: the desired foot positions (x, y) in the yaw-aligned
// base frame. Foot i's raw phase t_i ∈ [0, 1) (t < stance ratio: stance) gives φ_i = |1 − 2 t_i| − 0.5 and
//   x_i = s_x,i·L/2 + φ_i·(c_vx − s_y,i·c_ωz·W/2)·0.5/f,   y_i = s_y,i·W/2 + φ_i·(c_vy + s_x,i·c_ωz·L/2)·0.5/f,
// s_x = +1 front / −1 rear, s_y = +1 left / −1 right, W stance width, L stance length, f gait frequency.
struct RaibertStance {
  double width_m = 0.30;   // W (walk-these-ways' Go1 default)
  double length_m = 0.45;  // L
};
std::array<Eigen::Vector2d, 4> RaibertDesiredFootPositions(const VelocityCommand& command,
                                                           double frequency_hz, const FootArray& foot_phases,
                                                           const RaibertStance& stance);
// Feet (x, y) relative to the base, in the yaw-aligned base frame (the frame the desired positions are in).
std::array<Eigen::Vector2d, 4> FootPositionsInYawFrame(const robots::RobotState& state);
// Equation (5), squared: Σ_feet Σ_{x,y} (p_desired − p_actual)² [m²].
double RaibertFootPlacementError(const std::array<Eigen::Vector2d, 4>& desired,
                                 const std::array<Eigen::Vector2d, 4>& actual);

// r^c (walk-these-ways' contact schedule): C_i = desired contact ∈ [0, 1] (GaitClock / gait_scheduler.h).
// Swing feet free of force: Σ (1 − C_i)·exp(−|F_i|²/σ_cf), F the foot's ground normal force [N].
double SwingFootForceReward(const FootArray& desired_contact, const FootArray& foot_force_N, double sigma_force);
// Stance feet still: Σ C_i·exp(−|v_i|²/σ_cv), v the foot's world velocity [m/s].
double StanceFootVelocityReward(const FootArray& desired_contact, const std::array<Eigen::Vector3d, 4>& v_WF,
                                double sigma_velocity);

// Not in Table III: walk-these-ways' `feet_clearance_cmd_linear` (go1_gym/envs/rewards/corl_rewards.py, where the
// height is the foot's world z on flat ground; here it is taken above the terrain under the foot). A swing foot
// should follow a tent in time, up to the commanded swing height h at mid-swing: foot i's swing progress
// s_i = clip((t_i − d)/(1 − d), 0, 1) (d the stance ratio; 0 in stance) gives the target h·(1 − |1 − 2 s_i|) + r
// (r the foot sphere's radius: the height is the sphere's centre), and the term is Σ (1 − C_i)·e_i² [m²] with
// e_i = target_i − z_i, z_i the centre above the terrain under it. kBelowOnly counts only feet below their target
// (e_i > 0): over a step down the terrain under a foot drops by the riser, and the two-sided term then asks the foot
// to come down early (what each form did on stairs: docs/training.md, "A swing height term").
enum class ClearanceSides { kBoth, kBelowOnly };
double SwingFootClearanceError(const FootArray& foot_phases, double stance_ratio, const FootArray& desired_contact,
                               const FootArray& foot_height_m, double swing_height_m, double foot_radius_m,
                               ClearanceSides sides = ClearanceSides::kBoth);

}  // namespace locobench::train
