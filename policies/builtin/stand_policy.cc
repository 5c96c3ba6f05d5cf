#include "policies/builtin/stand_policy.h"

#include <Eigen/Dense>
#include <array>

#include "common/error.h"
#include "policies/builtin/quadruped.h"
#include "robots/kinematics.h"

namespace locobench::policies::builtin {
namespace {

// Vertical forces on the four feet [N] carrying weight_N with no moment about the centre of mass p_WCom: rows
// Σ f = W, Σ f (x − x_com) = 0, Σ f (y − y_com) = 0, the minimum-norm solution of 3 equations in 4 unknowns.
std::array<double, 4> DistributeWeightOverFeet(double weight_N, const std::array<Eigen::Vector3d, 4>& p_WF,
                                               const Eigen::Vector3d& p_WCom) {
  Eigen::Matrix<double, 3, 4> A;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d d = p_WF[static_cast<size_t>(i)] - p_WCom;
    A.col(i) << 1.0, d.x(), d.y();
  }
  const Eigen::Vector3d b(weight_N, 0.0, 0.0);
  const Eigen::Vector4d f = A.transpose() * (A * A.transpose()).ldlt().solve(b);
  return {f[0], f[1], f[2], f[3]};
}

}  // namespace

Eigen::VectorXd StandingTorques(const robots::RobotModel& model, const Eigen::Matrix3d& R_WB, const Eigen::VectorXd& q,
                                double gravity_mps2) {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.linear() = R_WB;
  const auto X_WL = robots::ComputeLinkPoses(model, X_WB, q);
  const Eigen::Vector3d g_W(0.0, 0.0, -gravity_mps2);

  // ∂V/∂q: each link's weight through the Jacobian of its centre of mass (a point fixed to the link).
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(model.nq());
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (size_t l = 0; l < model.links().size(); ++l) {
    const robots::Link& link = model.links()[l];
    const Eigen::Vector3d p_WCom = X_WL[l] * link.p_LCom;
    moment += link.mass_kg * p_WCom;
    if (link.parent_link < 0) continue;
    Eigen::Matrix3Xd J = Eigen::Matrix3Xd::Zero(3, model.nq());
    for (int a = static_cast<int>(l); model.links()[static_cast<size_t>(a)].parent_link >= 0;
         a = model.links()[static_cast<size_t>(a)].parent_link) {
      const robots::Joint& joint = model.joints()[static_cast<size_t>(model.links()[static_cast<size_t>(a)].joint)];
      const Eigen::Vector3d axis_W = X_WL[static_cast<size_t>(a)].linear() * joint.axis_J;
      J.col(joint.q_index) = joint.type == robots::JointType::kPrismatic
                                 ? axis_W
                                 : Eigen::Vector3d(axis_W.cross(p_WCom - X_WL[static_cast<size_t>(a)].translation()));
    }
    tau -= J.transpose() * (link.mass_kg * g_W);
  }
  const double mass_kg = model.total_mass_kg();
  const Eigen::Vector3d p_WCom = moment / mass_kg;

  // − Σ J_footᵀ f: the ground pushing the feet up with the weight.
  std::array<Eigen::Vector3d, 4> p_WF;
  for (int foot = 0; foot < 4; ++foot) {
    LOCO_DEMAND(model.foot_frame(foot) >= 0, "the standing feed-forward needs four feet (robot.json foot_links)");
    p_WF[static_cast<size_t>(foot)] = robots::FramePose(model, X_WL, model.foot_frame(foot)).translation();
  }
  const std::array<double, 4> f_N = DistributeWeightOverFeet(mass_kg * gravity_mps2, p_WF, p_WCom);
  for (int foot = 0; foot < 4; ++foot) {
    const Eigen::Matrix3Xd J = robots::FramePositionJacobian(model, X_WL, model.foot_frame(foot));
    tau -= J.transpose() * Eigen::Vector3d(0.0, 0.0, f_N[static_cast<size_t>(foot)]);
  }
  return tau;
}

StandPolicy::StandPolicy(const robots::RobotModel& model, const StandParams& params, double gravity_mps2)
    : model_(&model), params_(params), gravity_mps2_(gravity_mps2) {
  if (params_.gravity_feed_forward) {
    for (int foot = 0; foot < 4; ++foot) {
      if (model.foot_frame(foot) < 0) {
        throw InputError(model.config().urdf_path, "foot_links",
                         "builtin:stand's weight feed-forward needs four feet (robot.json foot_links)");
      }
    }
  }
}

std::vector<ObsTerm> StandPolicy::required_terms() const {
  return {ObsTerm::kJointPositions, ObsTerm::kProjectedGravity};
}

void StandPolicy::Reset(std::uint64_t /*seed*/) {}

Action StandPolicy::Act(const Observation& obs) {
  const robots::RobotModel& model = *model_;
  const int nq = model.nq();
  LOCO_DEMAND(obs.q.size() == nq, "observation q has the wrong size");
  Action a;
  a.q_target = model.config().default_q;
  a.kp = params_.kp > 0.0 ? Eigen::VectorXd::Constant(nq, params_.kp) : model.config().kp;
  a.kd = params_.kd > 0.0 ? Eigen::VectorXd::Constant(nq, params_.kd) : model.config().kd;
  a.raw = Eigen::VectorXd::Zero(nq);
  a.tau_ff = params_.gravity_feed_forward
                 ? StandingTorques(model, AttitudeFromGravity(obs.projected_gravity_B).R_HB, obs.q, gravity_mps2_)
                 : Eigen::VectorXd::Zero(nq);
  return a;
}

}  // namespace locobench::policies::builtin
