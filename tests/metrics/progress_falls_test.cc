#include <gtest/gtest.h>

#include "metrics/falls.h"
#include "metrics/progress.h"
#include "synthetic_record.h"

namespace locobench::metrics {
namespace {

using testing::MakeConstantRecord;

TEST(Progress, DistanceAndProgressOfAPerfectWalk) {
  // 0.5 m/s for 10 s: samples from t = 0.02 to 10 s, so the recorded displacement is 0.5 * 9.98 m.
  const EpisodeRecord r = MakeConstantRecord(10.0, 0.02, {0.5, 0.0, 0.0}, Eigen::Vector3d(0.5, 0.0, 0.0));
  EXPECT_NEAR(*DistanceM(r).value, 0.5 * 9.98, 1e-9);
  EXPECT_NEAR(CommandedDistanceM(r), 5.0, 1e-9);
  EXPECT_NEAR(*ProgressRatio(r).value, 0.5 * 9.98 / 5.0, 1e-9);
}

TEST(Progress, WalkingSidewaysIsNoProgressOnAForwardCommand) {
  const EpisodeRecord r = MakeConstantRecord(10.0, 0.02, {0.5, 0.0, 0.0}, Eigen::Vector3d(0.0, 0.5, 0.0));
  EXPECT_NEAR(*ProgressRatio(r).value, 0.0, 1e-9);
  EXPECT_NEAR(*DistanceM(r).value, 0.5 * 9.98, 1e-9);
}

TEST(Progress, EarlyEndExtrapolatesTheCommandedDistance) {
  // Asked for 20 s at 0.5 m/s, recorded 4 s at 0.5 m/s: commanded 10 m, achieved 0.5 * 3.98 m.
  EpisodeRecord r = MakeConstantRecord(4.0, 0.02, {0.5, 0.0, 0.0}, Eigen::Vector3d(0.5, 0.0, 0.0));
  r.episode_length_s = 20.0;
  EXPECT_NEAR(CommandedDistanceM(r), 10.0, 1e-9);
  EXPECT_NEAR(*ProgressRatio(r).value, 0.5 * 3.98 / 10.0, 1e-9);
}

TEST(Progress, StandingCommandHasNoProgressRatio) {
  const EpisodeRecord r = MakeConstantRecord(5.0, 0.02, {0.0, 0.0, 0.5}, Eigen::Vector3d::Zero());
  EXPECT_FALSE(ProgressRatio(r).has_value());
  EXPECT_EQ(ProgressRatio(r).status, "no commanded translation");
}

TEST(Falls, FallAtThreePointTwoGivesThreePointTwo) {
  EpisodeRecord r = MakeConstantRecord(3.2, 0.02, {0.5, 0.0, 0.0}, Eigen::Vector3d(0.5, 0.0, 0.0));
  r.episode_length_s = 20.0;
  r.termination = Termination::kTilt;
  r.termination_time_s = 3.2;
  ASSERT_TRUE(TimeToFallS(r).has_value());
  EXPECT_DOUBLE_EQ(*TimeToFallS(r).value, 3.2);
  EXPECT_EQ(*Fell(r).value, 1.0);
  EXPECT_EQ(*Success(r).value, 0.0);
}

TEST(Falls, NoFallIsMissingWithAStatus) {
  const EpisodeRecord r = MakeConstantRecord(10.0, 0.02, {0.5, 0.0, 0.0}, Eigen::Vector3d(0.5, 0.0, 0.0));
  EXPECT_FALSE(TimeToFallS(r).has_value());
  EXPECT_EQ(TimeToFallS(r).status, "no fall");
  EXPECT_EQ(*Fell(r).value, 0.0);
}

TEST(Falls, LeavingTheTerrainIsNeitherAFallNorScored) {
  EpisodeRecord r = MakeConstantRecord(6.0, 0.02, {0.5, 0.0, 0.0}, Eigen::Vector3d(0.5, 0.0, 0.0));
  r.termination = Termination::kLeftTerrain;
  r.termination_time_s = 6.0;
  EXPECT_FALSE(IsFall(r.termination));
  EXPECT_EQ(TimeToFallS(r).status, "left the terrain");
  EXPECT_EQ(Fell(r).status, "left the terrain");
  EXPECT_FALSE(Fell(r).has_value());
  EXPECT_FALSE(Success(r).has_value());
  EXPECT_EQ(Success(r).status, "left the terrain");
}

TEST(Falls, DivergedIsNeitherAFallNorASuccess) {
  EpisodeRecord r = MakeConstantRecord(2.0, 0.02, {0.5, 0.0, 0.0}, Eigen::Vector3d(0.5, 0.0, 0.0));
  r.termination = Termination::kDiverged;
  r.termination_time_s = 2.0;
  EXPECT_EQ(TimeToFallS(r).status, "diverged");
  EXPECT_FALSE(Fell(r).has_value());
  EXPECT_EQ(*Success(r).value, 0.0);
}

TEST(Success, NeedsHalfTheCommandedDistance) {
  EpisodeRecord fast = MakeConstantRecord(10.0, 0.02, {0.5, 0.0, 0.0}, Eigen::Vector3d(0.3, 0.0, 0.0));
  EXPECT_EQ(*Success(fast).value, 1.0);  // progress ≈ 0.6
  EpisodeRecord slow = MakeConstantRecord(10.0, 0.02, {0.5, 0.0, 0.0}, Eigen::Vector3d(0.2, 0.0, 0.0));
  EXPECT_EQ(*Success(slow).value, 0.0);  // progress ≈ 0.4
  EpisodeRecord standing = MakeConstantRecord(10.0, 0.02, {0.0, 0.0, 0.0}, Eigen::Vector3d::Zero());
  EXPECT_EQ(*Success(standing).value, 1.0);  // nothing to track: surviving is success
}

}  // namespace
}  // namespace locobench::metrics
