#include "policies/builtin/stance_force.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace locobench::policies::builtin {
namespace {

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return S;
}

}  // namespace

std::array<Eigen::Vector3d, kNumFeet> DistributeStanceForces(const BodyWrench& wrench,
                                                            const std::array<Eigen::Vector3d, kNumFeet>& p_CF_H,
                                                            const std::array<double, kNumFeet>& stance_weight,
                                                            const StanceForceParams& params) {
  std::array<Eigen::Vector3d, kNumFeet> f;
  f.fill(Eigen::Vector3d::Zero());
  std::array<int, kNumFeet> active{};
  int n = 0;
  for (int i = 0; i < kNumFeet; ++i) {
    if (stance_weight[static_cast<size_t>(i)] >= params.min_weight) active[static_cast<size_t>(n++)] = i;
  }
  if (n == 0) return f;

  Eigen::MatrixXd A(6, 3 * n);
  for (int k = 0; k < n; ++k) {
    const int i = active[static_cast<size_t>(k)];
    A.block<3, 3>(0, 3 * k) = Eigen::Matrix3d::Identity();
    A.block<3, 3>(3, 3 * k) = params.moment_weight * Skew(p_CF_H[static_cast<size_t>(i)]);
  }
  Eigen::Matrix<double, 6, 1> w;
  w << wrench.force_H, params.moment_weight * wrench.moment_H;
  Eigen::MatrixXd H = A.transpose() * A;
  for (int k = 0; k < n; ++k) {
    const double wk = stance_weight[static_cast<size_t>(active[static_cast<size_t>(k)])];
    H.block<3, 3>(3 * k, 3 * k) += (params.regularisation / wk) * Eigen::Matrix3d::Identity();
  }
  const Eigen::VectorXd x = H.ldlt().solve(A.transpose() * w);

  for (int k = 0; k < n; ++k) {
    Eigen::Vector3d fk = x.segment<3>(3 * k);
    // The ground only pushes, and only within the friction pyramid.
    fk.z() = std::max(0.0, fk.z());
    const double limit = params.friction_coefficient * fk.z();
    fk.x() = std::clamp(fk.x(), -limit, limit);
    fk.y() = std::clamp(fk.y(), -limit, limit);
    f[static_cast<size_t>(active[static_cast<size_t>(k)])] = fk;
  }
  return f;
}

BodyWrench BodyPdWrench(const BodyPdGains& gains, const BodyPdInput& in) {
  BodyWrench out;
  out.force_H.x() = gains.kd_velocity * in.v_xy_error_H.x();
  out.force_H.y() = gains.kd_velocity * in.v_xy_error_H.y();
  out.force_H.z() = in.mass_kg * in.gravity_mps2 + gains.kp_height * in.height_error_m - gains.kd_height * in.vz_mps;
  out.moment_H.x() = -gains.kp_attitude * in.roll_rad - gains.kd_attitude * in.w_H.x();
  out.moment_H.y() = -gains.kp_attitude * in.pitch_rad - gains.kd_attitude * in.w_H.y();
  out.moment_H.z() = gains.kd_yaw_rate * in.yaw_rate_error_radps;
  return out;
}

}  // namespace locobench::policies::builtin
