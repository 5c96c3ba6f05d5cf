// Divergence as a status (issue 16): each physical bound ends an episode as diverged with the quantity and its value
// in the message, ahead of the fall rules; the Solo12-sized robot at the user's Kp 3 / Kd 0.2 diverges within a
// second instead of flying to 297,088 m, and at Kd 0.05 it stands its whole episode.
#include "episodes/divergence.h"

#include <gtest/gtest.h>

#include "episodes/episode.h"
#include "episodes/termination.h"
#include "policies/builtin/stand_policy.h"
#include "robots/robot_loader.h"
#include "sim/world.h"
#include "terrains/heightfield.h"
#include "tests/solo_sized_robot.h"
#include "tests/temp_dir.h"

namespace locobench::episodes {
namespace {

robots::RobotModel SoloSized(double kp, double kd) {
  return robots::LoadRobot(testing::WriteSoloSizedRobot(testing::UniqueTempDir("divergence"), kp, kd));
}

// The robot standing still in its default pose on flat ground.
robots::RobotState Standing(const robots::RobotModel& model) {
  sim::InitialState initial;
  initial.p_WB.z() = model.config().nominal_base_height_m;
  return sim::World(model, nullptr, {}, initial).state();
}

TEST(DivergenceTest, BoundsScaleWithTheRobot) {
  const robots::RobotModel model = SoloSized(3.0, 0.05);
  const DivergenceBounds b = BoundsFor(model);
  EXPECT_EQ(b.base_speed_mps, 50.0);
  EXPECT_NEAR(b.base_rate_radps, 50.0 / 0.239, 1e-9);
  EXPECT_NEAR(b.joint_speed_radps, 100.0 / 0.239, 1e-9);
  EXPECT_NEAR(b.height_above_terrain_m, 2.39, 1e-9);
  EXPECT_NEAR(b.depth_below_terrain_m, 0.239, 1e-9);
}

TEST(DivergenceTest, EachBoundNamesItsQuantityAndValue) {
  const robots::RobotModel model = SoloSized(3.0, 0.05);
  const DivergenceBounds bounds = BoundsFor(model);
  const robots::RobotState standing = Standing(model);
  EXPECT_EQ(CheckDivergence(bounds, model, standing, nullptr), "");

  robots::RobotState s = standing;
  s.v_WB_W = Eigen::Vector3d(53.0, 0.0, 0.0);
  EXPECT_EQ(CheckDivergence(bounds, model, s, nullptr), "base speed 53 m/s > 50 m/s");
  s = standing;
  s.w_WB_W = Eigen::Vector3d(0.0, 0.0, -250.0);
  EXPECT_EQ(CheckDivergence(bounds, model, s, nullptr), "base angular speed 250 rad/s > 209.2 rad/s");
  s = standing;
  s.qd[model.joints()[2].q_index] = -1234.4;
  EXPECT_EQ(CheckDivergence(bounds, model, s, nullptr), "FL_KFE speed 1234 rad/s > 418.4 rad/s");
  s = standing;
  s.p_WB.z() = 3.0;
  EXPECT_EQ(CheckDivergence(bounds, model, s, nullptr), "base height above the terrain's highest point 3 m > 2.39 m");
  s = standing;
  s.p_WB.z() = -0.5;
  EXPECT_EQ(CheckDivergence(bounds, model, s, nullptr), "base depth below the terrain's lowest point 0.5 m > 0.239 m");
}

// Over a hole the terrain under the base is 10 m down: a robot standing beside it is not far above "the terrain",
// and one that fell in is not below it. Only the terrain's extremes count.
TEST(DivergenceTest, HolesAndPlateausDoNotCount) {
  const robots::RobotModel model = SoloSized(3.0, 0.05);
  std::vector<double> heights(10 * 10, 0.0);
  heights[5 * 10 + 5] = -10.0;
  heights[2 * 10 + 2] = 2.0;
  const terrains::Heightfield terrain(10, 10, 0.1, Eigen::Vector2d(-0.5, -0.5), heights);
  const DivergenceBounds bounds = BoundsFor(model);
  robots::RobotState s = Standing(model);
  EXPECT_EQ(CheckDivergence(bounds, model, s, &terrain), "");  // 0.24 m over ground next to a 10 m hole
  s.p_WB.z() = -10.0 + 0.1;                                    // lying at the bottom of the hole
  EXPECT_EQ(CheckDivergence(bounds, model, s, &terrain), "");
  s.p_WB.z() = 2.0 + 2.0;  // 2 m above a 2 m plateau: a leap, not yet a blow-up
  EXPECT_EQ(CheckDivergence(bounds, model, s, &terrain), "");
  s.p_WB.z() = 2.0 + 2.5;
  EXPECT_NE(CheckDivergence(bounds, model, s, &terrain), "");
  s.p_WB.z() = -10.3;
  EXPECT_NE(CheckDivergence(bounds, model, s, &terrain), "");
}

// A blow-up that also tilts the robot is diverged, not a fall charged to the policy.
TEST(DivergenceTest, DivergenceComesBeforeTheFallRules) {
  const robots::RobotModel model = SoloSized(3.0, 0.05);
  robots::RobotState s = Standing(model);
  s.R_WB = Eigen::Quaterniond(Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitX()));
  std::string detail;
  EXPECT_EQ(TerminationRules(model).Check(s, nullptr, &detail), metrics::Termination::kTilt);
  s.v_WB_W.x() = 6953.0;
  EXPECT_EQ(TerminationRules(model).Check(s, nullptr, &detail), metrics::Termination::kDiverged);
  EXPECT_EQ(detail, "diverged: base speed 6953 m/s > 50 m/s");
}

metrics::EpisodeRecord Stand(const robots::RobotModel& model, double seconds) {
  policies::builtin::StandParams params;
  params.control_rate_hz = 200.0;
  params.gravity_feed_forward = true;
  policies::builtin::StandPolicy policy(model, params);
  EpisodeSetup setup;
  setup.robot = &model;
  setup.length_s = seconds;
  setup.init.random_yaw = false;
  return RunEpisode(setup, policy);
}

// The reproduction: Kd 0.2 at dt 0.005 s (kd·dt/I ≈ 2.8 at the knee) ends diverged within a second, with
// every recorded speed still small; Kd 0.05 stands the whole time.
TEST(DivergenceTest, TheUnstableSoloSizedRobotDivergesEarlyAndTheStableOneStands) {
  const metrics::EpisodeRecord unstable = Stand(SoloSized(3.0, 0.2), 10.0);
  EXPECT_EQ(unstable.termination, metrics::Termination::kDiverged) << unstable.termination_detail;
  EXPECT_EQ(unstable.termination_detail.rfind("diverged: ", 0), 0u) << unstable.termination_detail;
  EXPECT_LT(unstable.termination_time_s, 1.0);
  for (const metrics::EpisodeSample& sample : unstable.samples) {
    ASSERT_TRUE(sample.state.IsFinite());
    EXPECT_LT(sample.state.v_WB_W.norm(), 1e3);
    EXPECT_LT(sample.state.qd.cwiseAbs().maxCoeff(), 1e4);
    EXPECT_LT(sample.state.p_WB.z(), 100.0);
  }
  const metrics::EpisodeRecord stable = Stand(SoloSized(3.0, 0.05), 10.0);
  EXPECT_EQ(stable.termination, metrics::Termination::kNone) << stable.termination_detail;
}

}  // namespace
}  // namespace locobench::episodes
