// Stance force control: the ground-reaction forces (GRFs) that the stance feet should exert on the body so that it
// carries its weight and follows a body-height, attitude and horizontal-velocity PD, and the joint torques τ = −Jᵀ f
// that produce them quasi-statically (the leg pushes the ground with −f).
//
// Frames: H is the yaw-aligned, gravity-aligned frame at the base origin (z up along world z); the desired wrench and
// the forces are in H, foot positions are relative to the whole-body centre of mass C, expressed in H.
#pragma once

#include <Eigen/Geometry>
#include <array>

#include "common/gravity.h"
#include "policies/gait_clock.h"

namespace locobench::policies::builtin {

struct StanceForceParams {
  double friction_coefficient = 0.6;  // μ of the friction pyramid the forces are kept inside (below the sim's 1.0)
  double regularisation = 1e-4;       // λ: weight of Σ‖f_i‖²/w_i against the squared wrench error (biases Σf by ~λ)
  double min_weight = 0.05;           // feet with stance weight below this carry no force
  double moment_weight = 1.0;         // relative weight of the moment rows in the least-squares fit
  // > 0: the same least squares as a QP (dense_qp.h) whose constraints are the friction pyramid and each stance
  // joint's feed-forward torque within this fraction of its bounds (FootTorqueMap; builtin:trot's: ± the effort
  // limit), so that a leg at its limit hands load to the others instead of saturating;
  // 0: least squares, then each force projected (no torque bound).
  double torque_limit_fraction = 0.0;
};

// The joint torques of one leg's force, τ = tau_per_force · f_H, and their bounds lower_nm ≤ τ ≤ upper_nm (lower ≤ 0
// ≤ upper, so that f = 0 is feasible), scaled by StanceForceParams::torque_limit_fraction.
struct FootTorqueMap {
  Eigen::Matrix3d tau_per_force = Eigen::Matrix3d::Zero();
  Eigen::Vector3d lower_nm = Eigen::Vector3d::Constant(-1e9);
  Eigen::Vector3d upper_nm = Eigen::Vector3d::Constant(1e9);
};

// Desired body wrench about C in H.
struct BodyWrench {
  Eigen::Vector3d force_H = Eigen::Vector3d::Zero();   // [N]
  Eigen::Vector3d moment_H = Eigen::Vector3d::Zero();  // [N m]
};

// Weighted least squares: minimise ‖A f − w‖² + λ Σ ‖f_i‖² / w_i over the feet with stance weight w_i ≥ min_weight
// (A stacks [I; [p_i]×]), then project each f_i onto f_z ≥ 0 and the friction pyramid |f_x|, |f_y| ≤ μ f_z.
// Feet out of stance get zero. λ > 0 keeps the system well posed with two stance feet (a trot), where the moment about
// the line joining them cannot be produced. With params.torque_limit_fraction > 0 and `torque` given, the same
// objective under the pyramid and the torque bounds as constraints, solved as a QP.
std::array<Eigen::Vector3d, kNumFeet> DistributeStanceForces(
    const BodyWrench& wrench, const std::array<Eigen::Vector3d, kNumFeet>& p_CF_H,
    const std::array<double, kNumFeet>& stance_weight, const StanceForceParams& params,
    const std::array<FootTorqueMap, kNumFeet>* torque = nullptr);

// Gains of the body PD that sets the wrench.
struct BodyPdGains {
  double kp_height = 600.0;      // [N/m]
  double kd_height = 40.0;       // [N s/m]
  double kp_attitude = 60.0;     // [N m/rad] roll and pitch
  double kd_attitude = 4.0;      // [N m s/rad]
  double kd_yaw_rate = 3.0;      // [N m s/rad] on (ω_cmd − ω_z)
  double kd_velocity = 30.0;     // [N s/m] on (v_cmd − v) in x, y
};

struct BodyPdInput {
  double mass_kg = 0.0;
  double gravity_mps2 = kDefaultGravity_mps2;
  double height_error_m = 0.0;                          // desired − estimated base height
  double vz_mps = 0.0;                                  // vertical velocity estimate
  double roll_rad = 0.0, pitch_rad = 0.0;               // from the IMU's projected gravity
  Eigen::Vector3d w_H = Eigen::Vector3d::Zero();        // angular velocity in H [rad/s]
  Eigen::Vector2d v_xy_error_H = Eigen::Vector2d::Zero();  // commanded − estimated horizontal velocity [m/s]
  double yaw_rate_error_radps = 0.0;                    // commanded − measured yaw rate
};

BodyWrench BodyPdWrench(const BodyPdGains& gains, const BodyPdInput& input);

}  // namespace locobench::policies::builtin
