// Joint torques that hold a standing robot's weight, for feed-forward on top of a joint PD.
// Uses what a real robot knows: attitude (IMU) and joint encoders; it assumes all four feet on level ground.
#pragma once

#include <Eigen/Geometry>
#include <array>

#include "robots/robot_model.h"

namespace locobench::policies {

// Vertical ground forces on the four feet [N] that carry total weight m·g with no moment about the centre of mass
// (the minimum-norm solution of 3 equations in 4 unknowns), for feet positions p_WF and centre of mass p_WCom.
std::array<double, 4> DistributeWeightOverFeet(double weight_N, const std::array<Eigen::Vector3d, 4>& p_WF,
                                               const Eigen::Vector3d& p_WCom);

// τ = −Σ_links J_comᵀ m g⃗ − Σ_feet J_footᵀ f_foot: the static joint torques for the base attitude R_WB and joint
// positions q (nq), with DistributeWeightOverFeet's forces.
Eigen::VectorXd StandingFeedforwardTorques(const robots::RobotModel& model, const Eigen::Quaterniond& R_WB,
                                           const Eigen::VectorXd& q, double gravity_mps2 = 9.81);

}  // namespace locobench::policies
