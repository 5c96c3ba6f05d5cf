#include "policies/builtin/quadruped.h"

#include <algorithm>
#include <cmath>

#include "robots/foot_sphere.h"
#include "robots/kinematics.h"

namespace locobench::policies::builtin {

Quadruped::Quadruped(const robots::RobotModel& model) : model_(&model) {
  for (int i = 0; i < kNumFeet; ++i) legs_[static_cast<size_t>(i)] = ExtractLegGeometry(model, i);
  mass_kg_ = model.total_mass_kg();
  foot_radius_m_ = robots::FootSphereRadius(model, 0);
  for (int i = 0; i < kNumFeet; ++i) {
    default_p_BF_B_[static_cast<size_t>(i)] = LegForwardKinematics(leg(i), LegAngles(model.config().default_q, i));
  }
}

Eigen::Vector3d Quadruped::LegAngles(const Eigen::VectorXd& q, int foot) const {
  const LegGeometry& l = leg(foot);
  return {q[l.q_index[0]], q[l.q_index[1]], q[l.q_index[2]]};
}

Eigen::Vector3d Quadruped::CenterOfMass_B(const Eigen::VectorXd& q) const {
  const std::vector<Eigen::Isometry3d> X_BL = robots::ComputeLinkPoses(*model_, Eigen::Isometry3d::Identity(), q);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double mass = 0.0;
  for (size_t i = 0; i < X_BL.size(); ++i) {
    const robots::Link& link = model_->links()[i];
    sum += link.mass_kg * (X_BL[i] * link.p_LCom);
    mass += link.mass_kg;
  }
  return mass > 0.0 ? Eigen::Vector3d(sum / mass) : Eigen::Vector3d::Zero();
}

Attitude AttitudeFromGravity(const Eigen::Vector3d& projected_gravity_B) {
  // g_B = R_WBᵀ(0, 0, −1) = (sin θ, −sin φ cos θ, −cos φ cos θ) for R_WB = Rz Ry(θ) Rx(φ).
  const Eigen::Vector3d g = projected_gravity_B.normalized();
  Attitude a;
  a.pitch_rad = std::asin(std::clamp(g.x(), -1.0, 1.0));
  a.roll_rad = std::atan2(-g.y(), -g.z());
  a.R_HB = (Eigen::AngleAxisd(a.pitch_rad, Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(a.roll_rad, Eigen::Vector3d::UnitX()))
               .toRotationMatrix();
  return a;
}

}  // namespace locobench::policies::builtin
