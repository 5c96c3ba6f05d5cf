#include "sim/pd_stability.h"

#include <Eigen/Eigenvalues>

#include "common/error.h"
#include "sim/world.h"

namespace locobench::sim {

GainMargins PdStabilityMargins(const robots::RobotModel& model, const Eigen::VectorXd& kp, const Eigen::VectorXd& kd,
                               double dt_s) {
  LOCO_DEMAND(kp.size() == model.nq() && kd.size() == model.nq(), "gains have the wrong size");
  LOCO_DEMAND(dt_s > 0.0, "dt must be positive");
  InitialState initial;
  initial.p_WB.z() = 100.0;  // nowhere near the ground: the base is free
  const Eigen::MatrixXd W = World(model, nullptr, WorldConfig{}, initial).JointInverseInertia();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> modes(0.5 * (W + W.transpose()));
  const Eigen::VectorXd& mu = modes.eigenvalues();    // 1 / I of each mode
  const Eigen::MatrixXd& phi = modes.eigenvectors();  // column k: mode k
  const double h = dt_s;
  const Eigen::VectorXd g = kp * h * h + 2.0 * h * kd;

  GainMargins margins;
  for (const robots::Joint& joint : model.joints()) {
    const int j = joint.q_index;
    // W_jj = Σ_k μ_k φ_kj²: the mode with the largest term is the one a torque at j mostly drives.
    Eigen::Index mode = 0;
    (mu.array() * phi.row(j).transpose().array().square()).maxCoeff(&mode);
    JointGainMargin m;
    m.joint = joint.name;
    m.inertia_kgm2 = 1.0 / mu[mode];
    m.kp = kp[j];
    m.kd = kd[j];
    m.kp_max = 4.0 * m.inertia_kgm2 / (h * h) - 2.0 * m.kd / h;
    m.kd_max = 2.0 * m.inertia_kgm2 / h - m.kp * h / 2.0;
    m.ratio = g[j] / (4.0 * m.inertia_kgm2);
    margins.joints.push_back(m);
  }
  const Eigen::VectorXd root_g = g.cwiseMax(0.0).cwiseSqrt();
  const Eigen::MatrixXd S = root_g.asDiagonal() * W * root_g.asDiagonal();
  margins.ratio =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(0.5 * (S + S.transpose())).eigenvalues().maxCoeff() / 4.0;
  return margins;
}

}  // namespace locobench::sim
