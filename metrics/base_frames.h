// Base-frame read-outs shared by several metrics: the yaw-aligned base frame ("Y": origin at the base, z up along
// world z, x along the base's heading projected onto the ground; the heading is robots::YawOf) and roll/pitch angles.
//
// Velocity commands are expressed in Y (Isaac Lab's yaw_quat frame, legged_gym's commands), so tracking compares the
// command with the base velocity in Y, not in the tilted base frame B: a pitched robot walking straight is not
// penalised for the vertical component its body frame sees.
#pragma once

#include <Eigen/Geometry>

#include "robots/robot_state.h"

namespace locobench::metrics {

// Roll and pitch of the base [rad] (intrinsic z-y-x: R_WB = Rz(yaw) Ry(pitch) Rx(roll)).
struct RollPitch {
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
};
RollPitch RollPitchOf(const Eigen::Quaterniond& R_WB);

// Linear velocity of the base origin expressed in Y [m/s] (x forward, y left, z up).
Eigen::Vector3d BaseVelocityInYawFrame(const robots::RobotState& state);

// Yaw rate of the base [rad/s]: the angular velocity's world-z component (equal to its Y-z component).
double BaseYawRate(const robots::RobotState& state);

// Rotation taking Y-frame vectors to the world frame (rotation by the base yaw about z).
Eigen::Matrix3d R_WY(const robots::RobotState& state);

}  // namespace locobench::metrics
