// Success on a directional tile (a straight staircase) means reaching the goal distance along the goal heading.
#include <gtest/gtest.h>

#include "metrics/falls.h"

namespace locobench::metrics {
namespace {

EpisodeRecord WalkedAlongX(double distance_m) {
  EpisodeRecord record;
  record.episode_length_s = 2.0;
  record.start_xy_m = Eigen::Vector2d(0.5, -0.2);
  record.goal_yaw_rad = 0.0;
  record.goal_distance_m = 3.98;  // stairs_straight defaults: 1 m + 8 × 0.31 m + 0.5 m
  for (int i = 1; i <= 100; ++i) {
    EpisodeSample sample;
    sample.state.time_s = 0.02 * i;
    sample.state.p_WB = Eigen::Vector3d(0.5 + distance_m * i / 100.0, -0.2, 0.3);
    sample.command.vx_mps = 0.4;
    record.samples.push_back(sample);
  }
  return record;
}

TEST(DirectionalSuccessTest, GoalReachedOrNot) {
  EXPECT_EQ(*Success(WalkedAlongX(4.0)).value, 1.0);
  EXPECT_EQ(*Success(WalkedAlongX(3.9)).value, 0.0);
  // Far enough, but the wrong way along the heading.
  EpisodeRecord backwards = WalkedAlongX(4.0);
  backwards.goal_yaw_rad = M_PI;
  EXPECT_EQ(*Success(backwards).value, 0.0);
  // A fall is a failure however far the robot got.
  EpisodeRecord fell = WalkedAlongX(5.0);
  fell.termination = Termination::kTilt;
  EXPECT_EQ(*Success(fell).value, 0.0);
}

}  // namespace
}  // namespace locobench::metrics
