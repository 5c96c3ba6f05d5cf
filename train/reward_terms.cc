#include "train/reward_terms.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace locobench::train {
namespace {

constexpr std::array<double, 4> kFrontSign{1.0, 1.0, -1.0, -1.0};  // FL, FR, RL, RR
constexpr std::array<double, 4> kLeftSign{1.0, -1.0, 1.0, -1.0};

}  // namespace

double LinearVelocityTracking(const VelocityCommand& command, const Eigen::Vector3d& v_B, double sigma) {
  const double ex = command.vx_mps - v_B.x(), ey = command.vy_mps - v_B.y();
  return std::exp(-(ex * ex + ey * ey) / sigma);
}

double YawRateTracking(const VelocityCommand& command, const Eigen::Vector3d& w_B, double sigma) {
  const double e = command.yaw_rate_radps - w_B.z();
  return std::exp(-(e * e) / sigma);
}

double TorqueSquared(const Eigen::VectorXd& tau) { return tau.squaredNorm(); }

double JointAccelerationSquared(const Eigen::VectorXd& qd_now, const Eigen::VectorXd& qd_before, double dt_s) {
  LOCO_DEMAND(dt_s > 0.0 && qd_now.size() == qd_before.size(), "joint acceleration needs dt and equal sizes");
  return ((qd_now - qd_before) / dt_s).squaredNorm();
}

double ActionRateSquared(const Eigen::VectorXd& action_now, const Eigen::VectorXd& action_before) {
  LOCO_DEMAND(action_now.size() == action_before.size(), "actions of different sizes");
  return (action_now - action_before).squaredNorm();
}

double BodyHeightErrorSquared(double commanded_height_m, double base_height_m) {
  const double e = commanded_height_m - base_height_m;
  return e * e;
}

double CollisionCount(const robots::RobotState& state) {
  return static_cast<double>(state.links_in_ground_contact.size());
}

double VerticalVelocitySquared(const Eigen::Vector3d& v_B) { return v_B.z() * v_B.z(); }

double RollPitchRateSquared(const Eigen::Vector3d& w_B) { return w_B.head<2>().squaredNorm(); }

double TiltSquared(const Eigen::Vector3d& projected_gravity_B) { return projected_gravity_B.head<2>().squaredNorm(); }

std::array<Eigen::Vector2d, 4> RaibertDesiredFootPositions(const VelocityCommand& command,
                                                           double frequency_hz, const FootArray& foot_phases,
                                                           const RaibertStance& stance) {
  LOCO_DEMAND(frequency_hz > 0.0, "gait frequency must be positive");
  const double half_period = 0.5 / frequency_hz;
  std::array<Eigen::Vector2d, 4> out;
  for (size_t i = 0; i < 4; ++i) {
    const double phi = std::abs(1.0 - 2.0 * foot_phases[i]) - 0.5;
    const double vx = command.vx_mps - kLeftSign[i] * command.yaw_rate_radps * stance.width_m / 2.0;
    const double vy = command.vy_mps + kFrontSign[i] * command.yaw_rate_radps * stance.length_m / 2.0;
    out[i] = {kFrontSign[i] * stance.length_m / 2.0 + phi * vx * half_period,
              kLeftSign[i] * stance.width_m / 2.0 + phi * vy * half_period};
  }
  return out;
}

std::array<Eigen::Vector2d, 4> FootPositionsInYawFrame(const robots::RobotState& state) {
  const Eigen::Vector3d x_axis = state.R_WB * Eigen::Vector3d::UnitX();
  const double yaw = std::atan2(x_axis.y(), x_axis.x());
  const Eigen::Matrix2d R_yaw_T = Eigen::Rotation2Dd(-yaw).toRotationMatrix();
  std::array<Eigen::Vector2d, 4> out;
  for (size_t i = 0; i < 4; ++i) out[i] = R_yaw_T * (state.p_WF[i] - state.p_WB).head<2>();
  return out;
}

double RaibertFootPlacementError(const std::array<Eigen::Vector2d, 4>& desired,
                                 const std::array<Eigen::Vector2d, 4>& actual) {
  double sum = 0.0;
  for (size_t i = 0; i < 4; ++i) sum += (desired[i] - actual[i]).squaredNorm();
  return sum;
}

double SwingFootForceReward(const FootArray& desired_contact, const FootArray& foot_force_N, double sigma_force) {
  double sum = 0.0;
  for (size_t i = 0; i < 4; ++i) {
    sum += (1.0 - desired_contact[i]) * std::exp(-foot_force_N[i] * foot_force_N[i] / sigma_force);
  }
  return sum;
}

double StanceFootVelocityReward(const FootArray& desired_contact, const std::array<Eigen::Vector3d, 4>& v_WF,
                                double sigma_velocity) {
  double sum = 0.0;
  for (size_t i = 0; i < 4; ++i) sum += desired_contact[i] * std::exp(-v_WF[i].squaredNorm() / sigma_velocity);
  return sum;
}

double SwingFootClearanceError(const FootArray& foot_phases, double stance_ratio, const FootArray& desired_contact,
                               const FootArray& foot_height_m, double swing_height_m, double foot_radius_m,
                               ClearanceSides sides) {
  double sum = 0.0;
  for (size_t i = 0; i < 4; ++i) {
    const double progress = std::clamp((foot_phases[i] - stance_ratio) / (1.0 - stance_ratio), 0.0, 1.0);
    const double target_m = swing_height_m * (1.0 - std::abs(1.0 - 2.0 * progress)) + foot_radius_m;
    double error_m = target_m - foot_height_m[i];
    if (sides == ClearanceSides::kBelowOnly) error_m = std::max(error_m, 0.0);
    sum += (1.0 - desired_contact[i]) * error_m * error_m;
  }
  return sum;
}

}  // namespace locobench::train
