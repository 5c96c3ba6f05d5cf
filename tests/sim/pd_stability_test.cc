// The explicit PD's stability limit (sim/pd_stability.h) against Bullet itself: the inverse mass matrix is what one
// step does with a torque, and gains just under the limit damp a disturbed leg of a free-floating robot while gains
// just over it make it grow.
#include "sim/pd_stability.h"

#include <gtest/gtest.h>

#include "robots/robot_loader.h"
#include "sim/world.h"
#include "tests/solo_sized_robot.h"
#include "tests/temp_dir.h"

namespace locobench::sim {
namespace {

robots::RobotModel SoloSized(double kp, double kd) {
  return robots::LoadRobot(testing::WriteSoloSizedRobot(testing::UniqueTempDir("pd-stability"), kp, kd));
}

InitialState HighAbove(const robots::RobotModel& model) {
  InitialState initial;
  initial.p_WB.z() = 100.0;
  initial.q = model.config().default_q;
  return initial;
}

// Column j of JointInverseInertia is the joint accelerations one step gives a unit torque at joint j from rest.
TEST(PdStabilityTest, InverseInertiaIsWhatAStepDoesWithATorque) {
  const robots::RobotModel model = SoloSized(3.0, 0.05);
  WorldConfig config;
  config.gravity_mps2 = 0.0;
  World world(model, nullptr, config, HighAbove(model));
  const Eigen::MatrixXd W = world.JointInverseInertia();
  ASSERT_EQ(W.rows(), model.nq());
  EXPECT_LT((W - W.transpose()).norm(), 1e-9 * W.norm());  // a symmetric matrix, as M⁻¹ is
  for (int j : {0, 1, 2, 8}) {
    World pushed(model, nullptr, config, HighAbove(model));
    Eigen::VectorXd tau = Eigen::VectorXd::Zero(model.nq());
    tau[j] = 1e-3;
    pushed.StepTorque(tau);
    const Eigen::VectorXd qdd = pushed.state().qd / config.dt_s / 1e-3;
    EXPECT_LT((qdd - W.col(j)).norm(), 1e-6 * W.col(j).norm()) << "joint " << j;
  }
}

// The knee carries the lower leg and the foot: their inertia about the knee axis (parallel axis theorem with the
// URDF's numbers) is what the knee would meet with the thigh held; with the thigh and the base free (and the thigh's
// PD fixed within a step) its fastest mode meets less: the I ≈ 3.6e-4 kg m² against 5.4e-4.
TEST(PdStabilityTest, KneeInertiaIsBelowTheHeldThighOne) {
  const robots::RobotModel model = SoloSized(3.0, 0.05);
  const GainMargins margins = PdStabilityMargins(model, model.config().kp, model.config().kd, 0.005);
  ASSERT_EQ(model.joints()[2].name, "FL_KFE");
  const double knee_kgm2 = margins.joints[2].inertia_kgm2;
  const double locked_kgm2 = 0.00012029 + 0.03070001 * 0.08928215 * 0.08928215 + 0.00000084 + 0.00693606 * 0.16 * 0.16;
  EXPECT_LT(knee_kgm2, 0.8 * locked_kgm2);
  EXPECT_GT(knee_kgm2, 0.5 * locked_kgm2);
  EXPECT_NEAR(knee_kgm2, 3.6e-4, 0.3e-4);
}

// Largest |q̇| over the last tenth of 1 s of holding the default pose after a 1 µrad knick of every joint, in the
// air, against the largest over the first tenth: below 1 the knick dies out, above 1 it grows (infinite once past
// 1000 rad/s: a growing Nyquist mode gets there within 1 s).
double Growth(const robots::RobotModel& model, const Eigen::VectorXd& kp, const Eigen::VectorXd& kd) {
  WorldConfig config;
  config.gravity_mps2 = 0.0;
  InitialState initial = HighAbove(model);
  initial.q.array() += 1e-6;
  World world(model, nullptr, config, initial);
  const Eigen::VectorXd q_target = model.config().default_q;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nq());
  double early_max = 0.0, late_max = 0.0;
  for (int step = 0; step < 200; ++step) {
    world.StepPd(q_target, kp, kd, zero);
    const double speed = world.state().qd.cwiseAbs().maxCoeff();
    if (!(speed < 1e3)) return INFINITY;
    if (step < 20) early_max = std::max(early_max, speed);
    if (step >= 180) late_max = std::max(late_max, speed);
  }
  return late_max / early_max;
}

double SmallestLimit(const GainMargins& margins, double JointGainMargin::*limit) {
  double smallest = INFINITY;
  for (const JointGainMargin& m : margins.joints) smallest = std::min(smallest, m.*limit);
  return smallest;
}

// One gain pair for every joint (as robot.json gives) 10 % under the limit: the knick dies out; 10 % over: it grows.
// Both ways: kd at Kp 3, and kp at Kd 0.01.
TEST(PdStabilityTest, GainsJustUnderTheLimitSettleAndJustOverItGrow) {
  const robots::RobotModel model = SoloSized(3.0, 0.05);
  const double dt_s = WorldConfig{}.dt_s;
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(model.nq());
  const double kd_max =
      SmallestLimit(PdStabilityMargins(model, 3.0 * ones, 0.0 * ones, dt_s), &JointGainMargin::kd_max);
  EXPECT_NEAR(kd_max, 0.137, 0.015);  // 2 I / h − kp h / 2 with the knee's I
  EXPECT_TRUE(PdStabilityMargins(model, 3.0 * ones, 0.9 * kd_max * ones, dt_s).stable());
  EXPECT_FALSE(PdStabilityMargins(model, 3.0 * ones, 1.1 * kd_max * ones, dt_s).stable());
  EXPECT_LT(Growth(model, 3.0 * ones, 0.9 * kd_max * ones), 0.1);
  EXPECT_GT(Growth(model, 3.0 * ones, 1.1 * kd_max * ones), 10.0);

  const double kp_max =
      SmallestLimit(PdStabilityMargins(model, 0.0 * ones, 0.01 * ones, dt_s), &JointGainMargin::kp_max);
  EXPECT_LT(Growth(model, 0.9 * kp_max * ones, 0.01 * ones), 0.5);
  EXPECT_GT(Growth(model, 1.1 * kp_max * ones, 0.01 * ones), 10.0);
}

TEST(PdStabilityTest, MarginsFollowTheFormula) {
  const robots::RobotModel model = SoloSized(3.0, 0.2);
  const GainMargins margins = PdStabilityMargins(model, model.config().kp, model.config().kd, 0.005);
  ASSERT_EQ(margins.joints.size(), 12u);
  double worst = 0.0;
  for (const JointGainMargin& m : margins.joints) {
    worst = std::max(worst, m.ratio);
    const double h = 0.005, I = m.inertia_kgm2;
    EXPECT_DOUBLE_EQ(m.ratio, (3.0 * h * h + 2.0 * 0.2 * h) / (4.0 * I));
    // At kd_max (with this kp) and at kp_max (with this kd) the ratio is exactly 1.
    EXPECT_NEAR((m.kp * h * h + 2.0 * m.kd_max * h) / (4.0 * I), 1.0, 1e-12);
    EXPECT_NEAR((m.kp_max * h * h + 2.0 * m.kd * h) / (4.0 * I), 1.0, 1e-12);
  }
  // One gain pair on every joint: the robot's ratio is its fastest mode's, which is the worst joint's.
  EXPECT_NEAR(margins.ratio, worst, 1e-9 * worst);
  // The kd·dt/I ≈ 2.8 at the knee: (a + 2 b) / 4 with b ≈ 2.9 and a = kp h² / I ≈ 0.2.
  EXPECT_NEAR(margins.ratio, 1.5, 0.1);
}

}  // namespace
}  // namespace locobench::sim
