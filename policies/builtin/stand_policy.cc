#include "policies/builtin/stand_policy.h"

#include "common/error.h"
#include "policies/builtin/stance_force.h"

namespace locobench::policies::builtin {

StandPolicy::StandPolicy(const robots::RobotModel& model, const StandParams& params) : robot_(model), params_(params) {}

std::vector<ObservationTerm> StandPolicy::required_terms() const {
  return {ObservationTerm::kJointPositions, ObservationTerm::kProjectedGravity};
}

void StandPolicy::Reset(std::uint64_t /*seed*/) {}

Action StandPolicy::Act(const Observation& obs) {
  const robots::RobotModel& model = robot_.model();
  const int nq = model.nq();
  LOCO_DEMAND(obs.q.size() == nq, "observation q has the wrong size");
  Action a;
  a.q_target = model.config().default_q;
  a.kp = params_.kp > 0.0 ? Eigen::VectorXd::Constant(nq, params_.kp) : model.config().kp;
  a.kd = params_.kd > 0.0 ? Eigen::VectorXd::Constant(nq, params_.kd) : model.config().kd;
  a.tau_ff = Eigen::VectorXd::Zero(nq);
  a.raw = Eigen::VectorXd::Zero(nq);
  if (!params_.gravity_feed_forward) return a;

  const Attitude att = AttitudeFromGravity(obs.projected_gravity_B);
  const Eigen::Vector3d p_BC_B = robot_.CenterOfMass_B(obs.q);
  std::array<Eigen::Vector3d, kNumFeet> p_CF_H;
  std::array<Eigen::Matrix3d, kNumFeet> J;
  for (int i = 0; i < kNumFeet; ++i) {
    const Eigen::Vector3d q_leg = robot_.LegAngles(obs.q, i);
    p_CF_H[static_cast<size_t>(i)] = att.R_HB * (LegForwardKinematics(robot_.leg(i), q_leg) - p_BC_B);
    J[static_cast<size_t>(i)] = LegJacobian(robot_.leg(i), q_leg);
  }
  BodyWrench wrench;
  wrench.force_H = Eigen::Vector3d(0.0, 0.0, robot_.mass_kg() * 9.81);
  const auto f_H = DistributeStanceForces(wrench, p_CF_H, {1.0, 1.0, 1.0, 1.0}, params_.force);
  for (int i = 0; i < kNumFeet; ++i) {
    const Eigen::Vector3d f_B = att.R_HB.transpose() * f_H[static_cast<size_t>(i)];
    const Eigen::Vector3d tau = -J[static_cast<size_t>(i)].transpose() * f_B;
    const LegGeometry& leg = robot_.leg(i);
    for (int k = 0; k < 3; ++k) a.tau_ff[leg.q_index[static_cast<size_t>(k)]] = tau[k];
  }
  return a;
}

}  // namespace locobench::policies::builtin
