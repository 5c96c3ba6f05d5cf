#include "policies/builtin/stance_force.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "policies/builtin/dense_qp.h"

namespace locobench::policies::builtin {
namespace {

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return S;
}

// min ½ fᵀH f − gᵀf (the least squares above, whose unconstrained minimum is `unconstrained`) under f_z ≥ 0,
// |f_x|, |f_y| ≤ μ f_z and fraction · the torque bounds, in units of the unconstrained minimum's largest component so
// that the QP is of unit magnitude.
Eigen::VectorXd ConstrainedForces(const Eigen::MatrixXd& H, const Eigen::VectorXd& g,
                                  const Eigen::VectorXd& unconstrained, int n, const std::array<int, kNumFeet>& active,
                                  const std::array<FootTorqueMap, kNumFeet>& torque, const StanceForceParams& params) {
  constexpr int kRows = 11;  // per foot, as A f ≥ b: f_z ≥ 0, four pyramid faces, three joint torques each way
  const double unit_n = std::max(1.0, unconstrained.cwiseAbs().maxCoeff());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(kRows * n, 3 * n);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(kRows * n);
  const double mu = params.friction_coefficient;
  for (int k = 0; k < n; ++k) {
    const int r = kRows * k, c = 3 * k;
    A(r, c + 2) = 1.0;
    for (int axis = 0; axis < 2; ++axis) {
      for (int side = 0; side < 2; ++side) {  // μ f_z ∓ f_axis ≥ 0
        A(r + 1 + 2 * axis + side, c + 2) = mu;
        A(r + 1 + 2 * axis + side, c + axis) = side == 0 ? -1.0 : 1.0;
      }
    }
    const FootTorqueMap& map = torque[static_cast<size_t>(active[static_cast<size_t>(k)])];
    const double scale = params.torque_limit_fraction / unit_n;
    A.block<3, 3>(r + 5, c) = -map.tau_per_force;  // τ ≤ fraction · upper
    b.segment<3>(r + 5) = -scale * map.upper_nm;
    A.block<3, 3>(r + 8, c) = map.tau_per_force;  // τ ≥ fraction · lower
    b.segment<3>(r + 8) = scale * map.lower_nm;
  }
  // Start from a small upward force on every foot, strictly inside the pyramids (a degenerate vertex at f = 0 would
  // cost the active-set method extra iterations), unless a torque bound is that tight.
  Eigen::VectorXd start = Eigen::VectorXd::Zero(3 * n);
  for (int k = 0; k < n; ++k) start[3 * k + 2] = 0.01;
  if (((A * start - b).array() < 0.0).any()) start.setZero();
  return unit_n * SolveDenseQp(H, -g / unit_n, A, b, start).x;
}

}  // namespace

std::array<Eigen::Vector3d, kNumFeet> DistributeStanceForces(const BodyWrench& wrench,
                                                             const std::array<Eigen::Vector3d, kNumFeet>& p_CF_H,
                                                             const std::array<double, kNumFeet>& stance_weight,
                                                             const StanceForceParams& params,
                                                             const std::array<FootTorqueMap, kNumFeet>* torque) {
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
  const Eigen::VectorXd g = A.transpose() * w;
  const Eigen::VectorXd x = H.ldlt().solve(g);
  if (params.torque_limit_fraction > 0.0 && torque != nullptr) {
    const Eigen::VectorXd fc = ConstrainedForces(H, g, x, n, active, *torque, params);
    for (int k = 0; k < n; ++k) f[static_cast<size_t>(active[static_cast<size_t>(k)])] = fc.segment<3>(3 * k);
    return f;
  }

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
