#include "metrics/base_frames.h"

#include <algorithm>
#include <cmath>

namespace locobench::metrics {

RollPitch RollPitchOf(const Eigen::Quaterniond& R_WB) {
  const Eigen::Matrix3d R = R_WB.normalized().toRotationMatrix();
  RollPitch rp;
  // For R = Rz(y) Ry(p) Rx(r): R(2,0) = -sin p, R(2,1) = cos p sin r, R(2,2) = cos p cos r.
  rp.pitch_rad = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  rp.roll_rad = std::atan2(R(2, 1), R(2, 2));
  return rp;
}

Eigen::Matrix3d R_WY(const robots::RobotState& state) {
  return Eigen::AngleAxisd(robots::YawOf(state.R_WB), Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

Eigen::Vector3d BaseVelocityInYawFrame(const robots::RobotState& state) {
  return R_WY(state).transpose() * state.v_WB_W;
}

double BaseYawRate(const robots::RobotState& state) { return state.w_WB_W.z(); }

}  // namespace locobench::metrics
