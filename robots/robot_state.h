// RobotState: one instant of one robot, as read out of a simulation (sim::World) and recorded in episodes.
// Plain data: no Bullet types, so policies/ and metrics/ can use it.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <vector>

namespace locobench::robots {

struct RobotState {
  double time_s = 0.0;

  // Base (root link frame B).
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();                // position of B in W [m]
  Eigen::Quaterniond R_WB = Eigen::Quaterniond::Identity();      // orientation of B in W
  Eigen::Vector3d v_WB_W = Eigen::Vector3d::Zero();              // linear velocity of B's origin, in W [m/s]
  Eigen::Vector3d w_WB_W = Eigen::Vector3d::Zero();              // angular velocity of B, in W [rad/s]
  Eigen::Vector3d v_WB_B = Eigen::Vector3d::Zero();              // the same, expressed in B
  Eigen::Vector3d w_WB_B = Eigen::Vector3d::Zero();

  // Joints, in RobotModel q order.
  Eigen::VectorXd q;    // [rad] (nq)
  Eigen::VectorXd qd;   // [rad/s] (nq)
  Eigen::VectorXd tau;  // torque applied in the last physics step, after clamping [N m] (nq)

  // Feet FL, FR, RL, RR (the foot frames of robot.json).
  std::array<Eigen::Vector3d, 4> p_WF{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                      Eigen::Vector3d::Zero()};  // [m]
  std::array<Eigen::Vector3d, 4> v_WF{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                      Eigen::Vector3d::Zero()};  // [m/s]
  std::array<double, 4> foot_normal_force_N{0.0, 0.0, 0.0, 0.0};  // summed normal contact force with the ground

  // Links (RobotModel link indices) other than the feet that touch the ground now.
  std::vector<int> links_in_ground_contact;

  // Gravity direction (unit, world -z) expressed in B: what an IMU's attitude gives a policy.
  Eigen::Vector3d projected_gravity_B() const { return R_WB.conjugate() * Eigen::Vector3d(0.0, 0.0, -1.0); }
  // Angle between base z and world z [rad].
  double tilt_rad() const;
  // True when every number in the state is finite.
  bool IsFinite() const;
};

// Heading of a base orientation: rotation about world z of the base x axis [rad], in (-pi, pi].
double YawOf(const Eigen::Quaterniond& R_WB);

}  // namespace locobench::robots
