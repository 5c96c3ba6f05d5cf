// Will the explicit PD of sim::World be stable at its physics step? The largest stable kp and kd per joint, from the
// inverse mass matrix at the default pose (docs/robots.md, "Gain stability", has the derivation).
//
// World::StepPd evaluates tau = Kp (q_target − q) − Kd q̇ on the state at the start of the step, and Bullet integrates
// semi-implicitly (v' = v + h W tau, then q' = q + h v', W the joint block of M⁻¹ with the base free). For one mode of
// inertia I (an eigenvector of W, eigenvalue 1/I) and a = kp h² / I, b = kd h / I, a step maps (q, h q̇) by
// [[1 − a, 1 − b], [−a, 1 − b]]; both eigenvalues lie inside the unit circle exactly when a > 0 and a + 2 b < 4
// (Jury's conditions on det = 1 − b and trace = 2 − a − b). So, with g = kp h² + 2 kd h,
//   stable ⇔ g / (4 I) < 1,   kd_max = 2 I / h − kp h / 2,   kp_max = 4 I / h² − 2 kd / h.
// With one gain pair for every joint (robot.json) the modes decouple and the fastest one (smallest I) decides. A foot
// on the ground only adds inertia, so the free-base check covers swing and stance.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "robots/robot_model.h"

namespace locobench::sim {

struct JointGainMargin {
  std::string joint;
  // The inertia of the mode that carries most of this joint's response to its own torque [kg·m²]: the knee's is the
  // fast knee-against-thigh mode of its leg, lighter than the leg below the knee.
  double inertia_kgm2 = 0.0;
  double kp = 0.0;  // the gains checked [N·m/rad], [N·m·s/rad]
  double kd = 0.0;
  double kp_max = 0.0;  // largest stable kp at this kd (≤ 0: kd alone is over the limit) [N·m/rad]
  double kd_max = 0.0;  // largest stable kd at this kp [N·m·s/rad]
  double ratio = 0.0;   // (kp h² + 2 kd h) / (4 I): stable below 1

  bool stable() const { return ratio < 1.0; }
};

struct GainMargins {
  std::vector<JointGainMargin> joints;  // in the model's joint order
  // λ_max(G^½ W G^½) / 4 with G = diag(kp h² + 2 kd h): the whole robot is stable below 1 (exact when kd / kp is the
  // same on every joint, as robot.json's one gain pair is).
  double ratio = 0.0;

  bool stable() const { return ratio < 1.0; }
};

// The margins of gains kp, kd (nq, robot q order) at physics step dt_s, at the default pose with the base free.
GainMargins PdStabilityMargins(const robots::RobotModel& model, const Eigen::VectorXd& kp, const Eigen::VectorXd& kd,
                               double dt_s);

}  // namespace locobench::sim
