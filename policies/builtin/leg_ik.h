// Analytic inverse kinematics of a 3-DoF quadruped leg (abduction about x, hip about y, knee about y), with the leg's
// geometry read from a RobotModel, so any robot of this morphology works (Go1, Ask1, A1, Go2 of the corpus).
//
// Geometry, from the joints on the chain base → foot frame (fixed joints are already merged by the loader):
//   p_BA  abduction joint origin in the base frame B
//   p_AH  hip joint origin in the abduction link frame (its y is the "thigh offset", ±0.08 m on Go1)
//   p_HK  knee joint origin in the thigh link frame (the thigh: (0, 0, −0.213) on Go1)
//   p_KF  foot frame origin in the calf link frame (the calf: (0, 0, −0.213) on Go1)
// and the joint axes, which must be ±x (abduction), ±y (hip, knee) with identity joint-frame rotations. Anything else is
// reported as an InputError naming the joint. A negative axis flips the sign of that joint angle.
//
// Forward map (θ the angles about +x, +y, +y):
//   p_BF = p_BA + Rx(θ1)·(p_AH + Ry(θ2)·(p_HK + Ry(θ3)·p_KF))
// The y components of p_AH, p_HK, p_KF add up to a constant lateral offset d in the abduction frame. Branches chosen:
//   abduction: the foot hangs below the hip (z < 0 in the abduction frame);
//   knee: backward (the knee lies behind the hip–foot line, as on Go1 and Ask1 with their knee angles < 0).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <string>

#include "robots/robot_model.h"

namespace locobench::policies::builtin {

struct LegGeometry {
  int foot = 0;                           // 0 FL, 1 FR, 2 RL, 3 RR
  std::array<int, 3> q_index{-1, -1, -1};  // abduction, hip, knee: indices into q
  std::array<double, 3> axis_sign{1.0, 1.0, 1.0};  // q = axis_sign · θ
  Eigen::Vector3d p_BA = Eigen::Vector3d::Zero();  // [m]
  Eigen::Vector3d p_AH = Eigen::Vector3d::Zero();  // [m]
  Eigen::Vector3d p_HK = Eigen::Vector3d::Zero();  // [m]
  Eigen::Vector3d p_KF = Eigen::Vector3d::Zero();  // [m]
  std::array<double, 3> lower{}, upper{};          // joint limits of the three joints [rad]

  double lateral_offset_m() const { return p_AH.y() + p_HK.y() + p_KF.y(); }
  double thigh_length_m() const { return std::hypot(p_HK.x(), p_HK.z()); }
  double calf_length_m() const { return std::hypot(p_KF.x(), p_KF.z()); }
  // Reachable distances between the hip joint and the foot in the sagittal plane [m].
  double min_sagittal_reach_m() const;
  double max_sagittal_reach_m() const;
};

// Extracts foot `foot`'s leg. Throws InputError when the chain is not abduction-hip-knee as described above.
LegGeometry ExtractLegGeometry(const robots::RobotModel& model, int foot);

// Foot position in B for the leg's joint angles q_leg = (q_abduction, q_hip, q_knee) [rad].
Eigen::Vector3d LegForwardKinematics(const LegGeometry& leg, const Eigen::Vector3d& q_leg);
// 3 × 3 Jacobian ∂p_BF/∂q_leg.
Eigen::Matrix3d LegJacobian(const LegGeometry& leg, const Eigen::Vector3d& q_leg);

struct LegIkResult {
  Eigen::Vector3d q = Eigen::Vector3d::Zero();  // (q_abduction, q_hip, q_knee) [rad]
  bool clamped = false;  // the target was outside the workspace or the solution outside the joint limits
};

// Exact IK of foot target p_BF (in B). Throws std::domain_error saying why the target is unreachable (too close to the
// abduction axis, beyond full extension, inside minimum fold). Joint limits are not applied.
Eigen::Vector3d SolveLegIk(const LegGeometry& leg, const Eigen::Vector3d& p_BF);

// For control: moves an unreachable target to the nearest point of the workspace (keeping the sagittal extension
// within [min_reach + margin, extension_ratio · max_reach]), then clamps the angles to the joint limits.
LegIkResult SolveLegIkClamped(const LegGeometry& leg, const Eigen::Vector3d& p_BF, double extension_ratio = 0.98);

}  // namespace locobench::policies::builtin
