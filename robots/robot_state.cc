#include "robots/robot_state.h"

#include <algorithm>
#include <cmath>

namespace locobench::robots {

double RobotState::tilt_rad() const {
  const double cos_tilt = (R_WB * Eigen::Vector3d::UnitZ()).z();
  return std::acos(std::clamp(cos_tilt, -1.0, 1.0));
}

double YawOf(const Eigen::Quaterniond& R_WB) {
  // Heading of the base x axis projected on the ground. Well defined unless the base x axis is vertical.
  const Eigen::Vector3d x_W = R_WB.normalized() * Eigen::Vector3d::UnitX();
  return std::atan2(x_W.y(), x_W.x());
}

bool RobotState::IsFinite() const {
  bool finite = p_WB.allFinite() && R_WB.coeffs().allFinite() && v_WB_W.allFinite() && w_WB_W.allFinite() &&
                q.allFinite() && qd.allFinite() && tau.allFinite();
  for (int i = 0; i < 4; ++i) {
    finite = finite && p_WF[static_cast<size_t>(i)].allFinite() && v_WF[static_cast<size_t>(i)].allFinite() &&
             std::isfinite(foot_normal_force_N[static_cast<size_t>(i)]);
  }
  return finite;
}

}  // namespace locobench::robots
