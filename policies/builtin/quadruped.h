// What the built-in controllers know about a quadruped, derived once from its RobotModel: the four legs (geometry for
// IK and Jacobians), total mass, the foot radius, the default-pose stance, and per-step helpers for the whole-body
// centre of mass and the attitude given by the IMU.
#pragma once

#include <Eigen/Geometry>
#include <array>

#include "policies/gait_clock.h"
#include "policies/builtin/leg_ik.h"
#include "robots/robot_model.h"

namespace locobench::policies::builtin {

class Quadruped {
 public:
  explicit Quadruped(const robots::RobotModel& model);

  const robots::RobotModel& model() const { return *model_; }
  const LegGeometry& leg(int foot) const { return legs_[static_cast<size_t>(foot)]; }
  double mass_kg() const { return mass_kg_; }
  // Radius of the foot's collision sphere centred on the foot frame (0 if there is none) [m]: the foot frame sits this
  // high above the ground in stance.
  double foot_radius_m() const { return foot_radius_m_; }
  // Foot positions in B at the default pose [m].
  const std::array<Eigen::Vector3d, kNumFeet>& default_p_BF_B() const { return default_p_BF_B_; }

  Eigen::Vector3d LegAngles(const Eigen::VectorXd& q, int foot) const;
  // Whole-body centre of mass in B for joint positions q [m].
  Eigen::Vector3d CenterOfMass_B(const Eigen::VectorXd& q) const;

 private:
  const robots::RobotModel* model_;
  std::array<LegGeometry, kNumFeet> legs_;
  double mass_kg_ = 0.0;
  double foot_radius_m_ = 0.0;
  std::array<Eigen::Vector3d, kNumFeet> default_p_BF_B_;
};

// Roll and pitch (ZYX Euler: R_WB = Rz(yaw) Ry(pitch) Rx(roll)) from the projected gravity g_B, and R_HB = Ry Rx, the
// rotation from B to the yaw-aligned frame H. Yaw is not observable from gravity, and not needed.
struct Attitude {
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  Eigen::Matrix3d R_HB = Eigen::Matrix3d::Identity();
};
Attitude AttitudeFromGravity(const Eigen::Vector3d& projected_gravity_B);

}  // namespace locobench::policies::builtin
