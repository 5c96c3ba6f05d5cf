// Leg IK against the model's forward kinematics (robots/kinematics.h, independent of the IK's own geometry).
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "test_robots.h"
#include "policies/builtin/leg_ik.h"
#include "robots/kinematics.h"

namespace locobench::policies::builtin {
namespace {

class LegIkTest : public ::testing::TestWithParam<testing::TestRobot> {};

// Foot position in B by the model's FK for joint positions q.
Eigen::Vector3d ModelFootPosition(const robots::RobotModel& model, const Eigen::VectorXd& q, int foot) {
  const auto X_BL = robots::ComputeLinkPoses(model, Eigen::Isometry3d::Identity(), q);
  return robots::FramePose(model, X_BL, model.foot_frame(foot)).translation();
}

TEST_P(LegIkTest, RandomReachableTargetsRoundTrip) {
  const auto model = testing::LoadTestRobot(GetParam());
  if (!model) GTEST_SKIP() << GetParam().path << " is not there";
  std::mt19937_64 rng(12345);
  for (int foot = 0; foot < 4; ++foot) {
    const LegGeometry leg = ExtractLegGeometry(*model, foot);
    EXPECT_GT(leg.thigh_length_m(), 0.05);
    EXPECT_GT(leg.calf_length_m(), 0.05);
    // A working range where the foot hangs below the hip and the knee bends backward (the branches IK chooses),
    // intersected with the joint limits.
    const double s_hip = leg.axis_sign[1], s_knee = leg.axis_sign[2];
    std::uniform_real_distribution<double> abd(-0.5, 0.5), hip(-0.4, 1.6), knee(-2.5, -0.9);
    int tested = 0;
    for (int trial = 0; trial < 400 && tested < 200; ++trial) {
      Eigen::VectorXd q = model->config().default_q;
      // θ ranges are in the +y-axis convention; q = sign·θ.
      const Eigen::Vector3d q_leg(abd(rng) * leg.axis_sign[0], hip(rng) * s_hip, knee(rng) * s_knee);
      bool within = true;
      for (int k = 0; k < 3; ++k) {
        within &= q_leg[k] >= leg.lower[static_cast<size_t>(k)] && q_leg[k] <= leg.upper[static_cast<size_t>(k)];
      }
      // The foot hangs below the hip, clear of the abduction axis (the abduction branch IK chooses).
      within &= (LegForwardKinematics(leg, Eigen::Vector3d(0.0, q_leg[1], q_leg[2])) - leg.p_BA).z() < -0.1;
      if (!within) continue;
      for (int k = 0; k < 3; ++k) q[leg.q_index[static_cast<size_t>(k)]] = q_leg[k];
      const Eigen::Vector3d p_BF = ModelFootPosition(*model, q, foot);
      // The IK's own forward map agrees with the model's.
      EXPECT_LT((LegForwardKinematics(leg, q_leg) - p_BF).norm(), 1e-12);

      const Eigen::Vector3d q_ik = SolveLegIk(leg, p_BF);
      Eigen::VectorXd q2 = q;
      for (int k = 0; k < 3; ++k) q2[leg.q_index[static_cast<size_t>(k)]] = q_ik[k];
      EXPECT_LT((ModelFootPosition(*model, q2, foot) - p_BF).norm(), 1e-9) << "foot " << foot;
      // Same branch: the same joint angles come back.
      EXPECT_LT((q_ik - q_leg).cwiseAbs().maxCoeff(), 1e-7) << "foot " << foot << " q " << q_leg.transpose();
      ++tested;
    }
    EXPECT_GE(tested, 100) << "too few samples within the joint limits on foot " << foot;
  }
}

TEST_P(LegIkTest, JacobianMatchesModelJacobian) {
  const auto model = testing::LoadTestRobot(GetParam());
  if (!model) GTEST_SKIP() << GetParam().path << " is not there";
  const Eigen::VectorXd q = model->config().default_q;
  const auto X_BL = robots::ComputeLinkPoses(*model, Eigen::Isometry3d::Identity(), q);
  for (int foot = 0; foot < 4; ++foot) {
    const LegGeometry leg = ExtractLegGeometry(*model, foot);
    const Eigen::Matrix3Xd J_model = robots::FramePositionJacobian(*model, X_BL, model->foot_frame(foot));
    const Eigen::Vector3d q_leg(q[leg.q_index[0]], q[leg.q_index[1]], q[leg.q_index[2]]);
    const Eigen::Matrix3d J = LegJacobian(leg, q_leg);
    for (int k = 0; k < 3; ++k) {
      EXPECT_LT((J.col(k) - J_model.col(leg.q_index[static_cast<size_t>(k)])).norm(), 1e-12);
    }
  }
}

TEST_P(LegIkTest, UnreachableTargetsAreReportedAndClampedForControl) {
  const auto model = testing::LoadTestRobot(GetParam());
  if (!model) GTEST_SKIP() << GetParam().path << " is not there";
  const LegGeometry leg = ExtractLegGeometry(*model, 0);
  const double reach = leg.max_sagittal_reach_m();
  // Far below the hip: beyond full extension.
  const Eigen::Vector3d too_far = leg.p_BA + Eigen::Vector3d(0.0, leg.lateral_offset_m(), -1.5 * reach);
  EXPECT_THROW(SolveLegIk(leg, too_far), std::domain_error);
  try {
    SolveLegIk(leg, too_far);
  } catch (const std::domain_error& e) {
    EXPECT_NE(std::string(e.what()).find("reachable"), std::string::npos) << e.what();
  }
  // On the abduction axis: closer than the lateral offset.
  EXPECT_THROW(SolveLegIk(leg, leg.p_BA + Eigen::Vector3d(0.05, 0.0, 0.0)), std::domain_error);

  const LegIkResult r = SolveLegIkClamped(leg, too_far, 0.95);
  EXPECT_TRUE(r.clamped);
  EXPECT_TRUE(r.q.allFinite());
  // The clamped solution stays within 95 % of full extension (and within the joint limits).
  const Eigen::Vector3d p = LegForwardKinematics(leg, r.q);
  const Eigen::Vector3d p_hip = leg.p_BA + Eigen::Vector3d(leg.p_AH.x(), leg.lateral_offset_m(), leg.p_AH.z());
  EXPECT_LE((p - p_hip).norm(), 0.95 * reach + 1e-9);
  for (int k = 0; k < 3; ++k) {
    EXPECT_GE(r.q[k], leg.lower[static_cast<size_t>(k)]);
    EXPECT_LE(r.q[k], leg.upper[static_cast<size_t>(k)]);
  }

  // A reachable target in a bent pose is not clamped and is hit exactly.
  const Eigen::Vector3d q_leg(0.1 * leg.axis_sign[0], 0.8 * leg.axis_sign[1], -1.5 * leg.axis_sign[2]);
  const LegIkResult ok = SolveLegIkClamped(leg, LegForwardKinematics(leg, q_leg));
  EXPECT_FALSE(ok.clamped);
  EXPECT_LT((ok.q - q_leg).norm(), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Robots, LegIkTest, ::testing::ValuesIn(testing::CandidateRobots()),
                         [](const ::testing::TestParamInfo<testing::TestRobot>& info) { return info.param.label; });

}  // namespace
}  // namespace locobench::policies::builtin
