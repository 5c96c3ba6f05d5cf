// Table III's terms on constructed states: each term's defining cases, and the weighted, dt-scaled sum.
#include "train/reward.h"

#include <gtest/gtest.h>

#include <cmath>

#include "policies/gait_clock.h"

namespace locobench::train {
namespace {

robots::RobotState StandingState() {
  robots::RobotState s;
  s.p_WB = {1.0, 2.0, 0.3};
  s.q = Eigen::VectorXd::Zero(12);
  s.qd = Eigen::VectorXd::Zero(12);
  s.tau = Eigen::VectorXd::Zero(12);
  const double x[4] = {0.225, 0.225, -0.225, -0.225}, y[4] = {0.15, -0.15, 0.15, -0.15};
  for (size_t i = 0; i < 4; ++i) s.p_WF[i] = s.p_WB + Eigen::Vector3d(x[i], y[i], -0.3);
  return s;
}

TEST(RewardTermsTest, PerfectTrackingGivesTheMaximumAndErrorsDecayWithSigma) {
  VelocityCommand c{0.5, -0.2, 0.7};
  EXPECT_DOUBLE_EQ(LinearVelocityTracking(c, {0.5, -0.2, 0.3}, 0.15), 1.0);  // v_z does not count
  EXPECT_DOUBLE_EQ(YawRateTracking(c, {0.4, -0.1, 0.7}, 0.15), 1.0);         // only ω_z counts
  EXPECT_NEAR(LinearVelocityTracking(c, {0.2, 0.2, 0.0}, 0.15), std::exp(-(0.09 + 0.16) / 0.15), 1e-12);
  EXPECT_NEAR(YawRateTracking(c, {0, 0, 0.4}, 0.15), std::exp(-0.09 / 0.15), 1e-12);
}

// walk-these-ways' swing height term: a tent over the swing, 0 at lift-off and touchdown, the commanded height at
// mid-swing, plus the foot radius (the height is the sphere's centre); stance feet (C = 1) do not count.
TEST(RewardTermsTest, SwingClearanceFollowsTheCommandedTentOverTheSwing) {
  const double h = 0.2, r = 0.02;
  // Stance ratio 0.5: FL mid-swing (t 0.75), FR a quarter into swing (t 0.625), RL and RR in stance.
  const FootArray phases{0.75, 0.625, 0.25, 0.1}, contact{0.0, 0.0, 1.0, 1.0};
  EXPECT_NEAR(SwingFootClearanceError(phases, 0.5, contact, {h + r, h / 2 + r, 0.0, 0.5}, h, r), 0.0, 1e-15);
  // Each swing foot on the ground: its target squared; a stance foot anywhere costs nothing.
  EXPECT_NEAR(SwingFootClearanceError(phases, 0.5, contact, {r, r, 0.3, 0.3}, h, r), h * h + (h / 2) * (h / 2), 1e-15);
  // Weighted by 1 − C: half a contact halves the cost.
  EXPECT_NEAR(SwingFootClearanceError(phases, 0.5, {0.5, 1.0, 1.0, 1.0}, {r, r, 0, 0}, h, r), 0.5 * h * h, 1e-15);
  // Another stance ratio moves the tent: d 0.6, t 0.8 is mid-swing.
  EXPECT_NEAR(SwingFootClearanceError({0.8, 0.1, 0.1, 0.1}, 0.6, {0, 1, 1, 1}, {h + r, 0, 0, 0}, h, r), 0.0, 1e-15);
  // At lift-off and touchdown the target is the radius.
  EXPECT_NEAR(SwingFootClearanceError({0.5, 0.9999999, 0.1, 0.1}, 0.5, {0, 0, 1, 1}, {r, r, 0, 0}, h, r), 0.0, 1e-12);
  // The one-sided form counts a foot below its target as the two-sided one does, and one above it not at all (over a
  // step down, the terrain under the foot drops away).
  const auto below = ClearanceSides::kBelowOnly;
  EXPECT_NEAR(SwingFootClearanceError(phases, 0.5, contact, {r, r, 0.3, 0.3}, h, r, below), h * h + (h / 2) * (h / 2),
              1e-15);
  EXPECT_NEAR(SwingFootClearanceError(phases, 0.5, contact, {h + r + 0.15, r, 0, 0}, h, r, below), (h / 2) * (h / 2),
              1e-15);
  EXPECT_NEAR(SwingFootClearanceError(phases, 0.5, contact, {h + r + 0.15, r, 0, 0}, h, r),
              0.15 * 0.15 + (h / 2) * (h / 2), 1e-15);
  // Not in Table III: weight 0 unless a config sets it; the two-sided one named as walk-these-ways names it.
  EXPECT_EQ(RewardWeights{}.weight[static_cast<size_t>(RewardTerm::kSwingFootClearance)], 0.0);
  EXPECT_EQ(RewardWeights{}.weight[static_cast<size_t>(RewardTerm::kSwingFootClearanceShortfall)], 0.0);
  EXPECT_STREQ(RewardTermName(RewardTerm::kSwingFootClearance), "feet_clearance_cmd_linear");
  for (int k = 0; k < kNumRewardTerms; ++k) {
    const auto term = static_cast<RewardTerm>(k);
    EXPECT_EQ(RewardTermByName(RewardTermName(term)), term);
  }
  EXPECT_FALSE(RewardTermByName("feet_clearance"));
}

TEST(RewardTermsTest, PenaltiesAreSquaresOfWhatTheyPenalise) {
  Eigen::VectorXd tau(3), qd0(3), qd1(3), a0(3), a1(3);
  tau << 1, -2, 3;
  EXPECT_DOUBLE_EQ(TorqueSquared(tau), 14.0);
  qd0 << 0, 0, 0;
  qd1 << 0.02, 0, -0.04;
  EXPECT_NEAR(JointAccelerationSquared(qd1, qd0, 0.02), 1.0 + 4.0, 1e-12);  // (1, 0, −2) rad/s²
  a0 << 0.1, 0.2, 0.3;
  a1 << 0.1, 0.5, 0.3;
  EXPECT_NEAR(ActionRateSquared(a1, a0), 0.09, 1e-12);
  EXPECT_NEAR(BodyHeightErrorSquared(0.30, 0.26), 0.0016, 1e-12);
  EXPECT_DOUBLE_EQ(VerticalVelocitySquared({3, 4, -0.5}), 0.25);
  EXPECT_DOUBLE_EQ(RollPitchRateSquared({1, -2, 5}), 5.0);
  EXPECT_DOUBLE_EQ(TiltSquared({0, 0, -1}), 0.0);
  EXPECT_NEAR(TiltSquared({0.6, 0, -0.8}), 0.36, 1e-12);
  robots::RobotState s = StandingState();
  EXPECT_EQ(CollisionCount(s), 0.0);
  s.links_in_ground_contact = {3, 7};  // e.g. two calves on a stair edge
  EXPECT_EQ(CollisionCount(s), 2.0);
}

TEST(RaibertTest, StandingStillTheTargetIsTheNominalStance) {
  const RaibertStance stance;  // W 0.30, L 0.45
  const auto desired = RaibertDesiredFootPositions({}, 3.0, {0.1, 0.6, 0.6, 0.1}, stance);
  EXPECT_NEAR(desired[0].x(), 0.225, 1e-12);
  EXPECT_NEAR(desired[0].y(), 0.15, 1e-12);
  EXPECT_NEAR(desired[3].x(), -0.225, 1e-12);
  EXPECT_NEAR(desired[3].y(), -0.15, 1e-12);
  // The constructed state has its feet exactly there: the error is 0, whatever the base position and yaw.
  robots::RobotState s = StandingState();
  EXPECT_NEAR(RaibertFootPlacementError(desired, FootPositionsInYawFrame(s)), 0.0, 1e-24);
  const Eigen::Quaterniond yaw(Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitZ()));
  for (auto& p : s.p_WF) p = s.p_WB + yaw * (p - s.p_WB);
  s.R_WB = yaw;
  EXPECT_NEAR(RaibertFootPlacementError(desired, FootPositionsInYawFrame(s)), 0.0, 1e-20);
}

TEST(RaibertTest, OffsetsFollowThePhaseTheVelocityAndTheYawGeometry) {
  const RaibertStance stance;
  const double f = 2.0;  // half period 0.25 s
  // At touchdown (t = 0) φ = +0.5: the foot lands ahead by 0.5·v·0.5/f; mid-stance (t = 0.25) φ = 0; lift-off
  // (t = 0.5) φ = −0.5: behind.
  VelocityCommand forward{0.8, 0.0, 0.0};
  const auto d = RaibertDesiredFootPositions(forward, f, {0.0, 0.25, 0.5, 0.75}, stance);
  EXPECT_NEAR(d[0].x() - 0.225, 0.5 * 0.8 * 0.25, 1e-12);
  EXPECT_NEAR(d[1].x() - 0.225, 0.0, 1e-12);
  EXPECT_NEAR(d[2].x() + 0.225, -0.5 * 0.8 * 0.25, 1e-12);
  EXPECT_NEAR(d[3].x() + 0.225, 0.0, 1e-12);
  // Lateral command: equation (3)'s v_y^cmd term moves every foot the same way.
  const auto side = RaibertDesiredFootPositions({0.0, 0.4, 0.0}, f, {0.0, 0.0, 0.0, 0.0}, stance);
  for (size_t i = 0; i < 4; ++i) EXPECT_NEAR(side[i].y() - (i % 2 == 0 ? 0.15 : -0.15), 0.5 * 0.4 * 0.25, 1e-12);
  // Yaw rate ω: a foot at (±L/2, ±W/2) moves with ω × r = (−ω y, ω x): front feet left, rear feet right, left feet
  // back, right feet forward.
  const double w = 1.0;
  const auto turn = RaibertDesiredFootPositions({0.0, 0.0, w}, f, {0.0, 0.0, 0.0, 0.0}, stance);
  const double dy = 0.5 * w * 0.45 / 2 * 0.25, dx = 0.5 * w * 0.30 / 2 * 0.25;
  EXPECT_NEAR(turn[0].y() - 0.15, dy, 1e-12);    // FL
  EXPECT_NEAR(turn[2].y() - 0.15, -dy, 1e-12);   // RL
  EXPECT_NEAR(turn[0].x() - 0.225, -dx, 1e-12);  // FL
  EXPECT_NEAR(turn[1].x() - 0.225, dx, 1e-12);   // FR
}

TEST(RaibertTest, ErrorIsTheSumOfSquaredDistances) {
  std::array<Eigen::Vector2d, 4> a{}, b{};
  for (auto& v : a) v.setZero();
  b = a;
  b[1] = {0.03, -0.04};
  b[2] = {0.1, 0.0};
  EXPECT_NEAR(RaibertFootPlacementError(a, b), 0.0025 + 0.01, 1e-15);
}

TEST(ContactScheduleTest, SwingFootPressingTheGroundIsPenalisedAndStanceFeetMayPush) {
  // Trot, clock 0.25: FR and RL in stance (t' = 0.25 → C ≈ 1), FL and RR in swing (C ≈ 0).
  const auto feet = policies::EvaluateGait(0.25, policies::GaitPhaseOffsets(policies::Gait::kTrot), 0.5);
  FootArray c{};
  for (size_t i = 0; i < 4; ++i) c[i] = feet[i].desired_contact;
  EXPECT_LT(c[0], 1e-3);
  EXPECT_GT(c[1], 1 - 1e-3);
  const double sigma = 100.0;
  const double free_swing = SwingFootForceReward(c, {0.0, 80.0, 80.0, 0.0}, sigma);
  const double pressing_swing = SwingFootForceReward(c, {40.0, 80.0, 80.0, 0.0}, sigma);
  EXPECT_NEAR(free_swing, 2.0, 2e-3);  // both swing feet free: Σ(1 − C)
  EXPECT_LT(pressing_swing, free_swing - 0.99);  // FL's term drops from 1 to exp(−16)
  // Stance feet at rest score Σ C; a sliding stance foot loses its share.
  std::array<Eigen::Vector3d, 4> v{Eigen::Vector3d(1, 0, 0), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                   Eigen::Vector3d(0, 1, 0)};
  EXPECT_NEAR(StanceFootVelocityReward(c, v, 10.0), 2.0, 2e-3);  // the moving feet are the swing feet
  v[1] = {0.0, 3.0, 0.0};
  EXPECT_NEAR(StanceFootVelocityReward(c, v, 10.0), 1.0 + std::exp(-0.9), 3e-3);
}

TEST(RewardTest, WeightsSignsNamesAndDtScaling) {
  const RewardWeights w;
  EXPECT_EQ(w.weight[static_cast<size_t>(RewardTerm::kLinearVelocityTracking)], 1.0);
  EXPECT_EQ(w.weight[static_cast<size_t>(RewardTerm::kYawRateTracking)], 0.5);
  for (RewardTerm t : {RewardTerm::kTorques, RewardTerm::kJointAccelerations, RewardTerm::kActionRate,
                       RewardTerm::kBodyHeight, RewardTerm::kCollisions, RewardTerm::kLinearVelocityZ,
                       RewardTerm::kAngularVelocityXY, RewardTerm::kOrientation, RewardTerm::kRaibertFootPlacement}) {
    EXPECT_LT(w.weight[static_cast<size_t>(t)], 0.0) << RewardTermName(t);
  }
  EXPECT_STREQ(RewardTermName(RewardTerm::kRaibertFootPlacement), "raibert_heuristic");

  // Standing still at the commanded height with its feet at the nominal stance, on command 0, mid-stance for the
  // schedule, no torque: every penalty is 0 and the positive terms are at their maxima.
  robots::RobotState now = StandingState(), before = StandingState();
  const Eigen::VectorXd a = Eigen::VectorXd::Zero(12);
  RewardInputs in;
  in.now = &now;
  in.before = &before;
  in.action = &a;
  in.previous_action = &a;
  in.gait_frequency_hz = 2.0;
  in.commanded_body_height_m = 0.3;
  in.base_height_m = 0.3;
  in.foot_phases = {0.25, 0.75, 0.75, 0.25};
  in.desired_contact = {1.0, 0.0, 0.0, 1.0};
  in.control_dt_s = 0.02;
  const RewardBreakdown r = ComputeReward(in, w);
  EXPECT_DOUBLE_EQ(r.raw[static_cast<size_t>(RewardTerm::kLinearVelocityTracking)], 1.0);
  EXPECT_NEAR(r.raw[static_cast<size_t>(RewardTerm::kRaibertFootPlacement)], 0.0, 1e-24);
  EXPECT_DOUBLE_EQ(r.raw[static_cast<size_t>(RewardTerm::kSwingFootForce)], 2.0);
  EXPECT_DOUBLE_EQ(r.raw[static_cast<size_t>(RewardTerm::kStanceFootVelocity)], 2.0);
  EXPECT_NEAR(r.total, 0.02 * (1.0 + 0.5 + 2.0 + 2.0), 1e-12);
  double sum = 0.0;
  for (size_t k = 0; k < r.weighted.size(); ++k) {
    EXPECT_DOUBLE_EQ(r.weighted[k], w.weight[k] * 0.02 * r.raw[k]);
    sum += r.weighted[k];
  }
  EXPECT_DOUBLE_EQ(r.total, sum);

  // A torque of 10 N·m on one joint costs 1e-4·100·dt.
  now.tau(0) = 10.0;
  EXPECT_NEAR(ComputeReward(in, w).weighted[static_cast<size_t>(RewardTerm::kTorques)], -1e-4 * 100 * 0.02, 1e-15);
}

}  // namespace
}  // namespace locobench::train
