// Forward kinematics and frame Jacobians of a RobotModel: pure functions, (model, base pose, q) → poses.
// Used to place the Bullet multibody, to check it (FK test), by controllers (leg IK, Jᵀf) and by metrics.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "robots/robot_model.h"

namespace locobench::robots {

// X_WL of every link, in RobotModel::links() order, for base pose X_WB and joint positions q (nq).
std::vector<Eigen::Isometry3d> ComputeLinkPoses(const RobotModel& model, const Eigen::Isometry3d& X_WB,
                                                const Eigen::VectorXd& q);

// X_WF of frame `frame` given the link poses of ComputeLinkPoses.
Eigen::Isometry3d FramePose(const RobotModel& model, const std::vector<Eigen::Isometry3d>& X_WL, int frame);

// 3 × nq Jacobian of the frame origin's position with respect to q, expressed in W, with the base held fixed:
// v_WF_W = J q̇ (+ base motion terms, not included).
Eigen::Matrix3Xd FramePositionJacobian(const RobotModel& model, const std::vector<Eigen::Isometry3d>& X_WL,
                                       int frame);

// Motion of a single joint: the transform from the joint frame J to the child link frame at position q_i.
Eigen::Isometry3d JointMotion(const Joint& joint, double q_i);

}  // namespace locobench::robots
